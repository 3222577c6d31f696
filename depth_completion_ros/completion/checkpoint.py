"""Checkpoints: a plain dict (arch, config, state_dict, meta, and optionally the sigma_calibration that
`dcr calibrate-sigma` fitted) readable with weights_only=True."""

from __future__ import annotations

import os
from pathlib import Path

import torch

from .networks import ARCHS, CompletionNet, build_network

REQUIRED_KEYS = ("arch", "config", "state_dict", "meta")


def save_checkpoint(path, model: CompletionNet, meta: dict, **extra) -> None:
    """Write atomically (temporary file + rename), so an interrupted run never leaves half a file.

    `extra` holds training state (optimizer, scheduler, epoch) for resumable `.last` files.
    """
    state = {k: v.detach().cpu() for k, v in model.state_dict().items()}
    write_checkpoint(path, {"arch": model.arch, "config": model.config, "state_dict": state, "meta": dict(meta), **extra})


def write_checkpoint(path, payload: dict) -> None:
    """Write a checkpoint dict atomically (temporary file + rename)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    torch.save(payload, tmp)
    os.replace(tmp, path)


def read_checkpoint(path) -> dict:
    """The checkpoint dict, or ValueError naming the file and what is wrong with it."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"checkpoint {path} not found")
    try:
        ckpt = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # torch.load raises many types (pickle, zip, runtime) for a bad file
        raise ValueError(f"checkpoint {path} is corrupt or not a torch checkpoint: {exc}") from exc
    if not isinstance(ckpt, dict):
        raise ValueError(f"checkpoint {path} holds a {type(ckpt).__name__}, expected a dict")
    missing = [k for k in REQUIRED_KEYS if k not in ckpt]
    if missing:
        raise ValueError(f"checkpoint {path} lacks keys {missing}")
    if ckpt["arch"] not in ARCHS:
        raise ValueError(f"checkpoint {path} is for unknown architecture {ckpt['arch']!r}")
    return ckpt


def load_network(path, arch: str | None = None) -> tuple[CompletionNet, dict]:
    """Rebuild the network of a checkpoint; refuse one for another `arch` or with mismatched weights."""
    ckpt = read_checkpoint(path)
    if arch is not None and ckpt["arch"] != arch:
        raise ValueError(f"checkpoint {path} is for architecture {ckpt['arch']!r}, not {arch!r}")
    try:
        model = build_network(ckpt["arch"], **ckpt["config"])
        model.load_state_dict(ckpt["state_dict"])
    except (TypeError, RuntimeError) as exc:
        detail = " ".join(str(exc).split())
        raise ValueError(f"checkpoint {path} does not match a {ckpt['arch']} network: {detail}") from exc
    return model, ckpt
