"""QoS as real drivers use it, and a mismatch said in full when it happens.

A TurtleBot3's LiDAR driver publishes `scan` best effort (rclpy's `qos_profile_sensor_data`,
as Nav2's costmap subscribes); a reliable subscription never matches it, and DDS says so
only as an incompatible-QoS event. Every subscription made here logs that event with the
topic, its own profile and what each publisher on the topic offers, so the mismatch is one
line in the log instead of a silent robot.
"""

from __future__ import annotations

from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.node import Node
from rclpy.qos import (
    QoSProfile,
    ReliabilityPolicy,
    qos_policy_name_from_kind,
    qos_profile_sensor_data,
)

SCAN_QOS = {
    # what a LiDAR driver publishes (best effort, depth 5): matches reliable publishers too
    "sensor_data": qos_profile_sensor_data,
    "reliable": QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE),
}


def scan_qos(name: str) -> QoSProfile:
    try:
        return SCAN_QOS[name]
    except KeyError:
        raise ValueError(f"parameter scan_qos: '{name}' is not one of {sorted(SCAN_QOS)}") from None


def describe(qos: QoSProfile) -> str:
    return (
        f"{qos.reliability.name.lower()}, {qos.durability.name.lower()}, "
        f"{qos.history.name.lower()} depth {qos.depth}"
    )


def subscribe(node: Node, msg_type, topic: str, callback, qos: QoSProfile | int, **kw):
    """`node.create_subscription`, logging an incompatible publisher with both profiles."""
    profile = qos if isinstance(qos, QoSProfile) else QoSProfile(depth=qos)

    def incompatible(event) -> None:
        resolved = node.resolve_topic_name(topic)
        offered = [describe(i.qos_profile) for i in node.get_publishers_info_by_topic(resolved)]
        node.get_logger().error(
            f"'{resolved}': a publisher offers QoS incompatible with this subscription "
            f"({describe(profile)}; policy {qos_policy_name_from_kind(event.last_policy_kind)}); "
            f"publishers offer: {'; '.join(offered) or 'none seen yet'}. No messages arrive "
            f"from it"
        )

    events = SubscriptionEventCallbacks(incompatible_qos=incompatible)
    return node.create_subscription(
        msg_type, topic, callback, profile, event_callbacks=events, **kw
    )
