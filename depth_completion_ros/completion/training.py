"""Two-stage training (Tao et al. 2022): depth with a depth loss, then the uncertainty decoder with
L_unc on a frozen encoder and depth decoder; optionally everything jointly with L_unc.

Single process on CPU or CUDA, or under `torchrun` with DistributedDataParallel (one process per
GPU; only rank 0 writes). Deterministic for a given seed: model initialisation, sampling order
and augmentation all derive from it. Resumable from OUT.last, written after every epoch.
"""

from __future__ import annotations

import math
import os
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import torch
import torch.distributed as dist
from torch import nn
from torch.nn.parallel import DistributedDataParallel
from torch.utils.data import DataLoader, DistributedSampler
from tqdm import tqdm

from .checkpoint import load_network, read_checkpoint, save_checkpoint
from .dataset import CompletionDataset
from .losses import DEPTH_LOSSES, UNCERTAINTY_LOSSES, valid_mask
from .networks import ARCHS, UNCERTAINTY_MODULE, CompletionNet, build_network

STAGES = ("depth", "unc", "joint")
GRAD_CLIP_NORM = 1.0


@dataclass
class TrainConfig:
    arch: str
    stage: str
    data: list[str]
    val: str
    out: str
    gt: str = "dense"
    loss: str = "rel"
    unc_loss: str = "gaussian"
    epochs: int = 30
    init: str | None = None
    resume: bool = False
    batch_size: int = 4
    crop: tuple[int, int] | None = None
    max_steps_per_epoch: int | None = None
    lr: float = 1e-4
    lr_step: int = 5
    lr_gamma: float = 0.1
    seed: int = 0
    num_workers: int = 0
    width: float | None = None  # FastDepth*'s width multiplier for a fresh network (default 1; --init keeps its own)

    def __post_init__(self):
        if self.arch not in ARCHS:
            raise ValueError(f"unknown architecture {self.arch!r}; choose one of {', '.join(ARCHS)}")
        if self.stage not in STAGES:
            raise ValueError(f"unknown stage {self.stage!r}; choose one of {', '.join(STAGES)}")
        if self.loss not in DEPTH_LOSSES:
            raise ValueError(f"unknown loss {self.loss!r}; choose one of {', '.join(DEPTH_LOSSES)}")
        if self.unc_loss not in UNCERTAINTY_LOSSES:
            raise ValueError(f"unknown uncertainty loss {self.unc_loss!r}; choose one of {', '.join(UNCERTAINTY_LOSSES)}")
        if self.epochs < 1 or self.batch_size < 1 or self.lr <= 0:
            raise ValueError(
                f"epochs and batch size must be >= 1 and lr > 0, got {self.epochs}, {self.batch_size}, {self.lr}"
            )
        if self.width is not None and (self.arch != "fastdepth" or self.init):
            raise ValueError("width sets a fresh FastDepth*'s channels; other architectures and --init (which keeps "
                             "its checkpoint's width) take none")

    @property
    def last_path(self) -> Path:
        return Path(self.out + ".last")


def trains(child_name: str, stage: str) -> bool:
    """Whether a top-level submodule of the network is trained in this stage."""
    return stage == "joint" or (child_name == UNCERTAINTY_MODULE) == (stage == "unc")


def configure_stage(net: CompletionNet, stage: str) -> list[nn.Parameter]:
    """Set requires_grad per stage and return the trained parameters."""
    for name, child in net.named_children():
        child.requires_grad_(trains(name, stage))
    return [p for p in net.parameters() if p.requires_grad]


def freeze_untrained(net: CompletionNet, stage: str) -> None:
    """Put frozen submodules in eval mode, so their BatchNorm statistics stay as trained."""
    for name, child in net.named_children():
        if not trains(name, stage):
            child.eval()


def stage_loss(cfg: TrainConfig, depth, log_var, gt) -> torch.Tensor:
    return DEPTH_LOSSES[cfg.loss](depth, gt) if cfg.stage == "depth" else UNCERTAINTY_LOSSES[cfg.unc_loss](depth, log_var, gt)


def _to(batch: dict, device: torch.device) -> dict:
    return {k: v.to(device, non_blocking=True).contiguous(memory_format=torch.channels_last) for k, v in batch.items()}


def _loader(dataset, cfg: TrainConfig, world: int, rank: int, shuffle: bool) -> DataLoader:
    # DistributedSampler also serves the single-process case: seeded, epoch-dependent order.
    sampler = DistributedSampler(dataset, num_replicas=world, rank=rank, shuffle=shuffle, seed=cfg.seed)
    return DataLoader(dataset, batch_size=cfg.batch_size, sampler=sampler, num_workers=cfg.num_workers,
                      drop_last=shuffle and len(dataset) >= cfg.batch_size * world)


def validate(net: CompletionNet, loader: DataLoader, cfg: TrainConfig, device: torch.device, world: int) -> float:
    """Validation loss of the stage, weighted by valid pixels over the whole split (all ranks)."""
    net.eval()
    total = torch.zeros(2, dtype=torch.float64, device=device)
    with torch.no_grad():
        for batch in loader:
            batch = _to(batch, device)
            depth, log_var = net(batch["image"], batch["sparse"])
            n = valid_mask(batch["gt"]).sum()
            total += torch.stack([stage_loss(cfg, depth, log_var, batch["gt"]).double() * n, n.double()])
    if world > 1:
        dist.all_reduce(total)
    return float(total[0] / total[1]) if total[1] > 0 else math.nan


def train(cfg: TrainConfig) -> dict:
    """Run the configured stage; returns {"best_val", "out", "history": [{epoch, train_loss, val_loss, lr}]}."""
    world = int(os.environ.get("WORLD_SIZE", "1"))
    rank = int(os.environ.get("RANK", "0"))
    if torch.cuda.is_available():
        device = torch.device("cuda", int(os.environ.get("LOCAL_RANK", "0")))
        torch.cuda.set_device(device)
    else:
        device = torch.device("cpu")
    if world > 1:
        dist.init_process_group("nccl" if device.type == "cuda" else "gloo")
    try:
        return _train(cfg, device, world, rank)
    finally:
        if world > 1:
            dist.destroy_process_group()


def _train(cfg: TrainConfig, device: torch.device, world: int, rank: int) -> dict:
    torch.manual_seed(cfg.seed)
    train_set = CompletionDataset(cfg.data, cfg.gt, cfg.crop, augment=True, seed=cfg.seed)
    val_set = CompletionDataset([cfg.val], cfg.gt)
    if cfg.init:
        net, _ = load_network(cfg.init, arch=cfg.arch)
    else:
        net = build_network(cfg.arch, **({} if cfg.width is None else {"width": cfg.width}))
    params = configure_stage(net, cfg.stage)
    net.to(device, memory_format=torch.channels_last)
    model = DistributedDataParallel(net, device_ids=[device.index] if device.type == "cuda" else None) if world > 1 else net
    optimizer = torch.optim.Adam(params, lr=cfg.lr)
    scheduler = torch.optim.lr_scheduler.StepLR(optimizer, step_size=cfg.lr_step, gamma=cfg.lr_gamma)
    start, best = 0, math.inf
    if cfg.resume:
        last = read_checkpoint(cfg.last_path)
        if (last["arch"], last["meta"].get("stage")) != (cfg.arch, cfg.stage):
            raise ValueError(
                f"{cfg.last_path} is a {last['arch']}/{last['meta'].get('stage')} run, not {cfg.arch}/{cfg.stage}"
            )
        if last["config"] != net.config:
            raise ValueError(f"{cfg.last_path} holds a network built with {last['config']}, this run builds {net.config}")
        net.load_state_dict(last["state_dict"])
        optimizer.load_state_dict(last["optimizer"])
        scheduler.load_state_dict(last["scheduler"])
        start, best = last["epoch"] + 1, last["best_val"]
    train_loader = _loader(train_set, cfg, world, rank, shuffle=True)
    val_loader = _loader(val_set, cfg, world, rank, shuffle=False)
    loss_name = cfg.loss if cfg.stage == "depth" else ("l_unc" if cfg.unc_loss == "gaussian" else f"l_unc_{cfg.unc_loss}")
    meta = {**asdict(cfg), "loss_name": loss_name, "world_size": world, "torch": str(torch.__version__)}
    history = []
    for epoch in range(start, cfg.epochs):
        train_set.set_epoch(epoch)
        train_loader.sampler.set_epoch(epoch)
        model.train()
        freeze_untrained(net, cfg.stage)
        steps = min(len(train_loader), cfg.max_steps_per_epoch or len(train_loader))
        running, started = 0.0, time.time()
        bar = tqdm(train_loader, total=steps, desc=f"epoch {epoch + 1}/{cfg.epochs}", disable=rank != 0, leave=False)
        for step, batch in enumerate(bar):
            if step >= steps:
                break
            batch = _to(batch, device)
            depth, log_var = model(batch["image"], batch["sparse"])
            loss = stage_loss(cfg, depth, log_var, batch["gt"])
            optimizer.zero_grad(set_to_none=True)
            loss.backward()
            # One frame with a near-zero ground truth can spike REL by orders of magnitude.
            torch.nn.utils.clip_grad_norm_(net.parameters(), GRAD_CLIP_NORM)
            optimizer.step()
            running += loss.item()
            bar.set_postfix({loss_name: f"{running / (step + 1):.4f}"})
        bar.close()
        val = validate(net, val_loader, cfg, device, world)
        lr = optimizer.param_groups[0]["lr"]
        scheduler.step()
        improved = val < best
        best = min(best, val)
        history.append({"epoch": epoch, "train_loss": running / max(steps, 1), "val_loss": val, "lr": lr})
        if rank == 0:
            epoch_meta = {**meta, **history[-1]}
            if improved:
                save_checkpoint(cfg.out, net, epoch_meta)
            save_checkpoint(cfg.last_path, net, epoch_meta, optimizer=optimizer.state_dict(),
                            scheduler=scheduler.state_dict(), epoch=epoch, best_val=best)
            print(f"epoch {epoch + 1}/{cfg.epochs}: train {loss_name} {history[-1]['train_loss']:.4f}, "
                  f"val {loss_name} {val:.4f}, lr {lr:.1e}, {time.time() - started:.0f} s"
                  + (" (best, saved)" if improved else ""), flush=True)
    return {"best_val": best, "out": cfg.out, "history": history}
