"""Deployment runtimes: ONNX export parity, the measured choice, its cache and its fallbacks."""

import json
import logging
import os

import numpy as np
import pytest
import torch

from depth_completion_ros.completion import runtimes
from depth_completion_ros.completion.inference import DepthCompleter
from depth_completion_ros.completion.networks import ARCHS, build_network

pytestmark = pytest.mark.usefixtures("torch_one_thread")


def structured_frame(h=37, w=53):
    """A grey ramp with a bright box, and a 16-beam-like sparse depth of a tilted plane 2-9 m away."""
    v, u = np.mgrid[:h, :w]
    image = (40 + 3 * u + 2 * v).clip(0, 255).astype(np.uint8)
    image[h // 4: h // 2, w // 3: w // 2] = 230
    sparse = np.zeros((h, w), np.float32)
    sparse[::3, :] = (2.0 + 7.0 * u[::3] / w + 1.5 * v[::3] / h).astype(np.float32)
    return image, sparse


def trained_like(arch):
    """A network whose heads are not zero (build_network zeroes the depth head), in eval mode."""
    torch.manual_seed(0)
    net = build_network(arch)
    for head in (net.depth_decoder.head, ):
        torch.nn.init.normal_(head.weight, std=0.01)
    return net.eval()


@pytest.mark.parametrize("arch", ARCHS)
def test_exported_logits_match_torch_at_an_odd_size(arch, tmp_path, monkeypatch):
    monkeypatch.setenv("DCR_CACHE_DIR", str(tmp_path))
    net = trained_like(arch)
    image, sparse = structured_frame()
    depth0, sigma0 = DepthCompleter(net, device="cpu", precision="float32", backend="torch").complete(image, sparse)
    assert np.ptp(depth0) > 1.0  # a frame with structure, not a constant
    for backend in ("onnxruntime", "openvino"):
        depth, sigma = DepthCompleter(net, device="cpu", precision="float32", backend=backend).complete(image, sparse)
        assert np.median(np.abs(depth - depth0) / depth0) < 0.005, backend
        assert np.median(np.abs(sigma - sigma0) / sigma0) < 0.02, backend
    assert len(list((tmp_path / "onnx").glob(f"{arch}_*_64x64.onnx"))) == 1


def test_onnx_runtime_threads_sleep_between_runs_instead_of_spinning(tmp_path):
    """ONNX Runtime's workers, left to their default, spin after a run and burn CPU that the mapper (or
    the next runtime choose() times) needs; ours idle. Measured as the process's CPU time in the 0.3 s
    after a run on two threads."""
    import time

    import onnxruntime

    if len(os.sched_getaffinity(0)) < 2:
        pytest.skip("needs two cores: one thread has no workers to spin")
    path = runtimes.export_onnx(build_network("fastdepth").eval(), tmp_path / "m.onnx", 96, 128)
    x = torch.zeros(1, 1, 96, 128)

    def idle_cpu_after_a_run(run):
        run()
        run()
        start = time.process_time()
        time.sleep(0.3)
        return time.process_time() - start

    options = onnxruntime.SessionOptions()
    options.intra_op_num_threads = 2
    default = onnxruntime.InferenceSession(str(path), options, providers=["CPUExecutionProvider"])
    spun = idle_cpu_after_a_run(lambda: default.run(None, {"image": x.numpy(), "depth": x.numpy()}))
    if spun < 0.02:
        pytest.skip(f"ONNX Runtime's default threads did not spin here ({spun:.3f} s CPU after a run)")
    ours = runtimes.OnnxRuntimeLogits(path, threads=2)
    assert idle_cpu_after_a_run(lambda: ours(x, x)) < 0.01 < spun


def test_auto_picks_a_measured_runtime_logs_it_once_and_reuses_the_cached_choice(tmp_path, monkeypatch, caplog):
    monkeypatch.setenv("DCR_CACHE_DIR", str(tmp_path))
    net = trained_like("fastdepth")
    image, sparse = structured_frame()
    with caplog.at_level(logging.INFO, logger="depth_completion_ros.completion"):
        completer = DepthCompleter(net, device="cpu")
        completer.complete(image, sparse)
        completer.complete(image, sparse)
    choices = [r for r in caplog.records if "completion runtime for" in r.getMessage()]
    assert len(choices) == 1 and "measured:" in choices[0].getMessage()
    picked = completer.chosen["53x37"]
    assert picked.split("/")[0] in runtimes.available_backends()
    caplog.clear()
    with caplog.at_level(logging.INFO, logger="depth_completion_ros.completion"):
        again = DepthCompleter(net, device="cpu")
        again.complete(image, sparse)
    assert again.chosen["53x37"] == picked and "measured before" in caplog.records[-1].getMessage()


def test_auto_with_only_torch_installed_falls_back_to_it(tmp_path, monkeypatch):
    monkeypatch.setenv("DCR_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(runtimes, "available_backends", lambda: ["torch"])
    completer = DepthCompleter(trained_like("fastdepth"), device="cpu", precision="float32")
    completer.complete(*structured_frame())
    assert completer.chosen == {"53x37": "torch/float32"}
    with pytest.raises(ValueError, match="no runtime for backend 'openvino'"):
        runtimes.candidates("openvino")


@pytest.mark.parametrize("native", [True, False])
def test_bfloat16_is_offered_where_native_and_runs_on_torch_when_asked_for_anywhere(monkeypatch, native):
    monkeypatch.setattr(runtimes, "native_bfloat16", lambda: native)
    monkeypatch.setattr(runtimes, "available_backends", lambda: ["torch", "onnxruntime", "openvino"])
    names = lambda pool: sorted(c.name for c in pool)  # noqa: E731
    auto = ["onnxruntime/float32", "openvino/float32", "torch/float32"]
    assert names(runtimes.candidates()) == sorted(auto + (["openvino/bfloat16", "torch/bfloat16"] if native else []))
    assert names(runtimes.candidates("auto", "bfloat16")) == (["openvino/bfloat16", "torch/bfloat16"] if native
                                                              else ["torch/bfloat16"])
    with pytest.raises(ValueError, match="no runtime for backend 'onnxruntime' and precision 'bfloat16'"):
        runtimes.candidates("onnxruntime", "bfloat16")
    if not native:
        with pytest.raises(ValueError, match="no runtime for backend 'openvino' and precision 'bfloat16'"):
            runtimes.candidates("openvino", "bfloat16")


def test_a_corrupt_cached_export_is_rebuilt_not_trusted(tmp_path, monkeypatch, caplog):
    monkeypatch.setenv("DCR_CACHE_DIR", str(tmp_path))
    net = trained_like("fastdepth")
    image, sparse = structured_frame()
    expected = DepthCompleter(net, device="cpu", precision="float32", backend="onnxruntime").complete(image, sparse)
    (cached,) = (tmp_path / "onnx").glob("*.onnx")
    cached.write_bytes(b"not an onnx model")
    with caplog.at_level(logging.WARNING, logger="depth_completion_ros.completion"):
        depth, sigma = DepthCompleter(net, device="cpu", precision="float32", backend="onnxruntime").complete(image, sparse)
    assert any("unreadable" in r.getMessage() for r in caplog.records)
    np.testing.assert_allclose(depth, expected[0], rtol=1e-6)
    assert cached.stat().st_size > 1000


def test_a_bad_backend_is_refused():
    with pytest.raises(ValueError, match="unknown backend"):
        DepthCompleter(trained_like("fastdepth"), device="cpu", backend="tensorflow")


def test_an_int8_twin_is_found_checked_against_its_weights_and_measured_by_auto(tmp_path, monkeypatch, caplog):
    monkeypatch.setenv("DCR_CACHE_DIR", str(tmp_path / "cache"))
    net = trained_like("fastdepth")
    completer = DepthCompleter(net, device="cpu", precision="float32", backend="torch")
    frames = []
    for seed in range(4):
        image, sparse = structured_frame(64, 96)
        image = np.roll(image, 7 * seed, axis=1)
        frames.append(net.prepare(torch.tensor(image)[None, None], torch.tensor(sparse)[None, None]))
    path = runtimes.quantize_int8(completer.net, frames, tmp_path / "model.int8.xml")
    assert path.is_file() and path.with_suffix(".bin").is_file()
    # Any stride-padded size: the twin is reshaped to the frame's.
    image, sparse = structured_frame(61, 83)
    reference = completer.complete(image, sparse)
    int8 = DepthCompleter(net, device="cpu", precision="int8", int8_model=path)
    depth, sigma = int8.complete(image, sparse)
    assert int8.chosen == {"83x61": "openvino/int8"}
    assert np.median(np.abs(depth - reference[0]) / reference[0]) < 0.02
    assert np.median(np.abs(sigma - reference[1]) / reference[1]) < 0.1
    assert {c.name for c in runtimes.candidates(int8=True)} >= {"openvino/int8", "openvino/float32"}
    assert "openvino/int8" not in {c.name for c in runtimes.candidates()}
    auto = DepthCompleter(net, device="cpu", int8_model=path)
    auto.complete(image, sparse)
    measured = json.loads((tmp_path / "cache" / "choices.json").read_text())
    assert any("openvino/int8" in rates for rates in measured.values())
    # A twin of other weights, or an unreadable one, is never used: the completer runs without it.
    other = trained_like("fastdepth")
    torch.nn.init.normal_(other.depth_decoder.head.weight, std=0.02)
    with caplog.at_level(logging.WARNING):
        assert DepthCompleter(other, device="cpu", int8_model=path).int8_model is None
        assert "quantized from other weights" in caplog.text
        broken = tmp_path / "broken.int8.xml"
        broken.write_text("<net")
        assert DepthCompleter(net, device="cpu", int8_model=broken).int8_model is None
        assert "unreadable" in caplog.text
    with pytest.raises(ValueError, match="int8 twin"):
        DepthCompleter(other, device="cpu", precision="int8", int8_model=path)


def test_the_bundled_int8_twin_passes_the_accuracy_check_on_bench_nets_scene():
    """bench-net judges int8 on a scene frame; on uniform noise the twin fails a check it passes on
    real frames, and auto would time float32 where a node runs int8."""
    from depth_completion_ros.completion.benchmark import scene_frame
    from depth_completion_ros.completion.inference import int8_path, resolve_checkpoint

    image, sparse = scene_frame(240, 424)
    assert 14 <= np.count_nonzero((sparse > 0).any(axis=1)) <= 16 and sparse.max() <= 60
    net = DepthCompleter("default", device="cpu", precision="float32", backend="torch", calibrated=False).net
    s = torch.tensor(sparse)[None, None]
    x, d = net.prepare(torch.tensor(image)[None, None], s)
    twin = runtimes.OpenVinoLogits(int8_path(resolve_checkpoint("default")), "float32", 1, tuple(x.shape[-2:]))
    reference = runtimes.TorchLogits(net, torch.device("cpu"), torch.float32)(x, d)
    depth_change, sigma_change = runtimes.agreement(net.finish(*twin(x, d), s), net.finish(*reference, s))
    assert depth_change <= runtimes.DEPTH_TOLERANCE and sigma_change <= runtimes.SIGMA_TOLERANCE


def test_auto_rates_each_runtime_by_its_fastest_frame_timed_in_turn_so_a_burst_does_not_pick(tmp_path, monkeypatch):
    """Three runners of known cost: 'slow' takes 20 ms a frame; 'fast' 8 ms, but its first timed frame
    meets a 150 ms burst of other work; 'wrong' is fastest and moves depth by 10 %. Timed one after
    the other over a few frames, the burst made 'slow' look faster; rated by fastest frames in turn,
    'fast' wins at about 1 / 8 ms and 'wrong' is rated 0."""
    import time

    monkeypatch.setenv("DCR_CACHE_DIR", str(tmp_path))

    class Net(torch.nn.Module):
        def logits(self, image, depth):
            return depth + 1.0, torch.zeros_like(depth)

    class Factory:
        net, digest, threads = Net(), "test", 1

        def build(self, candidate, height, width):
            calls = []

            def run(image, depth):
                calls.append(1)
                seconds = {"fast/float32": 0.008, "slow/float32": 0.020, "wrong/float32": 0.002}[candidate.name]
                time.sleep(seconds + (0.150 if candidate.name == "fast/float32" and len(calls) == 2 else 0.0))
                scale = 1.1 if candidate.name == "wrong/float32" else 1.0
                return (depth + 1.0) * scale, torch.zeros_like(depth)
            return run

    pool = [runtimes.Candidate(name, "float32") for name in ("slow", "fast", "wrong")]
    frame = (torch.zeros(1, 1, 4, 6), torch.ones(1, 1, 4, 6))
    best, _, rates = runtimes.choose(Factory(), pool, lambda image, depth: (image, depth), lambda d, s, _: (d, s), frame)
    assert best.name == "fast/float32" and rates["wrong/float32"] == 0.0
    assert 60 < rates["fast/float32"] <= 125 and rates["slow/float32"] <= 50


def test_bench_net_times_every_runtime_in_turn_a_call_of_each_per_round(monkeypatch):
    """Two calls on a fake clock: 'slow' costs 0.5 s, 'fast' 0.1 s, and a 5 s burst of other work hits
    one round of 'fast'. Timed in turn, a call of each per round after the warm-up rounds, the burst
    falls on one round of five, so the median rounds are 0.5 and 0.1 s."""
    from depth_completion_ros.completion import benchmark

    clock, order = [0.0], []

    def call(name, seconds):
        def run():
            order.append(name)
            burst = 5.0 if name == "fast" and order.count("fast") == 4 else 0.0
            clock[0] += seconds + burst
        return run

    monkeypatch.setattr(benchmark.time, "perf_counter", lambda: clock[0])
    times = benchmark.interleaved_times({"slow": call("slow", 0.5), "fast": call("fast", 0.1)}, warmup=2, repeats=5)
    assert order == ["slow", "fast"] * 7
    assert times["slow"] == pytest.approx([0.5] * 5)
    assert times["fast"] == pytest.approx([0.1, 5.1, 0.1, 0.1, 0.1])
    assert np.median(times["fast"]) == pytest.approx(0.1)


@pytest.mark.parametrize("arch", ARCHS)
def test_bench_net_counts_a_frames_multiply_adds_as_its_convolutions_do(arch):
    """The ceiling's yardstick: torch's FLOP counter against each convolution's output size times
    its kernel's reach (input channels per group x kernel area), and each transposed convolution's
    input size times its kernel's spread (output channels per group x kernel area), summed with
    forward hooks, at a size the stride pads (61 x 97 -> 64 x 128)."""
    from depth_completion_ros.completion.benchmark import multiply_adds

    net = build_network(arch).eval()
    counted = []
    for module in net.modules():
        if isinstance(module, torch.nn.Conv2d):
            reach = module.in_channels // module.groups * module.kernel_size[0] * module.kernel_size[1]
            module.register_forward_hook(lambda m, i, out, reach=reach: counted.append(out.numel() * reach))
        elif isinstance(module, torch.nn.ConvTranspose2d):
            spread = module.out_channels // module.groups * module.kernel_size[0] * module.kernel_size[1]
            module.register_forward_hook(lambda m, i, out, spread=spread: counted.append(i[0].numel() * spread))
    with torch.inference_mode():
        net.logits(torch.zeros(1, 1, 64, 128), torch.zeros(1, 1, 64, 128))
    expected = sum(counted)
    counted.clear()
    assert multiply_adds(net, 61, 97) == expected > 0


def test_inference_threads_set_torch_opencv_and_numba_alike():
    import cv2
    import numba
    import torch

    from depth_completion_ros.completion.inference import use_inference_threads

    before = torch.get_num_threads(), cv2.getNumThreads(), numba.get_num_threads()
    try:
        assert use_inference_threads(1) == 1
        assert torch.get_num_threads() == cv2.getNumThreads() == numba.get_num_threads() == 1
        halves = use_inference_threads(0)  # half the cores this process may use, at least one
        assert halves == max(1, len(os.sched_getaffinity(0)) // 2) == cv2.getNumThreads() == numba.get_num_threads()
        with pytest.raises(ValueError, match="threads"):
            use_inference_threads(-1)
    finally:
        torch.set_num_threads(before[0])
        cv2.setNumThreads(before[1])
        numba.set_num_threads(before[2])


def test_inference_threads_hold_in_a_fresh_process():
    """The first call in a process launches numba's threading layer, which must not reset torch's
    count afterwards (with the OpenMP layer it did: one thread asked for, two run)."""
    import subprocess
    import sys

    code = ("import cv2, numba, torch\n"
            "from depth_completion_ros.completion.inference import use_inference_threads\n"
            "print(use_inference_threads(1), torch.get_num_threads(), cv2.getNumThreads(), numba.get_num_threads())")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert out == ["1", "1", "1", "1"]


@pytest.mark.parametrize("backend", ["torch", "onnxruntime", "openvino"])
def test_a_completer_completes_from_two_threads_at_once_as_from_one(backend, tmp_path, monkeypatch):
    """The completion node's workers share one completer: frames completed by two threads at once
    come out exactly as one thread completes them (OpenVINO gives each thread its own request)."""
    from concurrent.futures import ThreadPoolExecutor

    monkeypatch.setenv("DCR_CACHE_DIR", str(tmp_path))
    completer = DepthCompleter("default", device="cpu", precision="float32", backend=backend, streams=2)
    rng = np.random.default_rng(3)
    frames = [(rng.integers(0, 255, (64, 96), dtype=np.uint8),
               np.where(rng.random((64, 96)) < 0.05, rng.uniform(1, 20, (64, 96)), 0).astype(np.float32))
              for _ in range(8)]
    alone = [completer.complete(*frame) for frame in frames]
    with ThreadPoolExecutor(2) as pool:
        together = list(pool.map(lambda frame: completer.complete(*frame), frames * 3))
    for (depth, sigma), (expected_depth, expected_sigma) in zip(together, alone * 3):
        np.testing.assert_array_equal(depth, expected_depth)
        np.testing.assert_array_equal(sigma, expected_sigma)
    if backend == "openvino":  # two streams, so the two threads' requests run at once
        runner = next(iter(completer.runtimes.values()))[1]
        assert runner.compiled.get_property("NUM_STREAMS") == 2


def test_threads_that_complete_a_new_size_at_once_wait_for_one_choice(tmp_path, monkeypatch):
    import threading
    import time

    from depth_completion_ros.completion import inference

    monkeypatch.setenv("DCR_CACHE_DIR", str(tmp_path))
    calls = []

    def slow_choose(*args, **kwargs):
        calls.append(threading.get_ident())
        time.sleep(0.2)  # long enough for the other thread to come while the first one chooses
        return runtimes.choose(*args, **kwargs)

    monkeypatch.setattr(inference, "choose", slow_choose)
    completer = DepthCompleter("default", device="cpu", precision="float32")
    frame = (np.full((48, 64), 90, np.uint8), np.where(np.arange(48)[:, None] % 4 == 0, 5.0, 0).astype(np.float32)
             * np.ones((1, 64), np.float32))
    threads = [threading.Thread(target=completer.complete, args=frame) for _ in range(2)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert len(calls) == 1 and len(completer.chosen) == 1
