"""Dataset reading, training stages, resuming and the completion commands, on tiny synthetic data."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from depth_completion_ros.cli import build_parser, main as dcr
from depth_completion_ros.completion.checkpoint import load_network, read_checkpoint, save_checkpoint
from depth_completion_ros.completion.dataset import CompletionDataset
from depth_completion_ros.completion.networks import UNCERTAINTY_MODULE, build_network
from depth_completion_ros.completion.training import TrainConfig, train

REPO = Path(__file__).resolve().parents[1]


pytestmark = pytest.mark.usefixtures("torch_one_thread")


def synthetic_frames(n, h, w, seed):
    """Textured slanted planes under a sky band: inverse depth is linear in the pixel coordinates,
    so the dense depth is learnable from the sparse rows and the image."""
    rng = np.random.default_rng(seed)
    v, u = np.mgrid[:h, :w].astype(np.float64)
    frames = {k: [] for k in ("image", "sparse16", "depth64", "dense", "accumulated")}
    for _ in range(n):
        near, far = rng.uniform(2, 5), rng.uniform(12, 30)
        tilt = rng.uniform(-0.3, 0.3)
        t = np.clip(v / h + tilt * (u / w - 0.5), 0, 1)
        depth = 1.0 / (1.0 / far + (1.0 / near - 1.0 / far) * t)
        sky = v < rng.integers(2, h // 5)
        dense = np.where(sky, 256.0, depth)
        image = np.where(sky, 230.0, 60 + 40 * np.sin(u * 0.7 + 30.0 / depth) + 1200.0 / depth)
        rows64 = (v.astype(int) % 2 == 0) & ~sky
        rows16 = (v.astype(int) % 8 == 3) & ~sky
        frames["image"].append(np.clip(image, 0, 255).astype(np.uint8))
        frames["dense"].append(dense)
        frames["sparse16"].append(np.where(rows16, depth, 0.0))
        frames["depth64"].append(np.where(rows64, depth, 0.0))
        frames["accumulated"].append(np.where(rows64 | (v.astype(int) % 2 == 1) & ~sky, depth, 0.0))
    return {k: np.stack(a).astype(np.uint8 if k == "image" else np.float32) for k, a in frames.items()}


def write_dataset(root, shard_sizes=(4,), h=48, w=64, seed=0):
    """A dataset directory in the `dcr dataset` format (manifest.json + per-shard .npy stacks)."""
    root = Path(root)
    shards = []
    for s, n in enumerate(shard_sizes):
        shard_dir = root / f"shard_{s:03d}"
        shard_dir.mkdir(parents=True)
        for key, stack in synthetic_frames(n, h, w, seed + s).items():
            np.save(shard_dir / f"{key}.npy", stack)
        shards.append({"dir": shard_dir.name, "count": n})
    manifest = {"version": 1, "rig": "synthetic", "camera": {"width": w, "height": h, "K": [50, 0, w / 2, 0, 50, h / 2, 0, 0, 1]},
                "shards": shards, "seeds": [seed], "keys": ["image", "sparse16", "depth64", "dense", "accumulated"]}
    (root / "manifest.json").write_text(json.dumps(manifest))
    return root


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    return write_dataset(tmp_path_factory.mktemp("tiny") / "data")


def config(tiny, out, **overrides):
    base = dict(arch="fastdepth", stage="depth", data=[str(tiny)], val=str(tiny), out=str(out), epochs=2,
                batch_size=4, crop=(32, 48), lr=1e-3, lr_step=100)
    return TrainConfig(**{**base, **overrides})


def test_dataset_frames_crops_and_augmentation(tmp_path):
    root = write_dataset(tmp_path / "d", shard_sizes=(2, 3))
    full = CompletionDataset(root, gt="accumulated")
    assert len(full) == 5
    image, sparse, gt = full.frame(3)  # second shard, second frame
    reference = np.load(root / "shard_001" / "accumulated.npy")[1]
    np.testing.assert_array_equal(gt, reference)
    assert image.dtype == np.uint8 and sparse.dtype == np.float32

    crops = CompletionDataset(root, gt="dense", crop=(16, 24), augment=True, seed=3)
    item = crops[3]
    assert set(item) == {"image", "sparse", "gt"} and item["gt"].shape == (1, 16, 24)
    again = crops[3]
    assert all(torch.equal(item[k], again[k]) for k in item), "same seed, epoch and index: same sample"
    dense = np.load(root / "shard_001" / "dense.npy")[1]
    # The crop (maybe flipped) is a window of the frame: find it.
    crop = item["gt"][0].numpy()
    windows = np.lib.stride_tricks.sliding_window_view
    assert any(np.any(np.all(windows(frame, (16, 24)) == crop, axis=(2, 3))) for frame in (dense, dense[:, ::-1]))
    crops.set_epoch(1)
    epoch0 = CompletionDataset(root, crop=(16, 24), augment=True, seed=3)
    assert any(not torch.equal(crops[i]["gt"], epoch0[i]["gt"]) for i in range(5)), "another epoch, other crops"


def test_train_config_refuses_an_unknown_uncertainty_loss(tiny, tmp_path):
    with pytest.raises(ValueError, match="unknown uncertainty loss 'cauchy'; choose one of gaussian, laplace"):
        config(tiny, tmp_path / "x.pt", stage="unc", unc_loss="cauchy")


def test_dataset_refuses_bad_directories(tmp_path):
    with pytest.raises(FileNotFoundError, match="manifest.json"):
        CompletionDataset(tmp_path)
    root = write_dataset(tmp_path / "d")
    with pytest.raises(ValueError, match="unknown ground truth"):
        CompletionDataset(root, gt="lidar")
    with pytest.raises(ValueError, match="crop 64x48 does not fit frames of 48x64"):
        CompletionDataset(root, crop=(64, 48))
    manifest = json.loads((root / "manifest.json").read_text())
    (root / "manifest.json").write_text(json.dumps({**manifest, "version": 2}))
    with pytest.raises(ValueError, match="unsupported version 2"):
        CompletionDataset(root)
    (root / "manifest.json").write_text(json.dumps({**manifest, "keys": ["image", "sparse16", "dense"]}))
    with pytest.raises(ValueError, match="lacks \\['accumulated'\\]"):
        CompletionDataset(root, gt="accumulated")
    (root / "manifest.json").write_text(json.dumps(manifest))
    np.save(root / "shard_000" / "dense.npy", np.zeros((4, 48, 63), np.float32))
    with pytest.raises(ValueError, match=r"stacks must all be \(4, H, W\)"):
        CompletionDataset(root)


def test_overfit_four_samples(tmp_path):
    # Frames large enough that BatchNorm sees a few values per channel at the 1/32 bottleneck.
    # The untrained network already reproduces the lidar prior, so what is left to learn is mostly
    # the sky (256 m): L1 pulls it hard, where REL's pull on an underestimate is only f / y.
    data = write_dataset(tmp_path / "data", h=96, w=128)
    result = train(config(data, tmp_path / "fd.pt", crop=None, epochs=30, loss="l1", lr=3e-3))
    train_losses = [h["train_loss"] for h in result["history"]]
    assert np.mean(train_losses[-5:]) < 0.6 * train_losses[0], train_losses
    val_losses = [h["val_loss"] for h in result["history"]]
    assert result["best_val"] == min(val_losses)
    _, ckpt = load_network(tmp_path / "fd.pt", arch="fastdepth")
    assert ckpt["meta"]["val_loss"] == pytest.approx(min(val_losses)) and ckpt["meta"]["stage"] == "depth"


@pytest.mark.parametrize("unc_loss, loss_name", [("gaussian", "l_unc"), ("laplace", "l_unc_laplace")])
def test_unc_stage_trains_only_the_uncertainty_decoder(tiny, tmp_path, unc_loss, loss_name):
    torch.manual_seed(5)
    start = build_network("s2d")
    init = tmp_path / "depth.pt"
    save_checkpoint(init, start, {"stage": "depth"})
    result = train(config(tiny, tmp_path / "unc.pt", arch="s2d", stage="unc", init=str(init), epochs=2, unc_loss=unc_loss))
    assert len(result["history"]) == 2
    trained, ckpt = load_network(tmp_path / "unc.pt")
    assert ckpt["meta"]["unc_loss"] == unc_loss and ckpt["meta"]["loss_name"] == loss_name
    before, after = start.state_dict(), trained.state_dict()
    unc = [k for k in before if k.startswith(UNCERTAINTY_MODULE + ".")]
    frozen = [k for k in before if k not in unc]
    # Frozen weights and BatchNorm statistics (eval mode) stay exactly as initialised.
    assert all(torch.equal(before[k], after[k]) for k in frozen)
    assert any(not torch.equal(before[k], after[k]) for k in unc if before[k].is_floating_point())


def test_a_fresh_fastdepth_trains_at_its_width_and_later_stages_keep_it(tiny, tmp_path):
    train(config(tiny, tmp_path / "depth.pt", epochs=1, width=0.5))
    net, ckpt = load_network(tmp_path / "depth.pt")
    assert ckpt["config"]["width"] == 0.5 and net.encoder[0][1][0].out_channels == 32
    train(config(tiny, tmp_path / "unc.pt", stage="unc", init=str(tmp_path / "depth.pt"), epochs=1))
    assert read_checkpoint(tmp_path / "unc.pt")["config"]["width"] == 0.5
    with pytest.raises(ValueError, match="--init .* take none"):
        config(tiny, tmp_path / "x.pt", stage="unc", init=str(tmp_path / "depth.pt"), width=0.5)
    with pytest.raises(ValueError, match="other architectures"):
        config(tiny, tmp_path / "x.pt", arch="s2d", width=0.5)
    with pytest.raises(ValueError, match=r"depth\.pt\.last holds a network built with .*'width': 0\.5"):
        train(config(tiny, tmp_path / "depth.pt", epochs=2, resume=True))


def test_resume_continues_exactly(tiny, tmp_path):
    straight = train(config(tiny, tmp_path / "a.pt", epochs=3))
    train(config(tiny, tmp_path / "b.pt", epochs=2))
    resumed = train(config(tiny, tmp_path / "b.pt", epochs=3, resume=True))
    assert [h["epoch"] for h in resumed["history"]] == [2]
    assert resumed["history"][0]["val_loss"] == pytest.approx(straight["history"][2]["val_loss"], rel=1e-4)
    last_a, last_b = read_checkpoint(tmp_path / "a.pt.last"), read_checkpoint(tmp_path / "b.pt.last")
    assert last_b["epoch"] == 2
    for k, v in last_a["state_dict"].items():
        torch.testing.assert_close(last_b["state_dict"][k], v, rtol=1e-4, atol=1e-5)
    with pytest.raises(ValueError, match="fastdepth/depth run, not fastdepth/unc"):
        train(config(tiny, tmp_path / "b.pt", stage="unc", epochs=4, resume=True))


def test_commands_train_eval_and_bench(tiny, tmp_path, capsys):
    out = tmp_path / "fd.pt"
    assert dcr(["train", "--arch", "fastdepth", "--stage", "depth", "--data", str(tiny), "--val", str(tiny),
                "--epochs", "1", "--out", str(out), "--crop", "32x48", "--lr", "1e-3"]) == 0
    for model in (str(out), "linear", "ipbasic"):
        metrics = tmp_path / f"{Path(model).stem}.json"
        preds = tmp_path / f"pred_{Path(model).stem}"
        plot = tmp_path / f"{Path(model).stem}.png"
        assert dcr(["eval-depth", "--model", model, "--data", str(tiny), "--json", str(metrics),
                    "--save-predictions", str(preds), "--device", "cpu", "--plot", str(plot)]) == 0
        assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        result = json.loads(metrics.read_text())
        for key in ("rmse", "mae", "rel", "imae", "delta_1_05", "delta_1_10", "delta_1_25", "l_unc", "ause",
                    "within_1sigma", "within_2sigma", "within_3sigma", "n_frames", "n_pixels", "sky_far_fraction"):
            assert key in result, key
        assert result["n_frames"] == 4 and result["n_pixels"] > 0 and result["n_sky_pixels"] > 0
        saved = np.load(preds / "000000.npz")
        assert set(saved.files) == {"depth", "sigma", "gt", "sparse"} and saved["depth"].shape == (48, 64)
    assert "RMSE m" in capsys.readouterr().out
    linear = json.loads((tmp_path / "linear.json").read_text())
    assert linear["rmse"] < 1.0, "rows every 8 px of a smooth surface interpolate well"

    bench = tmp_path / "bench.json"
    assert dcr(["bench-net", "--arch", "fastdepth", "--size", "64x48", "--repeats", "1", "--json", str(bench)]) == 0
    numbers = json.loads(bench.read_text())
    assert set(numbers) == {"fastdepth"}
    assert numbers["fastdepth"]["cpu_hz"] > 0 and numbers["fastdepth"]["peak_memory_mb"] > 0
    fastdepth = numbers["fastdepth"]
    assert fastdepth["cpu_hz_torch_float32"] == fastdepth["backends"]["torch/float32"] > 0
    assert fastdepth["multiply_adds"] > 0 and fastdepth["float32_matmul_rate"] > 0
    # The bundled model's int8 twin passes the check on bench-net's scene, so auto may take it where it is fastest.
    assert fastdepth["cpu_precision"] in ("float32", "bfloat16", "int8") and fastdepth["cpu_backend"] in ("torch", "onnxruntime", "openvino")
    assert fastdepth["cpu_precision"] != "int8" or fastdepth["cpu_backend"] == "openvino"
    assert set(fastdepth["backends"]) == set(fastdepth["network_hz"]) >= {"torch/float32", "onnxruntime/float32", "openvino/float32"}
    assert f"{fastdepth['cpu_backend']}/{fastdepth['cpu_precision']}" in fastdepth["backends"] and "cuda_hz" in fastdepth

    assert dcr(["eval-depth", "--model", str(tmp_path / "absent.pt"), "--data", str(tiny), "--json", str(bench)]) == 2


def test_only_training_asks_for_passive_openmp_waiting():
    parser = build_parser()
    train_args = parser.parse_args(["train", "--arch", "fastdepth", "--stage", "depth", "--data", "d", "--val", "v",
                                    "--out", "o.pt"])
    assert train_args.omp_wait_policy == "PASSIVE"
    for command in (["eval-depth", "--model", "default", "--data", "d", "--json", "o.json"], ["bench-net"]):
        assert getattr(parser.parse_args(command), "omp_wait_policy", None) is None, command[0]


def test_train_under_torchrun_with_two_processes(tiny, tmp_path):
    out = tmp_path / "ddp.pt"
    env = {**os.environ, "PYTHONPATH": str(REPO), "OMP_NUM_THREADS": "1", "CUDA_VISIBLE_DEVICES": ""}
    cmd = [sys.executable, "-m", "torch.distributed.run", "--standalone", "--nproc_per_node", "2",
           "-m", "depth_completion_ros.cli", "train", "--arch", "fastdepth", "--stage", "depth", "--data", str(tiny),
           "--val", str(tiny), "--epochs", "1", "--batch-size", "2", "--crop", "32x48", "--out", str(out)]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=240, cwd=tmp_path, env=env)
    assert proc.returncode == 0, proc.stderr[-3000:]
    _, ckpt = load_network(out)
    assert ckpt["meta"]["world_size"] == 2
