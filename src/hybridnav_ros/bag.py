"""The topics a run records, and a rosbag2 (MCAP) writer that never leaves half a bag.

Messages arrive as serialized CDR (raw subscriptions) and are written as they are;
`rosbags` writes the rosbag2 layout (`metadata.yaml` + `.mcap`, profile `ros2`,
`ros2msg` schemas), which `rosbags`, `ros2 bag` and Foxglove read. The bag grows in
`DIR.partial` and is renamed to `DIR` when closed, so a `DIR` is always complete.
"""

from __future__ import annotations

import importlib
import os
from pathlib import Path

from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

# design section 4, plus the monitor's and controller's metrics: (topic, type, latched)
TOPICS: list[tuple[str, str, bool]] = [
    ("/scan", "sensor_msgs/msg/LaserScan", False),
    ("/odom", "nav_msgs/msg/Odometry", False),
    ("/tf", "tf2_msgs/msg/TFMessage", False),
    ("/tf_static", "tf2_msgs/msg/TFMessage", True),
    ("/clock", "rosgraph_msgs/msg/Clock", False),
    ("/map", "nav_msgs/msg/OccupancyGrid", True),
    ("/cmd_vel", "geometry_msgs/msg/Twist", False),
    ("/goal_pose", "geometry_msgs/msg/PoseStamped", True),
    ("/global_costmap", "nav_msgs/msg/OccupancyGrid", True),
    ("/global_plan", "nav_msgs/msg/Path", True),
    ("/subgoal", "hybridnav_msgs/msg/SubGoal", False),
    ("/navigation/result", "hybridnav_msgs/msg/EpisodeResult", False),
    ("/navigation/replans", "std_msgs/msg/UInt32", False),
    ("/navigation/planning_time", "std_msgs/msg/Float64", False),
    ("/navigation/control_latency", "std_msgs/msg/Float64", False),
    ("/navigation/inference_time", "std_msgs/msg/Float64", False),
    ("/navigation/monitor_tick", "std_msgs/msg/Header", False),
]


def message_class(msgtype: str) -> type:
    """'sensor_msgs/msg/LaserScan' -> the rclpy message class."""
    pkg, kind, name = msgtype.split("/")
    return getattr(importlib.import_module(f"{pkg}.{kind}"), name)


def msg_share_dir() -> Path:
    """Where the built hybridnav_msgs .msg files are (inside the venv)."""
    import hybridnav_msgs

    here = Path(hybridnav_msgs.__file__).resolve()
    for parent in here.parents:
        cand = parent / "share" / "hybridnav_msgs" / "msg"
        if cand.is_dir():
            return cand
    raise FileNotFoundError(f"hybridnav_msgs .msg files not found above {here}")


def typestore():
    """Jazzy's types plus ours."""
    store = get_typestore(Stores.ROS2_JAZZY)
    types = {}
    for f in sorted(msg_share_dir().glob("*.msg")):
        types.update(get_types_from_msg(f.read_text(), f"hybridnav_msgs/msg/{f.stem}"))
    store.register(types)
    return store


class BagWriter:
    def __init__(self, path: str | Path, topics: list[tuple[str, str, bool]] = TOPICS) -> None:
        self.path = Path(path)
        if self.path.exists():
            raise FileExistsError(f"{self.path}: a bag is already there; choose another --record")
        self.partial = self.path.with_name(self.path.name + ".partial")
        if self.partial.exists():  # left by a run that was killed: not ours to keep
            for f in self.partial.iterdir():
                f.unlink()
            self.partial.rmdir()
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.store = typestore()
        self.writer = Writer(self.partial, version=9, storage_plugin=StoragePlugin.MCAP)
        self.writer.open()
        self.connections = {
            topic: self.writer.add_connection(topic, msgtype, typestore=self.store)
            for topic, msgtype, _ in topics
        }
        self.count = 0

    def write(self, topic: str, stamp_ns: int, data: bytes) -> None:
        self.writer.write(self.connections[topic], stamp_ns, data)
        self.count += 1

    def close(self) -> Path:
        self.writer.close()
        # the .mcap inside is named after the directory; keep the name matching once moved
        os.replace(self.partial, self.path)
        for f in self.path.glob("*.mcap"):
            want = self.path / f"{self.path.name}_0.mcap"
            if f != want and f.name.startswith(self.partial.name):
                f.rename(want)
                meta = self.path / "metadata.yaml"
                meta.write_text(meta.read_text().replace(f.name, want.name))
        return self.path
