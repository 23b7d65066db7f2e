#!/usr/bin/env python3
"""Sub-goal manager: /global_plan + /odom -> /subgoal (hybridnav_msgs/SubGoal) every period.

Publishes one sub-goal per /odom message (each control period in lockstep),
stamped with that odometry's stamp, so a consumer can match it to the scan of
the same step.
"""

from __future__ import annotations

import sys

from hybridnav_msgs.msg import SubGoal
from nav_msgs.msg import Odometry, Path
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile

from hybridnav.observation import relative_target
from hybridnav.subgoals import SubGoalSelector
from hybridnav_ros.conversions import quaternion_yaw
from hybridnav_ros.node_main import run_node

PARAMS: dict[str, tuple[object, str]] = {
    "lookahead": (1.5, "farthest distance [m] of a sub-goal along the plan"),
    "reached_distance": (0.3, "a waypoint this close [m] counts as passed"),
}


class SubGoalManagerNode(Node):
    def __init__(self) -> None:
        super().__init__("subgoal_manager")
        for name, (default, doc) in PARAMS.items():
            self.declare_parameter(name, default, ParameterDescriptor(description=doc))
        self.selector = SubGoalSelector(
            lookahead=float(self.get_parameter("lookahead").value),
            reached=float(self.get_parameter("reached_distance").value),
        )
        self.frame = "map"
        latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.create_subscription(Path, "/global_plan", self.on_plan, latched)
        self.create_subscription(Odometry, "/odom", self.on_odom, 10)
        self.pub = self.create_publisher(SubGoal, "/subgoal", 10)

    def on_plan(self, msg: Path) -> None:
        self.frame = msg.header.frame_id or "map"
        self.selector.set_path([(p.pose.position.x, p.pose.position.y) for p in msg.poses])

    def on_odom(self, msg: Odometry) -> None:
        x, y = msg.pose.pose.position.x, msg.pose.pose.position.y
        sg = self.selector.select((x, y))
        if sg is None:
            return
        yaw = quaternion_yaw(msg.pose.pose.orientation)
        out = SubGoal()
        out.header.stamp, out.header.frame_id = msg.header.stamp, self.frame
        out.target.x, out.target.y = float(sg.target[0]), float(sg.target[1])
        out.distance, out.angle = relative_target(x, y, yaw, *sg.target)
        out.index, out.count, out.is_final = sg.index, sg.count, sg.is_final
        self.pub.publish(out)


def main(argv: list[str] | None = None) -> int:
    return run_node("subgoal_manager", SubGoalManagerNode, argv)


if __name__ == "__main__":
    sys.exit(main())
