"""`hybridnav_ros.latest_sample`: the newest message, read on demand, over real DDS; its name
resolved in the node's namespace and remaps; the executor never dispatches it."""

from __future__ import annotations

import time

import pytest

pytestmark = pytest.mark.integration


def test_the_newest_message_is_read_on_demand_and_never_dispatched(monkeypatch) -> None:
    import rclpy
    from rclpy.context import Context
    from std_msgs.msg import Header

    from hybridnav_ros.latest_sample import LatestSample
    from hybridnav_ros.process_group import lease_domain_id
    from hybridnav_ros.waiting import make_executor

    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    lease = lease_domain_id()
    ctx = Context()
    rclpy.init(context=ctx, domain_id=lease.domain_id)
    try:
        talker = rclpy.create_node("talker", namespace="robot_a", context=ctx)
        reader = rclpy.create_node(
            "reader", namespace="robot_a", context=ctx,
            cli_args=["--ros-args", "-r", "odom:=odom_filtered"],
        )  # fmt: skip
        pub = talker.create_publisher(Header, "odom_filtered", 10)
        sample: LatestSample[Header] = LatestSample(reader, Header, "odom")
        assert sample.topic == "/robot_a/odom_filtered"
        assert sample.take() is None
        assert list(reader.subscriptions) == []  # not the executor's to dispatch
        ex = make_executor(ctx)
        ex.add_node(talker)
        ex.add_node(reader)
        end = time.monotonic() + 10
        while pub.get_subscription_count() < 1:
            assert time.monotonic() < end, "the sample's subscription never matched"
            ex.spin_once(timeout_sec=0.01)
        for i in range(20):
            pub.publish(Header(frame_id=str(i)))
        newest = None
        while newest is None or newest.frame_id != "19":
            assert time.monotonic() < end, f"the newest never came (last {newest})"
            ex.spin_once(timeout_sec=0.01)
            newest = sample.take()
        assert sample.take().frame_id == "19"  # nothing newer: the same one again
        sample.destroy()
        ex.remove_node(talker)
        ex.remove_node(reader)
        talker.destroy_node()
        reader.destroy_node()
    finally:
        ctx.try_shutdown()
        lease.release()
