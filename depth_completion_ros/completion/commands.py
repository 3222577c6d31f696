"""`dcr train`, `dcr eval-depth`, `dcr calibrate-sigma`, `dcr quantize` and `dcr bench-net`. Heavy imports stay
inside the handlers."""

from __future__ import annotations

import argparse
from pathlib import Path

from ..results import write_json


def _pair(text: str, order: str) -> tuple[int, int]:
    try:
        a, b = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected {order} like 240x320, got {text!r}") from None
    if a < 1 or b < 1:
        raise argparse.ArgumentTypeError(f"{order} must be positive, got {text!r}")
    return a, b


def _crop(text: str) -> tuple[int, int]:
    return _pair(text, "HxW")


def _size(text: str) -> tuple[int, int]:
    return _pair(text, "WxH")


def frame_source_arguments(p, model_help: str, data_help: str) -> None:
    """--model and the frames it is scored or fitted on: a dataset (with its truth) or the KITTI sample."""
    p.add_argument("--model", required=True, help=model_help)
    source = p.add_mutually_exclusive_group(required=True)
    source.add_argument("--data", help=data_help)
    source.add_argument("--kitti", help="KITTI raw sample directory: 16 rings in, the other 48 as truth")
    p.add_argument("--gt", default="dense", choices=("dense", "accumulated", "depth64"), help="ground truth for --data")


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "train", help="train a depth-completion network (one stage)",
        description="Train one stage: depth (encoder + depth decoder, depth loss), unc (uncertainty decoder "
        "only, L_unc, the rest frozen) or joint (everything, L_unc). Keeps the best epoch on --val in OUT and "
        "the resumable state in OUT.last. Runs under torchrun with DistributedDataParallel when WORLD_SIZE > 1.",
    )
    p.add_argument("--arch", required=True, choices=("fastdepth", "s2d", "us2d"))
    p.add_argument("--stage", required=True, choices=("depth", "unc", "joint"))
    p.add_argument("--data", required=True, help="training dataset directories, comma-separated")
    p.add_argument("--val", required=True, help="validation dataset directory")
    p.add_argument("--gt", default="dense", choices=("dense", "accumulated", "depth64"), help="ground truth (default dense)")
    p.add_argument("--loss", default="rel", choices=("rel", "logl1", "l1", "l2"),
                   help="depth-stage loss (default rel); logl1 = mean |log y - log f| also learns the sky")
    p.add_argument("--epochs", type=int, default=30)
    p.add_argument("--out", required=True, help="checkpoint to write (best on validation)")
    p.add_argument("--unc-loss", default="gaussian", choices=("gaussian", "laplace"),
                   help="uncertainty-stage likelihood (default gaussian, the paper's L_unc); laplace suits heavy-tailed "
                        "(real) depth errors")
    p.add_argument("--init", help="start from this checkpoint's weights (e.g. the depth stage for stage unc)")
    p.add_argument("--resume", action="store_true", help="continue from OUT.last")
    p.add_argument("--batch-size", type=int, default=4)
    p.add_argument("--crop", type=_crop,
                   help="random training crop HxW (default: full frames); keep the frames' full height, since the "
                   "networks' receptive field spans the image and shorter crops teach them to rely on crop borders")
    p.add_argument("--max-steps-per-epoch", type=int)
    p.add_argument("--lr", type=float, default=1e-4,
                   help="Adam learning rate (paper: 1e-4); short CPU runs learn faster with ~1e-3")
    p.add_argument("--lr-step", type=int, default=5, help="epochs between x0.1 learning-rate steps (default 5)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--num-workers", type=int, default=0, help="data-loader worker processes (default 0)")
    p.add_argument("--width", type=float,
                   help="FastDepth*'s width multiplier (MobileNet's alpha) for a fresh network (default 1; the `fast` "
                        "model is 0.5)")
    p.set_defaults(func=run_train, omp_wait_policy="PASSIVE")

    p = subparsers.add_parser(
        "eval-depth", help="score a completion model or baseline",
        description="Score depth and uncertainty against ground truth within 80 m (sky scored apart) and "
        "write the metrics as JSON: rmse, mae (m), rel (%%), imae (1/km), delta_1_05/1_10/1_25 (%%), l_unc, ause.",
    )
    frame_source_arguments(p, "checkpoint path, a bundled model (default, fast, kitti), or a baseline: linear, ipbasic, prior",
                           "dataset directory written by `dcr dataset`")
    p.add_argument("--json", required=True, help="metrics output file")
    p.add_argument("--save-predictions", help="directory for per-frame npz (depth, sigma, gt, sparse)")
    p.add_argument("--max-frames", type=int, help="score only the first N frames")
    p.add_argument("--plot", help="PNG: the middle frame (input, truth, depth, sigma, error), the sparsification "
                                  "curves and the sigma reliability curve")
    p.add_argument("--device", default="auto", help="auto, cpu or cuda[:N] (networks only)")
    p.add_argument("--precision", default="auto", choices=("auto", "float32", "bfloat16", "int8"),
                   help="network compute precision (default auto: measured, bfloat16 where the CPU has it natively, "
                        "int8 where the model has an int8 twin and it matches float32)")
    p.add_argument("--backend", default="auto", choices=("auto", "torch", "onnxruntime", "openvino"),
                   help="network runtime (auto: the fastest measured here that matches torch)")
    p.add_argument("--uncalibrated", action="store_true", help="score the network's raw sigma, not the checkpoint's "
                                                               "calibrated one")
    p.add_argument("--rho", type=float, default=2.0, help="the map's rejection ratio for the pass share per band")
    p.set_defaults(func=run_eval_depth)

    p = subparsers.add_parser(
        "calibrate-sigma", help="fit a network's sigma calibration on validation data and store it with the checkpoint",
        description="Complete every validation frame with the raw sigma, fit per band of predicted depth (0-5, 5-10, "
        "10-20, 20-50 m) a monotone map from predicted sigma to the LEVEL quantile of |error|, and "
        "write the checkpoint with it to OUT. DepthCompleter applies it on every runtime. Fit on validation frames only, never on test data.",
    )
    frame_source_arguments(p, "checkpoint path, default or kitti",
                           "validation dataset directory written by `dcr dataset` or `dcr dataset-kitti`")
    p.add_argument("--level", type=float, default=0.6827,
                   help="the quantile of |error| that sigma is made to cover (default 0.6827: a Gaussian's 1 sigma)")
    p.add_argument("--out", required=True, help="checkpoint to write (the input's weights, with the calibration)")
    p.add_argument("--json", help="the fit and the per-band shares before and after, on the fitting data")
    p.set_defaults(func=run_calibrate_sigma)

    p = subparsers.add_parser(
        "quantize", help="make a network's int8 twin for OpenVINO (NNCF post-training quantization)",
        description="Calibrate int8 activation ranges on training frames (never validation or test frames) and "
        "write the quantized logits as an OpenVINO model beside the checkpoint (NAME.int8.xml/.bin), where "
        "DepthCompleter finds it: `auto` then measures it and takes it only where it is the fastest and matches "
        "float32 within the accuracy check. Reports how far it moves depth and sigma on other training frames.",
    )
    frame_source_arguments(p, "checkpoint path, default or kitti",
                           "training dataset directory written by `dcr dataset` or `dcr dataset-kitti` (its image "
                           "and sparse16 are used; --gt only names a truth the directory holds)")
    p.add_argument("--frames", type=int, default=32, help="calibration frames (default 32), spread over the data")
    p.add_argument("--check-frames", type=int, default=8, help="further frames for the agreement report")
    p.add_argument("--out", help="the int8 model's .xml (default: beside the checkpoint)")
    p.set_defaults(func=run_quantize)

    p = subparsers.add_parser(
        "bench-net", help="inference rate and peak memory of the networks",
        description="Time DepthCompleter.complete for each network with its uncertainty decoder on CPU "
        "(all torch threads; at the default precision and in float32) and on CUDA when present; each network "
        "runs in a fresh process.",
    )
    p.add_argument("--arch", default="all", choices=("all", "fastdepth", "fastdepth_fast", "s2d", "us2d"),
                   help="fastdepth: the bundled default model; fastdepth_fast: the bundled half-width fast one")
    p.add_argument("--size", type=_size, default=(848, 480), help="image WxH (default 848x480)")
    p.add_argument("--repeats", type=int, default=5, help="timed frames per network and device")
    p.add_argument("--json", help="write {arch: {cpu_hz, cuda_hz, peak_memory_mb, ...}}")
    p.set_defaults(func=run_bench_net)


def run_train(args) -> int:
    from .training import TrainConfig, train

    cfg = TrainConfig(
        arch=args.arch, stage=args.stage, data=[d for d in args.data.split(",") if d], val=args.val, out=args.out,
        gt=args.gt, loss=args.loss, unc_loss=args.unc_loss, epochs=args.epochs, init=args.init, resume=args.resume,
        batch_size=args.batch_size, crop=args.crop, max_steps_per_epoch=args.max_steps_per_epoch,
        lr=args.lr, lr_step=args.lr_step, seed=args.seed, num_workers=args.num_workers, width=args.width,
    )
    result = train(cfg)
    print(f"best validation loss {result['best_val']:.4f} -> {result['out']}")
    return 0


METRIC_COLUMNS = (
    ("rmse", "RMSE m", "{:.3f}"), ("mae", "MAE m", "{:.3f}"), ("rel", "REL %", "{:.2f}"),
    ("imae", "iMAE 1/km", "{:.2f}"), ("delta_1_05", "d<1.05", "{:.1f}"), ("delta_1_10", "d<1.10", "{:.1f}"),
    ("delta_1_25", "d<1.25", "{:.1f}"), ("l_unc", "L_unc", "{:.3f}"), ("ause", "AUSE", "{:.3f}"),
    ("within_1sigma", "<1sig %", "{:.1f}"), ("within_2sigma", "<2sig %", "{:.1f}"), ("within_3sigma", "<3sig %", "{:.1f}"),
)


def _frames(args):
    from .dataset import CompletionDataset
    from .kitti_sample import KittiSample

    return KittiSample(args.kitti) if args.kitti else CompletionDataset(args.data, gt=args.gt)


def print_band_table(title: str, bands: dict) -> None:
    """Per band: pixels, errors within 1-3 sigma, the gate's pass share, and the errors within the
    gate's own bound rho sigma(d) (the most a sigma could pass with no error beyond it)."""
    print(f"{title}\n{'band':>9} {'pixels %':>9} {'<1sig %':>8} {'<2sig %':>8} {'<3sig %':>8} {'pass rho %':>10} "
          f"{'|e|<rho sig(d) %':>16}")
    columns = (("within_1sigma", 8), ("within_2sigma", 8), ("within_3sigma", 8), ("pass_rho", 10), ("within_gate", 16))
    for label, r in bands.items():
        print(f"{label:>9} {r['share_pct']:9.1f} "
              + " ".join(f"{'-':>{width}}" if r[key] is None else f"{r[key]:{width}.1f}" for key, width in columns))


def run_eval_depth(args) -> int:
    import numpy as np
    from tqdm import tqdm

    from .calibration import BandStats
    from .inference import make_completer
    from .metrics import DepthMetrics

    frames = _frames(args)
    completer = make_completer(args.model, args.device, args.precision, args.backend, calibrated=not args.uncalibrated)
    n = len(frames) if args.max_frames is None else min(len(frames), args.max_frames)
    save_dir = Path(args.save_predictions) if args.save_predictions else None
    if save_dir:
        save_dir.mkdir(parents=True, exist_ok=True)
    metrics = DepthMetrics()
    bands = BandStats(rho=args.rho)
    shown = None
    for i in tqdm(range(n), desc=f"eval {args.model}", leave=False):
        image, sparse, gt = frames.frame(i)
        depth, sigma = completer.complete(image, sparse)
        metrics.add(depth, sigma, gt)
        scored = metrics.scored(gt)
        bands.add(depth[scored], sigma[scored], depth[scored] - gt[scored])
        if i == n // 2:
            shown = (image, sparse, depth, sigma, gt)
        if save_dir:
            np.savez_compressed(save_dir / f"{i:06d}.npz", depth=depth, sigma=sigma, gt=gt, sparse=sparse)
    result = {"model": args.model, "data": args.kitti or args.data, "gt": "kitti_48_rings" if args.kitti else args.gt,
              "runtime": getattr(completer, "chosen", None),
              "sigma_calibrated": getattr(completer, "calibration", None) is not None, **metrics.result(),
              "rho": args.rho, "bands": bands.result()}
    widths = [max(len(title), 7) for _, title, _ in METRIC_COLUMNS]
    titles = " ".join(f"{title:>{w}}" for (_, title, _), w in zip(METRIC_COLUMNS, widths))
    print(f"{'model':<16} {'frames':>6} {titles}  sky>50m")
    sky = result["sky_far_fraction"]
    print(f"{Path(args.model).stem:<16} {result['n_frames']:>6} "
          + " ".join(f"{'-' if result[k] is None else fmt.format(result[k]):>{w}}" for (k, _, fmt), w in zip(METRIC_COLUMNS, widths))
          + ("       -" if sky is None else f"  {100 * sky:6.1f}%"))
    print_band_table(f"by band of predicted depth ({'calibrated' if result['sigma_calibrated'] else 'raw'} sigma; "
                     f"pass: sigma <= {args.rho:g} sigma(d))", result["bands"])
    write_json(args.json, result)
    if args.plot and shown is not None:
        from .figure import write_evaluation_figure

        title = (f"{args.model} on {args.kitti or args.data}: REL {result['rel']:.2f} %, "
                 f"delta<1.05 {result['delta_1_05']:.1f} %, AUSE {result['ause']:.3f}")
        figure = write_evaluation_figure(Path(args.plot), title, *shown, metrics.curves(), metrics.reliability())
        print(f"figure: {figure}")
    return 0


def run_calibrate_sigma(args) -> int:
    import numpy as np
    from tqdm import tqdm

    from .calibration import BandStats, fit_calibration
    from .checkpoint import read_checkpoint, write_checkpoint
    from .inference import DepthCompleter, resolve_checkpoint
    from .metrics import DepthMetrics

    frames = _frames(args)
    completer = DepthCompleter(args.model, precision="float32", calibrated=False)  # fitted on the reference precision
    rng = np.random.default_rng(0)
    pooled, per_frame = [], 200_000
    for i in tqdm(range(len(frames)), desc=f"calibrate {args.model}", leave=False):
        image, sparse, gt = frames.frame(i)
        depth, sigma = completer.complete(image, sparse)
        scored = DepthMetrics().scored(gt) & (depth <= 50.0)
        d, s, e = depth[scored], sigma[scored], depth[scored] - gt[scored]
        pick = rng.choice(d.size, per_frame, replace=False) if d.size > per_frame else slice(None)
        pooled.append((d[pick], s[pick], e[pick]))
    if not pooled:
        raise ValueError(f"no frames in {args.kitti or args.data}")
    depth, sigma, error = (np.concatenate(parts) for parts in zip(*pooled))
    source = f"{args.kitti or args.data} (gt {'kitti_48_rings' if args.kitti else args.gt}, {len(frames)} frames)"
    calibration = fit_calibration(depth, sigma, error, fitted_on=source, level=args.level)
    before, after = BandStats(), BandStats()
    before.add(depth, sigma, error)
    after.add(depth, calibration.apply(depth, sigma), error)
    print_band_table(f"{args.model} on {source}, raw sigma", before.result())
    print_band_table("calibrated (in-sample)", after.result())
    ckpt = read_checkpoint(resolve_checkpoint(args.model))
    ckpt["sigma_calibration"] = calibration.to_dict()
    write_checkpoint(args.out, ckpt)
    print(f"wrote {args.out} with its sigma calibration (level {args.level:g}, fitted on {source})")
    if args.json:
        write_json(args.json, {"model": args.model, "calibration": calibration.to_dict(), "raw": before.result(),
                               "calibrated": after.result()})
    return 0


# CPU targets at 848x480 on 2 cores for the whole step: issue 25's, for a two-core CPU without AMX (the
# paper's mobile GPU: 9.7, 8.3 and 1.4 Hz). An earlier issue's, on a 2-core Xeon with AMX, were 15 Hz
# for FastDepth* (three cameras at the lidar's 5 Hz) and 2.5 Hz for U-S2D.
CPU_TARGET_HZ_848x480 = {"fastdepth": 12.0, "fastdepth_fast": 12.0, "s2d": 5.0, "us2d": 2.0}


def run_quantize(args) -> int:
    import numpy as np
    import torch

    from .inference import DepthCompleter, int8_path, resolve_checkpoint
    from .runtimes import DEPTH_TOLERANCE, SIGMA_TOLERANCE, OpenVinoLogits, TorchLogits, agreement, quantize_int8

    frames = _frames(args)
    if args.frames < 1 or args.check_frames < 0:
        raise ValueError("need --frames >= 1 and --check-frames >= 0")
    # Frames spread over the data, alternately for calibration and the check, the calibration first.
    picks = np.unique(np.linspace(0, len(frames) - 1, min(len(frames), args.frames + args.check_frames)).round().astype(int))
    calibration = picks[::max(1, len(picks) // args.frames)][:args.frames]
    check = [i for i in picks if i not in set(calibration)][:args.check_frames]
    net = DepthCompleter(args.model, device="cpu", precision="float32", calibrated=False).net

    def prepared(i):
        image, sparse, _ = frames.frame(int(i))
        sparse_t = torch.tensor(sparse)[None, None]
        return net.prepare(torch.tensor(image)[None, None], sparse_t), sparse_t

    inputs = [prepared(i)[0] for i in calibration]
    out = Path(args.out) if args.out else int8_path(resolve_checkpoint(args.model))
    print(f"quantize {args.model}: {len(inputs)} calibration frames of {args.kitti or args.data} -> {out}")
    path = quantize_int8(net, inputs, out)
    if check:
        reference = TorchLogits(net, torch.device("cpu"), torch.float32)
        quantized, changes = {}, []  # one compiled twin per frame size
        for i in check:
            (image, depth), sparse = prepared(i)
            size = tuple(image.shape[-2:])
            if size not in quantized:
                quantized[size] = OpenVinoLogits(path, "float32", torch.get_num_threads(), size)
            changes.append(agreement(net.finish(*quantized[size](image, depth), sparse),
                                     net.finish(*reference(image, depth), sparse)))
        worst = np.max(changes, axis=0)
        print(f"against float32 on {len(check)} other frames, the worst median relative change: depth {100 * worst[0]:.3f} % "
              f"(the check allows {100 * DEPTH_TOLERANCE:g} %), sigma {100 * worst[1]:.2f} % (allows {100 * SIGMA_TOLERANCE:g} %)")
    print(f"wrote {path} and {path.with_suffix('.bin')}")
    return 0


def run_bench_net(args) -> int:
    import torch

    from .benchmark import BENCHED, benchmark_networks

    archs = BENCHED if args.arch == "all" else (args.arch,)
    width, height = args.size
    results = benchmark_networks(archs, width, height, repeats=args.repeats)
    targets = CPU_TARGET_HZ_848x480 if (width, height) == (848, 480) else {}
    print(f"whole completion step at {width}x{height} with the uncertainty decoder, {torch.get_num_threads()} threads "
          "(Hz; network alone in brackets)")
    for arch, r in results.items():
        target = f", target {targets[arch]:.1f}" if arch in targets else ""
        cuda = "" if r["cuda_hz"] is None else f", CUDA {r['cuda_hz']:.1f}"
        print(f"{arch}: auto -> {r['cpu_backend']}/{r['cpu_precision']} {r['cpu_hz']:.2f} Hz = "
              f"{r['cpu_hz'] / r['cpu_hz_torch_float32']:.2f}x torch/float32{target}{cuda}, peak {r['peak_memory_mb']:.0f} MB")
        for name, hz in r["backends"].items():
            print(f"    {name:<22} {hz:7.2f}  ({r['network_hz'][name]:.2f})  {hz / r['cpu_hz_torch_float32']:5.2f}x")
        gmac, matmul = r["multiply_adds"] / 1e9, r["float32_matmul_rate"] / 1e9
        need = f"; at the target it would need {targets[arch] * gmac / matmul:.2f}x that rate" if arch in targets else ""
        print(f"    {gmac:.1f} G multiply-adds a frame; at this CPU's float32 matrix-multiply rate ({matmul:.0f} G a "
              f"second, measured) the network alone would run {matmul / gmac:.2f} Hz{need}")
    if args.json:
        write_json(args.json, results)
    return 0
