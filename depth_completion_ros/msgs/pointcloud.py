"""sensor_msgs/PointCloud2 <-> numpy structured arrays, with sensor_msgs_py.point_cloud2 semantics.

A point is a structured dtype with the fields' explicit offsets and itemsize = point_step, so
padding bytes are kept; a field with count > 1 becomes name_0 .. name_{count-1}. Organised clouds
(height > 1) are height x width arrays, unorganised ones (height 1) have shape (width,).
"""

from __future__ import annotations

import numpy as np
from numpy.lib import recfunctions

from .buffers import flat_bytes, is_big_endian, view_buffer
from .stamp import make_header
from .types import MessageTypes

# PointField datatype constants 1..8.
_DATATYPES = {
    1: np.dtype(np.int8), 2: np.dtype(np.uint8), 3: np.dtype(np.int16), 4: np.dtype(np.uint16),
    5: np.dtype(np.int32), 6: np.dtype(np.uint32), 7: np.dtype(np.float32), 8: np.dtype(np.float64),
}
_DATATYPE_OF = {dtype: code for code, dtype in _DATATYPES.items()}

XYZ_DTYPE = np.dtype({"names": ["x", "y", "z"], "formats": [np.float32] * 3, "offsets": [0, 4, 8], "itemsize": 12})


def _ouster_dtype(ring) -> np.dtype:
    """Ouster ouster_ros point (PCL_ADD_POINT4D pads x, y, z to 16 bytes; range in mm)."""
    return np.dtype({
        "names": ["x", "y", "z", "intensity", "t", "reflectivity", "ring", "ambient", "range"],
        "formats": [np.float32, np.float32, np.float32, np.float32, np.uint32, np.uint16, ring, np.uint16, np.uint32],
        "offsets": [0, 4, 8, 16, 20, 24, 26, 28, 32],
        "itemsize": 48,
    })


OUSTER_POINT_DTYPE = _ouster_dtype(np.uint8)  # NCD-era driver: ring is uint8
OUSTER_POINT_DTYPE_RING16 = _ouster_dtype(np.uint16)  # newer drivers: ring is uint16


def _point_dtype(fields, point_step: int, is_bigendian: bool) -> np.dtype:
    """Structured dtype of one point; raises ValueError for layouts that cannot be read unambiguously."""
    order = ">" if is_bigendian else "<"
    names, formats, offsets = [], [], []
    for field in fields:
        if field.datatype not in _DATATYPES:
            raise ValueError(f"PointField {field.name!r} has unknown datatype {field.datatype} (expected 1..8)")
        if field.count < 1:
            raise ValueError(f"PointField {field.name!r} has count {field.count} (expected >= 1)")
        if not field.name:
            raise ValueError(f"PointField at offset {field.offset} has an empty name")
        base = _DATATYPES[field.datatype].newbyteorder(order)
        sub_names = [field.name] if field.count == 1 else [f"{field.name}_{i}" for i in range(field.count)]
        for i, name in enumerate(sub_names):
            names.append(name)
            formats.append(base)
            offsets.append(int(field.offset) + i * base.itemsize)
    if len(set(names)) != len(names):
        raise ValueError(f"PointCloud2 has duplicate field names: {names}")
    previous_end, previous_name = 0, None
    for start, name, fmt in sorted(zip(offsets, names, formats), key=lambda span: span[0]):
        if start < previous_end:
            raise ValueError(f"PointFields {previous_name!r} and {name!r} overlap at byte {start}")
        previous_end, previous_name = start + fmt.itemsize, name
    if previous_end > point_step:
        raise ValueError(
            f"point_step {point_step} is smaller than the fields: {previous_name!r} ends at byte {previous_end}"
        )
    return np.dtype({"names": names, "formats": formats, "offsets": offsets, "itemsize": point_step})


def cloud_to_array(msg) -> np.ndarray:
    """Points of a PointCloud2 in native byte order: a view of msg.data unless bytes had to be swapped."""
    height, width = int(msg.height), int(msg.width)
    point_step, row_step = int(msg.point_step), int(msg.row_step)
    dtype = _point_dtype(msg.fields, point_step, bool(msg.is_bigendian))
    if row_step < width * point_step:
        raise ValueError(f"row_step {row_step} is smaller than width * point_step = {width * point_step}")
    shape, strides = (height, width), (row_step, point_step)
    points = view_buffer(msg.data, row_step * height, "PointCloud2 row_step * height", shape, dtype, strides)
    return points[0] if height == 1 else points


def cloud_xyz(msg) -> np.ndarray:
    """x, y, z of every point as float32, shape (N, 3) or (H, W, 3) for an organised cloud."""
    points = cloud_to_array(msg)
    missing = [name for name in "xyz" if name not in points.dtype.names]
    if missing:
        raise ValueError(f"PointCloud2 has no field(s) {missing}; fields are {list(points.dtype.names)}")
    return np.stack([points[name] for name in "xyz"], axis=-1).astype(np.float32, copy=False)


def _point_fields(dtype: np.dtype, types: MessageTypes) -> tuple[list, bool]:
    """PointFields of a structured dtype and whether its multi-byte fields are big-endian."""
    fields, big = [], set()
    for name, (field_dtype, offset, *_) in dtype.fields.items():
        base, shape = field_dtype.subdtype or (field_dtype, ())
        if len(shape) > 1:
            raise ValueError(f"field {name!r} has shape {shape}; PointField counts are one-dimensional")
        datatype = _DATATYPE_OF.get(base.newbyteorder("="))
        if datatype is None:
            raise ValueError(f"field {name!r} has dtype {base}; PointCloud2 holds only int8..uint32, float32, float64")
        if base.itemsize > 1:
            big.add(is_big_endian(base))
        count = int(np.prod(shape)) if shape else 1
        fields.append(
            types.new("sensor_msgs/msg/PointField", name=name, offset=int(offset), datatype=datatype, count=count)
        )
    if len(big) > 1:
        raise ValueError(f"point dtype mixes big- and little-endian fields: {dtype}")
    return fields, big == {True}


def array_to_cloud(points: np.ndarray, frame_id: str, stamp_ns: int, types: MessageTypes):
    """PointCloud2 of a structured array (or of plain (..., 3) x, y, z values, written as float32).

    1-D arrays give an unorganised cloud, 2-D arrays an organised one. The byte order is the
    array's; is_dense says whether every float value is finite.
    """
    points = np.asarray(points)
    if points.dtype.names is None:
        if points.shape[-1:] != (3,):
            raise ValueError(f"plain arrays must be (..., 3) x, y, z values, got shape {points.shape}")
        points = recfunctions.unstructured_to_structured(points.astype(np.float32, copy=False), XYZ_DTYPE)
    if points.ndim not in (1, 2):
        raise ValueError(f"points must be 1-D (unorganised) or 2-D (organised), got shape {points.shape}")
    fields, is_bigendian = _point_fields(points.dtype, types)
    height, width = (1, points.shape[0]) if points.ndim == 1 else points.shape
    is_dense = all(
        np.isfinite(points[name]).all() for name in points.dtype.names if points.dtype[name].base.kind == "f"
    )
    return types.new(
        "sensor_msgs/msg/PointCloud2",
        header=make_header(frame_id, stamp_ns, types),
        height=int(height),
        width=int(width),
        fields=fields,
        is_bigendian=is_bigendian,
        point_step=points.dtype.itemsize,
        row_step=int(width) * points.dtype.itemsize,
        data=flat_bytes(points),
        is_dense=bool(is_dense),
    )
