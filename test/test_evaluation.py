"""The offline experiments end to end on short simulated bags: dcr map (raw and completed) and
dcr eval-map against the simulator's ground truth."""

import json

import numpy as np
import pytest

from depth_completion_ros.cli import main
from depth_completion_ros.evaluation.map_metrics import evaluate_map
from depth_completion_ros.evaluation.mapping_run import build_map
from depth_completion_ros.mapping import OccupancyMap
from depth_completion_ros.mapping.octree import finest_voxels


def test_finest_voxels_tile_leaves_exactly():
    centres = np.array([[0.0, 0.0, 0.0], [1.0, 1.0, 1.0]])
    sizes = np.array([0.4, 0.1])
    voxels = np.concatenate(list(finest_voxels(centres, sizes, 0.1)))
    assert len(voxels) == 4**3 + 1
    big = voxels[np.linalg.norm(voxels - centres[0], axis=1) < 1]
    assert np.allclose(big.min(axis=0), -0.15) and np.allclose(big.max(axis=0), 0.15)


def test_free_volume_by_distance_matches_every_finest_voxel_counted_by_hand(raw_maps):
    """Against the finest voxels of the raw 64-beam map, each placed in its band by its own centre:
    tiling big leaves into blocks moves volume between bands by at most a block's half diagonal."""
    from scipy.spatial import cKDTree

    from depth_completion_ros.evaluation.beam_gap import free_volume_by_distance

    bag, maps = raw_maps
    occ = OccupancyMap.load(maps["raw64"][0] / "map.npz")
    positions = np.array([[0.0, 0.0, 1.5], [3.0, 0.0, 1.5]]) + occ.leaves()[0].mean(axis=0) * [1, 1, 0]
    edges = (0.0, 5.0, 15.0, 50.0)
    bands = free_volume_by_distance(occ, positions, edges)
    centres, sizes, log_odds = occ.leaves()
    voxels = np.concatenate(list(finest_voxels(centres[log_odds < 0], sizes[log_odds < 0], occ.config.resolution)))
    distance = cKDTree(positions).query(voxels)[0]
    exact = np.histogram(distance, edges)[0] * occ.config.resolution ** 3
    assert bands.sum() == pytest.approx(exact.sum(), rel=0.01)
    assert np.allclose(bands, exact, rtol=0.05)
    assert np.all(exact > 0)


def test_beam_gap_one_scan_of_sixteen_beams_frees_about_a_quarter_of_sixty_four(tmp_path):
    out = tmp_path / "gap.json"
    assert main(["beam-gap", "--rig", "ncd", "--seed", "3", "--duration", "0.6", "--checkpoints", "1",
                 "--json", str(out), "--plot", str(tmp_path / "gap.png")]) == 0
    result = json.loads(out.read_text())
    assert result["scans"] == 3 and result["scans_at"] == [1, 3]
    assert 3.0 < result["first_scan_ratio"] < 5.0  # one ring in four, from one pose
    assert result["final_ratio_raw64_over_raw16"] < result["first_scan_ratio"]  # motion fills the gaps
    assert result["travelled_m"][0] == 0.0 and result["travelled_m"][-1] > 0.3
    assert (tmp_path / "gap.png").stat().st_size > 10_000


@pytest.fixture(scope="module")
def raw_maps(simulated_bags, tmp_path_factory):
    bag = simulated_bags["mcap"]
    out = tmp_path_factory.mktemp("maps")
    return bag, {kind: (out / kind, build_map(bag.root, out / kind, kind)) for kind in ("raw16", "raw64")}


def test_map_writes_a_loadable_map_mesh_and_summary(raw_maps):
    _, maps = raw_maps
    for kind, (out, summary) in maps.items():
        occ = OccupancyMap.load(out / "map.npz")
        assert (out / "mesh.ply").stat().st_size > 0
        assert json.loads((out / "summary.json").read_text())["input"] == kind
        assert summary["scans"] == 3  # 0.5 s of 10 Hz lidar integrated at 5 Hz
        assert occ.free_volume() == pytest.approx(summary["free_volume_m3"])


def test_map_until_integrates_only_the_first_seconds(raw_maps, tmp_path):
    bag, maps = raw_maps
    summary = build_map(bag.root, tmp_path / "early", "raw16", until_s=0.2)
    assert summary["scans"] == 2 and summary["until_s"] == 0.2  # the scans at 0 and 0.2 s
    assert summary["free_volume_m3"] < maps["raw16"][1]["free_volume_m3"]


def test_sixty_four_beams_see_more_free_space_than_sixteen(raw_maps):
    _, maps = raw_maps
    assert maps["raw64"][1]["free_volume_m3"] > 1.2 * maps["raw16"][1]["free_volume_m3"]


def test_eval_map_scores_free_space_against_ground_truth(raw_maps, tmp_path):
    bag, maps = raw_maps
    out = tmp_path / "eval.json"
    assert main(["eval-map", "--map", str(maps["raw64"][0]), "--gt", str(bag.ground_truth), "--json", str(out)]) == 0
    metrics = json.loads(out.read_text())
    # Lidar free space is nearly all confirmed by the dense ground truth; completeness is bounded by it.
    assert metrics["incorrect_free_pct"] < 5.0
    assert 0 < metrics["correct_free_m3"] <= metrics["gt_free_m3"] * 1.02
    assert 0 < metrics["completeness_m3"] <= metrics["gt_occupied_m3"]
    assert metrics["map_memory_mb"] > 0
    # The survey covers only 4 m around the path in tests, so accuracy is checked near the sensor.
    assert np.isfinite(metrics["accuracy_m"])


def test_completed_input_adds_camera_depth(simulated_bags, raw_maps, tmp_path):
    bag, maps = raw_maps
    summary = build_map(bag.root, tmp_path / "linear", "completed", cameras="all", model="linear")
    assert summary["camera_frames"] == 3 * summary["scans"]
    assert summary["free_volume_m3"] > maps["raw16"][1]["free_volume_m3"]


def test_dcr_map_in_the_paper_protocol_stays_in_the_cameras_view(simulated_bags, raw_maps, tmp_path):
    bag, maps = raw_maps
    sparse16 = build_map(bag.root, tmp_path / "sparse16", "sparse16", cameras="all")
    sparse64 = build_map(bag.root, tmp_path / "sparse64", "sparse64", cameras="all")
    front = build_map(bag.root, tmp_path / "front", "sparse16", cameras="front")
    assert sparse16["camera_frames"] == 3 * sparse16["scans"] and front["camera_frames"] == front["scans"]
    assert sparse16["model"] is None and sparse16["cameras"] == ["front", "left", "right"]
    assert 0 < front["free_volume_m3"] < sparse16["free_volume_m3"] < sparse64["free_volume_m3"]
    assert sparse16["free_volume_m3"] < maps["raw16"][1]["free_volume_m3"]
    only = build_map(bag.root, tmp_path / "completed_only", "completed_only", cameras="all", model="linear")
    both = build_map(bag.root, tmp_path / "completed", "completed", cameras="all", model="linear")
    assert 0 < only["free_volume_m3"] < both["free_volume_m3"] and only["camera_frames"] == both["camera_frames"]


def test_map_refuses_an_unknown_camera(simulated_bags, tmp_path):
    with pytest.raises(ValueError, match="no camera 'rear'"):
        build_map(simulated_bags["mcap"].root, tmp_path / "m", "completed", cameras="rear", model="linear")


def test_an_empty_map_scores_no_free_space_and_no_completeness(raw_maps):
    bag, maps = raw_maps
    empty = OccupancyMap(OccupancyMap.load(maps["raw16"][0] / "map.npz").config)
    metrics = evaluate_map(empty, bag.ground_truth, progress=False)
    assert metrics["correct_free_m3"] == 0 and metrics["completeness_m3"] == 0


def test_contact_sheet_draws_the_bag_read_back(simulated_bags, tmp_path):
    from matplotlib.image import imread

    from depth_completion_ros.bagio.contact_sheet import write_contact_sheet
    from depth_completion_ros.sensors.calibration import load_calibration

    bag = simulated_bags["sqlite3"]
    png = write_contact_sheet(bag.bag, load_calibration(bag.ground_truth), tmp_path / "sheet.png", frames=2)
    pixels = imread(png)
    assert pixels.shape[0] > 500 and pixels.shape[1] > 1000, "two frames' rows plus the top view"
    assert pixels[..., :3].std() > 0.05, "the sheet shows images, not a blank canvas"


def _wall_map(distance: float) -> OccupancyMap:
    """A 40x30 camera at the origin looking along +z at a wall `distance` away."""
    from depth_completion_ros.sensors import PinholeCamera

    camera = PinholeCamera.from_intrinsics(40, 30, 30.0, 30.0, 19.5, 14.5)
    occ_map = OccupancyMap()
    occ_map.integrate_depth(np.full(camera.shape, distance, np.float32), None, camera, np.eye(4))
    return occ_map, camera


def test_reference_scoring_counts_every_class_voxel_by_voxel(tmp_path):
    from depth_completion_ros.evaluation.map_metrics import compare_to_reference, in_camera_views

    ours, camera = _wall_map(3.0)
    reference, _ = _wall_map(2.0)  # the reference sees a nearer wall: our free space beyond it is wrong
    res = ours.config.resolution
    # Brute force: every voxel centre of a box around both frusta, classified in both maps.
    axes = [np.arange(np.floor(lo / res), np.ceil(hi / res)) for lo, hi in ((-3.0, 3.0), (-2.5, 2.5), (-0.5, 3.5))]
    centres = (np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3) + 0.5) * res
    ours_free = ours.classify(centres) < 0
    theirs = reference.classify(centres)
    expected = np.array([np.sum(ours_free & (theirs < 0)), np.sum(ours_free & (theirs > 0)),
                         np.sum(ours_free & (theirs == 0))]) * res ** 3
    assert np.all(expected > 0)  # every class occurs: confirmed, contradicted (the near wall), unseen
    # Away from the boundary: no face neighbour (brute force over the same grid) is free in the reference.
    grid = {tuple(k): v for k, v in zip(np.floor(centres / res).astype(int), theirs)}
    wrong = np.floor(centres[ours_free & (theirs > 0)] / res).astype(int)
    faces = np.concatenate([np.eye(3, dtype=int), -np.eye(3, dtype=int)])
    deep = sum(all(grid.get(tuple(k + f), 0) >= 0 for f in faces) for k in wrong) * res ** 3
    assert 0 < deep < expected[1]  # the wall's band is thicker than a voxel: both kinds occur
    scores = compare_to_reference(ours, reference)
    np.testing.assert_allclose([scores["free_confirmed_m3"], scores["free_contradicted_m3"], scores["free_unseen_m3"]],
                               expected, rtol=1e-9)
    assert scores["free_contradicted_inside_m3"] == pytest.approx(deep)
    assert scores["free_m3"] == pytest.approx(ours.free_volume())
    assert scores["free_contradicted_pct"] == pytest.approx(100 * expected[1] / expected.sum())
    # Only inside the camera's view up to 2.5 m.
    narrow = in_camera_views(camera, [np.eye(4)], 2.5)  # nearer than 2.5 m
    inside = narrow(centres)
    scores = compare_to_reference(ours, reference, inside=narrow)
    assert scores["free_m3"] == pytest.approx(np.sum(ours_free & inside) * res ** 3)
    assert scores["free_m3"] < expected.sum()

    ours.save(tmp_path / "ours.npz")
    reference.save(tmp_path / "reference.npz")
    out = tmp_path / "scores.json"
    assert main(["eval-map", "--map", str(tmp_path / "ours.npz"), "--reference", str(tmp_path / "reference.npz"),
                 "--json", str(out)]) == 0
    assert json.loads(out.read_text())["free_contradicted_m3"] == pytest.approx(expected[1])


def test_ground_truth_is_built_once_per_configuration_and_again_when_damaged(raw_maps):
    from dataclasses import replace

    from depth_completion_ros.evaluation.map_metrics import ground_truth_occupancy

    bag, maps = raw_maps
    config = OccupancyMap.load(maps["raw16"][0] / "map.npz").config
    first = ground_truth_occupancy(bag.ground_truth, config, progress=False)
    cached = sorted((bag.ground_truth / "cache").glob("ground_truth_*.npz"))
    again = ground_truth_occupancy(bag.ground_truth, replace(config, threads=1), progress=False)  # threads: same file
    assert sorted((bag.ground_truth / "cache").glob("ground_truth_*.npz")) == cached
    np.testing.assert_array_equal(again.occupied_voxels(), first.occupied_voxels())
    assert again.free_volume() == first.free_volume() > 0
    coarser = ground_truth_occupancy(bag.ground_truth, replace(config, resolution=0.2), progress=False)
    assert len(list((bag.ground_truth / "cache").glob("ground_truth_*.npz"))) == len(cached) + 1
    assert coarser.config.resolution == 0.2
    for path in cached:
        path.write_bytes(path.read_bytes()[:100])  # cut short
    rebuilt = ground_truth_occupancy(bag.ground_truth, config, progress=False)
    np.testing.assert_array_equal(rebuilt.occupied_voxels(), first.occupied_voxels())


def test_dcr_experiments_writes_every_table_from_dcr_commands_and_reuses_them(simulated_bags, tmp_path):
    bag = simulated_bags["mcap"]  # maths3cam: three cameras
    assert main(["dataset", "--out", str(tmp_path / "campus_test"), "--rig", "ncd", "--seeds", "100", "--samples", "2"]) == 0
    args = ["experiments", "--out", str(tmp_path / "reports"), "--work", str(tmp_path / "work"), "--bag", str(bag.root),
            "--campus-test", str(tmp_path / "campus_test"), "--kitti", str(tmp_path / "no_kitti"),
            "--kitti-test", str(tmp_path / "no_kitti_test"), "--kitti-bag", str(tmp_path / "no_kitti_bag"),
            "--kitti-val-bag", str(tmp_path / "no_kitti_val_bag"), "--rhos", "2,1000", "--plan-runs", "2", "--skip-runtime"]
    assert main(args) == 0
    results = json.loads((tmp_path / "reports" / "experiments.json").read_text())
    assert set(results["table_1"]["campus"]) >= {"linear", "ipbasic", "default", "default_raw_sigma"}
    assert results["table_1"]["campus"]["default"]["n_frames"] == 2 and "skipped" in results["table_1"]["kitti_real"]
    assert "skipped" in results["kitti_maps"] and "skipped" in results["kitti_validation_maps"]
    maps = results["table_2"]
    assert set(maps) == {"sparse16", "sparse64", "completed_only_mono", "completed_only_3cam", "raw16", "raw64", "completed_3cam"}
    assert maps["completed_only_3cam"]["camera_frames"] == 3 * maps["completed_only_mono"]["camera_frames"] > 0
    assert maps["sparse16"]["camera_frames"] == maps["completed_only_3cam"]["camera_frames"]
    bands = maps["completed_only_3cam"]["completed_pixels_by_band"]
    assert sum(b["pixels"] for b in bands.values()) > 0 and maps["sparse16"]["completed_pixels_by_band"] is None
    # The rho = 2 map of the ablation is Table II's; no rejection frees at least as much.
    assert results["rho_ablation"]["2.0"] == maps["completed_only_3cam"]
    assert results["rho_ablation"]["1000.0"]["free_m3"] >= results["rho_ablation"]["2.0"]["free_m3"]
    campus = results["table_1"]["campus"]
    assert campus["default"]["bands"] != campus["default_raw_sigma"]["bands"]
    assert campus["default_raw_sigma"]["sigma_calibrated"] is False and campus["default"]["sigma_calibrated"] is True
    assert all(0 <= p["success_rate"] <= 1 and p["runs"] == 2 for p in results["planning"].values())
    assert all(isinstance(c["holds"], bool) for c in results["claims"]) and len(results["claims"]) >= 9
    assert any(c.startswith("dcr map --bag") for c in results["commands"])
    text = (tmp_path / "reports" / "experiments.md").read_text()
    assert "Table II" in text and "The paper's protocol" in text and "rho_ablation.png" in text and (tmp_path / "reports" / "rho_ablation.png").is_file()
    logs = sorted((tmp_path / "work" / "logs").iterdir())
    assert main(args) == 0  # every step's output is there: nothing runs again
    assert sorted((tmp_path / "work" / "logs").iterdir()) == logs
