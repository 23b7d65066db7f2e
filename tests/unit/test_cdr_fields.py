"""The navigator's CDR field reader against rclpy's own serialisation."""

from __future__ import annotations

import random

import pytest
from hybridnav_msgs.msg import SafetyState, SubGoal
from nav_msgs.msg import Odometry
from rclpy.serialization import serialize_message

from hybridnav_ros.cdr_fields import odom_fields, safety_fields, subgoal_fields


@pytest.mark.parametrize("frames", [("", ""), ("odom", "base_footprint"), ("o", "abcdefg")])
def test_odometry_fields_match_rclpy(frames: tuple[str, str]) -> None:
    rng = random.Random(len(frames[0]) * 7 + len(frames[1]))
    for _ in range(20):
        m = Odometry()
        m.header.frame_id, m.child_frame_id = frames
        m.header.stamp.sec, m.header.stamp.nanosec = rng.randrange(2**31), rng.randrange(10**9)
        m.pose.pose.position.x, m.pose.pose.position.y = rng.uniform(-50, 50), rng.uniform(-50, 50)
        m.pose.pose.orientation.z = rng.uniform(-1, 1)
        m.pose.covariance[0] = m.twist.covariance[35] = 9.0
        m.twist.twist.linear.x, m.twist.twist.linear.y = rng.uniform(-1, 1), 7.0
        m.twist.twist.angular.x, m.twist.twist.angular.z = 8.0, rng.uniform(-3, 3)
        f = odom_fields(serialize_message(m))
        assert f.stamp_ns == m.header.stamp.sec * 10**9 + m.header.stamp.nanosec
        assert (f.x, f.y) == (m.pose.pose.position.x, m.pose.pose.position.y)
        assert (f.vx, f.wz) == (m.twist.twist.linear.x, m.twist.twist.angular.z)


@pytest.mark.parametrize("frame", ["", "map", "abc"])
def test_safety_and_subgoal_fields_match_rclpy(frame: str) -> None:
    for decision in (SafetyState.PASS, SafetyState.STOPPED):
        s = SafetyState(decision=decision, v_in=0.4, w_in=0.1, v_out=-0.05, ttc_in=2.0)
        s.header.frame_id, s.header.stamp.sec, s.header.stamp.nanosec = frame, 12, 345
        f = safety_fields(serialize_message(s))
        assert (f.stamp_ns, f.decision, f.v_out) == (12 * 10**9 + 345, decision, -0.05)
    for wait in (False, True):
        g = SubGoal(distance=1.0, angle=0.5, index=3, count=9, is_final=not wait, wait=wait)
        g.header.frame_id, g.header.stamp.sec = frame, 3
        f = subgoal_fields(serialize_message(g))
        assert (f.stamp_ns, f.wait) == (3 * 10**9, wait)
