"""Each node's health on /diagnostics (diagnostic_msgs/DiagnosticArray), as diagnostic_updater
publishes it: once per `period` s of wall time, one status per node, named by the node's
full name, with what it is doing and how old and how frequent its inputs are.

An input is counted where its callback runs (`Inputs.seen`: a clock read and an addition
per message), and reported with its age (wall seconds since the last message) and its
rate over the last period; one older than `stale_after` makes the status WARN, and the
node can add its own values and a level (the recorder its topics without a publisher, the
collision monitor its fail-safe stop). /diagnostics is absolute, as diagnostic_updater's
is: stacks under several namespaces share it, told apart by the node names.
"""

from __future__ import annotations

import time
from collections.abc import Callable

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.clock import Clock, ClockType
from rclpy.node import Node

OK, WARN, ERROR = DiagnosticStatus.OK, DiagnosticStatus.WARN, DiagnosticStatus.ERROR
Extra = Callable[[], tuple[bytes, str, dict[str, object]]]  # level, message, values


class Diagnostics:
    def __init__(self, node: Node, period: float = 1.0, stale_after: float = 2.0) -> None:
        self.node, self.period, self.stale_after = node, period, stale_after
        self.name = node.get_fully_qualified_name().lstrip("/")
        self.last: dict[str, float] = {}
        self.counts: dict[str, int] = {}
        self.reported: dict[str, int] = {}
        self.extras: list[Extra] = []
        self.pub = node.create_publisher(DiagnosticArray, "/diagnostics", 10)
        steady = Clock(clock_type=ClockType.STEADY_TIME)  # lockstep sim time may stand still
        node.create_timer(period, self.publish, clock=steady)

    def seen(self, topic: str) -> None:
        """One message on `topic` (call it from the topic's callback)."""
        self.last[topic] = time.monotonic()
        self.counts[topic] = self.counts.get(topic, 0) + 1

    def watch(self, *topics: str) -> None:
        """Report these inputs even before their first message."""
        for t in topics:
            self.counts.setdefault(t, 0)

    def add(self, extra: Extra) -> None:
        """A function giving (level, message, values) to fold into the status."""
        self.extras.append(extra)

    def status(self) -> DiagnosticStatus:
        now = time.monotonic()
        level, problems, values = OK, [], {}
        for topic, count in sorted(self.counts.items()):
            name = self.node.resolve_topic_name(topic)
            rate = (count - self.reported.get(topic, 0)) / self.period
            self.reported[topic] = count
            last = self.last.get(topic)
            age = None if last is None else now - last
            values[f"{name} age [s]"] = "never" if age is None else f"{age:.2f}"
            values[f"{name} rate [Hz]"] = f"{rate:.1f}"
            if age is None or age > self.stale_after:
                level = max(level, WARN)
                problems.append(f"{name} {'never received' if age is None else 'stale'}")
        for extra in self.extras:
            lv, message, more = extra()
            level = max(level, lv)
            values.update({k: str(v) for k, v in more.items()})
            if message:
                problems.append(message)
        s = DiagnosticStatus(level=level, name=self.name, hardware_id="hybridnav")
        s.message = "; ".join(problems) if problems else "ok"
        s.values = [KeyValue(key=k, value=str(v)) for k, v in values.items()]
        return s

    def publish(self) -> None:
        msg = DiagnosticArray(status=[self.status()])
        msg.header.stamp = self.node.get_clock().now().to_msg()
        self.pub.publish(msg)
