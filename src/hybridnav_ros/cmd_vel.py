"""Velocity commands as Twist or, with `enable_stamped_cmd_vel`, as TwistStamped.

ROS 2 Jazzy's diff_drive_controller takes geometry_msgs/TwistStamped, and Nav2 Jazzy's
`enable_stamped_cmd_vel` switches its controller, collision monitor and velocity smoother
to it. Here the controller, the collision monitor and the simulator (and the recorder and
the live view, to record and show it) take the same parameter; a stamped command carries
the time of the observation it answers and the robot's base frame.
"""

from __future__ import annotations

from collections.abc import Callable

from builtin_interfaces.msg import Time
from geometry_msgs.msg import Twist, TwistStamped
from rclpy.node import Node

STAMPED_PARAMS: dict[str, tuple] = {
    "enable_stamped_cmd_vel": (
        False,
        "velocity commands as geometry_msgs/TwistStamped (Jazzy's diff_drive_controller; "
        "Nav2's enable_stamped_cmd_vel) instead of Twist",
    ),
}


class CmdVelPublisher:
    """Publishes (v, w) as the chosen type on `topic`."""

    def __init__(self, node: Node, topic: str, stamped: bool, frame: str = "base_footprint"):
        self.stamped, self.frame = stamped, frame
        self.pub = node.create_publisher(TwistStamped if stamped else Twist, topic, 10)

    def publish(self, v: float, w: float, stamp: Time | None = None) -> None:
        twist = Twist()
        twist.linear.x, twist.angular.z = v, w
        if not self.stamped:
            self.pub.publish(twist)
            return
        msg = TwistStamped(twist=twist)
        msg.header.frame_id = self.frame
        if stamp is not None:
            msg.header.stamp = stamp
        self.pub.publish(msg)


def subscribe_cmd_vel(
    node: Node, topic: str, stamped: bool, callback: Callable[[Twist], None]
) -> None:
    """`callback(twist)` for each command on `topic`, of either type."""
    if stamped:
        node.create_subscription(TwistStamped, topic, lambda m: callback(m.twist), 10)
    else:
        node.create_subscription(Twist, topic, callback, 10)
