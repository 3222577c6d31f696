"""Map files: a versioned .npz (no pickles), written atomically and validated when read."""

from __future__ import annotations

import os
import tempfile
import zipfile
from pathlib import Path

import numpy as np

FORMAT = "depth_completion_ros.occupancy_map"
FORMAT_VERSION = 2  # 2: cell means are int16 fixed point (kernels.CELL_STEPS)


def write_map_file(path: str | Path, config_json: str, root_codes: np.ndarray, arrays: dict[str, np.ndarray],
                   meta_json: str = "{}"):
    """Write to a temporary file next to `path`, then os.replace it into place (never half-written).
    `meta_json` is what the writer wants to find again with the map (e.g. the last scan fused)."""
    path = Path(path)
    fd, tmp = tempfile.mkstemp(prefix=path.name + ".", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            np.savez_compressed(f, format=np.array(FORMAT), format_version=np.array(FORMAT_VERSION),
                                config=np.array(config_json), meta=np.array(meta_json), root_codes=root_codes, **arrays)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600; a saved map is shared like any other file
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def read_map_file(path: str | Path, dtypes: dict[str, type]) -> tuple[str, np.ndarray, dict[str, np.ndarray], str]:
    """(config JSON, root codes, arrays, meta JSON) of a map file; ValueError naming the problem if it is
    not one. Files written before the meta entry existed read as "{}"."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no map file at {path}")
    try:
        with np.load(path, allow_pickle=False) as npz:
            data = {k: npz[k] for k in npz.files}
    except (zipfile.BadZipFile, OSError, ValueError, EOFError) as exc:
        raise ValueError(f"{path} is not a readable .npz map file: {exc}") from exc
    if data.get("format", np.array("")).item() != FORMAT:
        raise ValueError(f"{path} is not an occupancy map file (missing or wrong 'format' entry)")
    version = int(data["format_version"]) if "format_version" in data else None
    if version != FORMAT_VERSION:
        raise ValueError(f"{path} has map format version {version}; this build reads version {FORMAT_VERSION}")
    expected = {"config": np.str_, "root_codes": np.int64, **dtypes}
    for name, dtype in expected.items():
        if name not in data:
            raise ValueError(f"{path} lacks the '{name}' array")
        a = data[name]
        if a.dtype.type is not np.dtype(dtype).type or a.ndim != (0 if name == "config" else 1):
            raise ValueError(f"{path}: '{name}' has dtype {a.dtype} and {a.ndim} dims, expected {np.dtype(dtype)}")
    pairs = (("node_child", "node_mean", "node_weight"), ("block_offset", "block_scale"), ("cell_mean", "cell_weight"))
    for group in pairs:
        lengths = {len(data[name]) for name in group}
        if len(lengths) != 1:
            raise ValueError(f"{path}: arrays {group} differ in length")
    meta = data.get("meta", np.array("{}"))
    if meta.dtype.type is not np.str_ or meta.ndim != 0:
        raise ValueError(f"{path}: 'meta' has dtype {meta.dtype} and {meta.ndim} dims, expected a string")
    return str(data["config"]), data["root_codes"], {name: data[name] for name in dtypes}, str(meta)
