"""The paper's camera-view protocol (sparse16, sparse64, completed_only) and the calibrated sigma."""

import json

import numpy as np
import pytest
from scipy.stats import norm

from depth_completion_ros.cli import main
from depth_completion_ros.completion.calibration import BandStats, SigmaCalibration, band_index, fit_calibration
from depth_completion_ros.completion.checkpoint import read_checkpoint, write_checkpoint
from depth_completion_ros.completion.inference import DepthCompleter, make_completer, resolve_checkpoint
from depth_completion_ros.mapping import MapConfig, OccupancyMap
from depth_completion_ros.pipeline import PipelineConfig, ReconstructionPipeline, completion_for_map, trusted_pixels
from depth_completion_ros.sensors.camera import PinholeCamera
from depth_completion_ros.sensors.lidar import OS1_64
from depth_completion_ros.sensors.projection import lidar_support, project_to_depth
from depth_completion_ros.sensors.se3 import invert
from depth_completion_ros.sensors.sigma import linear_sigma

# The optical frame (z forward, x right, y down) looking along the lidar's x axis, 0.1 m above it.
T_LIDAR_CAM = np.array([[0, 0, 1, 0.05], [-1, 0, 0, 0], [0, -1, 0, 0.1], [0, 0, 0, 1]], dtype=float)
CAMERA = PinholeCamera(96, 64, np.array([[60.0, 0, 47.5], [0, 60.0, 31.5], [0, 0, 1]]))
T_WORLD_LIDAR = np.eye(4)
T_WORLD_LIDAR[:3, 3] = (1.0, -0.5, 1.2)


def box_scan(half=(7.0, 6.0), floor=-1.2, ceiling=2.5):
    """Every OS1-64 beam's return off the walls, floor and ceiling of a box room around the lidar."""
    d = OS1_64.ray_directions().reshape(-1, 3)
    with np.errstate(divide="ignore"):
        t = np.min(np.stack([np.where(d[:, 0] > 0, half[0] / d[:, 0], np.inf), np.where(d[:, 0] < 0, -half[0] / d[:, 0], np.inf),
                             np.where(d[:, 1] > 0, half[1] / d[:, 1], np.inf), np.where(d[:, 1] < 0, -half[1] / d[:, 1], np.inf),
                             np.where(d[:, 2] > 0, ceiling / d[:, 2], np.inf), np.where(d[:, 2] < 0, floor / d[:, 2], np.inf)]), axis=0)
    rings = np.repeat(np.arange(OS1_64.rings), OS1_64.columns)
    return (d * t[:, None]).astype(np.float32), rings


def camera_only_map(points):
    """The reference: the points projected into the camera and fused as a depth image with the linear model."""
    reference = OccupancyMap(MapConfig())
    sparse = project_to_depth(points, invert(T_LIDAR_CAM), CAMERA, max_range=reference.config.max_range)
    reference.integrate_depth(sparse, None, CAMERA, T_WORLD_LIDAR @ T_LIDAR_CAM)
    return reference, sparse


@pytest.mark.parametrize("input_kind, keep", [("sparse16", 4), ("sparse64", 1)])
def test_sparse_inputs_fuse_the_kept_returns_as_a_depth_image_in_each_camera_and_nothing_else(input_kind, keep):
    xyz, rings = box_scan()
    pipeline = ReconstructionPipeline(OccupancyMap(MapConfig()), OS1_64, PipelineConfig(input_kind))
    used = pipeline.integrate_scan(xyz, rings, T_WORLD_LIDAR, [(CAMERA, T_LIDAR_CAM)])
    assert used == len(xyz) // keep
    reference, sparse = camera_only_map(xyz[rings % keep == 0])
    assert np.count_nonzero(sparse) > 100
    leaves, reference_leaves = pipeline.map.leaves(), reference.leaves()
    for ours, theirs in zip(leaves, reference_leaves):
        np.testing.assert_array_equal(ours, theirs)
    # Behind the camera nothing is known, where the 360-degree raw input knows free space.
    behind = T_WORLD_LIDAR[:3, 3] + np.array([[-3.0, 0.0, 0.0], [-2.0, 1.0, 0.3]])
    assert np.all(pipeline.map.classify(behind) == 0)
    raw = ReconstructionPipeline(OccupancyMap(MapConfig()), OS1_64, PipelineConfig("raw64"))
    raw.integrate_scan(xyz, rings, T_WORLD_LIDAR, [(CAMERA, T_LIDAR_CAM)])  # the 360-degree input ignores cameras
    assert np.all(raw.map.classify(behind) == -1)


def test_completed_only_fuses_the_completed_images_without_the_scan():
    xyz, rings = box_scan()
    image = np.full(CAMERA.shape, 128, np.uint8)
    pipelines = {kind: ReconstructionPipeline(OccupancyMap(MapConfig()), OS1_64, PipelineConfig(kind), make_completer("linear"))
                 for kind in ("completed", "completed_only")}
    for pipeline in pipelines.values():
        pipeline.integrate_scan(xyz, rings, T_WORLD_LIDAR)
        (sparse, depth, sigma), = pipeline.complete_views([(image, CAMERA, T_WORLD_LIDAR @ T_LIDAR_CAM)], xyz, rings,
                                                          T_WORLD_LIDAR)
        pipeline.fuse_completion(depth, sigma, CAMERA, T_WORLD_LIDAR @ T_LIDAR_CAM)
    reference = OccupancyMap(MapConfig())
    reference.integrate_depth(depth, sigma, CAMERA, T_WORLD_LIDAR @ T_LIDAR_CAM)
    for ours, theirs in zip(pipelines["completed_only"].map.leaves(), reference.leaves()):
        np.testing.assert_array_equal(ours, theirs)
    # The robot's protocol fuses the 360-degree scan too, which frees space all round.
    assert pipelines["completed"].map.free_volume() > 1.3 * pipelines["completed_only"].map.free_volume() > 0


def test_pipeline_config_names_its_inputs():
    with pytest.raises(ValueError, match="input must be one of"):
        PipelineConfig("sparse32")
    assert [PipelineConfig(k).fuses_scan for k in ("raw16", "sparse16", "completed_only")] == [True, False, False]
    assert PipelineConfig("completed_only").completes and not PipelineConfig("sparse64").completes


# ------------------------------------------------------------------ sigma calibration
def test_band_index_and_band_stats_against_counts_by_hand():
    depth = np.array([1.0, 4.99, 5.0, 12.0, 30.0, 60.0])
    np.testing.assert_array_equal(band_index(depth), [0, 0, 1, 2, 3, 3])
    sigma = np.array([0.1, 0.1, 1.0, 0.5, 0.2, 0.1])
    error = np.array([0.05, -0.25, 0.5, 1.2, -0.1, 0.0])
    stats = BandStats(rho=2.0)
    stats.add(depth, sigma, error)
    r = stats.result()
    # 60 m lies beyond the map's range and is not counted; 0-5 m: |e| 0.05 <= 0.1, 0.25 <= 3 * 0.1.
    assert [r[b]["pixels"] for b in r] == [2, 1, 1, 1]
    assert r["0-5 m"]["within_1sigma"] == 50.0 and r["0-5 m"]["within_3sigma"] == 100.0
    assert r["10-20 m"]["within_2sigma"] == 0.0 and r["10-20 m"]["within_3sigma"] == 100.0
    # The gate: sigma <= 2 sigma(d): 0.1 <= 2 * 0.06; 1.0 > 2 * 0.26; 0.5 <= 2 * 0.2 is false; 0.2 <= 0.4.
    assert 2 * linear_sigma(np.array([1.0]))[0] == pytest.approx(0.12)
    assert [r[b]["pass_rho"] for b in r] == [100.0, 0.0, 0.0, 100.0]
    # Errors within the gate's own bound 2 sigma(d) (sigma(d) is sigma_max, 0.2 m, from 3.33 m on):
    # 0.05 <= 0.12 and 0.25 <= 0.4; 0.5 > 0.4; 1.2 > 0.4; 0.1 <= 0.4.
    assert 2 * linear_sigma(np.array([4.99, 30.0])) == pytest.approx([0.4, 0.4])
    assert [r[b]["within_gate"] for b in r] == [100.0, 0.0, 0.0, 100.0]
    assert r["0-5 m"]["share_pct"] == pytest.approx(40.0)


def synthetic_pixels(rng, n=400_000):
    """Gaussian errors whose spread is k times the predicted sigma: k a different value per band, and
    growing with sigma in the far band."""
    depth, sigma = rng.uniform(0.5, 45.0, n), rng.uniform(0.05, 1.5, n)
    k = np.choose(band_index(depth), [0.2, 0.4, 0.8, 1.0]) * np.where(band_index(depth) == 3, 1 + sigma, 1)
    return depth, sigma, k, rng.normal(0, 1, n) * k * sigma


def test_calibration_recovers_a_known_error_spread_per_band_and_keeps_the_ranking():
    rng = np.random.default_rng(3)
    depth, sigma, _, error = synthetic_pixels(rng)
    calibration = fit_calibration(depth, sigma, error, fitted_on="synthetic")
    # On fresh pixels from the same law, 68.3 / 95.4 % lie within 1 / 2 calibrated sigma per band.
    depth2, sigma2, k2, error2 = synthetic_pixels(rng)
    calibrated = calibration.apply(depth2, sigma2)
    stats = BandStats(max_range=50.0)
    stats.add(depth2, calibrated, error2)
    for band, r in stats.result().items():
        assert r["within_1sigma"] == pytest.approx(68.3, abs=1.5), band
        assert r["within_2sigma"] == pytest.approx(95.4, abs=1.5), band
    # The true sigma is k * sigma: the calibrated one follows it (bins are wide at the ends).
    mid = (sigma2 > 0.3) & (sigma2 < 1.2)
    np.testing.assert_allclose(np.median(calibrated[mid] / (k2[mid] * sigma2[mid])), norm.ppf(0.5 + 0.6827 / 2), rtol=0.05)
    for b in range(4):  # monotone within a band
        sel = band_index(depth2) == b
        order = np.argsort(sigma2[sel])
        assert np.all(np.diff(calibrated[sel][order]) >= -1e-6)
    assert SigmaCalibration.from_dict(json.loads(json.dumps(calibration.to_dict()))) == calibration
    # apply() is, per band, np.interp of log(calibrated / predicted) in log sigma, flat beyond the knots.
    bands = band_index(depth2)
    for b, (x, y) in enumerate(zip(calibration.sigma_knots, calibration.calibrated_knots)):
        sel = bands == b
        lx = np.log(x)
        expected = sigma2[sel] * np.exp(np.interp(np.log(sigma2[sel]), lx, np.log(y) - lx))
        np.testing.assert_allclose(calibrated[sel], expected, rtol=1e-5)
    assert calibration.apply(np.full((2, 3), 7.0), np.full((2, 3), 0.2)).shape == (2, 3)


def test_lidar_support_brackets_the_pixels_between_two_returns_of_their_column():
    sparse = np.zeros((7, 12), np.float32)
    sparse[1, 0] = 3.0  # a return at row 1 and one at row 5, both in column 0
    sparse[5, 0] = 3.5
    sparse[2, 11] = 9.0  # one return only: it brackets its own row alone
    support = lidar_support(sparse, reach=2)
    expected = np.zeros((7, 12), bool)
    expected[1:6, 0:3] = True  # rows 1-5, columns within 2 of column 0
    expected[2, 9:12] = True
    np.testing.assert_array_equal(support, expected)
    np.testing.assert_array_equal(lidar_support(np.stack([sparse, sparse]), reach=2), np.stack([expected, expected]))


def test_trusted_pixels_match_scipy_filters_on_random_images():
    """The brute-force reference: a dilation per row and cumulative maxima for the support, scipy's
    maximum_filter and minimum_filter for the depth edges."""
    from scipy.ndimage import maximum_filter, maximum_filter1d, minimum_filter

    def support_reference(sparse, reach):
        near = maximum_filter1d(sparse > 0, size=2 * reach + 1, axis=-1)
        above = np.maximum.accumulate(near, axis=-2)
        return above & np.flip(np.maximum.accumulate(np.flip(near, axis=-2), axis=-2), axis=-2)

    rng = np.random.default_rng(0)
    for trial in range(60):
        h, w = rng.integers(1, 30, 2)
        depth = (rng.uniform(1, 2, (h, w)) * rng.choice([1.0, 1.05, 1.2], (h, w))).astype(np.float32)
        sparse = np.where(rng.random((h, w)) < [0.0, 0.03, 0.2, 0.6][trial % 4], depth, 0).astype(np.float32)
        for reach in (0, 1, 4):
            np.testing.assert_array_equal(lidar_support(sparse, reach), support_reference(sparse, reach))
        span = (maximum_filter(depth, 5) - minimum_filter(depth, 5)) / depth
        np.testing.assert_array_equal(trusted_pixels(depth, sparse), support_reference(sparse, 4) & (span <= 0.1))
    depth = np.full((9, 9), 5.0, np.float32)
    depth[4, 4] = np.nan  # a NaN puts its whole window on an edge
    expected = np.ones((9, 9), bool)
    expected[2:7, 2:7] = False
    np.testing.assert_array_equal(trusted_pixels(depth, np.full((9, 9), 5.0, np.float32)), expected)


def test_a_malformed_calibration_is_refused_naming_what_is_wrong():
    with pytest.raises(ValueError, match="increase"):
        SigmaCalibration((0.0, 5.0), ((0.2, 0.1),), ((0.1, 0.2),), 0.68, "x")
    with pytest.raises(ValueError, match="one knot list per band"):
        SigmaCalibration((0.0, 5.0, 10.0), ((0.1,),), ((0.1,),), 0.68, "x")
    with pytest.raises(ValueError, match="malformed sigma calibration"):
        SigmaCalibration.from_dict({"band_edges": [0, 5]})
    with pytest.raises(ValueError, match="at least 200"):
        fit_calibration(np.ones(10), np.ones(10), np.ones(10), "x")


def test_completed_pixels_are_trusted_between_the_rings_and_off_depth_edges():
    sparse = np.zeros((12, 20), np.float32)
    sparse[2, :] = 5.0  # two kept rings, at rows 2 and 9
    sparse[9, :] = 5.0
    depth = np.full((12, 20), 5.0, np.float32)
    depth[:, 14:] = 9.0  # a depth edge between columns 13 and 14
    trusted = trusted_pixels(depth, sparse)
    expected = np.zeros((12, 20), bool)
    expected[2:10, :] = True  # bracketed: rows 2-9
    expected[:, 12:16] = False  # within 2 columns of the edge, the 5 x 5 window spans 5-9 m (80 %)
    np.testing.assert_array_equal(trusted, expected)
    sigma = np.full((12, 20), 0.1, np.float32)
    sparse[9, 13] = 7.0  # one ring's return inside the edge's window
    fused_depth, fused_sigma = completion_for_map(depth, sigma, sparse)
    measured = sparse > 0
    # The lidar's returns are kept as measured, with the sensor's sigma(d) = clamp(0.052 d, 0.06, 0.2) ...
    np.testing.assert_array_equal(fused_depth[measured], sparse[measured])
    np.testing.assert_allclose(fused_sigma[measured], np.clip(0.052 * sparse[measured], 0.06, 0.2), rtol=1e-6)
    # ... the other trusted pixels keep the completion, and the untrusted are rejected (sigma infinite).
    np.testing.assert_array_equal(fused_depth[~measured], depth[~measured])
    assert np.all(np.isinf(fused_sigma[~expected & ~measured])) and np.all(fused_sigma[expected & ~measured] == np.float32(0.1))
    _, untrusted_too = completion_for_map(depth, sigma, sparse, fuse_untrusted=True)
    assert np.all(untrusted_too[~measured] == np.float32(0.1))


def test_the_checkpoints_calibration_is_applied_to_every_runtimes_sigma(tmp_path, torch_one_thread):
    ckpt = read_checkpoint(resolve_checkpoint("default"))
    half = SigmaCalibration((0.0, 50.0), ((1.0,),), ((0.5,),), 0.6827, "a constant half, for the test")
    ckpt["sigma_calibration"] = half.to_dict()
    write_checkpoint(tmp_path / "half.pt", ckpt)
    image = np.tile(np.linspace(20, 220, 64, dtype=np.uint8), (48, 1))
    sparse = np.zeros((48, 64), np.float32)
    sparse[::4] = np.linspace(2, 9, 64)
    raw_depth, raw_sigma = DepthCompleter(tmp_path / "half.pt", "cpu", "float32", "torch", calibrated=False).complete(image, sparse)
    for backend in ("torch", "onnxruntime"):
        depth, sigma = DepthCompleter(tmp_path / "half.pt", "cpu", "float32", backend).complete(image, sparse)
        np.testing.assert_allclose(depth, raw_depth, rtol=1e-3, atol=1e-3)
        np.testing.assert_allclose(sigma, 0.5 * raw_sigma, rtol=1e-3, atol=1e-4)
    ckpt["sigma_calibration"] = {"band_edges": [0.0, 50.0]}
    write_checkpoint(tmp_path / "bad.pt", ckpt)
    with pytest.raises(ValueError, match="bad.pt: malformed sigma calibration"):
        DepthCompleter(tmp_path / "bad.pt", "cpu", "float32", "torch")


def test_the_bundled_models_carry_a_calibration_fitted_on_validation_data():
    for name in ("default", "fast", "kitti"):
        fitted_on = read_checkpoint(resolve_checkpoint(name))["sigma_calibration"]["fitted_on"]
        assert "val" in fitted_on or "20-29" in fitted_on, (name, fitted_on)
        assert DepthCompleter(name).calibration is not None


def test_calibrate_sigma_and_eval_depth_report_the_bands(tmp_path, torch_one_thread, capsys):
    assert main(["dataset", "--out", str(tmp_path / "val"), "--rig", "ncd", "--seeds", "50", "--samples", "2"]) == 0
    assert main(["calibrate-sigma", "--model", "default", "--data", str(tmp_path / "val"), "--out", str(tmp_path / "c.pt"),
                 "--json", str(tmp_path / "fit.json")]) == 0
    fit = json.loads((tmp_path / "fit.json").read_text())
    crowded = [b for b, r in fit["calibrated"].items() if r["share_pct"] >= 5]
    assert crowded and all(abs(fit["calibrated"][b]["within_1sigma"] - 68.3) < 3 for b in crowded)
    for flag in ([], ["--uncalibrated"]):
        out = tmp_path / f"eval{len(flag)}.json"
        assert main(["eval-depth", "--model", str(tmp_path / "c.pt"), "--data", str(tmp_path / "val"), "--json", str(out), *flag]) == 0
        result = json.loads(out.read_text())
        assert result["sigma_calibrated"] is (not flag) and set(result["bands"]) == {"0-5 m", "5-10 m", "10-20 m", "20-50 m"}
        assert sum(r["pixels"] for r in result["bands"].values()) > 0
    assert "pass rho" in capsys.readouterr().out
