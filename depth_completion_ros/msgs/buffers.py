"""Arrays over message byte buffers: strided views for decoding, flat bytes for encoding."""

from __future__ import annotations

import sys

import numpy as np


def view_buffer(data, expected_bytes: int, what: str, shape: tuple, dtype: np.dtype, strides: tuple) -> np.ndarray:
    """Array over `data` (bytes, array.array or ndarray) in native byte order, copied only to swap bytes.

    `what` names the expected size in the error, e.g. 'PointCloud2 row_step * height'.
    """
    buffer = np.frombuffer(data, dtype=np.uint8)
    if buffer.size != expected_bytes:
        raise ValueError(f"data has {buffer.size} bytes but {what} is {expected_bytes}")
    array = np.ndarray(shape, dtype=dtype, buffer=buffer, strides=strides)
    return array.astype(dtype.newbyteorder("="), copy=False)


def is_big_endian(dtype: np.dtype) -> bool:
    return dtype.byteorder == ">" or (dtype.byteorder == "=" and sys.byteorder == "big")


def flat_bytes(array: np.ndarray) -> np.ndarray:
    """The array's bytes as a 1-D uint8 array, shared with `array` when it is contiguous."""
    return np.ascontiguousarray(array).reshape(-1).view(np.uint8)
