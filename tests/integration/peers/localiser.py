"""Test peer: a localiser's map -> odom on /tf, as AMCL publishes it.

On each /clock, at most every `period` sim seconds, it publishes the transform
(`x`, `y`, `yaw`: where the odom frame lies in the map) stamped `future` seconds ahead of
the clock, as AMCL future-dates it by its transform_tolerance so that lookups at the
present succeed.
"""

from __future__ import annotations

import math
import sys

from builtin_interfaces.msg import Time
from rclpy.node import Node
from rosgraph_msgs.msg import Clock
from tf2_msgs.msg import TFMessage

from hybridnav_ros.conversions import stamp_ns, transform


class Localiser(Node):
    def __init__(self) -> None:
        super().__init__("localiser")
        p = {k: float(self.declare_parameter(k, v).value) for k, v in
             {"x": 0.0, "y": 0.0, "yaw": 0.0, "period": 0.05, "future": 0.2}.items()}  # fmt: skip
        self.p = p
        self.last = -math.inf
        self.pub = self.create_publisher(TFMessage, "/tf", 10)
        self.create_subscription(Clock, "/clock", self.on_clock, 10)

    def on_clock(self, msg: Clock) -> None:
        now = stamp_ns(msg.clock) * 1e-9
        if now - self.last < self.p["period"]:
            return
        self.last = now
        ns = round((now + self.p["future"]) * 1e9)
        t = transform("map", "odom", self.p["x"], self.p["y"], 0.0, self.p["yaw"], Time())
        t.header.stamp.sec, t.header.stamp.nanosec = divmod(ns, 1_000_000_000)
        self.pub.publish(TFMessage(transforms=[t]))


if __name__ == "__main__":
    from spin_peer import spin_peer

    sys.exit(spin_peer(Localiser))
