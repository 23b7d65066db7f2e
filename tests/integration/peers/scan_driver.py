"""Test peer: the simulator's /scan re-published as a real LiDAR driver sends it.

On `output` (default /scan_driver): best effort (the LDS drivers' SensorDataQoS), stamped
`offset` seconds after the simulator's stamp (so never equal to the odometry's), and an
out-of-range beam as 0.0, the LDS driver's "no return", instead of REP 117's +inf. With
`stop_after` >= 0 it stops relaying scans stamped later than that (sim seconds): a LiDAR
that died.
"""

from __future__ import annotations

import math
import sys
from array import array

from rclpy.node import Node
from rclpy.qos import QoSProfile, qos_profile_sensor_data
from sensor_msgs.msg import LaserScan


class ScanDriver(Node):
    def __init__(self) -> None:
        super().__init__("scan_driver")
        self.offset_ns = round(float(self.declare_parameter("offset", 0.007).value) * 1e9)
        self.stop_after = float(self.declare_parameter("stop_after", -1.0).value)
        output = str(self.declare_parameter("output", "/scan_driver").value)
        self.pub = self.create_publisher(LaserScan, output, qos_profile_sensor_data)
        self.create_subscription(LaserScan, "/scan", self.on_scan, QoSProfile(depth=10))
        self.relayed = 0

    def on_scan(self, msg: LaserScan) -> None:
        t = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
        if 0 <= self.stop_after < t:
            if self.relayed >= 0:
                self.get_logger().info(f"scan of {t:.2f} s: not relayed, nor any later one")
                self.relayed = -1
            return
        ns = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec + self.offset_ns
        msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(ns, 1_000_000_000)
        msg.ranges = array("f", (0.0 if math.isinf(r) and r > 0 else r for r in msg.ranges))
        self.pub.publish(msg)
        self.relayed += 1


if __name__ == "__main__":
    from spin_peer import spin_peer

    sys.exit(spin_peer(ScanDriver))
