"""Frame-by-frame inference for nodes and evaluation: arrays in, (depth, sigma) arrays out."""

from __future__ import annotations

import copy
import os
import threading
from pathlib import Path

import cv2
import numba
import numpy as np
import torch
from numba import njit, prange
from torch import nn
from torch.nn.utils.fusion import fuse_conv_bn_eval

from .baselines import IPBasic, LinearInterpolation
from .calibration import SigmaCalibration, calibrated_log_sigma
from .checkpoint import load_network
from .inputs import check_frame
from .networks import LOG_DEPTH_RANGE, LOG_VAR_RANGE, CompletionNet
from .prefill import RingPrior, prior_array
from .runtimes import BACKENDS, Candidate, RuntimeFactory, TorchLogits, candidates, choose, int8_twin, native_bfloat16

MODELS_DIR = Path(__file__).resolve().parent.parent / "models"
BUNDLED_MODELS = {"default": "fastdepth_unc.pt", "fast": "fastdepth_fast.pt", "kitti": "fastdepth_kitti.pt"}


def resolve_checkpoint(name_or_path) -> Path:
    """A bundled model name ("default", "fast", "kitti") or a path to a checkpoint file."""
    if str(name_or_path) in BUNDLED_MODELS:
        path = MODELS_DIR / BUNDLED_MODELS[str(name_or_path)]
        if not path.is_file():
            raise FileNotFoundError(f"bundled model {name_or_path!r} ({path}) is missing: train it with `dcr train`")
        return path
    return Path(name_or_path)


def select_device(device: str = "auto") -> torch.device:
    if device == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    return torch.device(device)


# The tables of SigmaCalibration for an uncalibrated completer (never read).
NO_CALIBRATION = (np.zeros(0), np.zeros((1, 1)), np.zeros((1, 1)), np.ones(1, np.int64))
PRECISIONS = ("auto", "float32", "bfloat16", "int8")


def int8_path(checkpoint: Path) -> Path:
    """Where a checkpoint's int8 twin lives (`dcr quantize` writes it): beside it, NAME.int8.xml/.bin."""
    return Path(checkpoint).with_suffix(".int8.xml")


def resolve_precision(precision: str, device: torch.device) -> torch.dtype:
    """The torch compute dtype for the network's convolutions. "auto" picks bfloat16 on CPUs with
    native bfloat16 dot products (AMX or AVX512-BF16), where oneDNN runs these networks 1.2-3.4x as
    fast and depth moves by about 0.1 % (median; sigma 1.5 %); float32 everywhere else (including
    CUDA) and for int8, which only OpenVINO runs."""
    if precision not in PRECISIONS:
        raise ValueError(f"unknown precision {precision!r}; choose one of {', '.join(PRECISIONS)}")
    if precision == "auto":
        return torch.bfloat16 if device.type == "cpu" and native_bfloat16() else torch.float32
    return torch.float32 if precision == "int8" else getattr(torch, precision)


def fold_batchnorm(model: nn.Module) -> nn.Module:
    """Copy of an eval-mode model with every Conv -> BatchNorm pair (transposed or not) folded into one
    convolution."""
    model = copy.deepcopy(model).eval()
    for seq in model.modules():
        if not isinstance(seq, nn.Sequential):
            continue
        for i in range(len(seq) - 1):
            conv, bn = seq[i], seq[i + 1]
            if isinstance(conv, (nn.Conv2d, nn.ConvTranspose2d)) and isinstance(bn, nn.BatchNorm2d):
                seq[i] = fuse_conv_bn_eval(conv, bn, transpose=isinstance(conv, nn.ConvTranspose2d))
                seq[i + 1] = nn.Identity()
    return model


@njit(cache=True, nogil=True, parallel=True)
def _finish(depth_logit, log_var, prior, depth_scale, calibrated, inner_edges, log_x, log_ratio, counts,
            depth_out, sigma_out):
    """CompletionNet.finish, sigma = exp(log_var / 2) and the sigma calibration in one pass over the
    pixels (B x H x W): in torch and numpy they took about 20 ms a frame at 848x480 on a 2-core AMD
    EPYC. exp(clamp(logit + log(prior / scale))) is computed as clamp(exp(logit) prior), one exp a pixel."""
    low = depth_scale * np.exp(np.float32(LOG_DEPTH_RANGE[0]))
    high = depth_scale * np.exp(np.float32(LOG_DEPTH_RANGE[1]))
    n_images, h, w = prior.shape
    for job in prange(n_images * h):
        b, r = job // h, job % h
        for c in range(w):
            p = prior[b, r, c]
            depth = np.exp(depth_logit[b, r, c]) * (max(p, np.float32(1e-3)) if p > 0 else depth_scale)
            depth = min(max(depth, low), high)
            log_sigma = 0.5 * min(max(log_var[b, r, c], np.float32(LOG_VAR_RANGE[0])), np.float32(LOG_VAR_RANGE[1]))
            if calibrated:
                log_sigma = calibrated_log_sigma(depth, np.float64(log_sigma), inner_edges, log_x, log_ratio, counts)
            depth_out[b, r, c] = depth
            sigma_out[b, r, c] = np.exp(log_sigma)


class DepthCompleter:
    """A network ready for inference: BatchNorm folded, inference mode, its convolutional part on a
    deployment runtime (see runtimes.py).

    `model` is a bundled name, a checkpoint path or a CompletionNet instance (e.g. for benchmarks).
    `backend` "auto" measures torch, ONNX Runtime and OpenVINO (those installed) on the first frame
    of each size and keeps the fastest that matches torch float32 (a cached choice is reused);
    "torch", "onnxruntime" or "openvino" force one. `precision` "auto" lets the choice include
    bfloat16 where the CPU computes it natively, and int8 where the model has an int8 twin
    (`int8_model`, by default the checkpoint's NAME.int8.xml); "float32", "bfloat16" or "int8" fix
    it. CUDA runs torch.
    A checkpoint's sigma calibration (see calibration.py) is applied to every runtime's sigma unless
    `calibrated` is False (the raw sigma, e.g. to fit a calibration). `streams` threads may complete
    at once (the completion node's workers), each frame on the torch thread count.
    """

    def __init__(self, model: str | Path | CompletionNet = "default", device: str = "auto", precision: str = "auto",
                 backend: str = "auto", calibrated: bool = True, int8_model: Path | None = None, streams: int = 1):
        self.calibration = None
        if isinstance(model, CompletionNet):
            net, self.name = model, model.arch
        else:
            path = resolve_checkpoint(model)
            int8_model = int8_path(path) if int8_model is None else int8_model
            net, ckpt = load_network(path)
            self.name = str(model)
            if calibrated and ckpt.get("sigma_calibration") is not None:
                try:
                    self.calibration = SigmaCalibration.from_dict(ckpt["sigma_calibration"])
                except ValueError as exc:
                    raise ValueError(f"checkpoint {path}: {exc}") from exc
        self.sigma_tables = NO_CALIBRATION if self.calibration is None else self.calibration.tables()
        if backend not in ("auto", *BACKENDS):
            raise ValueError(f"unknown backend {backend!r}; choose auto or one of {', '.join(BACKENDS)}")
        self.arch = net.arch
        self.device = select_device(device)
        if self.device.type != "cpu" and backend not in ("auto", "torch"):
            raise ValueError(f"backend {backend!r} runs on the CPU; device {self.device} runs torch")
        self.dtype = resolve_precision(precision, self.device)
        self.net = fold_batchnorm(net).to(self.device, memory_format=torch.channels_last)
        self.int8_model = None if int8_model is None or self.device.type != "cpu" else int8_twin(self.net, int8_model)
        if precision == "int8" and self.int8_model is None:
            raise ValueError(f"precision int8 needs the model's int8 twin ({int8_model or 'none given'}); make it with "
                             "`dcr quantize`")
        if streams < 1:
            raise ValueError(f"streams must be >= 1, got {streams}")
        self.backend, self.precision, self.streams = backend, precision, streams
        self.runtimes: dict[tuple[int, int], tuple] = {}  # padded size -> (Candidate, runner)
        self.choosing = threading.Lock()

    def runtime(self, image: torch.Tensor, sparse: torch.Tensor):
        """The logits runner for this frame's size, chosen (and logged) the first time the size comes.
        Threads that complete at once wait for one choice: each timing the candidates beside the
        others would measure them slow and choose twice."""
        size = tuple(image.shape[-2:])
        with self.choosing:
            if size not in self.runtimes:
                if self.device.type != "cpu" or self.backend == "torch" and self.precision != "auto":
                    self.runtimes[size] = (Candidate("torch", str(self.dtype).removeprefix("torch.")),
                                           TorchLogits(self.net, self.device, self.dtype))
                else:
                    pool = candidates(self.backend, self.precision, int8=self.int8_model is not None)
                    factory = RuntimeFactory(self.net, int8_model=self.int8_model, streams=self.streams)
                    candidate, runner, _ = choose(factory, pool, self.net.prepare, self.net.finish, (image[:1], sparse[:1]))
                    self.runtimes[size] = (candidate, runner)
            return self.runtimes[size]

    def complete(self, image: np.ndarray, sparse: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Dense depth and sigma (float32 H x W, metres) from a grey uint8 image and sparse depth."""
        return self.complete_batch([image], [sparse])[0]

    def complete_batch(self, images: list, sparses: list) -> list:
        """[(depth, sigma)] for frames of one size in one pass (the cameras of one stamp)."""
        frames = [check_frame(image, sparse) for image, sparse in zip(images, sparses)]
        if len({image.shape for image, _ in frames}) > 1:
            return [self.complete_batch([image], [sparse])[0] for image, sparse in frames]
        # Copies, so read-only (e.g. from ROS message buffers) or flipped arrays are fine.
        images, sparse = np.stack([image for image, _ in frames]), np.stack([sparse for _, sparse in frames])
        with torch.inference_mode():
            x = torch.from_numpy(images).to(self.device)[:, None]
            d = torch.from_numpy(sparse).to(self.device)[:, None]
            _, runner = self.runtime(x, d)
            logits = self.net.input_size_logits(*runner(*self.net.prepare(x, d)), *sparse.shape[-2:])
            depth_logit, log_var = (np.ascontiguousarray(t[:, 0].cpu().numpy()) for t in logits)
        depth, sigma = np.empty_like(sparse), np.empty_like(sparse)
        _finish(depth_logit, log_var, prior_array(sparse), np.float32(self.net.depth_scale), self.calibration is not None,
                *self.sigma_tables, depth, sigma)
        return list(zip(depth, sigma))

    @property
    def chosen(self) -> dict:
        """{padded size: "backend/precision"} of the runtimes in use."""
        return {f"{w}x{h}": candidate.name for (h, w), (candidate, _) in self.runtimes.items()}


def use_inference_threads(threads: int = 0) -> int:
    """Set the CPU threads torch (and so every runtime, see runtimes.py) completes depth on, for this
    process: `threads`, or with 0 half of this computer's cores (at least one), leaving the rest to the
    map. On 2 cores one thread completes FastDepth* at 848x480 as fast as two (68-69 against 66-76 ms
    a frame) and the graph in lockstep ran at 1.17-1.34x `dcr map` instead of 0.82-0.89x. `dcr map` and the
    completion node follow the same rule, so both measure and pick the same runtime and the graph
    in lockstep builds `dcr map`'s map. OpenCV, which the trust mask runs on (pipeline.trusted_pixels),
    gets the same count: on its default of every core, a frame's mask cost 8.5 ms of CPU against 7.0
    on one thread, beside a busy graph. So do numba's kernels (the prior, the output transform), for the
    calling thread only (numba counts per thread), so the thread that completes calls this: with the
    other core busy, a `fast` frame took 87-96 ms on one numba thread against 105-113 ms on two.
    Numba's threads are set first: launching its OpenMP layer sets OpenMP's thread count to all the
    cores, which torch shares, so torch set before it ran on two threads in a fresh process asked for one.
    Returns the thread count."""
    if threads < 0:
        raise ValueError(f"threads must be >= 0, got {threads}")
    threads = threads or max(1, len(os.sched_getaffinity(0)) // 2)
    numba.set_num_threads(min(threads, numba.config.NUMBA_NUM_THREADS))
    torch.set_num_threads(threads)
    cv2.setNumThreads(threads)
    return torch.get_num_threads()


def make_completer(name: str, device: str = "auto", precision: str = "auto", backend: str = "auto",
                   calibrated: bool = True, streams: int = 1):
    """Anything with `.complete(image, sparse) -> (depth, sigma)` by name: "linear", "ipbasic",
    "prior" (the lidar ring prior the networks refine), a bundled network ("default", "fast", "kitti") or a
    checkpoint path; `streams`: threads that may complete at once."""
    baselines = {cls.name: cls for cls in (LinearInterpolation, IPBasic, RingPrior)}
    return (baselines[name]() if name in baselines
            else DepthCompleter(name, device, precision, backend, calibrated, streams=streams))
