"""Training and evaluation frames from `dcr dataset` directories.

A directory holds `manifest.json` ({"version": 1, "shards": [{"dir", "count"}, ...], ...}) and,
per shard, .npy stacks of shape (n, H, W): image (uint8 grey), sparse16 (network input), and the
ground truths dense (sky = 256 m), accumulated and depth64 (float32 metres, 0 = none). Stacks are
memory-mapped, so a random crop reads only its own rows.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import torch
from torch.utils.data import Dataset

GROUND_TRUTHS = ("dense", "accumulated", "depth64")
INPUTS = ("image", "sparse16")
MANIFEST_VERSION = 1


def _open_directory(root: Path, keys: tuple[str, ...]) -> list[dict[str, np.ndarray]]:
    """Memory-mapped stacks of every shard of one dataset directory, checked for consistency."""
    manifest_path = root / "manifest.json"
    if not manifest_path.is_file():
        raise FileNotFoundError(f"{manifest_path} not found: not a dataset directory written by `dcr dataset`")
    try:
        manifest = json.loads(manifest_path.read_text())
    except json.JSONDecodeError as exc:
        raise ValueError(f"{manifest_path} is not valid JSON: {exc}") from exc
    if manifest.get("version") != MANIFEST_VERSION:
        raise ValueError(f"{manifest_path}: unsupported version {manifest.get('version')!r}, expected {MANIFEST_VERSION}")
    missing = set(keys) - set(manifest.get("keys", keys))
    if missing:
        raise ValueError(f"{manifest_path}: dataset lacks {sorted(missing)} (it has {manifest['keys']})")
    shards = []
    for shard in manifest.get("shards", []):
        arrays = {}
        for key in keys:
            path = root / shard["dir"] / f"{key}.npy"
            if not path.is_file():
                raise FileNotFoundError(f"{path} not found (listed in {manifest_path})")
            arrays[key] = np.load(path, mmap_mode="r")
        shapes = {key: a.shape for key, a in arrays.items()}
        first = arrays[keys[0]].shape
        if any(s != first for s in shapes.values()) or len(first) != 3 or first[0] != shard["count"]:
            raise ValueError(f"{root / shard['dir']}: stacks must all be ({shard['count']}, H, W), got {shapes}")
        shards.append(arrays)
    return shards


class CompletionDataset(Dataset):
    """Frames (image, sparse16, ground truth) of one or more dataset directories.

    `frame(i)` gives raw arrays for evaluation. Indexing gives float32 tensors (1 x h x w) for
    training: a random crop of size `crop` (h, w) and, with `augment`, a horizontal flip and a
    brightness change. The randomness of item i in epoch e depends only on (seed, e, i), so runs
    repeat exactly whatever the loader's worker count.
    """

    def __init__(self, roots, gt: str = "dense", crop: tuple[int, int] | None = None, augment: bool = False, seed: int = 0):
        if gt not in GROUND_TRUTHS:
            raise ValueError(f"unknown ground truth {gt!r}; choose one of {', '.join(GROUND_TRUTHS)}")
        roots = [Path(roots)] if isinstance(roots, (str, Path)) else [Path(r) for r in roots]
        self.gt, self.crop, self.augment, self.seed, self.epoch = gt, crop, augment, seed, 0
        keys = INPUTS + (gt,)
        self._shards = [shard for root in roots for shard in _open_directory(root, keys)]
        self._index = [(s, j) for s, shard in enumerate(self._shards) for j in range(len(shard["image"]))]
        if not self._index:
            raise ValueError(f"no frames in {', '.join(map(str, roots))}")
        if crop is not None:
            smallest = min(shard["image"].shape[1:] for shard in self._shards)
            if crop[0] > smallest[0] or crop[1] > smallest[1] or min(crop) < 1:
                raise ValueError(f"crop {crop[0]}x{crop[1]} does not fit frames of {smallest[0]}x{smallest[1]}")

    def __len__(self) -> int:
        return len(self._index)

    def set_epoch(self, epoch: int) -> None:
        self.epoch = int(epoch)

    def frame(self, i: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(image uint8, sparse16 float32, ground truth float32) of frame i, full size."""
        shard, j = self._shards[self._index[i][0]], self._index[i][1]
        return np.array(shard["image"][j]), np.array(shard["sparse16"][j]), np.array(shard[self.gt][j])

    def __getitem__(self, i: int) -> dict[str, torch.Tensor]:
        shard, j = self._shards[self._index[i][0]], self._index[i][1]
        rng = np.random.default_rng([self.seed, self.epoch, i])
        h, w = shard["image"].shape[1:]
        ch, cw = self.crop or (h, w)
        top, left = rng.integers(0, h - ch + 1), rng.integers(0, w - cw + 1)
        window = (j, slice(top, top + ch), slice(left, left + cw))
        image = shard["image"][window].astype(np.float32)
        sparse = np.array(shard["sparse16"][window], dtype=np.float32)
        gt = np.array(shard[self.gt][window], dtype=np.float32)
        if self.augment:
            if rng.random() < 0.5:
                image, sparse, gt = image[:, ::-1], sparse[:, ::-1], gt[:, ::-1]
            image = np.clip(image * rng.uniform(0.8, 1.2), 0.0, 255.0)
        return {name: torch.from_numpy(np.ascontiguousarray(a))[None] for name, a in
                (("image", image), ("sparse", sparse), ("gt", gt))}
