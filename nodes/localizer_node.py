#!/usr/bin/env python3
"""Localiser: owns `map -> odom` on /tf, each scan fitted to /map (AMCL's place in Nav2).

For a robot whose odometry drifts (a heading bias, wheels that slip: the simulator's
`odom_drift` and `wheel_slip`, or a real robot), run with the simulator's
`publish_map_to_odom` off (`launch.py navigate --localizer`). Each scan is fitted to
/map's walls from the pose the last `map -> odom` and the scan's odometry predict, and
`map -> odom` moves part of the way to the fit (`hybridnav.planning.map_localizer`). Each
/odom gets `map -> odom` on /tf at its stamp (the stack's nodes look it up there, waiting
a moment for it: `hybridnav_ros.tf_buffer`), and, with `post_date`, that many seconds
after it too, as AMCL post-dates by its `transform_tolerance`, for nodes that look up at
"now". `initialpose`
(geometry_msgs/PoseWithCovarianceStamped: RViz's 2D Pose Estimate) puts the robot where it
says; an odometry that jumps farther than `max_odom_step` (a new episode's start) puts
`map -> odom` back to `initial_map_to_odom`. The LiDAR's pose on the robot comes from TF
(`base_footprint -> <the scan's frame_id>`).
"""

from __future__ import annotations

import math
import sys

from geometry_msgs.msg import PoseWithCovarianceStamped
from nav_msgs.msg import OccupancyGrid, Odometry
from rclpy.clock import Clock, ClockType
from rclpy.qos import DurabilityPolicy, QoSProfile
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage

from hybridnav.planning.map_localizer import LocalizerConfig, MapLocalizer
from hybridnav.task.stamp_history import StampHistory
from hybridnav_ros.conversions import (
    grid_from_msg,
    ns_time,
    odom_pose,
    scan_ranges,
    stamp_ns,
    transform,
)
from hybridnav_ros.diagnostics import OK
from hybridnav_ros.lifecycle import ManagedNode
from hybridnav_ros.node_main import run_node
from hybridnav_ros.parameters import FRAME_PARAMS, SENSOR_PARAMS, declare_parameters
from hybridnav_ros.qos import scan_qos, subscribe
from hybridnav_ros.tf_buffer import TfBuffer

DEFAULTS = LocalizerConfig()
PARAMS: dict[str, tuple] = {
    "initial_map_to_odom": (
        [0.0, 0.0, 0.0],
        "[x m, y m, yaw rad] map -> odom at the start (the simulator's odom_origin), and "
        "again whenever the odometry jumps (a new episode)",
    ),
    "post_date": (
        0.0,
        "[s] > 0: map -> odom is also published this far after each odometry's stamp (AMCL's "
        "transform_tolerance), for nodes that look it up at 'now'; 0: at the stamp only (a "
        "post-dated one would carry an episode's correction into the next's first step)",
        (0.0, 2.0),
    ),
    "gain": (DEFAULTS.gain, "share of the way map -> odom moves to each scan's fit", (0.0, 1.0)),
    "clip": (
        DEFAULTS.clip,
        "[m] scan points farther than this from /map's walls (movers, boxes) are left out",
        (0.01, 2.0),
    ),
    "stiffness": (
        DEFAULTS.stiffness,
        "the predicted pose's prior, in scan points' worth: it holds the fit where the walls "
        "tell nothing (along a corridor)",
        (0.0, 1000.0),
    ),
    "min_inliers": (DEFAULTS.min_inliers, "scan points on the walls a fit needs", (3, 10000)),
    "max_jump": (
        DEFAULTS.max_jump,
        "[m, rad] a fit that moves the pose farther than this is refused",
        (0.0, 10.0),
    ),
    "max_turn_rate": (
        DEFAULTS.max_turn_rate,
        "[rad/s] no fit while the odometry turns faster (a late scan is then seen turned)",
        (0.0, 100.0),
    ),
    "max_odom_step": (
        DEFAULTS.max_odom_step,
        "[m] odometry that jumps farther between two messages is a new start",
        (0.0, 100.0),
    ),
    **SENSOR_PARAMS,
    **FRAME_PARAMS,
}


class LocalizerNode(ManagedNode):
    def __init__(self) -> None:
        super().__init__("localizer")
        declare_parameters(self, PARAMS)

    def configure(self) -> None:
        p = self.parameters_now(PARAMS)
        initial = [float(v) for v in p["initial_map_to_odom"]]  # type: ignore[union-attr]
        if len(initial) != 3 or not all(math.isfinite(v) for v in initial):
            raise ValueError(f"parameter initial_map_to_odom: expected [x, y, yaw], got {initial}")
        self.initial = (initial[0], initial[1], initial[2])
        self.cfg = LocalizerConfig(
            gain=float(p["gain"]),
            clip=float(p["clip"]),
            stiffness=float(p["stiffness"]),
            min_inliers=int(p["min_inliers"]),  # type: ignore[arg-type]
            max_jump=float(p["max_jump"]),
            max_turn_rate=float(p["max_turn_rate"]),
            max_odom_step=float(p["max_odom_step"]),
        )
        self.post_date_ns = int(float(p["post_date"]) * 1e9)
        self.tolerance_ns = int(float(p["transform_tolerance"]) * 1e9)
        self.base_frame = str(p["robot_base_frame"])
        self.map_frame = "map"
        self.localizer: MapLocalizer | None = None  # once /map is in
        self.odoms: StampHistory[Odometry] = StampHistory()
        self.odom: Odometry | None = None
        self.tf = self.own(TfBuffer(self))
        latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.create_subscription(OccupancyGrid, "map", self.on_map, latched)
        self.create_subscription(Odometry, "odom", self.on_odom, 10)
        self.create_subscription(PoseWithCovarianceStamped, "initialpose", self.on_initial_pose, 10)
        subscribe(self, LaserScan, "scan", self.on_scan, scan_qos(str(p["scan_qos"])))
        self.pub_tf = self.create_publisher(TFMessage, "/tf", 100)
        # the newest again, every 0.1 s of wall time: a node that subscribes /tf only when a
        # lookup needs it (in lockstep, at an episode's first step) gets it once matched
        self.create_timer(0.1, self.republish, clock=Clock(clock_type=ClockType.STEADY_TIME))
        self.diag.watch("scan", "odom")
        self.diag.add(self.status)

    def status(self) -> tuple[bytes, str, dict[str, object]]:
        loc = self.localizer
        if loc is None:
            return OK, "", {"map": "not yet"}
        c = loc.correction
        return OK, "", {"fits": loc.fits, "refused": loc.refused,
                        "map -> odom": f"({c.x:.3f}, {c.y:.3f}, {c.yaw:.3f})"}  # fmt: skip

    def on_map(self, msg: OccupancyGrid) -> None:
        self.map_frame = msg.header.frame_id or "map"
        old = self.localizer
        self.localizer = MapLocalizer(grid_from_msg(msg), self.cfg, self.initial)
        if old is not None:  # a new map of the same place: keep where the robot is
            self.localizer.correction, self.localizer.last_odom = old.correction, old.last_odom
        self.get_logger().info(
            f"map in ('{self.map_frame}', {msg.info.width} x {msg.info.height} cells): "
            f"owning {self.map_frame} -> odom"
        )

    def on_odom(self, msg: Odometry) -> None:
        self.diag.seen("odom")
        self.odom = msg
        self.odoms.add(stamp_ns(msg.header.stamp), msg)
        self.publish(msg)

    def publish(self, odom: Odometry) -> None:
        if self.localizer is None:
            return
        c = self.localizer.correction
        frame = odom.header.frame_id.lstrip("/") or "odom"
        stamp = stamp_ns(odom.header.stamp)
        out = TFMessage()
        for at in sorted({stamp, stamp + self.post_date_ns}):
            out.transforms.append(
                transform(self.map_frame, frame, c.x, c.y, 0.0, c.yaw, ns_time(at))
            )
        self.pub_tf.publish(out)

    def republish(self) -> None:
        if self.odom is not None:
            self.publish(self.odom)

    def on_scan(self, msg: LaserScan) -> None:
        self.diag.seen("scan")
        paired = self.odoms.nearest(stamp_ns(msg.header.stamp), self.tolerance_ns)
        if self.localizer is None or paired is None:
            return
        odom = paired[1]
        lidar = self.tf.sensor_pose(odom.child_frame_id or self.base_frame, msg.header.frame_id)
        if lidar is None:
            return
        self.localizer.lidar = lidar
        pose = odom_pose(odom)
        ranges, increment = scan_ranges(msg)
        restarts = self.localizer.restarts
        fit = self.localizer.update(pose, ranges, increment, odom.twist.twist.angular.z)
        if self.localizer.restarts > restarts:
            self.get_logger().info("the odometry jumped (a new start): map -> odom reset")
        if not fit.accepted and fit.reason != "turning":
            self.get_logger().debug(f"scan not fitted: {fit.reason}")
        if self.odom is not None:  # the newest odometry gets the new correction at once
            self.publish(self.odom)

    def on_initial_pose(self, msg: PoseWithCovarianceStamped) -> None:
        if self.localizer is None or self.odom is None:
            self.get_logger().warning("initialpose ignored: no /map or no /odom yet")
            return
        if msg.header.frame_id.lstrip("/") not in ("", self.map_frame):
            self.get_logger().warning(
                f"initialpose in frame '{msg.header.frame_id}' ignored: only "
                f"'{self.map_frame}' is known"
            )
            return
        at = odom_pose(msg)
        self.localizer.set_pose(at, odom_pose(self.odom))
        self.get_logger().info(f"initial pose ({at[0]:.2f}, {at[1]:.2f}, {at[2]:.2f})")
        self.publish(self.odom)


def main(argv: list[str] | None = None) -> int:
    return run_node("localizer", LocalizerNode, argv)


if __name__ == "__main__":
    sys.exit(main())
