#!/usr/bin/env python3
"""Live view: the run's topics over the Foxglove WebSocket protocol (foxglove-sdk), on
127.0.0.1 only.

Subscribes raw (serialized CDR, no decode) to the topics the recorder records
(`hybridnav_ros.bag.TOPICS`: map, scan, odometry, TF, plan, sub-goal, obstacles, commands,
results) and forwards each message as it came, with its `ros2msg` schema, so Foxglove
decodes it exactly as it decodes the bags; latched topics reach a client that connects
later. Message times are sim time; the server also broadcasts /clock (Time capability).
Open Foxglove, "Open connection", Foxglove WebSocket, ws://127.0.0.1:PORT, and load the
layout `config/foxglove_layout.json`.

Client publish (the SDK's ClientPublish capability): a client may publish on the topics of
`client_topics` (default only `goal_pose`, as geometry_msgs/msg/PoseStamped in JSON or
CDR), which the bridge republishes with RViz's QoS (reliable, volatile, depth 5): Foxglove's
3D panel Publish tool, set to Pose on `goal_pose`, sends the robot a goal. Any other topic,
type or a message that does not decode is refused with a warning naming it.
"""

from __future__ import annotations

import json
import sys

import foxglove
from geometry_msgs.msg import PoseStamped
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import deserialize_message
from rosgraph_msgs.msg import Clock

from hybridnav_ros.bag import message_class, topics, typestore
from hybridnav_ros.cmd_vel import STAMPED_PARAMS
from hybridnav_ros.conversions import stamp_ns
from hybridnav_ros.node_main import run_node
from hybridnav_ros.parameters import declare_parameters

HOST = "127.0.0.1"  # never another interface: the run's data stays on this machine
PARAMS: dict[str, tuple] = {
    "port": (8765, "WebSocket port on 127.0.0.1 (0: any free port, logged)"),
    "client_topics": (["goal_pose"], "topics a client may publish (PoseStamped only)"),
    **STAMPED_PARAMS,
}
POSE = "geometry_msgs/msg/PoseStamped"


def pose_from_json(data: bytes) -> PoseStamped:
    """A PoseStamped as Foxglove writes it in JSON (stamp `nanosec` or `nsec`, may be absent)."""
    d = json.loads(data)
    msg = PoseStamped()
    header = d.get("header", {})
    msg.header.frame_id = str(header.get("frame_id", ""))
    stamp = header.get("stamp", {})
    msg.header.stamp.sec = int(stamp.get("sec", 0))
    msg.header.stamp.nanosec = int(stamp.get("nanosec", stamp.get("nsec", 0)))
    pose = d["pose"]
    p, q = pose.get("position", {}), pose.get("orientation", {})
    msg.pose.position.x, msg.pose.position.y = float(p["x"]), float(p["y"])
    msg.pose.position.z = float(p.get("z", 0.0))
    msg.pose.orientation.x, msg.pose.orientation.y = float(q.get("x", 0)), float(q.get("y", 0))
    msg.pose.orientation.z, msg.pose.orientation.w = float(q.get("z", 0)), float(q.get("w", 1))
    return msg


class FoxgloveBridgeNode(Node):
    def __init__(self) -> None:
        super().__init__("foxglove_bridge")
        p = declare_parameters(self, PARAMS)
        port = int(p["port"])
        if not 0 <= port <= 65535:
            raise ValueError(f"parameter port: expected 0..65535, got {port}")
        self.client_topics = {t.lstrip("/") for t in p["client_topics"]}
        rviz = QoSProfile(depth=5, reliability=ReliabilityPolicy.RELIABLE,
                          durability=DurabilityPolicy.VOLATILE)  # fmt: skip
        self.client_pubs = {t: self.create_publisher(PoseStamped, t, rviz)
                            for t in self.client_topics}  # fmt: skip
        self.server = foxglove.start_server(
            name="hybridnav", host=HOST, port=port,
            capabilities=[foxglove.Capability.Time, foxglove.Capability.ClientPublish],
            supported_encodings=["json", "cdr"], server_listener=ClientPublish(self),
        )  # fmt: skip
        store = typestore()
        self.channels: dict[str, foxglove.Channel] = {}
        latched = QoSProfile(
            depth=10, durability=DurabilityPolicy.TRANSIENT_LOCAL,
            reliability=ReliabilityPolicy.RELIABLE,
        )  # fmt: skip
        shown = topics(bool(p["enable_stamped_cmd_vel"]))
        for relative, msgtype, is_latched in shown:
            topic = self.resolve_topic_name(relative)  # under its namespace, after remaps
            text, _ = store.generate_msgdef(msgtype, ros_version=2)
            schema = foxglove.Schema(name=msgtype, encoding="ros2msg", data=text.encode())
            self.channels[topic] = foxglove.Channel(topic, schema=schema, message_encoding="cdr")
            self.create_subscription(
                message_class(msgtype), topic, lambda data, t=topic: self.forward(t, data),
                latched if is_latched else 100, raw=True,
            )  # fmt: skip
        self.create_subscription(Clock, "/clock", self.on_clock, 10)
        self.get_logger().info(
            f"Foxglove WebSocket on ws://{HOST}:{self.server.port}: {len(shown)} topics"
        )

    def forward(self, topic: str, data: bytes) -> None:
        self.channels[topic].log(data, log_time=self.get_clock().now().nanoseconds)

    def on_clock(self, msg: Clock) -> None:
        self.server.broadcast_time(stamp_ns(msg.clock))


class ClientPublish(foxglove.ServerListener):
    """What a client publishes, relayed to ROS (called on the SDK's threads; rclpy's
    publish is thread-safe)."""

    def __init__(self, node: FoxgloveBridgeNode) -> None:
        self.node = node
        self.channels: dict[tuple[int, int], object] = {}

    def on_client_advertise(self, client, channel) -> None:
        topic = channel.topic.lstrip("/")
        if topic not in self.node.client_topics or channel.schema_name != POSE:
            self.node.get_logger().warning(
                f"client {client.id} advertised '{channel.topic}' ({channel.schema_name}): "
                f"refused, clients may publish {POSE} on {sorted(self.node.client_topics)} only"
            )
            return
        self.channels[(client.id, channel.id)] = channel

    def on_client_unadvertise(self, client, client_channel_id: int) -> None:
        self.channels.pop((client.id, client_channel_id), None)

    def on_message_data(self, client, client_channel_id: int, data: bytes) -> None:
        channel = self.channels.get((client.id, client_channel_id))
        if channel is None:
            return
        try:
            if channel.encoding == "json":
                msg = pose_from_json(data)
            else:
                msg = deserialize_message(data, PoseStamped)
        except (ValueError, KeyError, TypeError, AttributeError) as exc:
            self.node.get_logger().warning(f"client message on '{channel.topic}' refused: {exc!r}")
            return
        self.node.client_pubs[channel.topic.lstrip("/")].publish(msg)


def close(node: FoxgloveBridgeNode) -> None:
    node.server.stop()


def main(argv: list[str] | None = None) -> int:
    return run_node("foxglove_bridge", FoxgloveBridgeNode, argv, fatal=(ValueError, OSError),
                    on_exit=close)  # fmt: skip


if __name__ == "__main__":
    sys.exit(main())
