"""Matching messages of several topics by stamp, as the nodes need it (no rclpy).

`ApproximateTimeSynchronizer` follows the rules of message_filters' Python implementation (not on
PyPI here); `ScanAssembler` gathers each kept scan with the completed depth its cameras send for
it, so the mapper fuses a scan and its views together, in order, without waiting forever;
`NewestRoundRobin` hands a worker slower than its inputs the newest frame of each source in turn;
`EveryNthScan` says which scans of the lidar the graph integrates.
"""

from __future__ import annotations

import itertools
from collections import deque
from dataclasses import dataclass, field


class EveryNthScan:
    """Every n-th scan of a lidar, counting from the first: the player (for lockstep), the sync node
    and the mapper each take the same scans of a bag so. A stamp at or before the one before (a bag
    played again, a restarted driver) starts the count afresh, as a new pass of the player does."""

    def __init__(self, n: int):
        if n < 1:
            raise ValueError(f"every_nth_scan must be >= 1, got {n}")
        self.n = n
        self.seen = 0
        self.last_ns: int | None = None

    def keep(self, stamp_ns: int) -> bool:
        if self.last_ns is not None and stamp_ns <= self.last_ns:
            self.seen = 0
        self.last_ns = stamp_ns
        self.seen += 1
        return (self.seen - 1) % self.n == 0


class ApproximateTimeSynchronizer:
    """message_filters.ApproximateTimeSynchronizer over integer stamps (ns).

    One queue per input keyed by stamp; a new message evicts its queue's oldest stamps beyond
    `queue_size`; candidates from every other input lie within `slop` (inclusive) of the new stamp,
    nearest first; the first combination in itertools.product order whose spread is strictly below
    `slop` is passed to `callback` in input order and removed. At most one set per message, so a
    slop of 0 never matches.
    """

    def __init__(self, num_inputs: int, queue_size: int, slop_s: float, callback):
        if num_inputs < 1 or queue_size < 1 or not slop_s >= 0:
            raise ValueError(f"need num_inputs >= 1, queue_size >= 1 and slop >= 0, got {num_inputs}, "
                             f"{queue_size}, {slop_s}")
        self.queues: list[dict] = [{} for _ in range(num_inputs)]
        self.queue_size = queue_size
        self.slop_ns = round(slop_s * 1e9)
        self.callback = callback

    def forget_after(self, stamp_ns: int):
        """Drop what is queued with stamps after `stamp_ns` (plus slop): after time jumps back, as when a
        bag loops, the previous pass's messages would otherwise crowd out the new ones (not in
        message_filters, which leaves this to the user)."""
        for queue in self.queues:
            for stale in [s for s in queue if s > stamp_ns + self.slop_ns]:
                del queue[stale]

    def add(self, index: int, stamp_ns: int, message) -> bool:
        """Queue `message` of input `index`; returns whether it completed a set."""
        queue = self.queues[index]
        queue[stamp_ns] = message
        while len(queue) > self.queue_size:
            del queue[min(queue)]
        candidates = []
        for other, other_queue in enumerate(self.queues):
            if other == index:
                continue
            near = sorted((s for s in other_queue if abs(s - stamp_ns) <= self.slop_ns), key=lambda s: abs(s - stamp_ns))
            if not near:
                return False
            candidates.append(near)
        for combination in itertools.product(*candidates):
            stamps = [*combination[:index], stamp_ns, *combination[index:]]
            if max(stamps) - min(stamps) < self.slop_ns and all(s in q for q, s in zip(self.queues, stamps)):
                messages = [q.pop(s) for q, s in zip(self.queues, stamps)]
                self.callback(*messages)
                return True
        return False


class ExactPairs:
    """Two halves of one frame that arrive on two topics with the same stamp (image and sparse depth,
    depth and sigma): `add` returns the pair (first, second) once both halves of a stamp are in.
    Each side keeps at most `max_unpaired` halves waiting; the oldest beyond that are dropped."""

    def __init__(self, max_unpaired: int = 10):
        self.waiting = ({}, {})
        self.max_unpaired = max_unpaired
        self.dropped = 0

    def add(self, which: int, stamp_ns: int, half):
        mine, other = self.waiting[which], self.waiting[1 - which]
        if stamp_ns in other:
            partner = other.pop(stamp_ns)
            return (half, partner) if which == 0 else (partner, half)
        mine[stamp_ns] = half
        while len(mine) > self.max_unpaired:
            del mine[min(mine)]
            self.dropped += 1
        return None


class NewestRoundRobin:
    """The newest items of each source (a camera), handed out one at a time, the sources in turn: a
    worker slower than its inputs always takes fresh data, no source starves, and nothing queues up.

    Each source keeps its newest `depth` items (1: only the newest; lockstep replay, which bounds the
    frames in flight, keeps that many so none is lost) and hands them out oldest first. `offer`
    returns whether it pushed out an older item (a drop); `pop` returns (source, item) of the next
    source in `sources` order, after the one served last, that holds an item and has none out, or
    None; `done(source)` hands that source's item back in. So several workers never hold two items
    of one source at once, and each source's results leave in its own order."""

    def __init__(self, sources, depth: int = 1):
        self.sources = list(sources)
        if len(set(self.sources)) != len(self.sources) or not self.sources or depth < 1:
            raise ValueError(f"sources must be distinct and at least one, and depth >= 1, got {self.sources}, {depth}")
        self.pending = {source: deque(maxlen=depth) for source in self.sources}
        self.out: set = set()  # the sources whose item a worker holds
        self.next_index = 0

    def offer(self, source, item) -> bool:
        if source not in self.pending:
            raise ValueError(f"unknown source {source!r} (have {self.sources})")
        kept = self.pending[source]
        dropped = len(kept) == kept.maxlen
        kept.append(item)
        return dropped

    def pop(self):
        for k in range(len(self.sources)):
            index = (self.next_index + k) % len(self.sources)
            source = self.sources[index]
            if self.pending[source] and source not in self.out:
                self.next_index = index + 1
                self.out.add(source)
                return source, self.pending[source].popleft()
        return None

    def done(self, source):
        self.out.discard(source)

    def __len__(self) -> int:
        return sum(len(kept) for kept in self.pending.values())


@dataclass
class PendingScan:
    stamp_ns: int
    scan: object
    arrived_s: float
    views: dict = field(default_factory=dict)  # camera -> (stamp_ns, view)


class ScanAssembler:
    """Each scan with the view (completed depth) of every camera within `slop` of it.

    A scan is ready, oldest first, once every camera has either sent its view or sent a view newer
    than the scan (the completion node skipped it to keep up), and the poses reach every stamp it
    needs; once its pose is known and `timeout_s` is up (0: at once), or when more than `max_pending`
    scans wait behind it, it goes with what it has (a scan is never held back for a camera that cannot
    keep up). A scan whose pose does not come goes after `pose_timeout_s` (or `timeout_s` if longer),
    for the caller to report. Views that arrive before their scan wait in a short per-camera queue;
    views for a scan already handed out are late: the caller fuses them on their own.
    """

    def __init__(self, cameras: list[str], slop_s: float, timeout_s: float, max_pending: int = 10,
                 pose_timeout_s: float = 1.0):
        self.cameras = list(cameras)
        self.slop_ns = round(slop_s * 1e9)
        self.timeout_s = timeout_s
        self.pose_timeout_s = pose_timeout_s
        self.pending: deque[PendingScan] = deque()
        self.early = {c: deque(maxlen=max_pending) for c in self.cameras}
        self.newest_view_ns = {c: None for c in self.cameras}
        self.max_pending = max_pending
        self.last_out_ns: int | None = None

    def clear(self):
        self.forget_after(-(2**62))

    def forget_after(self, stamp_ns: int):
        """Drop the scans and views stamped after `stamp_ns` (plus slop), for when time jumps back."""
        limit = stamp_ns + self.slop_ns
        self.pending = deque(f for f in self.pending if f.stamp_ns <= limit)
        for camera, queue in self.early.items():
            self.early[camera] = deque((item for item in queue if item[0] <= limit), maxlen=queue.maxlen)
            self.newest_view_ns[camera] = max((item[0] for item in self.early[camera]), default=None)
        self.last_out_ns = None

    def add_scan(self, stamp_ns: int, scan, now_s: float):
        """Queue a scan (with any of its views that came first)."""
        frame = PendingScan(stamp_ns, scan, now_s)
        for camera, queue in self.early.items():
            for item in list(queue):
                if abs(item[0] - stamp_ns) <= self.slop_ns:
                    self._attach(frame, camera, item)
                    queue.remove(item)
        self.pending.append(frame)

    def add_view(self, camera: str, stamp_ns: int, view) -> bool:
        """Attach a camera's view to its scan; returns False if that scan was already handed out."""
        newest = self.newest_view_ns[camera]
        self.newest_view_ns[camera] = stamp_ns if newest is None else max(newest, stamp_ns)
        near = [f for f in self.pending if abs(f.stamp_ns - stamp_ns) <= self.slop_ns]
        if near:
            self._attach(min(near, key=lambda f: abs(f.stamp_ns - stamp_ns)), camera, (stamp_ns, view))
            return True
        if self.last_out_ns is not None and stamp_ns <= self.last_out_ns + self.slop_ns:
            return False
        self.early[camera].append((stamp_ns, view))
        return True

    @staticmethod
    def _attach(frame: PendingScan, camera: str, item: tuple):
        current = frame.views.get(camera)
        if current is None or abs(item[0] - frame.stamp_ns) < abs(current[0] - frame.stamp_ns):
            frame.views[camera] = item

    def _settled(self, frame: PendingScan) -> bool:
        return all(c in frame.views or (self.newest_view_ns[c] or -1) > frame.stamp_ns + self.slop_ns
                   for c in self.cameras)

    def pop_ready(self, poses_cover, now_s: float) -> list[PendingScan]:
        """The scans ready to fuse, oldest first; `poses_cover(stamp_ns)` says whether the odometry has it."""
        ready = []
        while self.pending:
            frame = self.pending[0]
            waited = now_s - frame.arrived_s
            crowded = len(self.pending) > self.max_pending
            scan_posed = poses_cover(frame.stamp_ns)
            views_posed = all(poses_cover(s) for s, _ in frame.views.values())
            # With its pose: once its views are in, or the camera timeout is up (0: at once). Without
            # it: once both timeouts are up, to be reported as having no pose.
            due = scan_posed and ((self._settled(frame) and views_posed) or waited >= self.timeout_s)
            if not (due or crowded or waited >= max(self.timeout_s, self.pose_timeout_s)):
                break
            ready.append(self.pending.popleft())
            self.last_out_ns = frame.stamp_ns
        return ready
