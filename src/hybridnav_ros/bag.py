"""The topics a run records, and a rosbag2 (MCAP) writer that never leaves half a bag.

Messages arrive as serialized CDR (raw subscriptions) and are written as they are,
with the `mcap` library: profile `ros2`, `ros2msg` schemas, zstd-compressed chunks,
plus the rosbag2 `metadata.yaml`, which `rosbags`, `ros2 bag` and Foxglove read. The
bag grows in `DIR.partial` and is renamed to `DIR` when closed, so a `DIR` is always
complete. The open chunk is written out at least every `flush_period` seconds, so a
recorder killed outright (SIGKILL, power loss) leaves a `DIR.partial` of complete
chunks; `recover()` (`scripts/recover_bag.py`) reads back every one of them into `DIR`.
"""

from __future__ import annotations

import importlib
import os
import shutil
import time
from collections.abc import Iterator
from pathlib import Path

import yaml
from mcap.records import Channel, Message, Schema
from mcap.stream_reader import StreamReader
from mcap.writer import CompressionType, Writer
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from hybridnav.records.atomic_write import write_text_atomic

# design section 4, plus the monitor's and controller's metrics: (topic, type, latched), the
# names relative as the nodes use them (a recorder resolves them in its namespace)
TOPICS: list[tuple[str, str, bool]] = [
    ("scan", "sensor_msgs/msg/LaserScan", False),
    ("odom", "nav_msgs/msg/Odometry", False),
    ("/tf", "tf2_msgs/msg/TFMessage", False),
    ("/tf_static", "tf2_msgs/msg/TFMessage", True),
    ("/clock", "rosgraph_msgs/msg/Clock", False),
    ("map", "nav_msgs/msg/OccupancyGrid", True),
    ("cmd_vel", "geometry_msgs/msg/Twist", False),
    ("cmd_vel_nav", "geometry_msgs/msg/Twist", False),
    ("safety/state", "hybridnav_msgs/msg/SafetyState", False),
    ("safety/stats", "hybridnav_msgs/msg/SafetyStats", False),
    ("sim/obstacles", "visualization_msgs/msg/MarkerArray", False),
    ("navigation/goal", "geometry_msgs/msg/PoseStamped", True),
    ("navigation/goal_ended", "std_msgs/msg/Header", False),
    ("navigation/events", "hybridnav_msgs/msg/NavigationEvent", False),
    ("global_costmap", "nav_msgs/msg/OccupancyGrid", True),
    ("global_plan", "nav_msgs/msg/Path", True),
    ("subgoal", "hybridnav_msgs/msg/SubGoal", False),
    ("navigation/result", "hybridnav_msgs/msg/EpisodeResult", False),
    ("navigation/replans", "std_msgs/msg/UInt32", False),
    ("navigation/planning_time", "std_msgs/msg/Float64", False),
    ("navigation/planning_stats", "hybridnav_msgs/msg/PlanningStats", False),
    ("navigation/control_stats", "hybridnav_msgs/msg/ControlStats", False),
    ("navigation/monitor_tick", "std_msgs/msg/Header", False),
]

STAMPED_TYPES = {"cmd_vel": "geometry_msgs/msg/TwistStamped",
                 "cmd_vel_nav": "geometry_msgs/msg/TwistStamped"}  # fmt: skip


def topics(stamped_cmd_vel: bool = False) -> list[tuple[str, str, bool]]:
    """TOPICS, with the velocity commands as TwistStamped when the stack sends them so
    (`enable_stamped_cmd_vel`)."""
    if not stamped_cmd_vel:
        return list(TOPICS)
    return [(t, STAMPED_TYPES.get(t, kind), latched) for t, kind, latched in TOPICS]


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


def metadata_yaml(
    file_name: str, topics: dict[str, str], counts: dict[str, int], t0: int, t1: int
) -> str:
    """rosbag2's metadata.yaml (version 9) for one MCAP file; `topics` maps topic to type."""
    store = typestore()
    total = sum(counts.values())
    duration = {"nanoseconds": max(t1 - t0, 0)}
    start = {"nanoseconds_since_epoch": t0 if total else 0}
    info = {
        "version": 9,
        "storage_identifier": "mcap",
        "duration": duration,
        "starting_time": start,
        "message_count": total,
        "topics_with_message_count": [
            {
                "message_count": counts.get(topic, 0),
                "topic_metadata": {
                    "name": topic,
                    "type": msgtype,
                    "serialization_format": "cdr",
                    "offered_qos_profiles": [],
                    "type_description_hash": store.hash_rihs01(msgtype),
                },
            }
            for topic, msgtype in topics.items()
        ],
        "compression_format": "",
        "compression_mode": "",
        "relative_file_paths": [file_name],
        "files": [
            {
                "path": file_name,
                "starting_time": start,
                "duration": duration,
                "message_count": total,
            }
        ],
        "custom_data": None,
        "ros_distro": "jazzy",
    }
    return yaml.safe_dump({"rosbag2_bagfile_information": info}, sort_keys=False)


class BagWriter:
    """Writes raw CDR messages of `topics` to a rosbag2 MCAP bag at `path` (see the module)."""

    def __init__(
        self,
        path: str | Path,
        topics: list[tuple[str, str, bool]],
        flush_period: float = 1.0,
        chunk_size: int = 1 << 20,
    ) -> None:
        self.path = Path(path)
        if self.path.exists():
            raise FileExistsError(f"{self.path}: a bag is already there; choose another --record")
        self.partial = self.path.with_name(self.path.name + ".partial")
        if self.partial.exists():
            raise FileExistsError(
                f"{self.partial}: a bag a killed recorder left; recover it first "
                f"(scripts/recover_bag.py {self.partial}) or remove it"
            )
        self.partial.mkdir(parents=True)
        self.file_name = f"{self.path.name}_0.mcap"
        self._file = open(self.partial / self.file_name, "wb")  # noqa: SIM115
        self.writer = Writer(self._file, chunk_size=chunk_size, compression=CompressionType.ZSTD)
        self.writer.start(profile="ros2", library="hybridnav")
        store = typestore()
        self.types = {topic: msgtype for topic, msgtype, _ in topics}
        self.channels: dict[str, int] = {}
        schemas: dict[str, int] = {}
        for topic, msgtype in self.types.items():
            if msgtype not in schemas:
                text, _ = store.generate_msgdef(msgtype, ros_version=2)
                schemas[msgtype] = self.writer.register_schema(msgtype, "ros2msg", text.encode())
            self.channels[topic] = self.writer.register_channel(topic, "cdr", schemas[msgtype])
        self.writer.flush()  # schemas and channels on disk before any message
        self.counts = dict.fromkeys(self.types, 0)
        self.count, self.first, self.last = 0, None, 0
        self.flush_period = flush_period
        self._flushed = time.monotonic()

    def write(self, topic: str, stamp_ns: int, data: bytes) -> None:
        self.writer.add_message(
            self.channels[topic], log_time=stamp_ns, data=data, publish_time=stamp_ns,
            sequence=self.count,
        )  # fmt: skip
        self.counts[topic] += 1
        self.count += 1
        self.first = stamp_ns if self.first is None else min(self.first, stamp_ns)
        self.last = max(self.last, stamp_ns)
        now = time.monotonic()
        if now - self._flushed >= self.flush_period:
            self.writer.flush()
            self._flushed = now

    def close(self) -> Path:
        self.writer.finish()
        self._file.close()
        meta = metadata_yaml(self.file_name, self.types, self.counts, self.first or 0, self.last)
        write_text_atomic(self.partial / "metadata.yaml", meta)
        os.replace(self.partial, self.path)
        return self.path


def read_complete(path: Path) -> Iterator[Schema | Channel | Message]:
    """The schema, channel and message records of an MCAP file, up to the first record that
    is cut off or damaged (the end of what a killed writer got to disk)."""
    with open(path, "rb") as f:
        reader = StreamReader(f, validate_crcs=True)
        try:
            for record in reader.records:
                if isinstance(record, Schema | Channel | Message):
                    yield record
        except Exception:
            return


def recover(partial: str | Path) -> tuple[Path, int]:
    """Turn what a killed recorder left in `DIR.partial` into the bag `DIR`: every message of
    every complete chunk, a summary and metadata.yaml. Returns (DIR, messages recovered)."""
    partial = Path(partial)
    if not partial.name.endswith(".partial"):
        partial = partial.with_name(partial.name + ".partial")
    if not partial.is_dir():
        raise FileNotFoundError(f"{partial}: no partial bag to recover")
    path = partial.with_name(partial.name.removesuffix(".partial"))
    if path.exists():
        raise FileExistsError(f"{path} exists; recovering {partial} would overwrite it")
    if not any(partial.glob("*.mcap")):
        raise FileNotFoundError(f"{partial}: no .mcap file in it")
    source = partial.with_name(path.name + ".recovering")
    if source.exists():
        raise FileExistsError(f"{source}: an interrupted recovery; move it back to {partial}")
    partial.rename(source)  # the new bag grows in DIR.partial as any bag does
    files = sorted(source.glob("*.mcap"))
    schemas: dict[int, str] = {}
    channels: dict[int, tuple[str, int]] = {}
    for src in files:  # first pass: the topics and their types
        for rec in read_complete(src):
            if isinstance(rec, Schema):
                schemas[rec.id] = rec.name
            elif isinstance(rec, Channel):
                channels[rec.id] = (rec.topic, rec.schema_id)
    topics = [(topic, schemas[sid], False) for topic, sid in channels.values()]
    bag = BagWriter(path, topics, flush_period=float("inf"))
    for src in files:  # second pass: the messages, streamed
        for rec in read_complete(src):
            if isinstance(rec, Message):
                bag.write(channels[rec.channel_id][0], rec.log_time, rec.data)
    bag.close()
    shutil.rmtree(source)
    return path, bag.count
