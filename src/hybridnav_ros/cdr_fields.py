"""A few numbers of a message read straight from its serialized (CDR) bytes.

A node that sees every control step's odometry, safety state and sub-goal but needs only a
handful of their fields (the navigator: a pose, two speeds, two flags) subscribes `raw` and
reads them here: rclpy's deserialisation of an Odometry (every field, its 72 covariance
doubles into Python) is most of such a callback's cost, and the callback runs in lockstep
on every step. Messages come as DDS sends them: a 4-byte encapsulation header, then plain
CDR (XCDR1), each primitive aligned to its size from the end of that header. Only
little-endian plain CDR is read by offset (what rmw_fastrtps sends); any other
encapsulation falls back to `rclpy.serialization.deserialize_message`.
"""

from __future__ import annotations

import struct
from typing import NamedTuple

from hybridnav_msgs.msg import SafetyState, SubGoal
from nav_msgs.msg import Odometry
from rclpy.serialization import deserialize_message

from hybridnav_ros.conversions import stamp_ns

CDR_LE = b"\x00\x01"
_U32 = struct.Struct("<I")
_STAMP = struct.Struct("<iI")
_POSITION_XY = struct.Struct("<2d")
_TWIST = struct.Struct("<6d")
_SPEEDS = struct.Struct("<3d")  # SafetyState: v_in, w_in, v_out
_SUBGOAL_FLAGS = struct.Struct("<2I2?")  # index, count, is_final, wait
ODOM_TWIST_OFFSET = (3 + 4 + 36) * 8  # position, orientation, covariance: then the twist


class OdomFields(NamedTuple):
    stamp_ns: int
    x: float
    y: float
    vx: float  # twist.twist.linear.x
    wz: float  # twist.twist.angular.z


class SafetyFields(NamedTuple):
    stamp_ns: int
    decision: int
    v_out: float


class SubGoalFields(NamedTuple):
    stamp_ns: int
    wait: bool


def _align(pos: int, size: int) -> int:
    """`pos` (an offset in the whole buffer) aligned to `size` counted from byte 4."""
    return pos + (-(pos - 4) % size)


def _after_string(data: bytes, pos: int) -> int:
    pos = _align(pos, 4)
    return pos + 4 + _U32.unpack_from(data, pos)[0]


def _header(data: bytes) -> tuple[int, int]:
    """std_msgs/Header at the start: (stamp in ns, the offset after frame_id)."""
    sec, nanosec = _STAMP.unpack_from(data, 4)
    return sec * 1_000_000_000 + nanosec, _after_string(data, 12)


def odom_fields(data: bytes) -> OdomFields:
    """nav_msgs/Odometry: stamp, position x and y, linear x and angular z speeds."""
    if data[:2] != CDR_LE:
        m = deserialize_message(data, Odometry)
        p, t = m.pose.pose.position, m.twist.twist
        return OdomFields(stamp_ns(m.header.stamp), p.x, p.y, t.linear.x, t.angular.z)
    stamp, pos = _header(data)
    pos = _align(_after_string(data, pos), 8)  # child_frame_id, then the pose's doubles
    x, y = _POSITION_XY.unpack_from(data, pos)
    vx, _, _, _, _, wz = _TWIST.unpack_from(data, pos + ODOM_TWIST_OFFSET)
    return OdomFields(stamp, x, y, vx, wz)


def safety_fields(data: bytes) -> SafetyFields:
    """hybridnav_msgs/SafetyState: stamp, decision and the speed sent."""
    if data[:2] != CDR_LE:
        m = deserialize_message(data, SafetyState)
        return SafetyFields(stamp_ns(m.header.stamp), m.decision, m.v_out)
    stamp, pos = _header(data)
    _, _, v_out = _SPEEDS.unpack_from(data, _align(pos + 1, 8))  # after the uint8 decision
    return SafetyFields(stamp, data[pos], v_out)


def subgoal_fields(data: bytes) -> SubGoalFields:
    """hybridnav_msgs/SubGoal: stamp and whether the robot should wait."""
    if data[:2] != CDR_LE:
        m = deserialize_message(data, SubGoal)
        return SubGoalFields(stamp_ns(m.header.stamp), bool(m.wait))
    stamp, pos = _header(data)
    pos = _align(pos, 8) + 5 * 8  # target (3 doubles), distance, angle
    return SubGoalFields(stamp, _SUBGOAL_FLAGS.unpack_from(data, pos)[3])
