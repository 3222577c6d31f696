"""visualization_msgs/MarkerArray of octree leaves, as octomap_server draws its map.

One CUBE_LIST marker per octree depth (id = depth, 0 = root cube), all in namespace "map"; depths
without leaves get a DELETE marker so a viewer drops what it showed before. Cubes are coloured by
height (octomap_server's heightMapColor: hue 0.8 at the lowest leaf down to red at the highest) or
all in one colour.
"""

from __future__ import annotations

import struct

import numpy as np
from matplotlib.colors import hsv_to_rgb

MARKER_NAMESPACE = "map"
CUBE_LIST, ADD, DELETE = 6, 0, 2  # visualization_msgs/Marker constants


def height_colours(z: np.ndarray) -> np.ndarray:
    """RGB in [0, 1] per height, octomap_server's heightMapColor over the range of `z`."""
    span = max(float(z.max() - z.min()), 1e-9) if len(z) else 1.0
    hue = (1.0 - np.clip((z - (z.min() if len(z) else 0.0)) / span, 0.0, 1.0)) * 0.8
    return hsv_to_rgb(np.stack([hue, np.ones_like(hue), np.ones_like(hue)], axis=-1))


def leaf_depths(sizes: np.ndarray, resolution: float, tree_depth: int) -> np.ndarray:
    """Octree depth of leaves of edge `sizes` (the finest voxel is at `tree_depth`)."""
    return tree_depth - np.rint(np.log2(np.asarray(sizes) / resolution)).astype(np.int64)


def leaves_to_markers(centres: np.ndarray, sizes: np.ndarray, resolution: float, tree_depth: int, frame_id: str,
                      stamp_ns: int, colour=(0.0, 0.0, 1.0, 1.0), by_height: bool = True) -> bytes:
    """A MarkerArray with one CUBE_LIST per depth 0..tree_depth of the given leaves, serialised (CDR, what
    a publisher sends and a bag stores). It is written with numpy: built as messages, every cube was a
    Point object and every colour a ColorRGBA, 9 s for the 1.4 M occupied leaves of a 55 s map."""
    centres = np.asarray(centres, dtype=float).reshape(-1, 3)
    depths = leaf_depths(sizes, resolution, tree_depth)
    if np.any(depths < 0) or np.any(depths > tree_depth):
        raise ValueError(f"leaf sizes must be the voxel {resolution} m times 2^0..2^{tree_depth}")
    rgba = None
    if by_height:
        rgba = np.ones((len(centres), 4), np.float32)
        rgba[:, :3] = height_colours(centres[:, 2])
    order = np.argsort(depths, kind="stable")
    bounds = np.searchsorted(depths[order], np.arange(tree_depth + 2))
    sec, nanosec = divmod(int(stamp_ns), 1_000_000_000)
    out = _Cdr()
    out.scalars("<I", tree_depth + 1)
    for depth in range(tree_depth + 1):
        at_depth = order[bounds[depth]:bounds[depth + 1]]
        size = resolution * 2.0 ** (tree_depth - depth)
        out.scalars("<iI", sec, nanosec)
        out.string(frame_id)
        out.string(MARKER_NAMESPACE)
        out.scalars("<iii", depth, CUBE_LIST, ADD if len(at_depth) else DELETE)
        out.scalars("<7d", 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0)  # pose: identity
        out.scalars("<3d", size, size, size)  # scale
        out.scalars("<4f", *colour)
        out.scalars("<iI?", 0, 0, False)  # lifetime (forever), frame_locked
        out.sequence(centres[at_depth].astype("<f8"), 8)  # points
        out.sequence(rgba[at_depth] if rgba is not None else np.empty((0, 4), "<f4"), 4)  # colors
        out.string("")  # texture_resource
        out.scalars("<iI", 0, 0)  # texture: header stamp, frame_id, format, data
        out.string("")
        out.string("")
        out.scalars("<II", 0, 0)  # texture data, uv_coordinates
        out.string("")  # text
        out.string("")  # mesh_resource
        out.string("")  # mesh_file: filename, data
        out.scalars("<I?", 0, False)  # mesh_use_embedded_materials
    return out.bytes()


class _Cdr:
    """Little-endian CDR (XCDR1, what ROS 2 sends): each value aligned to its own size, counted from the
    end of the 4-byte encapsulation header; a sequence is its uint32 length, then its elements."""

    def __init__(self):
        self.chunks, self.offset = [b"\x00\x01\x00\x00"], 0

    def _put(self, data: bytes, align: int):
        pad = -self.offset % align
        self.chunks.append(bytes(pad) + data if pad else data)
        self.offset += pad + len(data)

    def scalars(self, fmt: str, *values):
        """Values of one struct format ("<iI", ...): each field aligned to its size, as a struct packs them
        when the first one is aligned (the formats here keep the larger fields first)."""
        self._put(struct.pack(fmt, *values), struct.calcsize("<" + fmt.lstrip("<0123456789")[0]))

    def string(self, text: str):
        data = text.encode() + b"\x00"
        self._put(struct.pack("<I", len(data)) + data, 4)

    def sequence(self, rows: np.ndarray, align: int):
        """A sequence of structs of one primitive type, one struct a row of `rows` (as it lies in memory)."""
        self.scalars("<I", len(rows))
        if len(rows):
            self._put(np.ascontiguousarray(rows).tobytes(), align)

    def bytes(self) -> bytes:
        return b"".join(self.chunks)
