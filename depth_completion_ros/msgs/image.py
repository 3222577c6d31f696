"""sensor_msgs/Image <-> numpy for the encodings this package uses (a small cv_bridge)."""

from __future__ import annotations

import numpy as np

from .buffers import flat_bytes, is_big_endian, view_buffer
from .stamp import make_header
from .types import MessageTypes

# encoding -> (pixel dtype, channels)
ENCODINGS = {
    "mono8": (np.dtype(np.uint8), 1),
    "mono16": (np.dtype(np.uint16), 1),
    "32FC1": (np.dtype(np.float32), 1),
    "rgb8": (np.dtype(np.uint8), 3),
    "bgr8": (np.dtype(np.uint8), 3),
}


def _layout(encoding: str) -> tuple[np.dtype, int]:
    if encoding not in ENCODINGS:
        raise ValueError(f"unsupported image encoding {encoding!r}; supported: {sorted(ENCODINGS)}")
    return ENCODINGS[encoding]


def image_to_array(msg, encoding: str | None = None) -> np.ndarray:
    """H x W (mono8, mono16, 32FC1) or H x W x 3 (rgb8, bgr8) array in native byte order.

    A view of msg.data (row padding in `step` skipped) unless bytes had to be swapped. Passing
    `encoding` states what the caller can handle, so a different image raises instead of being
    misread.
    """
    if encoding is not None and msg.encoding != encoding:
        raise ValueError(f"image encoding is {msg.encoding!r}, expected {encoding!r}")
    base, channels = _layout(msg.encoding)
    height, width, step = int(msg.height), int(msg.width), int(msg.step)
    dtype = base.newbyteorder(">" if msg.is_bigendian else "<")
    row_bytes = width * channels * dtype.itemsize
    if step < row_bytes:
        raise ValueError(f"Image step {step} is smaller than width * bytes per pixel = {row_bytes} ({msg.encoding})")
    strides = (step, channels * dtype.itemsize, dtype.itemsize)
    image = view_buffer(msg.data, step * height, "Image step * height", (height, width, channels), dtype, strides)
    return image[..., 0] if channels == 1 else image


def array_to_image(image: np.ndarray, encoding: str, frame_id: str, stamp_ns: int, types: MessageTypes):
    """Image message of an array whose dtype and shape match `encoding` (no silent conversion)."""
    base, channels = _layout(encoding)
    image = np.asarray(image)
    expected_shape = "H x W" if channels == 1 else f"H x W x {channels}"
    if image.ndim != (2 if channels == 1 else 3) or (channels > 1 and image.shape[2] != channels):
        raise ValueError(f"{encoding} needs an {expected_shape} array, got shape {image.shape}")
    if image.dtype.newbyteorder("=") != base:
        raise ValueError(f"{encoding} needs {base} pixels, got {image.dtype}")
    height, width = image.shape[:2]
    return types.new(
        "sensor_msgs/msg/Image",
        header=make_header(frame_id, stamp_ns, types),
        height=int(height),
        width=int(width),
        encoding=encoding,
        is_bigendian=int(base.itemsize > 1 and is_big_endian(image.dtype)),
        step=int(width) * channels * base.itemsize,
        data=flat_bytes(image),
    )
