"""Deployment runtimes for the networks' convolutional part (`CompletionNet.logits`).

PyTorch eager trains the networks; robots deploy them on a runtime: the logits are exported to ONNX
once per model and input size and run by ONNX Runtime or OpenVINO (float32, bfloat16 on CPUs with
AMX / AVX512-BF16, or int8 where the model has a quantized twin: `quantize_int8`, NNCF post-training
quantization), while the cheap input normalisation stays in torch and the lidar ring prior and the
output transform run in numba (`inference._finish`). `choose` measures the candidates on the first frame of a size, keeps the
fastest whose output matches torch float32 within the accuracy check, and caches that choice (keyed
by CPU, threads, size, model and runtime versions) with the exported and compiled models on disk.
"""

from __future__ import annotations

import hashlib
import importlib.util
import json
import logging
import math
import os
import platform
import threading
import time
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

log = logging.getLogger("depth_completion_ros.completion")

BACKENDS = ("torch", "onnxruntime", "openvino")
# The accuracy check against torch float32 on the same frame (median relative difference).
DEPTH_TOLERANCE = 0.005
SIGMA_TOLERANCE = 0.02


def cache_dir() -> Path:
    """Where exported and compiled models and the measured choices live ($DCR_CACHE_DIR to move it)."""
    return Path(os.environ.get("DCR_CACHE_DIR", Path.home() / ".cache" / "depth_completion_ros"))


def available_backends() -> list[str]:
    """The runtimes installed here (torch always is)."""
    return ["torch"] + [name for name in BACKENDS[1:] if importlib.util.find_spec(name) is not None]


def native_bfloat16() -> bool:
    """Whether this CPU computes bfloat16 natively (AMX or AVX512-BF16), where it is faster than float32."""
    return bool(torch.cpu._is_amx_tile_supported() or torch.cpu._is_avx512_bf16_supported())


def model_digest(net) -> str:
    """A short hash of the network's architecture and weights: the key of its exported models."""
    digest = hashlib.sha1(json.dumps([net.arch, net.config], sort_keys=True).encode())
    for name, tensor in net.state_dict().items():
        digest.update(name.encode())
        digest.update(tensor.detach().cpu().contiguous().numpy().tobytes())
    return digest.hexdigest()[:16]


class _Logits(torch.nn.Module):
    def __init__(self, net):
        super().__init__()
        self.net = net

    def forward(self, image, depth):
        return self.net.logits(image, depth)


def export_onnx(net, path: Path, height: int, width: int, dynamic: bool = False) -> Path:
    """The logits of `net` for 1 x 1 x height x width inputs (stride-padded) as an ONNX file, written
    atomically; `dynamic` leaves height and width free (any stride-padded size)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(f".tmp{os.getpid()}.onnx")
    inputs = (torch.zeros(1, 1, height, width), torch.zeros(1, 1, height, width))
    axes = {name: {2: "height", 3: "width"} for name in ("image", "depth", "depth_logit", "log_var")} if dynamic else None
    with torch.inference_mode(False), torch.no_grad(), warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)  # the TorchScript exporter: no onnxscript needed
        torch.onnx.export(_Logits(net).eval(), inputs, tmp, opset_version=17, dynamo=False, dynamic_axes=axes,
                          input_names=["image", "depth"], output_names=["depth_logit", "log_var"])
    tmp.replace(path)
    return path


# Layers int8 would move too far from float32 (chosen on training frames of the default model: with
# them quantized, sigma moved 5-9 % median, against 2.2 % with them in float32): the stems that read
# the raw image and sparse depth, FastDepth*'s first four encoder stages (`/encoder.N/`), the
# uncertainty decoder and both heads. The patterns match the exported graph's node names; S2D's and
# U-S2D's ResNet stages (`/encoder/stages.N/`) match none of them, so their encoders are quantized
# whole: on a briefly trained U-S2D that moved sigma 0.81 %, and the uncertainty decoder in int8 too 10.3 %.
INT8_KEPT_FLOAT = (".*stem.*", "/encoder.[0-3]/.*", ".*unc_decoder.*", ".*head.*")
INT8_DIGEST_KEY = "depth_completion_ros_model_digest"


def quantize_int8(net, frames, path: Path) -> Path:
    """NNCF post-training int8 quantization of the logits of `net` as an OpenVINO model (path.xml
    and .bin, any stride-padded size), its activation ranges calibrated on `frames`: (image, depth)
    tensors as `net.prepare` makes them, all of one size. The model digest goes into the file, so a
    model quantized from other weights is never used."""
    import nncf
    import openvino

    nncf.set_log_level(logging.WARNING)  # not a line per layer
    path = Path(path)
    if not frames:
        raise ValueError("int8 quantization needs calibration frames")
    height, width = frames[0][0].shape[-2:]
    onnx_path = export_onnx(net, path.with_suffix(f".tmp{os.getpid()}.onnx"), height, width, dynamic=True)
    try:
        model = openvino.Core().read_model(str(onnx_path))
        dataset = nncf.Dataset([(i.numpy(), d.numpy()) for i, d in frames], lambda f: {"image": f[0], "depth": f[1]})
        quantized = nncf.quantize(model, dataset, subset_size=len(frames), preset=nncf.QuantizationPreset.MIXED,
                                  fast_bias_correction=True,
                                  ignored_scope=nncf.IgnoredScope(patterns=list(INT8_KEPT_FLOAT), validate=False))
    finally:
        onnx_path.unlink(missing_ok=True)
    quantized.set_rt_info(model_digest(net), INT8_DIGEST_KEY)
    tmp = path.with_name(f"{path.stem}.tmp{os.getpid()}.xml")
    openvino.save_model(quantized, str(tmp))
    tmp.with_suffix(".bin").replace(path.with_suffix(".bin"))
    tmp.replace(path.with_suffix(".xml"))
    return path.with_suffix(".xml")


def int8_twin(net, path: Path) -> Path | None:
    """`path` if it holds the int8 model that quantize_int8 made of these very weights, else None
    (logged: a missing twin is normal, a stale or unreadable one is worth a warning)."""
    path = Path(path)
    if not path.is_file():
        return None
    import openvino

    try:
        digest = openvino.Core().read_model(str(path)).get_rt_info(INT8_DIGEST_KEY).astype(str)
    except Exception as exc:
        log.warning("int8 model %s is unreadable (%s); running without int8", path, exc)
        return None
    if digest != model_digest(net):
        log.warning("int8 model %s was quantized from other weights (digest %s, the model's is %s); run "
                    "`dcr quantize` again; running without int8", path, digest, model_digest(net))
        return None
    return path


class TorchLogits:
    def __init__(self, net, device: torch.device, dtype: torch.dtype):
        self.net, self.device, self.dtype = net, device, dtype

    def __call__(self, image: torch.Tensor, depth: torch.Tensor):
        autocast = torch.autocast(self.device.type, dtype=self.dtype, enabled=self.dtype != torch.float32)
        with torch.inference_mode(), autocast:
            return self.net.logits(image.contiguous(memory_format=torch.channels_last),
                                   depth.contiguous(memory_format=torch.channels_last))


class OnnxRuntimeLogits:
    """ONNX Runtime on the exported model. Its worker threads sleep between runs instead of spinning
    (ONNX Runtime's default), which kept a core busy after each run: the mapper beside it, or the
    next runtime that `choose` timed, lost it."""

    def __init__(self, onnx_path: Path, threads: int):
        import onnxruntime

        options = onnxruntime.SessionOptions()
        options.intra_op_num_threads = threads
        options.add_session_config_entry("session.intra_op.allow_spinning", "0")
        self.session = onnxruntime.InferenceSession(str(onnx_path), options, providers=["CPUExecutionProvider"])

    def __call__(self, image: torch.Tensor, depth: torch.Tensor):
        outputs = [self.session.run(None, {"image": i[None].numpy(), "depth": d[None].numpy()}) for i, d in zip(image, depth)]
        return tuple(torch.from_numpy(np.concatenate([o[k] for o in outputs])) for k in range(2))


class OpenVinoLogits:
    """OpenVINO on the exported ONNX model (float32, bfloat16), or on the int8 model of quantize_int8
    (reshaped to the frame's size; its float layers in float32). `streams` frames run at once, each
    on `threads` threads, each calling thread on its own infer request: the compiled model's own call
    shares one request and blocks every other caller, and one stream runs one request at a time (two
    threads inferring the `default` model at once on one stream got 1.08x one's frames a second on
    a 2-core AMD EPYC, on two streams 1.76x)."""

    def __init__(self, model_path: Path, precision: str, threads: int, size: tuple[int, int] | None = None,
                 streams: int = 1):
        import openvino

        core = openvino.Core()
        core.set_property({"CACHE_DIR": str(cache_dir() / "openvino")})
        config = {"INFERENCE_PRECISION_HINT": "bf16" if precision == "bfloat16" else "f32",
                  "INFERENCE_NUM_THREADS": threads * streams, "NUM_STREAMS": streams, "PERFORMANCE_HINT": "LATENCY"}
        model = core.read_model(str(model_path))
        if size is not None:
            model.reshape({name: [1, 1, *size] for name in ("image", "depth")})
        self.compiled = core.compile_model(model, "CPU", config)
        self.requests = threading.local()

    def __call__(self, image: torch.Tensor, depth: torch.Tensor):
        if not hasattr(self.requests, "request"):
            self.requests.request = self.compiled.create_infer_request()
        request = self.requests.request
        outputs = [request.infer([i[None].numpy(), d[None].numpy()]) for i, d in zip(image, depth)]
        return tuple(torch.from_numpy(np.concatenate([np.asarray(o[k]) for o in outputs])) for k in range(2))


@dataclass(frozen=True)
class Candidate:
    backend: str
    precision: str  # float32 | bfloat16 | int8

    @property
    def name(self) -> str:
        return f"{self.backend}/{self.precision}"


def candidates(backend: str = "auto", precision: str = "auto", int8: bool = False) -> list[Candidate]:
    """What `choose` may pick from for a CPU, given the requested backend and precision.

    bfloat16 is offered where the CPU computes it natively (AMX or AVX512-BF16), on torch and
    OpenVINO (ONNX Runtime has no bfloat16 path). Asked for by name on any other CPU it runs on
    torch, which emulates it: slowly, but with bfloat16's rounding, so its results can be checked.
    int8 is offered on OpenVINO when the model has an int8 twin (`int8`).
    """
    native = native_bfloat16()

    def offered(c: Candidate) -> bool:
        if c.precision == "float32":
            return True
        if c.precision == "int8":
            return int8 and c.backend == "openvino"
        return c.backend != "onnxruntime" and (native or (c.backend == "torch" and precision == "bfloat16"))

    pool = [c for c in (Candidate(b, p) for b in available_backends() for p in ("float32", "bfloat16", "int8"))
            if offered(c)]
    pool = [c for c in pool if (backend == "auto" or c.backend == backend) and (precision == "auto" or c.precision == precision)]
    if not pool:
        raise ValueError(f"no runtime for backend {backend!r} and precision {precision!r} here "
                         f"(available: {', '.join(available_backends())}"
                         + ("" if int8 else "; int8 needs the model's int8 twin, made by `dcr quantize`") + ")")
    return pool


class RuntimeFactory:
    """Builds the logits runner of a candidate for one stride-padded size, exporting (and re-exporting
    a corrupt cached file) as needed; `streams`: frames it runs at once, each on `threads` threads."""

    def __init__(self, net, threads: int | None = None, int8_model: Path | None = None, streams: int = 1):
        self.net = net
        self.threads = threads or torch.get_num_threads()
        self.digest = model_digest(net)
        self.int8_model = int8_model
        self.streams = streams

    def onnx_path(self, height: int, width: int) -> Path:
        return cache_dir() / "onnx" / f"{self.net.arch}_{self.digest}_{height}x{width}.onnx"

    def build(self, candidate: Candidate, height: int, width: int):
        if candidate.backend == "torch":
            return TorchLogits(self.net, torch.device("cpu"), getattr(torch, candidate.precision))
        if candidate.precision == "int8":
            return OpenVinoLogits(self.int8_model, "float32", self.threads, (height, width), self.streams)
        path = self.onnx_path(height, width)
        if not path.is_file():
            export_onnx(self.net, path, height, width)
        runner = OnnxRuntimeLogits if candidate.backend == "onnxruntime" else OpenVinoLogits
        args = (self.threads,) if candidate.backend == "onnxruntime" else (candidate.precision, self.threads, None, self.streams)
        try:
            return runner(path, *args)
        except Exception as exc:  # a truncated or corrupt cached export: rebuild it, never trust it
            log.warning("cached %s is unreadable (%s); exporting it again", path.name, exc)
            export_onnx(self.net, path, height, width)
            return runner(path, *args)


CHOICE_RULE = 3  # how choose() times the candidates (3: ONNX Runtime without spinning): a choice cached under another rule is measured again


def choice_key(digest: str, threads: int, height: int, width: int) -> str:
    versions = {name: importlib.import_module(name).__version__ for name in available_backends()}
    return json.dumps({"cpu": platform.processor() or platform.machine(), "cpu_model": _cpu_model(), "threads": threads,
                       "size": [height, width], "model": digest, "versions": versions, "rule": CHOICE_RULE},
                      sort_keys=True)


def _cpu_model() -> str:
    try:
        return next(line.split(":", 1)[1].strip() for line in open("/proc/cpuinfo") if line.startswith("model name"))
    except (OSError, StopIteration):
        return platform.machine()


def _median_relative(a: torch.Tensor, b: torch.Tensor) -> float:
    return float(torch.median(torch.abs(a - b) / torch.abs(b).clamp(min=1e-6)))


def agreement(out: tuple, reference: tuple) -> tuple[float, float]:
    """How far a runtime's (depth, log variance) moves from the reference's: the median relative
    change of depth and of sigma, which the accuracy check holds to DEPTH_ and SIGMA_TOLERANCE."""
    return (_median_relative(out[0], reference[0]),
            _median_relative(torch.exp(0.5 * out[1]), torch.exp(0.5 * reference[1])))


def choose(factory: RuntimeFactory, pool: list[Candidate], prepare, finish, frame, frames: int = 5):
    """(candidate, runner, {name: Hz}) of the fastest candidate in `pool` that passes the accuracy check
    on `frame` (image, sparse tensors). Rates measured before on this machine, for this size and
    model, come from the cache; only the candidates never measured are run (0 Hz: failed the check).
    The candidates are timed in turn, a frame each per round, and each rated by its fastest frame:
    on a shared host a burst of other work then slows one frame of each, not all frames of one
    (timed one after the other, 3 frames each, a 1.2x faster int8 twin lost to float32 on a noisy
    2-core host, and the cache kept that choice)."""
    image, depth = prepare(*frame)
    height, width = image.shape[-2:]
    key = choice_key(factory.digest, factory.threads, height, width)
    store = cache_dir() / "choices.json"
    try:
        known = json.loads(store.read_text()) if store.is_file() else {}
    except (OSError, ValueError):
        known = {}
    rates = dict(known.get(key, {}))
    missing = [c for c in pool if c.name not in rates]
    runners, failed = {}, set()
    if missing:
        reference = finish(*TorchLogits(factory.net, torch.device("cpu"), torch.float32)(image, depth), frame[1])
    fastest = {}  # the accurate candidates' fastest frame, in seconds
    for candidate in missing:
        rates[candidate.name] = 0.0  # until timed below
        try:
            runner = factory.build(candidate, height, width)
            out = finish(*runner(image, depth), frame[1])  # (also the warm-up)
            depth_change, sigma_change = agreement(out, reference)
            runners[candidate.name] = runner
            if depth_change <= DEPTH_TOLERANCE and sigma_change <= SIGMA_TOLERANCE:
                fastest[candidate.name] = math.inf
        except Exception as exc:  # a runtime that cannot run this network here is not a candidate
            log.warning("completion runtime %s failed: %s", candidate.name, exc)
            failed.add(candidate.name)
    for _ in range(frames):
        for name in fastest:
            start = time.perf_counter()
            finish(*runners[name](image, depth), frame[1])
            fastest[name] = min(fastest[name], time.perf_counter() - start)
    rates.update({name: round(1.0 / seconds, 2) for name, seconds in fastest.items()})
    if missing:
        known[key] = rates
        store.parent.mkdir(parents=True, exist_ok=True)
        tmp = store.with_suffix(f".tmp{os.getpid()}")
        tmp.write_text(json.dumps(known, indent=1))
        tmp.replace(store)
    best = max(pool, key=lambda c: rates[c.name])
    if rates[best.name] == 0.0 and len(pool) == 1 and best.name not in failed:
        # Asked for by name: run it as asked (unless it cannot run here), saying that it does not match.
        try:
            runner = runners.get(best.name) or factory.build(best, height, width)
            log.warning("completion runtime %s for %dx%d does not match torch float32 within the accuracy check "
                        "(or could not run here before); running it as asked", best.name, width, height)
            return best, runner, rates
        except Exception as exc:
            log.warning("completion runtime %s failed: %s", best.name, exc)
    if rates[best.name] == 0.0:
        best = Candidate("torch", "float32")
    log.info("completion runtime for %dx%d: %s (%s: %s)", width, height, best.name,
             "measured" if missing else "measured before", {c.name: rates.get(c.name) for c in pool})
    return best, runners.get(best.name) or factory.build(best, height, width), rates
