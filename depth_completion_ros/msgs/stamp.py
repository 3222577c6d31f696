"""builtin_interfaces/Time and std_msgs/Header <-> integer nanoseconds, the core library's clock."""

from __future__ import annotations

from .types import MessageTypes

_NS = 1_000_000_000


def stamp_to_ns(stamp) -> int:
    return int(stamp.sec) * _NS + int(stamp.nanosec)


def ns_to_stamp(stamp_ns: int, types: MessageTypes):
    sec, nanosec = divmod(int(stamp_ns), _NS)
    return types.new("builtin_interfaces/msg/Time", sec=sec, nanosec=nanosec)


def make_header(frame_id: str, stamp_ns: int, types: MessageTypes):
    return types.new("std_msgs/msg/Header", stamp=ns_to_stamp(stamp_ns, types), frame_id=str(frame_id))
