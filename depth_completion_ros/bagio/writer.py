"""One writer for ROS 1 .bag and ROS 2 (mcap, sqlite3) bags, over rosbags' typestores."""

from __future__ import annotations

from pathlib import Path

from rosbags.rosbag1 import Writer as Ros1Writer
from rosbags.rosbag2 import StoragePlugin
from rosbags.rosbag2 import Writer as Ros2Writer
from rosbags.typesys import Stores, get_typestore

from ..msgs import RosbagsTypes

BAG_FORMATS = ("mcap", "sqlite3", "ros1")


def bag_path(out: Path, fmt: str) -> Path:
    """Where a bag named `out` lives: a ROS 2 bag is a directory, a ROS 1 bag a `.bag` file."""
    out = Path(out)
    return out.with_suffix(".bag") if fmt == "ros1" else out


class BagWriter:
    """`write(topic, msgtype, message, t_ns)` with messages built from `self.types`."""

    def __init__(self, path: Path, fmt: str):
        if fmt not in BAG_FORMATS:
            raise ValueError(f"unknown bag format {fmt!r}; choose from {BAG_FORMATS}")
        self.format = fmt
        self.path = bag_path(path, fmt)
        if self.path.exists():
            raise ValueError(f"bag {self.path} already exists; remove it or choose another --out")
        self.path.parent.mkdir(parents=True, exist_ok=True)
        if fmt == "ros1":
            self.typestore = get_typestore(Stores.ROS1_NOETIC)
            self._writer = Ros1Writer(self.path)
            self._serialize = self.typestore.serialize_ros1
        else:
            self.typestore = get_typestore(Stores.ROS2_JAZZY)
            plugin = StoragePlugin.MCAP if fmt == "mcap" else StoragePlugin.SQLITE3
            self._writer = Ros2Writer(self.path, version=9, storage_plugin=plugin)
            self._serialize = self.typestore.serialize_cdr
        self.types = RosbagsTypes(self.typestore)
        self._connections: dict[str, object] = {}

    def __enter__(self) -> "BagWriter":
        self._writer.open()
        return self

    def __exit__(self, *exc):
        self._writer.close()

    def write(self, topic: str, msgtype: str, message, t_ns: int):
        self.write_serialized(topic, msgtype, self._serialize(message, msgtype), t_ns)

    def write_serialized(self, topic: str, msgtype: str, data: bytes, t_ns: int):
        """A message already serialised for this bag's format (CDR for ROS 2, as rclpy hands it over)."""
        conn = self._connections.get(topic)
        if conn is None:
            conn = self._writer.add_connection(topic, msgtype, typestore=self.typestore)
            self._connections[topic] = conn
        self._writer.write(conn, int(t_ns), data)
