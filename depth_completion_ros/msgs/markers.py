"""visualization_msgs/MarkerArray of octree leaves, as octomap_server draws its map.

One CUBE_LIST marker per octree depth (id = depth, 0 = root cube), all in namespace "map"; depths
without leaves get a DELETE marker so a viewer drops what it showed before. Cubes are coloured by
height (octomap_server's heightMapColor: hue 0.8 at the lowest leaf down to red at the highest) or
all in one colour.
"""

from __future__ import annotations

import numpy as np
from matplotlib.colors import hsv_to_rgb

from .stamp import make_header
from .types import MessageTypes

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
                      stamp_ns: int, types: MessageTypes, colour=(0.0, 0.0, 1.0, 1.0), by_height: bool = True):
    """A MarkerArray with one CUBE_LIST per depth 0..tree_depth of the given leaves."""
    centres = np.asarray(centres, dtype=float).reshape(-1, 3)
    depths = leaf_depths(sizes, resolution, tree_depth)
    if np.any(depths < 0) or np.any(depths > tree_depth):
        raise ValueError(f"leaf sizes must be the voxel {resolution} m times 2^0..2^{tree_depth}")
    rgb = height_colours(centres[:, 2]) if by_height else None
    point_cls = type(types.new("geometry_msgs/msg/Point"))
    colour_cls = type(types.new("std_msgs/msg/ColorRGBA"))
    header = make_header(frame_id, stamp_ns, types)
    markers = []
    for depth in range(tree_depth + 1):
        at_depth = np.flatnonzero(depths == depth)
        size = resolution * 2.0 ** (tree_depth - depth)
        fields = dict(header=header, ns=MARKER_NAMESPACE, id=depth, type=CUBE_LIST, action=ADD if len(at_depth) else DELETE,
                      pose=types.new("geometry_msgs/msg/Pose", orientation=types.new("geometry_msgs/msg/Quaternion", w=1.0)),
                      scale=types.new("geometry_msgs/msg/Vector3", x=size, y=size, z=size),
                      color=colour_cls(r=float(colour[0]), g=float(colour[1]), b=float(colour[2]), a=float(colour[3])))
        if len(at_depth):
            fields["points"] = [point_cls(x=x, y=y, z=z) for x, y, z in centres[at_depth].tolist()]
            if rgb is not None:
                fields["colors"] = [colour_cls(r=r, g=g, b=b, a=1.0) for r, g, b in rgb[at_depth].tolist()]
        markers.append(types.new("visualization_msgs/msg/Marker", **fields))
    return types.new("visualization_msgs/msg/MarkerArray", markers=markers)
