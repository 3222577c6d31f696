"""Networks, inference wrapper and checkpoints of depth_completion_ros.completion."""

from pathlib import Path

import numpy as np
import pytest
import torch

from depth_completion_ros.completion.checkpoint import load_network, read_checkpoint, save_checkpoint
from depth_completion_ros.completion.inference import (
    MODELS_DIR, DepthCompleter, fold_batchnorm, make_completer, resolve_checkpoint, resolve_precision,
)
from depth_completion_ros.completion.networks import ARCHS, UNCERTAINTY_MODULE, build_network, conv_bn


pytestmark = pytest.mark.usefixtures("torch_one_thread")


def random_frame(h, w, seed=0):
    rng = np.random.default_rng(seed)
    image = rng.integers(0, 256, (h, w), dtype=np.uint8)
    sparse = np.where(rng.random((h, w)) < 0.1, rng.uniform(1, 50, (h, w)), 0).astype(np.float32)
    return image, sparse


@pytest.mark.parametrize("arch", ARCHS)
@pytest.mark.parametrize("size", [(37, 53), (75, 248), (1, 1)])
def test_any_size_gives_full_size_depth_and_positive_sigma(arch, size):
    torch.manual_seed(0)
    net = build_network(arch).eval()
    image, sparse = random_frame(*size)
    with torch.no_grad():
        depth, log_var = net(torch.from_numpy(image)[None, None].float(), torch.from_numpy(sparse)[None, None])
    assert depth.shape == log_var.shape == (1, 1, *size)
    sigma = torch.exp(0.5 * log_var)
    assert torch.all(depth > 0) and torch.all(torch.isfinite(depth))
    assert torch.all(sigma > 0) and torch.all(torch.isfinite(sigma))


@pytest.mark.parametrize("kernel", [3, 5])
def test_upsampling_layer_is_zero_unpooling_then_a_convolution(kernel):
    # The reference, written out: each input at the top-left of its 2 x 2 block, zeros elsewhere,
    # then an ordinary k x k convolution with zero padding k // 2.
    torch.manual_seed(3)
    layer = conv_bn(6, 4, kernel, upsample=True, relu=False)[0]
    x = torch.randn(2, 6, 5, 7)
    unpooled = torch.zeros(2, 6, 10, 14)
    unpooled[..., ::2, ::2] = x
    kernel_weights = layer.weight.detach().flip(-2, -1).transpose(0, 1)  # cout x cin x k x k
    reference = torch.nn.functional.conv2d(unpooled, kernel_weights, padding=kernel // 2)
    with torch.no_grad():
        out = layer(x)
    assert out.shape == (2, 4, 10, 14)
    torch.testing.assert_close(out, reference, rtol=1e-5, atol=1e-5)


def test_depth_output_can_reach_sky():
    # Without lidar returns there is no prior: depth = depth_scale * exp(logit), so a head bias of
    # log(25.6) puts every pixel at 256 m (sky).
    net = build_network("fastdepth", depth_scale=10.0).eval()
    with torch.no_grad():
        net.depth_decoder.head.weight.zero_()
        net.depth_decoder.head.bias.fill_(float(np.log(25.6)))
        depth, _ = net(torch.zeros(1, 1, 32, 32), torch.zeros(1, 1, 32, 32))
    np.testing.assert_allclose(depth.numpy(), 256.0, rtol=1e-5)


def test_uncertainty_parameters_live_under_one_module():
    for arch in ARCHS:
        net = build_network(arch)
        names = [n for n, _ in net.named_parameters() if n.startswith(UNCERTAINTY_MODULE + ".")]
        assert names, arch
        # Changing the uncertainty decoder must not change the depth output.
        image, sparse = random_frame(40, 60)
        x, d = torch.from_numpy(image)[None, None].float(), torch.from_numpy(sparse)[None, None]
        net.eval()
        with torch.no_grad():
            depth_a, var_a = net(x, d)
            for p in getattr(net, UNCERTAINTY_MODULE).parameters():
                p.add_(0.1)
            depth_b, var_b = net(x, d)
        assert torch.equal(depth_a, depth_b), arch
        assert not torch.equal(var_a, var_b), arch


@pytest.mark.parametrize("arch", ARCHS)
def test_folded_batchnorm_matches_eval_network(arch):
    torch.manual_seed(1)
    net = build_network(arch)
    # Non-trivial BatchNorm statistics, as after training.
    for m in net.modules():
        if isinstance(m, torch.nn.BatchNorm2d):
            m.running_mean.uniform_(-0.2, 0.2)
            m.running_var.uniform_(0.5, 2.0)
            m.weight.data.uniform_(0.5, 1.5)
            m.bias.data.uniform_(-0.1, 0.1)
    net.eval()
    folded = fold_batchnorm(net)
    assert not any(isinstance(m, torch.nn.BatchNorm2d) for m in folded.modules())
    assert any(isinstance(m, torch.nn.BatchNorm2d) for m in net.modules()), "the original must be untouched"
    image, sparse = random_frame(45, 70, seed=2)
    x, d = torch.from_numpy(image)[None, None].float(), torch.from_numpy(sparse)[None, None]
    with torch.no_grad():
        ref, folded_out = net(x, d), folded(x, d)
    torch.testing.assert_close(folded_out[0], ref[0], rtol=1e-3, atol=1e-3)
    torch.testing.assert_close(folded_out[1], ref[1], rtol=1e-3, atol=1e-3)


def test_depth_completer_matches_network_and_checks_input(tmp_path):
    torch.manual_seed(0)
    net = build_network("s2d").eval()
    path = tmp_path / "s2d.pt"
    save_checkpoint(path, net, {"note": "test"})
    completer = DepthCompleter(path, device="cpu", precision="float32")
    image, sparse = random_frame(37, 53)
    depth, sigma = completer.complete(image, sparse)
    assert depth.dtype == sigma.dtype == np.float32 and depth.shape == sigma.shape == (37, 53)
    with torch.no_grad():
        ref_depth, ref_var = net(torch.from_numpy(image)[None, None].float(), torch.from_numpy(sparse)[None, None])
    np.testing.assert_allclose(depth, ref_depth[0, 0].numpy(), rtol=1e-3)
    np.testing.assert_allclose(sigma, np.exp(0.5 * ref_var[0, 0].numpy()), rtol=1e-3)
    frozen = np.frombuffer(image.tobytes(), np.uint8).reshape(image.shape)  # read-only, like a ROS buffer
    np.testing.assert_array_equal(completer.complete(frozen, sparse)[0], depth)
    assert completer.complete(image[:, ::-1], sparse[:, ::-1])[0].shape == (37, 53)
    with pytest.raises(ValueError, match="grey uint8"):
        completer.complete(image.astype(np.float32), sparse)
    with pytest.raises(ValueError, match="differs"):
        completer.complete(image, sparse[:-1])
    with pytest.raises(ValueError, match="finite and >= 0"):
        completer.complete(image, np.where(sparse > 0, np.nan, 0).astype(np.float32))


def ground_plane_frame(h=120, w=200, ring_gap=16):
    """A textured image over a ground plane 1.5 m below a camera with f = 100 px, and lidar rings
    every `ring_gap` rows on it: the sparse pattern the networks are trained on."""
    rows = np.arange(h, dtype=np.float32)[:, None] - h / 2 + 0.5
    ground = np.where(rows > 0, 100.0 * 1.5 / np.maximum(rows, 1e-3), 0.0) * np.ones((1, w), np.float32)
    sparse = np.zeros((h, w), np.float32)
    sparse[h // 2 + 4::ring_gap] = ground[h // 2 + 4::ring_gap]
    rng = np.random.default_rng(0)
    image = np.clip(90 + 60 * np.sin(np.arange(w) / 7.0)[None] + rng.normal(0, 15, (h, w)), 0, 255).astype(np.uint8)
    return image, sparse


def test_the_one_pass_output_transform_matches_torch_and_the_calibration():
    """DepthCompleter finishes in numba: the network's torch finish, exp(log_var / 2) and
    SigmaCalibration.apply, to float32 rounding."""
    completer = DepthCompleter("default", device="cpu", precision="float32", backend="torch")
    image, sparse = ground_plane_frame()
    depth, sigma = completer.complete(image, sparse)
    with torch.no_grad():
        ref_depth, ref_var = completer.net(torch.from_numpy(image)[None, None], torch.from_numpy(sparse)[None, None])
    ref_depth = ref_depth[0, 0].numpy()
    np.testing.assert_allclose(depth, ref_depth, rtol=1e-5)
    np.testing.assert_allclose(sigma, completer.calibration.apply(ref_depth, np.exp(0.5 * ref_var[0, 0].numpy())), rtol=1e-4)
    raw = DepthCompleter("default", device="cpu", precision="float32", backend="torch", calibrated=False)
    np.testing.assert_allclose(raw.complete(image, sparse)[1], np.exp(0.5 * ref_var[0, 0].numpy()), rtol=1e-5)


def test_bfloat16_inference_agrees_with_float32():
    image, sparse = ground_plane_frame()
    depth32, sigma32 = DepthCompleter("default", device="cpu", precision="float32").complete(image, sparse)
    depth16, sigma16 = DepthCompleter("default", device="cpu", precision="bfloat16").complete(image, sparse)
    assert depth16.dtype == sigma16.dtype == np.float32
    depth_change, sigma_change = np.abs(depth16 / depth32 - 1), np.abs(sigma16 / sigma32 - 1)
    assert np.median(depth_change) < 0.005 and np.percentile(depth_change, 99) < 0.03
    assert np.median(sigma_change) < 0.05
    with pytest.raises(ValueError, match="unknown precision 'half'"):
        DepthCompleter("default", device="cpu", precision="half")


def test_auto_precision_is_float32_off_cpu():
    assert resolve_precision("float32", torch.device("cpu")) == torch.float32
    assert resolve_precision("auto", torch.device("cuda")) == torch.float32
    assert resolve_precision("auto", torch.device("cpu")) in (torch.float32, torch.bfloat16)


def test_checkpoint_round_trip_and_refusals(tmp_path):
    torch.manual_seed(0)
    net = build_network("fastdepth")
    path = tmp_path / "fd.pt"
    save_checkpoint(path, net, {"stage": "depth"})
    loaded, ckpt = load_network(path, arch="fastdepth")
    assert ckpt["meta"] == {"stage": "depth"} and loaded.config == net.config
    for key, value in net.state_dict().items():
        assert torch.equal(loaded.state_dict()[key], value), key

    with pytest.raises(ValueError, match=r"fd\.pt.*architecture 'fastdepth', not 's2d'"):
        load_network(path, arch="s2d")

    corrupt = tmp_path / "corrupt.pt"
    corrupt.write_bytes(path.read_bytes()[:1000])
    with pytest.raises(ValueError, match=r"corrupt\.pt.*corrupt"):
        read_checkpoint(corrupt)

    no_keys = tmp_path / "nokeys.pt"
    torch.save({"arch": "fastdepth", "state_dict": {}}, no_keys)
    with pytest.raises(ValueError, match=r"nokeys\.pt lacks keys \['config', 'meta'\]"):
        read_checkpoint(no_keys)

    ckpt["state_dict"].pop("depth_decoder.head.bias")
    missing = tmp_path / "missing.pt"
    torch.save(ckpt, missing)
    with pytest.raises(ValueError, match=r"missing\.pt does not match a fastdepth network.*depth_decoder\.head\.bias"):
        load_network(missing)

    ckpt["arch"] = "s2d"  # fastdepth weights labelled as another architecture
    relabelled = tmp_path / "relabelled.pt"
    torch.save(ckpt, relabelled)
    with pytest.raises(ValueError, match=r"relabelled\.pt does not match a s2d network"):
        load_network(relabelled)

    with pytest.raises(FileNotFoundError):
        read_checkpoint(tmp_path / "absent.pt")


def test_a_half_width_fastdepth_has_a_quarter_of_the_weights_and_keeps_its_width_in_checkpoints(tmp_path):
    torch.manual_seed(0)
    full, half = build_network("fastdepth"), build_network("fastdepth", width=0.5)
    assert full.config == {"depth_scale": 10.0}  # full width: the digest of checkpoints before the option
    count = lambda net: sum(p.numel() for p in net.parameters())
    assert 0.22 < count(half) / count(full) < 0.3  # pointwise layers dominate: channels^2 scales by 1/4
    assert half.encoder[-1][1][0].out_channels == 512 and half.image_stem[0].out_channels == 16
    save_checkpoint(tmp_path / "half.pt", half, {"stage": "depth"})
    loaded, ckpt = load_network(tmp_path / "half.pt")
    assert ckpt["config"] == {"depth_scale": 10.0, "width": 0.5}
    image, sparse = random_frame(48, 64)
    x, d = torch.tensor(image)[None, None], torch.tensor(sparse)[None, None]
    with torch.inference_mode():
        for a, b in zip(half.eval()(x, d), loaded.eval()(x, d)):
            assert torch.equal(a, b)
    checkpoint = torch.load(tmp_path / "half.pt", weights_only=False)
    del checkpoint["config"]["width"]  # a checkpoint written before the option: full width
    torch.save(checkpoint, tmp_path / "old.pt")
    with pytest.raises(ValueError, match=r"old\.pt does not match a fastdepth network"):
        load_network(tmp_path / "old.pt")
    for width in (0.0, 1.5):
        with pytest.raises(ValueError, match="width must be in"):
            build_network("fastdepth", width=width)


def test_bundled_names_resolve_to_package_models():
    for name, file in (("default", "fastdepth_unc.pt"), ("fast", "fastdepth_fast.pt"), ("kitti", "fastdepth_kitti.pt")):
        if (MODELS_DIR / file).is_file():
            assert resolve_checkpoint(name) == MODELS_DIR / file
        else:
            with pytest.raises(FileNotFoundError, match=file):
                resolve_checkpoint(name)
    assert resolve_checkpoint("runs/model.pt") == Path("runs/model.pt")
    if (MODELS_DIR / "fastdepth_fast.pt").is_file():
        assert load_network(resolve_checkpoint("fast"))[0].width == 0.5


def test_make_completer_knows_baselines():
    assert make_completer("linear").name == "linear"
    assert make_completer("ipbasic").name == "ipbasic"
    with pytest.raises(ValueError, match="unknown architecture"):
        build_network("resnet")


def prior_reference(sparse, ring_gap_px=5, min_depth=0.3):
    """The lidar ring prior by brute force, column by column in plain Python, as its docstring says."""
    h, w = sparse.shape
    half = ring_gap_px // 2
    out = np.zeros((h, w))
    for c in range(w):
        window = sparse[:, max(c - half, 0):c + half + 1]
        nearest = [min((d for d in row if d > 0), default=0.0) for row in window]
        inv = [1.0 / max(d, min_depth) if d > 0 else 0.0 for d in nearest]
        rings = [r for r in range(h) if inv[r] > 0]
        for r in range(h):
            above = [q for q in rings if q <= r]
            below = [q for q in rings if q >= r]
            if above and below:
                a, b = above[-1], below[0]
                value = inv[a] + (r - a) / max(b - a, 1) * (inv[b] - inv[a])
            elif above:
                a = above[-1]
                slope = max((inv[a] - inv[above[-2]]) / (a - above[-2]), 0.0) if len(above) > 1 else 0.0
                value = min(inv[a] + slope * (r - a), 1.0 / min_depth)
            elif below:
                value = inv[below[0]]
            else:
                value = 0.0
            out[r, c] = 1.0 / value if value > 0 else 0.0
    return out


def test_the_lidar_prior_matches_a_brute_force_reference_and_is_exact_on_a_plane():
    from depth_completion_ros.completion.prefill import lidar_prior

    rng = np.random.default_rng(3)
    sparse = np.zeros((2, 1, 40, 30), np.float32)
    for b in range(2):
        for r in np.sort(rng.choice(40, 5, replace=False)):
            keep = rng.random(30) < 0.6
            sparse[b, 0, r, keep] = rng.uniform(0.1, 40.0, keep.sum())
    sparse[1, 0, :, 20:] = 0.0  # columns without any return stay 0
    prior = lidar_prior(torch.from_numpy(sparse)).numpy()
    assert prior.shape == sparse.shape and prior.dtype == np.float32
    for b in range(2):
        np.testing.assert_allclose(prior[b, 0], prior_reference(sparse[b, 0]), rtol=1e-5, atol=1e-6)
    assert not prior[1, 0, :, 22:].any()
    # A ground plane seen by a pinhole camera: 1/z is affine in the row, so between rings and below the
    # lowest one (the slope of the last two) the prior is the plane's depth itself.
    rows = np.arange(60, dtype=np.float32)
    plane = 1.0 / (0.02 + 0.004 * rows)  # z of the plane in each row
    rings = np.zeros((1, 1, 60, 8), np.float32)
    rings[0, 0, 10:60:12] = plane[10:60:12, None]
    filled = lidar_prior(torch.from_numpy(rings)).numpy()[0, 0]
    np.testing.assert_allclose(filled[10:], np.repeat(plane[10:, None], 8, axis=1), rtol=1e-5)
