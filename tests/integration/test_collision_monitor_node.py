"""The collision monitor node on its own: one /cmd_vel per /cmd_vel_nav, a wall ahead slows
it, a NaN command becomes a stop with a warning naming the values."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from hybridnav_ros.process_group import ProcessGroup, ros_args

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.integration


def test_commands_are_checked_one_for_one_and_a_nan_becomes_a_stop(
    node_procs: ProcessGroup, ros_node
) -> None:
    from builtin_interfaces.msg import Time
    from geometry_msgs.msg import Twist
    from hybridnav_msgs.msg import SafetyState
    from nav_msgs.msg import Odometry
    from sensor_msgs.msg import LaserScan

    from hybridnav_ros.waiting import spin_until

    mon = node_procs.start(
        "collision_monitor", REPO / "nodes/collision_monitor_node.py", ros_args({})
    )
    odom = ros_node.create_publisher(Odometry, "/odom", 10)
    scan = ros_node.create_publisher(LaserScan, "/scan", 10)
    nav = ros_node.create_publisher(Twist, "/cmd_vel_nav", 10)
    sent: list[Twist] = []
    states: list[SafetyState] = []
    ros_node.create_subscription(Twist, "/cmd_vel", sent.append, 10)
    ros_node.create_subscription(SafetyState, "/safety/state", states.append, 10)
    spin_until(
        ros_node,
        lambda: min(p.get_subscription_count() for p in (nav, odom, scan)) > 0,
        30,
        what="the monitor's subscriptions",
    )
    s = LaserScan()
    s.angle_increment = 2 * math.pi / 360
    # a wall 0.5 m ahead of the LiDAR, across the whole front half; nothing behind
    s.ranges = [0.5 / math.cos(math.radians(a)) if (a < 60 or a > 300) else math.inf
                for a in range(360)]  # fmt: skip
    o = Odometry()
    o.pose.pose.orientation.w = 1.0

    def command(v: float, w: float) -> tuple[Twist, SafetyState]:
        n = len(sent)
        cmd = Twist()
        cmd.linear.x, cmd.angular.z = v, w
        nav.publish(cmd)
        spin_until(ros_node, lambda: len(sent) > n and len(states) > n, 10, what="its answer")
        return sent[-1], states[-1]

    commands = 0
    for k in range(1, 20):  # /scan, /odom and /cmd_vel_nav are separate topics: the first
        s.header.stamp = o.header.stamp = Time(sec=k)  # commands may come before the scan
        odom.publish(o)
        scan.publish(s)
        full, state = command(0.5, 0.0)  # would reach the wall within 1 s
        commands += 1
        if math.isfinite(state.clearance):
            break
    assert math.isfinite(state.clearance), "the monitor never took the scan"
    assert 0.0 <= full.linear.x < 0.5 and state.decision != SafetyState.PASS
    assert state.ttc_in < 1.0
    bad, _ = command(math.nan, 0.3)
    commands += 1
    assert (bad.linear.x, bad.angular.z) == (0.0, 0.0)
    spin_until(ros_node, lambda: "is not finite" in mon.log_tail(), 5, what="the warning")
    assert len(sent) == len(states) == commands  # one /cmd_vel per /cmd_vel_nav
