"""Inference rate and peak memory of each network (with its uncertainty decoder), as a node runs it.

Each network is measured in a fresh process, so its peak resident memory is its own and not
what an earlier network left in the allocator. Timing covers the whole `DepthCompleter.complete`
call (array conversion, the lidar prior, the network, sigma) at the runtime a node gets by default
("auto", measured) and at every runtime and precision installed here, with torch float32 as the
peer in the same run; the network alone is timed too. All of them are timed in turn, a frame of
each per round (`interleaved_times`), so their ratios compare like with like on a noisy host.
FastDepth* is timed as the bundled models run it, `fastdepth` the default and `fastdepth_fast` the
half-width `fast` model, each with its int8 twin (auto takes int8 only where it passes the accuracy
check); S2D and U-S2D have random weights, which run as fast as trained ones, and an int8 twin
quantized on shifted copies of the timed frame.

The timed frame is a scene, not noise: `auto` takes a runtime only where it matches float32 on the
first frame, and int8, its activation ranges calibrated on real frames, is judged on what it was
calibrated for. On uniform noise the bundled model's int8 twin moved depth 1.2 % (the check allows
0.5 %), so `auto` ran float32 on the 2-core AMD EPYC, where on training frames it moves depth
0.02 % and sigma 0.7-1.7 %, and on this scene 0.02 % and 0.8 %.
"""

from __future__ import annotations

import multiprocessing
import os
import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import torch

# The benched networks; the FastDepth* rows are bundled models (their trained weights, sigma calibration
# and int8 twin), the others random weights of their architecture.
BUNDLED = {"fastdepth": "default", "fastdepth_fast": "fast"}
BENCHED = (*BUNDLED, "s2d", "us2d")


def _status_kb(field: str) -> int:
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith(field + ":"):
                return int(line.split()[1])
    raise ValueError(f"/proc/self/status has no {field}")


def multiply_adds(net, height: int, width: int) -> float:
    """Multiply-adds of one frame through the network's convolutional part (`logits`, at the
    stride-padded size), counted by torch's FLOP counter."""
    from torch.utils.flop_counter import FlopCounterMode

    frame = torch.zeros(1, 1, height, width)
    with torch.inference_mode(), FlopCounterMode(display=False) as counter:
        net.logits(*net.prepare(frame, frame))
    return counter.get_total_flops() / 2.0


def float32_matmul(n: int = 2048):
    """A float32 multiply of two n x n matrices (torch, on its threads) as a call of no arguments, and
    its multiply-adds. Timed in the rounds with the networks, its best rate is about what a float32
    network could at most sustain here: the yardstick of bench-net's ceilings."""
    a, b = torch.randn(n, n), torch.randn(n, n)
    return (lambda: a @ b), float(n) ** 3


def scene_frame(height: int, width: int) -> tuple[np.ndarray, np.ndarray]:
    """A grey image and its sparse depth as a camera sees a street: a ground plane 1 m below the
    camera and a wall 4-23 m away, textured, with 16 lidar rings from 15 % of the height above the
    horizon to the bottom row, every second column, up to 60 m."""
    v, u = np.mgrid[0:height, 0:width].astype(np.float32)
    horizon = 0.5 * height
    with np.errstate(divide="ignore"):
        ground = np.where(v > horizon + 1, 0.5 * width / (v - horizon), np.inf)
    wall = 12.0 + 8.0 * np.sin(2 * np.pi * u / width) + 3.0 * (u > 0.6 * width)
    depth = np.minimum(ground, wall).astype(np.float32)
    texture = 0.5 + 0.25 * np.sin(u / 7.0) * np.sin(v / 5.0)
    image = np.clip(255 * texture * np.clip(8.0 / depth, 0.2, 1.0) + 30, 0, 255).astype(np.uint8)
    sparse = np.zeros_like(depth)
    rows = np.linspace(horizon - 0.15 * height, height - 1, 16).round().astype(int)
    sparse[rows, ::2] = depth[rows, ::2]
    sparse[sparse > 60] = 0
    return image, sparse


def interleaved_times(calls: dict, warmup: int, repeats: int) -> dict[str, list[float]]:
    """Seconds of each of `calls` (name -> function of no arguments) in each of `repeats` rounds, the
    calls timed in turn, one of each per round. On a shared host a burst of other work then slows one
    call of each rather than every call of one: timed one after the other, `auto` and the same runtime
    fixed differed by up to 1.3x in one run on the 2-core AMD EPYC (S2D 5.32 against 4.64 Hz)."""
    for _ in range(warmup):
        for call in calls.values():
            call()
    times = {name: [] for name in calls}
    for _ in range(repeats):
        for name, call in calls.items():
            start = time.perf_counter()
            call()
            times[name].append(time.perf_counter() - start)
    return times


def _network_call(completer, image, sparse):
    """The convolutional part alone, on the runtime the completer chose, as a call of no arguments."""
    x = torch.tensor(image)[None, None]
    d = torch.tensor(sparse)[None, None]
    _, runner = completer.runtime(x, d)
    inputs = completer.net.prepare(x, d)
    return lambda: runner(*inputs)


def measure_network(arch: str, width: int, height: int, warmup: int = 2, repeats: int = 5) -> dict:
    """For one network: the whole completion step (prior, network, sigma) at the runtime "auto" picks
    (cpu_hz, cpu_backend, cpu_precision) and at every runtime and precision here (backends), the
    network alone (network_hz), the peer torch float32, peak resident memory, CUDA, and the yardstick
    of a ceiling: the network's multiply-adds a frame and this CPU's float32 matrix-multiply rate."""
    import tempfile
    from pathlib import Path

    from .inference import DepthCompleter
    from .networks import build_network
    from .runtimes import candidates, quantize_int8

    image, sparse = scene_frame(height, width)
    torch.manual_seed(0)
    rss_before = _status_kb("VmRSS")
    with open("/proc/self/clear_refs", "w") as f:
        f.write("5")  # resets the peak resident size (VmHWM) to the current one
    # Every runtime is measured afresh (its own cache): a choice cached on a busier day is not this run's.
    # measure_network runs in a process of its own (benchmark_networks), so the setting dies with it.
    with tempfile.TemporaryDirectory() as scratch:
        os.environ["DCR_CACHE_DIR"] = str(Path(scratch) / "cache")
        if arch in BUNDLED:
            net, twin = BUNDLED[arch], None
        else:
            net = build_network(arch)
            folded = DepthCompleter(net, device="cpu", precision="float32", backend="torch").net
            frames = [folded.prepare(torch.tensor(np.roll(image, 97 * k, axis=1))[None, None],
                                     torch.tensor(np.roll(sparse, 97 * k, axis=1))[None, None]) for k in range(4)]
            twin = quantize_int8(folded, frames, Path(scratch) / f"{arch}.int8.xml")
        auto = DepthCompleter(net, device="cpu", int8_model=twin)
        for _ in range(1 + warmup):
            auto.complete(image, sparse)
        backend, precision = next(iter(auto.chosen.values())).split("/")
        result = {"size": f"{width}x{height}", "cpu_backend": backend, "cpu_precision": precision,
                  "peak_memory_mb": (_status_kb("VmHWM") - rss_before) / 1024.0,
                  "multiply_adds": multiply_adds(auto.net, height, width)}
        calls = {"auto": lambda: auto.complete(image, sparse)}
        runtimes = candidates(int8=auto.int8_model is not None)
        for candidate in runtimes:
            fixed = DepthCompleter(net, device="cpu", backend=candidate.backend, precision=candidate.precision,
                                   int8_model=twin)
            calls[candidate.name] = lambda fixed=fixed: fixed.complete(image, sparse)
            calls[f"{candidate.name} network"] = _network_call(fixed, image, sparse)
        calls["float32 matmul"], matmul_multiply_adds = float32_matmul()
        times = interleaved_times(calls, warmup, repeats)
        rates = {name: 1.0 / float(np.median(seconds)) for name, seconds in times.items()}
        # The ceiling is what the CPU did at its best; each runtime is rated by its median round.
        result["float32_matmul_rate"] = matmul_multiply_adds / min(times["float32 matmul"])
        result["cpu_hz"] = rates["auto"]
        result["backends"] = {c.name: rates[c.name] for c in runtimes}
        result["network_hz"] = {c.name: rates[f"{c.name} network"] for c in runtimes}
    result["cpu_hz_torch_float32"] = result["backends"]["torch/float32"]
    result["cuda_hz"] = result["cuda_peak_memory_mb"] = None
    if torch.cuda.is_available():
        torch.cuda.reset_peak_memory_stats()
        gpu = DepthCompleter(net, device="cuda")
        # More warm-up (cuDNN chooses its algorithms on the first calls) and frames: they are cheap.
        seconds = interleaved_times({"cuda": lambda: gpu.complete(image, sparse)}, warmup + 3, repeats * 4)["cuda"]
        result["cuda_hz"] = 1.0 / float(np.median(seconds))
        result["cuda_peak_memory_mb"] = torch.cuda.max_memory_allocated() / 2**20
    return result


def benchmark_networks(archs, width: int, height: int, repeats: int = 5) -> dict[str, dict]:
    """measure_network for each architecture, each in its own spawned process."""
    results = {}
    context = multiprocessing.get_context("spawn")
    for arch in archs:
        with ProcessPoolExecutor(max_workers=1, mp_context=context) as pool:
            results[arch] = pool.submit(measure_network, arch, width, height, repeats=repeats).result()
    return results
