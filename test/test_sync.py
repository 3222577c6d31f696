"""Matching by stamp without ROS: message_filters' ApproximateTimeSynchronizer rules, the mapper's
scan assembly, and the live pose buffer."""

import numpy as np
import pytest

from depth_completion_ros.msgs.sync import ApproximateTimeSynchronizer, EveryNthScan, NewestRoundRobin, ScanAssembler
from depth_completion_ros.sensors.se3 import PoseBuffer, PoseTrajectory, make_pose

MS = 1_000_000


def synchroniser(n=2, queue_size=10, slop_s=0.1):
    sets = []
    return ApproximateTimeSynchronizer(n, queue_size, slop_s, lambda *m: sets.append(m)), sets


def test_slop_is_inclusive_for_candidates_but_strict_for_the_spread():
    sync, sets = synchroniser(slop_s=0.1)
    sync.add(1, 100 * MS, "b")
    assert not sync.add(0, 0, "a")  # 100 ms apart: a candidate, but a spread of exactly slop is not below it
    assert sync.add(0, 1 * MS, "a2")  # 99 ms apart
    assert sets == [("a2", "b")]
    assert sync.queues[0] == {0: "a"} and sync.queues[1] == {}  # the matched messages are removed


def test_sets_come_in_input_order_with_the_nearest_candidate_first():
    sync, sets = synchroniser(slop_s=0.1)
    sync.add(0, 30 * MS, "far")
    sync.add(0, -20 * MS, "near")
    sync.add(1, 0, "new")  # both within slop: the nearer (-20 ms) wins
    assert sets == [("near", "new")]


def test_the_first_combination_in_product_order_wins_not_the_tightest():
    sync, sets = synchroniser(n=3, slop_s=0.09)
    sync.add(1, 40 * MS, "b+40")
    sync.add(1, -50 * MS, "b-50")
    sync.add(2, -55 * MS, "c-55")
    sync.add(2, 60 * MS, "c+60")
    # Candidates nearest first: b (40, -50), c (-55, 60). (40, -55) spreads 95 ms >= 90; the next in
    # product order, (40, 60), spreads 60 ms and is taken, though (-50, -55) would be tighter.
    assert sync.add(0, 0, "a")
    assert sets == [("a", "b+40", "c+60")]


def test_one_set_per_message_and_a_zero_slop_never_matches():
    sync, sets = synchroniser(slop_s=0.1)
    sync.add(0, 0, "a0")
    sync.add(0, 10 * MS, "a1")
    sync.add(1, 5 * MS, "b")
    assert len(sets) == 1 and len(sync.queues[0]) == 1
    zero, none = synchroniser(slop_s=0.0)
    zero.add(0, 7, "a")
    assert not zero.add(1, 7, "b") and none == []


def test_queue_size_evicts_the_oldest_even_the_new_message():
    sync, sets = synchroniser(queue_size=2, slop_s=0.1)
    for stamp in (0, 1000 * MS, 2000 * MS):
        sync.add(0, stamp, stamp)
    assert sorted(sync.queues[0]) == [1000 * MS, 2000 * MS]
    sync.add(1, 3000 * MS, "b1")
    sync.add(1, 4000 * MS, "b2")
    assert not sync.add(1, 5 * MS, "old")  # older than both it holds: evicted at once, nothing matches
    assert sorted(sync.queues[1]) == [3000 * MS, 4000 * MS] and sets == []


def test_bad_synchroniser_arguments_are_refused():
    with pytest.raises(ValueError, match="queue_size"):
        ApproximateTimeSynchronizer(2, 0, 0.1, print)


def until(latest_ns):
    """poses_cover for odometry from 0 up to latest_ns."""
    return lambda stamp: 0 <= stamp <= latest_ns


def test_a_scan_goes_out_when_every_camera_answered_and_the_poses_reach_it():
    assembler = ScanAssembler(["front", "left"], slop_s=0.05, timeout_s=10.0)
    assembler.add_scan(100 * MS, "scan", now_s=0.0)
    assembler.add_view("front", 104 * MS, "f")
    assert assembler.pop_ready(until(200 * MS), now_s=0.1) == []  # left is missing
    assembler.add_view("left", 98 * MS, "l")
    assert assembler.pop_ready(until(103 * MS), now_s=0.1) == []  # no pose at the front image yet
    (frame,) = assembler.pop_ready(until(104 * MS), now_s=0.1)
    assert frame.views == {"front": (104 * MS, "f"), "left": (98 * MS, "l")}
    assert not assembler.add_view("front", 110 * MS, "late")  # its scan is gone


def test_a_camera_that_moved_past_a_scan_or_a_timeout_releases_it():
    assembler = ScanAssembler(["front", "left"], slop_s=0.05, timeout_s=1.0)
    assembler.add_view("left", 95 * MS, "early")  # before its scan: waits for it
    assembler.add_scan(100 * MS, "s1", now_s=0.0)
    assembler.add_scan(300 * MS, "s2", now_s=0.0)
    assembler.add_view("front", 302 * MS, "f2")  # front skipped s1 (the newest-first completion)
    (s1,) = assembler.pop_ready(until(10**12), now_s=0.1)
    assert s1.scan == "s1" and s1.views == {"left": (95 * MS, "early")}
    assert assembler.pop_ready(until(10**12), now_s=0.5) == []  # s2 still waits for left
    (s2,) = assembler.pop_ready(until(-1), now_s=1.0)  # timed out: goes with what it has
    assert s2.views == {"front": (302 * MS, "f2")}


def test_without_cameras_scans_wait_only_for_poses_and_too_many_go_without_them():
    assembler = ScanAssembler([], slop_s=0.05, timeout_s=5.0, max_pending=2)
    for t in (1, 2, 3):
        assembler.add_scan(t * 100 * MS, t, now_s=0.0)
    # Three wait for poses, one more than max_pending: the oldest goes out unposed (the caller counts it).
    assert [f.scan for f in assembler.pop_ready(until(50 * MS), now_s=0.0)] == [1]
    assert [f.scan for f in assembler.pop_ready(until(250 * MS), now_s=0.0)] == [2]


def test_a_camera_that_cannot_keep_up_never_holds_scans_back_beyond_max_pending():
    assembler = ScanAssembler(["front"], slop_s=0.05, timeout_s=60.0, max_pending=3)
    for t in range(1, 6):
        assembler.add_scan(t * 100 * MS, t, now_s=0.0)
    ready = assembler.pop_ready(until(10**12), now_s=0.0)
    assert [f.scan for f in ready] == [1, 2] and all(f.views == {} for f in ready)
    assembler.add_view("front", 302 * MS, "f3")
    assert [(f.scan, f.views) for f in assembler.pop_ready(until(10**12), now_s=0.0)] == [(3, {"front": (302 * MS, "f3")})]


def test_after_time_jumps_back_only_the_previous_pass_is_forgotten():
    assembler = ScanAssembler(["front"], slop_s=0.05, timeout_s=5.0)
    assembler.add_scan(900 * MS, "old scan", now_s=0.0)
    assembler.add_view("front", 904 * MS, "old view")
    assembler.add_view("front", 104 * MS, "new view")  # the looped bag's first view overtook its scan
    assembler.forget_after(100 * MS)
    assembler.add_scan(100 * MS, "new scan", now_s=0.0)
    (frame,) = assembler.pop_ready(until(10**12), now_s=0.0)
    assert frame.scan == "new scan" and frame.views == {"front": (104 * MS, "new view")}
    sync, sets = synchroniser()
    sync.add(0, 900 * MS, "old")
    sync.add(1, 104 * MS, "new image")
    sync.forget_after(100 * MS)
    assert sync.add(0, 100 * MS, "new scan") and sets == [("new scan", "new image")] and sync.queues[0] == {}


def _poses(n=20):
    """A turning, accelerating path: n poses 20 ms apart."""
    from scipy.spatial.transform import Rotation

    stamps = 1_000 * MS + np.arange(n) * 20 * MS
    rotations = Rotation.from_euler("z", np.linspace(0, 1.0, n)[:, None]).as_matrix()
    poses = np.stack([make_pose(R, (0.1 * i, 0.02 * i * i, 0.0)) for i, R in enumerate(rotations)])
    return stamps, poses


def served_by_one(rr):
    """What a single worker takes next from a NewestRoundRobin: it hands each item back when done."""
    taken = rr.pop()
    if taken is not None:
        rr.done(taken[0])
    return taken


def test_round_robin_serves_every_camera_in_turn_with_its_newest_frame():
    rr = NewestRoundRobin(["a", "b", "c"])
    assert served_by_one(rr) is None
    # Camera a floods: only its newest frame waits, each replaced one is a drop.
    assert [rr.offer("a", k) for k in range(4)] == [False, True, True, True]
    rr.offer("c", 10)
    assert served_by_one(rr) == ("a", 3) and len(rr) == 1
    # a comes again at once, but c, after it in turn, goes first; then b, which never came, is skipped.
    rr.offer("a", 4)
    rr.offer("b", 20)
    assert [served_by_one(rr) for _ in range(4)] == [("b", 20), ("c", 10), ("a", 4), None]
    # However fast one camera offers, another waits at most one frame of each other camera.
    served = []
    rr.offer("c", 11)
    for k in range(5):
        rr.offer("a", 100 + k)
        rr.offer("b", 200 + k)
        served.append(served_by_one(rr)[0])
    assert served[:3] == ["b", "c", "a"] and "c" not in served[3:]
    # Lockstep keeps as many as it lets be in flight, each camera's oldest first: none is lost.
    rr = NewestRoundRobin(["a", "b"], depth=2)
    assert [rr.offer(s, k) for s, k in (("a", 1), ("b", 1), ("a", 2), ("b", 2))] == [False] * 4
    assert [served_by_one(rr) for _ in range(5)] == [("a", 1), ("b", 1), ("a", 2), ("b", 2), None]
    assert [rr.offer("a", k) for k in (3, 4, 5)] == [False, False, True] and served_by_one(rr) == ("a", 4)
    with pytest.raises(ValueError, match="unknown source"):
        rr.offer("d", 0)
    with pytest.raises(ValueError, match="distinct"):
        NewestRoundRobin(["a", "a"])


def test_round_robin_never_hands_out_two_items_of_one_camera_at_once():
    """Two workers: while one completes camera a's frame, a's next waits and the other worker takes
    b's; once a's is done, a's next is handed out, so a's results leave in a's order."""
    rr = NewestRoundRobin(["a", "b"], depth=2)
    for k in (1, 2):
        rr.offer("a", k)
    assert rr.pop() == ("a", 1)
    assert rr.pop() is None  # a's second frame waits for its first
    rr.offer("b", 10)
    assert rr.pop() == ("b", 10)
    rr.done("a")
    assert rr.pop() == ("a", 2) and rr.pop() is None and len(rr) == 0
    rr.done("b")
    rr.done("a")
    rr.offer("b", 11)
    assert served_by_one(rr) == ("b", 11)


def test_every_nth_scan_counts_from_the_first_and_afresh_when_stamps_go_back():
    """The 1st, 3rd, 5th scan of a 10 Hz lidar at n = 2; a bag played again keeps its first scan
    again, as the player's new pass does; a repeated stamp is a restart too."""
    keeper = EveryNthScan(2)
    stamps = [100, 200, 300, 400, 500, 100, 200, 300, 300, 400]
    assert [keeper.keep(t) for t in stamps] == [True, False, True, False, True, True, False, True, True, False]
    assert all(EveryNthScan(1).keep(t) for t in stamps[:5])
    with pytest.raises(ValueError, match="every_nth_scan"):
        EveryNthScan(0)


def test_pose_buffer_interpolates_like_the_trajectory_and_keeps_the_newest():
    stamps, poses = _poses()
    buffer = PoseBuffer(max_poses=8)
    for stamp, pose in zip(stamps, poses):
        buffer.append(int(stamp), pose)
    assert len(buffer) == 8 and buffer.latest_ns == stamps[-1]
    full = PoseTrajectory(stamps, poses)
    for query in (stamps[-8], stamps[-5] + 7 * MS, stamps[-1]):
        np.testing.assert_allclose(buffer.at(int(query)), full.at(int(query)), atol=1e-12)
    with pytest.raises(ValueError, match="no pose for stamp"):
        buffer.at(int(stamps[0]))
    with pytest.raises(ValueError, match="not after"):
        buffer.append(int(stamps[-1]), poses[-1])


def test_pose_buffer_interpolates_large_turns_like_scipys_slerp():
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(3)
    stamps = np.cumsum(rng.integers(1, 40, 60)) * MS
    poses = np.stack([make_pose(Rotation.random(random_state=i), rng.normal(0, 5, 3)) for i in range(60)])
    buffer = PoseBuffer()
    for stamp, pose in zip(stamps, poses):
        buffer.append(int(stamp), pose)
    full = PoseTrajectory(stamps, poses)
    for query in rng.integers(stamps[0], stamps[-1], 500):
        np.testing.assert_allclose(buffer.at(int(query)), full.at(int(query)), atol=1e-9)

