"""A small TF buffer (there is no tf2_ros wheel): `tf` and `tf_static` into a TransformTree.

`tf_static` is subscribed as tf2's static listener does (reliable, transient local, depth
100) and dispatched: it is rare. `tf` is subscribed only once a lookup needs a chain that
`tf_static` does not hold, and then read on demand (`hybridnav_ros.latest_sample`: a
lookup takes what came on it first). So a node that looks up `map -> odom` every control
step pays nothing per step while a simulator publishes that transform on `tf_static`
(even a reader that is never dispatched costs its process a wake-up per message), and
reads the localiser's `tf` when one owns it; `tf` is let go again once no lookup has
needed it for `idle_s` (a lookup before `tf_static` arrived, say). A static transform
stays as it came: a localiser's `map -> odom` on `tf` is for a stack whose simulator
does not publish one (`publish_map_to_odom: false`). The names are tf2's, `/tf` and
`/tf_static`, which a namespaced stack remaps to its own `tf` and `tf_static` as Nav2's
bring-up does (`hybridnav_ros.process_group.namespace_remaps`); frame ids lose a
leading '/' as tf2 strips it.
"""

from __future__ import annotations

import time

from geometry_msgs.msg import TransformStamped
from nav_msgs.msg import Odometry
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from tf2_msgs.msg import TFMessage

from hybridnav.task.transform_tree import Transform2D, TransformLookupError, TransformTree
from hybridnav_ros.conversions import odom_pose, quaternion_yaw, stamp_ns
from hybridnav_ros.latest_sample import OnDemandSubscription

STATIC_QOS = QoSProfile(
    depth=100,
    history=HistoryPolicy.KEEP_LAST,
    reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.TRANSIENT_LOCAL,
)
DYNAMIC_QOS = QoSProfile(
    depth=100, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.RELIABLE
)

__all__ = ["TfBuffer", "TransformLookupError"]


def planar(t: TransformStamped) -> Transform2D:
    tr = t.transform.translation
    return Transform2D(tr.x, tr.y, quaternion_yaw(t.transform.rotation))


class TfBuffer:
    """The node's view of the frames; `lookup` as tf2's `lookup_transform`, planar."""

    def __init__(
        self, node: Node, cache_s: float = 10.0, idle_s: float = 5.0, wait_s: float = 0.1
    ) -> None:
        self.node, self.logger = node, node.get_logger()
        self.idle_s = idle_s
        self.wait_s = wait_s  # [s] wall time a lookup on `tf` waits for a transform to come
        self.first_wait_s = 2.0  # [s] the same for the lookup that subscribes `tf`
        self.flow_s = 0.5  # [s] waited for only when the newest is at most this much older
        self.needed = 0.0  # monotonic time a lookup last needed `tf`
        self.tree = TransformTree(cache_s)
        node.create_subscription(TFMessage, "/tf_static", self.on_static, STATIC_QOS)
        self.dynamic: OnDemandSubscription[TFMessage] | None = None  # `tf`, once needed

    def on_static(self, msg: TFMessage) -> None:
        self.add(msg, static=True)

    def add(self, msg: TFMessage, static: bool) -> None:
        for t in msg.transforms:
            parent, child = t.header.frame_id.lstrip("/"), t.child_frame_id.lstrip("/")
            self.tree.set(parent, child, stamp_ns(t.header.stamp), planar(t), static)

    def update(self) -> None:
        """Take what came on `tf` (subscribing it the first time)."""
        if self.dynamic is None:
            self.dynamic = OnDemandSubscription(self.node, TFMessage, "/tf", DYNAMIC_QOS)
            self.logger.info(f"subscribed {self.dynamic.topic} (a lookup needs it)")
        for msg in self.dynamic.take_all():
            self.add(msg, static=False)

    def lookup(
        self, target: str, source: str, stamp: int = 0, tolerance: float = 0.0
    ) -> Transform2D:
        """`source`'s pose in `target` at `stamp` [ns] (0: the newest); TransformLookupError
        names the frames and the reason."""
        if self.tree.is_static(target, source):
            if self.dynamic is not None and time.monotonic() - self.needed > self.idle_s:
                self.dynamic.destroy()
                self.dynamic = None
                self.logger.info("let /tf go: every lookup is static")
            return self.tree.lookup(target, source, stamp, tolerance)
        self.needed = time.monotonic()
        first = self.dynamic is None
        self.update()
        try:
            return self.tree.lookup(target, source, stamp, tolerance)
        except TransformLookupError:
            # as tf2's lookup_transform with a timeout, but only where the answer is on its
            # way: the chain's transforms flow and end just before `stamp` (a localiser acts
            # on the same /odom as this node), or /tf was just subscribed (matching comes
            # first; a localiser repeats its newest). A missing or stale transform fails at
            # once: the node keeps answering (its lifecycle services, a bring-up's other
            # messages) while no localiser is up.
            newest = self.tree.newest_dynamic(target, source)
            flowing = newest is not None and 0 <= stamp - newest <= int(self.flow_s * 1e9)
            if not (flowing or first):
                raise
        end = self.needed + (self.first_wait_s if first else self.wait_s)
        while True:
            time.sleep(0.001)
            self.update()
            try:
                return self.tree.lookup(target, source, stamp, tolerance)
            except TransformLookupError:
                if time.monotonic() >= end:
                    raise

    def pose_in(
        self, target: str, odom: Odometry, tolerance: float = 0.0
    ) -> tuple[float, float, float]:
        """The robot's (x, y, yaw) in `target` from an odometry message: its pose in the
        odometry's frame, brought over by TF at its stamp (`map -> odom`)."""
        pose = Transform2D(*odom_pose(odom))
        frame = odom.header.frame_id.lstrip("/") or target
        if frame == target:
            return pose.x, pose.y, pose.yaw
        tf = self.lookup(target, frame, stamp_ns(odom.header.stamp), tolerance)
        p = tf.compose(pose)
        return p.x, p.y, p.yaw

    def robot_pose(
        self, target: str, odom: Odometry, tolerance: float = 0.0
    ) -> tuple[float, float, float] | None:
        """`pose_in`, or None after a warning (throttled) that says why."""
        try:
            return self.pose_in(target, odom, tolerance)
        except TransformLookupError as e:
            self.logger.warning(f"no robot pose in '{target}': {e}", throttle_duration_sec=2.0)
            return None

    def sensor_pose(self, base: str, frame: str) -> Transform2D | None:
        """The pose of a sensor frame (a scan's frame_id) on the robot's `base` frame; an empty
        frame_id is the base itself. None after a warning (throttled) that says why."""
        frame = frame.lstrip("/")
        if not frame or frame == base:
            return Transform2D()
        try:
            return self.lookup(base, frame)
        except TransformLookupError as e:
            self.logger.warning(f"no pose of '{frame}' on '{base}': {e}", throttle_duration_sec=2.0)
            return None

    def destroy(self) -> None:
        if self.dynamic is not None:
            self.dynamic.destroy()
