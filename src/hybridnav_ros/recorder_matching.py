"""Whether the recorder has matched every publisher of the topics it records.

The launcher sees a publisher in its graph, and the recorder's subscription, before the
two have matched each other: discovery runs per pair of processes, and CI once recorded a
run's /cmd_vel_nav only from 7.8 s of sim time on. The recorder reports, per topic, the
publishers its subscription has matched (its /diagnostics values `<topic> publishers`,
published at once when they change); the launcher waits until each is at least the count
it sees itself before the first episode.
"""

from __future__ import annotations

from diagnostic_msgs.msg import DiagnosticArray
from rclpy.node import Node


class RecorderMatching:
    """The recorder's matched publishers per topic, as it last reported them."""

    def __init__(self, node: Node, recorder: str = "recorder") -> None:
        self.node = node
        ns = node.get_namespace().strip("/")
        self.name = f"{ns}/{recorder}" if ns else recorder
        self.matched: dict[str, int] | None = None
        node.create_subscription(DiagnosticArray, "/diagnostics", self.on_diagnostics, 50)

    def on_diagnostics(self, msg: DiagnosticArray) -> None:
        for status in msg.status:
            if status.name == self.name:
                suffix = " publishers"
                self.matched = {
                    kv.key[: -len(suffix)]: int(kv.value)
                    for kv in status.values
                    if kv.key.endswith(suffix) and kv.value.isdigit()
                }

    def unmatched(self, topics: set[str]) -> list[str]:
        """Those of `topics` (resolved names) with a publisher in this node's graph that the
        recorder has not matched (all of them before its first report)."""
        out = []
        for topic in sorted(topics):
            seen = self.node.count_publishers(topic)
            if seen and (self.matched is None or self.matched.get(topic, 0) < seen):
                out.append(topic)
        return out
