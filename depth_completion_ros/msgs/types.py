"""Message construction for two flavours: rclpy's generated classes and rosbags dataclasses.

Encoders build messages through a `MessageTypes`, so one codec serves the live nodes (rclpy) and
the offline bag tools (rosbags). Fields are named as in ROS 2; fields left out take their
message defaults; numeric array fields are given as numpy arrays of the field's dtype.
"""

from __future__ import annotations

import array
import importlib
from abc import ABC, abstractmethod

import numpy as np
from rosbags.interfaces import Nodetype
from rosbags.typesys.base import normalize_fieldname


class MessageTypes(ABC):
    @abstractmethod
    def new(self, msgtype: str, **fields):
        """A message of `msgtype` (e.g. 'sensor_msgs/msg/Image') with the given fields."""


class RclpyTypes(MessageTypes):
    """rclpy's generated message classes (sensor_msgs.msg etc.); rclpy itself is never imported."""

    def __init__(self):
        self._sequence_typecodes: dict[type, dict[str, str]] = {}

    @staticmethod
    def message_class(msgtype: str):
        """The generated class of `msgtype` (e.g. 'sensor_msgs/msg/Image'); ValueError if not installed."""
        package, kind, name = msgtype.split("/")
        try:
            return getattr(importlib.import_module(f"{package}.{kind}"), name)
        except (ImportError, AttributeError) as exc:
            raise ValueError(f"no ROS 2 message type {msgtype} is installed ({exc})") from exc

    def new(self, msgtype: str, **fields):
        """Sequence fields given as numpy arrays are held as they are (contiguous, of the field's
        dtype), shared with the caller's array: the generated setters copy every sequence into an
        array.array, twice from the constructor, and for a map of 20 MB those copies held the
        interpreter lock for 20 ms at a time while fusion waited for it. rclpy's conversion to C
        reads any buffer, so the field's slot takes the array."""
        cls = self.message_class(msgtype)
        typecodes = self._typecodes(cls)
        buffers = {key: np.ascontiguousarray(value, dtype=typecodes[key]).reshape(-1)
                   for key, value in fields.items() if key in typecodes and isinstance(value, np.ndarray)}
        msg = cls(**{key: value for key, value in fields.items() if key not in buffers})
        for key, value in buffers.items():
            setattr(msg, f"_{key}", value)
        return msg

    def _typecodes(self, cls) -> dict[str, str]:
        if cls not in self._sequence_typecodes:
            default = cls()
            self._sequence_typecodes[cls] = {
                key: value.typecode
                for key in cls.get_fields_and_field_types()
                if isinstance(value := getattr(default, key), array.array)
            }
        return self._sequence_typecodes[cls]


_ROSBAGS_DTYPES = {"byte": np.uint8, "char": np.uint8, "bool": np.bool_}


class RosbagsTypes(MessageTypes):
    """Dataclasses of a rosbags typestore, e.g. `get_typestore(Stores.ROS2_JAZZY)`.

    For a ROS 1 store, ROS 2 field names that differ only in case (CameraInfo d, k, r, p) map to
    the ROS 1 names (D, K, R, P), and ROS 1 only fields (Header.seq) take their defaults.
    """

    def __init__(self, typestore):
        self.typestore = typestore

    def new(self, msgtype: str, **fields):
        values = self._defaults(msgtype)
        by_lower = {key.lower(): key for key in values}
        for key, value in fields.items():
            if key not in values and key.lower() not in by_lower:
                raise ValueError(f"{msgtype} has no field {key!r}")
            values[key if key in values else by_lower[key.lower()]] = value
        return self.typestore.types[msgtype](**values)

    def _defaults(self, msgtype: str) -> dict:
        _, fielddefs = self.typestore.fielddefs[msgtype][:2]
        return {normalize_fieldname(name): self._default(desc) for name, desc in fielddefs}

    def _default(self, desc):
        node, spec = desc
        if node == Nodetype.NAME:
            return self.new(spec)
        if node == Nodetype.BASE:
            base = spec[0]
            if base in ("string", "wstring"):
                return ""
            return np.dtype(_ROSBAGS_DTYPES.get(base, base)).type(0).item()
        (element_node, element_spec), length = spec
        size = length if node == Nodetype.ARRAY else 0
        if element_node == Nodetype.BASE and element_spec[0] not in ("string", "wstring"):
            return np.zeros(size, dtype=_ROSBAGS_DTYPES.get(element_spec[0], element_spec[0]))
        return [self._default((element_node, element_spec)) for _ in range(size)]
