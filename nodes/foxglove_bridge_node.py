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
"""

from __future__ import annotations

import sys

import foxglove
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock

from hybridnav_ros.bag import TOPICS, message_class, typestore
from hybridnav_ros.conversions import stamp_ns
from hybridnav_ros.node_main import run_node
from hybridnav_ros.parameters import declare_parameters

HOST = "127.0.0.1"  # never another interface: the run's data stays on this machine
PARAMS: dict[str, tuple[object, str]] = {
    "port": (8765, "WebSocket port on 127.0.0.1 (0: any free port, logged)"),
}


class FoxgloveBridgeNode(Node):
    def __init__(self) -> None:
        super().__init__("foxglove_bridge")
        p = declare_parameters(self, PARAMS)
        port = int(p["port"])
        if not 0 <= port <= 65535:
            raise ValueError(f"parameter port: expected 0..65535, got {port}")
        self.server = foxglove.start_server(
            name="hybridnav", host=HOST, port=port, capabilities=[foxglove.Capability.Time]
        )
        store = typestore()
        self.channels: dict[str, foxglove.Channel] = {}
        latched = QoSProfile(
            depth=10, durability=DurabilityPolicy.TRANSIENT_LOCAL,
            reliability=ReliabilityPolicy.RELIABLE,
        )  # fmt: skip
        for topic, msgtype, is_latched in TOPICS:
            text, _ = store.generate_msgdef(msgtype, ros_version=2)
            schema = foxglove.Schema(name=msgtype, encoding="ros2msg", data=text.encode())
            self.channels[topic] = foxglove.Channel(topic, schema=schema, message_encoding="cdr")
            self.create_subscription(
                message_class(msgtype), topic, lambda data, t=topic: self.forward(t, data),
                latched if is_latched else 100, raw=True,
            )  # fmt: skip
        self.create_subscription(Clock, "/clock", self.on_clock, 10)
        self.get_logger().info(
            f"Foxglove WebSocket on ws://{HOST}:{self.server.port}: {len(TOPICS)} topics"
        )

    def forward(self, topic: str, data: bytes) -> None:
        self.channels[topic].log(data, log_time=self.get_clock().now().nanoseconds)

    def on_clock(self, msg: Clock) -> None:
        self.server.broadcast_time(stamp_ns(msg.clock))


def close(node: FoxgloveBridgeNode) -> None:
    node.server.stop()


def main(argv: list[str] | None = None) -> int:
    return run_node("foxglove_bridge", FoxgloveBridgeNode, argv, fatal=(ValueError, OSError),
                    on_exit=close)  # fmt: skip


if __name__ == "__main__":
    sys.exit(main())
