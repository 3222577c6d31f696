"""Open any bag we support (ROS 1 .bag, ROS 2 directory, bare .mcap/.db3) with rosbags' AnyReader."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from rosbags.highlevel import AnyReader


def resolve_bag(path: Path) -> Path:
    """The bag inside `path`: a ROS 2 bag directory, a .bag/.mcap/.db3 file, or a directory holding one .bag."""
    path = Path(path)
    if not path.exists():
        raise FileNotFoundError(f"no bag at {path}")
    if path.is_file() or (path / "metadata.yaml").exists():
        return path
    bags = sorted(path.glob("*.bag"))
    if len(bags) == 1:
        return bags[0]
    raise ValueError(f"{path} is neither a ROS 2 bag directory nor a directory with exactly one .bag file")


@contextmanager
def open_bag(path: Path) -> Iterator[AnyReader]:
    bag = resolve_bag(path)
    try:
        reader = AnyReader([bag])
        reader.open()
    except Exception as exc:  # rosbags raises its own error types for corrupt or unreadable bags
        raise ValueError(f"cannot read bag {bag}: {exc}") from exc
    try:
        yield reader
    finally:
        reader.close()


def read_messages(reader: AnyReader, topics: list[str] | None = None) -> Iterator[tuple[str, str, int, object]]:
    """(topic, msgtype, t_ns, deserialised message) in log-time order."""
    connections = [c for c in reader.connections if topics is None or c.topic in topics]
    for conn, t_ns, raw in reader.messages(connections=connections):
        yield conn.topic, conn.msgtype, t_ns, reader.deserialize(raw, conn.msgtype)
