"""Messages read when they are wanted rather than dispatched on every arrival.

A node that needs a fast topic only now and then (the navigator's feedback needs the
robot's pose ten times a wall second, the odometry comes every control step, several
hundred times a second in lockstep; a TF lookup needs `tf` only when a transform it
chains is not static) would pay a Python callback per message with an ordinary
subscription. These subscriptions are not handed to the executor: DDS keeps the newest
`depth` samples (KEEP_LAST, in its own C++ thread) and `take_all()` reads them. Each is an
rcl subscription of the node like any other, so remaps, the namespace and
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


class OnDemandSubscription(Generic[M]):
    """Messages of `msg_type` on `topic` (relative names resolve in the node's namespace and
    remaps), kept by DDS until taken; with `NEWEST_ONLY` (the default) only the newest."""

    def __init__(
        self, node: Node, msg_type: type[M], topic: str, qos: QoSProfile = NEWEST_ONLY
    ) -> None:
        self.msg_type = msg_type
        check_is_valid_msg_type(msg_type)  # and loads its type support
        with node.handle:
            self.handle: Any = _rclpy.Subscription(
                node.handle, msg_type, topic, qos.get_c_qos_profile()
            )
        self.topic = self.handle.get_topic_name()

    def take_all(self) -> list[M]:
        """What came since the last take, oldest first."""
        out = []
        with self.handle:
            while (taken := self.handle.take_message(self.msg_type, False)) is not None:
                out.append(taken[0])
        return out

    def destroy(self) -> None:
        self.handle.destroy_when_not_in_use()


class LatestSample(OnDemandSubscription[M]):
    """The newest message on a topic, or None before the first."""

    def __init__(self, node: Node, msg_type: type[M], topic: str) -> None:
        super().__init__(node, msg_type, topic)
        self.newest: M | None = None

    def take(self) -> M | None:
        """The newest message so far (the one taken before when nothing newer came)."""
        taken = self.take_all()
        if taken:
            self.newest = taken[-1]
        return self.newest
