"""The newest message on a topic, read when it is wanted rather than on every arrival.

A node that needs a fast topic only now and then (the navigator's feedback needs the
robot's pose ten times a wall second, the odometry comes every control step, several
hundred times a second in lockstep) would pay a Python callback per message with an
ordinary subscription. This subscription is not handed to the executor: DDS keeps the
newest sample (KEEP_LAST 1, best effort, in its own C++ thread) and `take()` reads it.
It is an rcl subscription of the node like any other, so remaps, the namespace and
`ros2 topic info` see it; only the executor does not. rclpy has no public call for a
subscription without a callback, hence its `_rclpy` binding, as `Node.create_subscription`
itself calls it.
"""

from __future__ import annotations

from typing import Any, Generic, TypeVar

from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
from rclpy.node import Node
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.type_support import check_is_valid_msg_type

M = TypeVar("M")

NEWEST_ONLY = QoSProfile(
    depth=1, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.BEST_EFFORT
)


class LatestSample(Generic[M]):
    """The newest message of `msg_type` on `topic` (relative names resolve in the node's
    namespace and remaps), or None before the first."""

    def __init__(self, node: Node, msg_type: type[M], topic: str, raw: bool = False) -> None:
        self.msg_type, self.raw = msg_type, raw
        check_is_valid_msg_type(msg_type)  # and loads its type support
        with node.handle:
            self.handle: Any = _rclpy.Subscription(
                node.handle, msg_type, topic, NEWEST_ONLY.get_c_qos_profile()
            )
        self.topic = self.handle.get_topic_name()
        self.newest: M | bytes | None = None

    def take(self) -> M | bytes | None:
        """The newest message so far (the one taken before when nothing newer came)."""
        with self.handle:
            taken = self.handle.take_message(self.msg_type, self.raw)
        if taken is not None:
            self.newest = taken[0]
        return self.newest

    def destroy(self) -> None:
        self.handle.destroy_when_not_in_use()
