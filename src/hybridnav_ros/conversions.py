"""Core values <-> ROS messages."""

from __future__ import annotations

import math
from array import array

import numpy as np
from builtin_interfaces.msg import Time
from geometry_msgs.msg import Quaternion, TransformStamped
from nav_msgs.msg import OccupancyGrid

from hybridnav.planning.costmap import INFLATED, Costmap, CostmapConfig
from hybridnav.task.laser_scan import canonical_scan
from hybridnav.world.occupancy import OCCUPIED, Grid


def to_time(seconds: float) -> Time:
    return ns_time(round(seconds * 1e9))


def ns_time(ns: int) -> Time:
    """A stamp from nanoseconds (the inverse of `stamp_ns`)."""
    sec, nanosec = divmod(ns, 1_000_000_000)
    return Time(sec=sec, nanosec=nanosec)


def to_seconds(stamp: Time) -> float:
    return stamp.sec + stamp.nanosec * 1e-9


def stamp_ns(stamp: Time) -> int:
    return stamp.sec * 1_000_000_000 + stamp.nanosec


def yaw_quaternion(yaw: float) -> Quaternion:
    return Quaternion(x=0.0, y=0.0, z=math.sin(yaw / 2), w=math.cos(yaw / 2))


def quaternion_yaw(q: Quaternion) -> float:
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


def odom_pose(msg) -> tuple[float, float, float]:
    """(x, y, yaw) of a nav_msgs/Odometry's pose (or a PoseWithCovarianceStamped's), in its
    own frame."""
    o = msg.pose.pose
    return o.position.x, o.position.y, quaternion_yaw(o.orientation)


def transform(
    parent: str, child: str, x: float, y: float, z: float, yaw: float, stamp: Time
) -> TransformStamped:
    t = TransformStamped()
    t.header.stamp, t.header.frame_id, t.child_frame_id = stamp, parent, child
    t.transform.translation.x, t.transform.translation.y = float(x), float(y)
    t.transform.translation.z = float(z)
    t.transform.rotation = yaw_quaternion(yaw)
    return t


def grid_message(grid: Grid, frame: str, stamp: Time) -> OccupancyGrid:
    msg = OccupancyGrid()
    msg.header.stamp, msg.header.frame_id = stamp, frame
    msg.info.map_load_time = stamp
    msg.info.resolution = float(grid.resolution)
    msg.info.width, msg.info.height = grid.width, grid.height
    msg.info.origin.position.x, msg.info.origin.position.y = map(float, grid.origin)
    msg.info.origin.orientation.w = 1.0
    msg.data = array("b", grid.data.reshape(-1).tobytes())
    return msg


def grid_from_msg(msg: OccupancyGrid) -> Grid:
    data = np.frombuffer(bytes(msg.data), np.int8).reshape(msg.info.height, msg.info.width)
    origin = (msg.info.origin.position.x, msg.info.origin.position.y)
    return Grid(data.copy(), msg.info.resolution, origin)


def costmap_from_msg(msg: OccupancyGrid) -> tuple[Costmap, np.ndarray]:
    """A /global_costmap (100 obstacle, 99 inflated) as a Costmap that needs no more
    inflation, and the mask of its obstacle cells."""
    grid = grid_from_msg(msg)
    blocked = grid.data >= INFLATED
    hard = grid.data == OCCUPIED
    grid.data[:] = 0
    grid.data[blocked] = OCCUPIED
    return Costmap(grid, CostmapConfig(inflation_radius=0.0)), hard


def scan_ranges(msg) -> tuple[np.ndarray, float]:
    """A sensor_msgs/LaserScan in the core's layout (`hybridnav.task.laser_scan`): REP 117
    ranges on 360 beams from 0 rad, and the increment to read them with."""
    return canonical_scan(
        msg.ranges, msg.angle_min, msg.angle_increment, msg.range_min, msg.range_max
    )
