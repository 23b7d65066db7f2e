#!/usr/bin/env python3
"""Recorder: every topic of the run into a rosbag2 MCAP bag (`output`), closed cleanly.

Subscribes raw (serialized CDR, no decode) to the topics in `hybridnav_ros.bag.TOPICS`;
latched topics with transient-local QoS so /map, /tf_static and the plan are there
even when published before the recorder started. Timestamps are sim time (/clock).
Ctrl-C or SIGTERM closes the bag (metadata.yaml written, DIR.partial renamed to DIR) once
nothing has arrived for 0.25 s, so the last messages of a run still in flight are kept.
"""

from __future__ import annotations

import signal
import sys
import time

from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from hybridnav_ros.bag import BagWriter, message_class, topics
from hybridnav_ros.cmd_vel import STAMPED_PARAMS
from hybridnav_ros.diagnostics import OK, Diagnostics
from hybridnav_ros.node_main import run_node
from hybridnav_ros.parameters import declare_parameters
from hybridnav_ros.waiting import spin_then_drain

PARAMS: dict[str, tuple] = {
    "output": ("runs/bag", "bag directory to create"),
    **STAMPED_PARAMS,
}


class RecorderNode(Node):
    def __init__(self) -> None:
        super().__init__("recorder")
        p = declare_parameters(self, PARAMS)
        # the names as this node resolves them: under its namespace, after its remaps
        chosen = topics(bool(p["enable_stamped_cmd_vel"]))
        names = [(self.resolve_topic_name(t), kind, latched) for t, kind, latched in chosen]
        self.bag = BagWriter(str(p["output"]), names)
        latched = QoSProfile(
            depth=10,
            durability=DurabilityPolicy.TRANSIENT_LOCAL,
            reliability=ReliabilityPolicy.RELIABLE,
        )
        self.subs = {}
        for topic, msgtype, is_latched in names:
            self.subs[topic] = self.create_subscription(
                message_class(msgtype),
                topic,
                lambda data, t=topic: self.on_message(t, data),
                latched if is_latched else 100,
                raw=True,
            )
        self.last_arrival = time.monotonic()
        self.diag = Diagnostics(self)
        self.diag.add(self.matched)
        # a matched publisher more or less is reported at once (the launcher waits for them)
        self.last_matched = self.matched_counts()
        steady = Clock(clock_type=ClockType.STEADY_TIME)
        self.create_timer(0.05, self.report_matching, clock=steady)
        self.get_logger().info(f"recording {len(names)} topics to {self.bag.path}")

    def matched_counts(self) -> dict[str, int]:
        """Per recorded topic, the publishers its subscription has matched."""
        return {t: sub.get_publisher_count() for t, sub in self.subs.items()}

    def report_matching(self) -> None:
        counts = self.matched_counts()
        if counts != self.last_matched:
            self.last_matched = counts
            self.diag.publish()

    def matched(self) -> tuple[bytes, str, dict]:
        """The recorded topics that have a matched publisher, and those that have none."""
        counts = self.matched_counts()
        missing = sorted(t for t, n in counts.items() if n == 0)
        values = {f"{t} publishers": n for t, n in counts.items()}
        message = f"no publisher on {', '.join(missing)}" if missing else ""
        return OK, message, values

    def on_message(self, topic: str, data: bytes) -> None:
        self.bag.write(topic, self.get_clock().now().nanoseconds, data)
        self.last_arrival = time.monotonic()


def close(node: RecorderNode) -> None:
    # a second Ctrl-C or SIGTERM must not cut the closing short (metadata.yaml, the rename)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
    path = node.bag.close()
    node.get_logger().info(f"bag closed: {path} ({node.bag.count} messages)")


def drain(node: RecorderNode) -> None:
    spin_then_drain(node, lambda: node.last_arrival)


def main(argv: list[str] | None = None) -> int:
    return run_node(
        "recorder", RecorderNode, argv, fatal=(ValueError, FileExistsError), on_exit=close,
        spin_node=drain,
    )  # fmt: skip


if __name__ == "__main__":
    sys.exit(main())
