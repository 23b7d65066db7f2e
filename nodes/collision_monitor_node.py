#!/usr/bin/env python3
"""Collision monitor: /cmd_vel_nav -> /cmd_vel, steering clear of what the scans show.

Between the controller and the simulator (`launch.py navigate --safety monitor`): every
/cmd_vel_nav is checked against the latest /scan, with the moving obstacles tracked from
successive scans (`hybridnav.safety`), and exactly one /cmd_vel goes out for it: the
command itself when its time to collision is at least `min_ttc`, otherwise the closest
twist that stays clear. It sees only what a robot has (/scan, /odom); /navigation/goal and
/navigation/result only mark the episodes for its account. Per command it publishes
/safety/state (hybridnav_msgs/SafetyState); per episode /safety/stats (SafetyStats); when
it begins to stop or to back the robot up, a STOP or REVERSE on /navigation/events
(hybridnav_msgs/NavigationEvent: the recoveries the navigator's feedback counts).

It fails safe, as Nav2's collision monitor does: while it has no scan or odometry, or the
newest is older than `source_timeout` by its clock (sim time from /clock under a simulator,
in lockstep too), every command becomes a stop, and the state's `reason` says which
source is how old. Scans are read as real drivers send them: `scan_qos` (sensor data by
default), the odometry nearest each scan's stamp within `transform_tolerance`, any beam
layout and REP 117 values (`hybridnav.task.laser_scan`: a "no return" is no point). The
LiDAR's pose on the robot comes from TF (`robot_base_frame` -> the scan's frame_id, on
`tf_static`); until it is known every command is a stop, and the state says which
transform is missing. It works in the odometry frame (no map needed); with /map and
`map -> odom` on TF, a scan cluster on the map's walls is never taken for a mover
(`track_map_margin`: a piece of wall that seems to slide would be rolled out at its
seeming velocity).
"""

from __future__ import annotations

import math
import sys
import time
from dataclasses import replace

import numpy as np
from geometry_msgs.msg import PoseStamped, Twist
from hybridnav_msgs.msg import EpisodeResult, NavigationEvent, SafetyState, SafetyStats
from nav_msgs.msg import OccupancyGrid, Odometry
from rclpy.clock import Clock, ClockType
from rclpy.qos import DurabilityPolicy, QoSProfile
from sensor_msgs.msg import LaserScan

from hybridnav.planning.scan_age import ScanAge
from hybridnav.planning.wall_distance import WallDistance
from hybridnav.safety.collision_monitor import Decision, SafetyConfig
from hybridnav.safety.safety_layer import SafetyLayer
from hybridnav.task.stamp_history import StampHistory
from hybridnav_ros.cmd_vel import STAMPED_PARAMS, CmdVelPublisher, subscribe_cmd_vel
from hybridnav_ros.conversions import grid_from_msg, odom_pose, scan_ranges, stamp_ns
from hybridnav_ros.diagnostics import OK, WARN
from hybridnav_ros.lifecycle import ManagedNode
from hybridnav_ros.node_main import run_node
from hybridnav_ros.parameters import (
    ANY,
    FRAME_PARAMS,
    SENSOR_PARAMS,
    TRACKER_PARAMS,
    declare_parameters,
    nonnegative,
    tracker_config,
)
from hybridnav_ros.qos import scan_qos, subscribe
from hybridnav_ros.tf_buffer import TfBuffer, TransformLookupError

DEFAULTS = SafetyConfig()
PARAMS: dict[str, tuple] = {
    "horizon": (DEFAULTS.horizon, "seconds each twist is rolled out", (0.1, 10.0)),
    "min_ttc": (DEFAULTS.min_ttc, "least time to collision [s] with a still point to pass"),
    "min_ttc_moving": (
        DEFAULTS.min_ttc_moving,
        "least time to collision [s] with a tracked moving obstacle to pass",
    ),
    "stop_distance": (
        DEFAULTS.stop_distance,
        "clearance [m] from the LiDAR to a still point that counts as a collision in the roll-out",
    ),
    "contact_distance": (
        DEFAULTS.contact_distance,
        "clearance [m] from the LiDAR that is contact (the collision rule): when no twist keeps "
        "the margins, the one that keeps off contact longest is sent",
        (0.0, ANY),
    ),
    "moving_margin": (DEFAULTS.moving_margin, "extra clearance [m] from a moving obstacle"),
    "moving_margin_rate": (
        DEFAULTS.moving_margin_rate,
        "growth [m/s] of that margin along the roll-out (the velocity is an estimate)",
    ),
    "stuck_steps": (
        DEFAULTS.stuck_steps,
        "commands in a row stopped or slowed below stuck_speed after which the robot counts as "
        "stuck",
    ),
    "stuck_speed": (DEFAULTS.stuck_speed, "[m/s] a changed command this slow counts as a stop"),
    "recovery_distance": (
        DEFAULTS.recovery_distance,
        "clearance [m] to still points a stuck robot may come within until it moves again",
    ),
    "recovery_steps": (
        DEFAULTS.recovery_steps,
        "stuck, for this many commands a stop is sent only where no twist that moves the "
        "robot keeps the margins (0: never)",
    ),
    "min_linear": (DEFAULTS.min_linear, "slowest linear speed [m/s] it may send (< 0: reverse)"),
    "turn_back_ttc": (
        DEFAULTS.turn_back_ttc,
        "> 0: a tracked mover may turn back, and its points moved at minus its velocity must "
        "stay clear this long [s] too; 0: off",
    ),
    "source_timeout": (
        0.5,
        "[s] a newest scan or odometry older than this (by this node's clock: sim time under "
        "a simulator) stops the robot, as Nav2's collision monitor does",
        (0.0, ANY),
    ),
    "lockstep": (
        False,
        "the simulator steps once per command (launch.py navigate and evaluate): a command "
        "is checked against the scan of its own step, held until that scan is in (at most "
        "hold_timeout), so that an episode does not depend on which of the controller's "
        "command and the simulator's scan reaches this node first",
    ),
    "hold_timeout": (
        1.0,
        "[s, wall] lockstep: a command held this long without its scan is checked against "
        "what there is",
        (0.0, ANY),
    ),
    **SENSOR_PARAMS,
    **FRAME_PARAMS,
    **STAMPED_PARAMS,
    **TRACKER_PARAMS,
    "turn_back_min_recede": (
        DEFAULTS.turn_back_min_recede,
        "only a mover moving away from the robot at least this fast [m/s] may turn back (the "
        "one it follows); -1: every mover",
    ),
}


class CollisionMonitorNode(ManagedNode):
    def __init__(self) -> None:
        super().__init__("collision_monitor")
        declare_parameters(self, PARAMS, live={"source_timeout": self.set_source_timeout})

    def configure(self) -> None:
        p = self.parameters_now(PARAMS)
        cfg = SafetyConfig(
            horizon=float(p["horizon"]),
            min_ttc=float(p["min_ttc"]),
            min_ttc_moving=float(p["min_ttc_moving"]),
            stop_distance=float(p["stop_distance"]),
            contact_distance=float(p["contact_distance"]),
            moving_margin=float(p["moving_margin"]),
            moving_margin_rate=float(p["moving_margin_rate"]),
            min_linear=float(p["min_linear"]),
            stuck_steps=int(p["stuck_steps"]),
            stuck_speed=float(p["stuck_speed"]),
            recovery_distance=float(p["recovery_distance"]),
            recovery_steps=int(p["recovery_steps"]),
            turn_back_ttc=float(p["turn_back_ttc"]),
            turn_back_min_recede=float(p["turn_back_min_recede"]),
        )
        tracking = tracker_config(p)
        self.layer = SafetyLayer(cfg, tracking)
        self.walls: WallDistance | None = None  # /map's, once in: clusters on it are no movers
        lag = int(p["scan_max_lag"])
        self.scan_age = ScanAge(max_lag=lag) if lag > 0 else None
        self.map_frame = "map"
        # where the LiDAR is on the robot: base -> the scan's frame
        self.tf = self.own(TfBuffer(self))
        self.base_frame = str(p["robot_base_frame"])
        self.lidar_frame: str | None = None  # the scan frame the layer has the pose of
        self.no_lidar = ""  # why the LiDAR's pose is not known ("" when it is)
        self.odom: StampHistory[Odometry] = StampHistory()
        self.tolerance_ns = int(float(p["transform_tolerance"]) * 1e9)
        self.set_source_timeout(p["source_timeout"])
        self.newest_scan = -1  # stamp [ns] of the newest scan, for the fail-safe stop
        self.stale_stops = 0  # commands of this episode stopped by it
        self.scan: LaserScan | None = None  # waiting for its odometry
        self.checked_stamp = None
        self.last_observed: tuple | None = None  # (stamp ns, what layer.observe took)
        self.compute: list[float] = []
        self.stopping = False  # the last command was stopped or reversed
        self.lockstep = bool(p["lockstep"])
        self.hold_timeout = float(p["hold_timeout"])
        self.held: tuple[Twist, float] | None = None  # a command waiting for its step's scan
        self.checked_ns = -1  # stamp of the scan the last command was checked against
        stamped = bool(p["enable_stamped_cmd_vel"])
        self.pub = CmdVelPublisher(self, "cmd_vel", stamped)
        self.pub_event = self.create_publisher(NavigationEvent, "navigation/events", 10)
        self.pub_state = self.create_publisher(SafetyState, "safety/state", 10)
        self.pub_stats = self.create_publisher(SafetyStats, "safety/stats", 10)
        latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)
        subscribe(self, LaserScan, "scan", self.on_scan, scan_qos(str(p["scan_qos"])))
        self.create_subscription(Odometry, "odom", self.on_odom, 10)
        subscribe_cmd_vel(self, "cmd_vel_nav", stamped, self.on_command)
        self.create_subscription(PoseStamped, "navigation/goal", self.on_goal, latched)
        self.create_subscription(EpisodeResult, "navigation/result", self.on_result, 10)
        if tracking.map_margin > 0:
            self.create_subscription(OccupancyGrid, "map", self.on_map, latched)
        self.diag.watch("scan", "odom", "cmd_vel_nav")
        if self.lockstep:
            steady = Clock(clock_type=ClockType.STEADY_TIME)
            self.create_timer(0.1, self.release_held, clock=steady)
        self.stale_reason = ""
        self.diag.add(lambda: (WARN if self.stale_reason else OK, self.stale_reason, {}))
        self.get_logger().info(
            f"horizon {cfg.horizon} s, min time to collision {cfg.min_ttc} s, "
            f"stop distance {cfg.stop_distance} m"
        )

    def on_goal(self, msg: PoseStamped) -> None:
        """A new goal starts the layer afresh, from the observation of the goal's time on: one
        that came before the goal (the navigator's goal follows an episode's first
        observation) is observed again."""
        self.layer.reset()
        self.stopping = False
        last = self.last_observed
        if last is not None and last[0] >= stamp_ns(msg.header.stamp):
            self.layer.observe(*last[1:])

    def on_result(self, msg: EpisodeResult) -> None:
        if self.last_observed is None or self.last_observed[0] <= stamp_ns(msg.header.stamp):
            # the episode's last observation and a command held for it go; one of the next
            # episode (when the result comes after its first scan) stays
            self.last_observed, self.held = None, None
        c = self.layer.counts
        stats = SafetyStats(header=msg.header, commands=sum(c.values()))
        stats.passed, stats.slowed = c[Decision.PASS], c[Decision.SLOWED]
        stats.steered = c[Decision.STEERED]
        stats.stopped = c[Decision.STOPPED] + self.stale_stops
        self.stale_stops = 0
        stats.compute_median = float(np.median(self.compute)) if self.compute else math.nan
        stats.compute_max = float(max(self.compute)) if self.compute else math.nan
        self.pub_stats.publish(stats)
        self.layer.reset()
        self.compute = []

    def on_map(self, msg: OccupancyGrid) -> None:
        self.walls = WallDistance(grid_from_msg(msg))
        self.map_frame = msg.header.frame_id or "map"
        self.get_logger().info(
            f"map in ('{self.map_frame}'): scan clusters within "
            f"{self.layer.tracker.cfg.map_margin} m of its walls are no movers"
        )

    def place_walls(self, odom: Odometry) -> None:
        """The map's walls in the odometry frame the tracker works in, at the scan's
        odometry (`map -> odom` from TF); without that transform, movers from the scan alone."""
        tracker = self.layer.tracker
        tracker.walls = None
        frame = odom.header.frame_id.lstrip("/")
        if self.walls is None or not frame:
            return
        try:
            at = self.tf.lookup(
                self.map_frame, frame, stamp_ns(odom.header.stamp), self.tolerance_ns * 1e-9
            )
        except TransformLookupError as e:
            self.get_logger().warning(f"movers from the scan alone: {e}", throttle_duration_sec=5.0)
            return
        tracker.walls, tracker.walls_pose = self.walls, (at.x, at.y, at.yaw)

    def on_odom(self, msg: Odometry) -> None:
        self.diag.seen("odom")
        self.odom.add(stamp_ns(msg.header.stamp), msg)
        self.observe()

    def on_scan(self, msg: LaserScan) -> None:
        self.diag.seen("scan")
        self.scan = msg
        self.newest_scan = max(self.newest_scan, stamp_ns(msg.header.stamp))
        self.observe()

    def observe(self, fallback: bool = False) -> None:
        """Feed the waiting scan to the tracker once the odometry nearest its stamp is in (or,
        with `fallback`, the newest odometry there is)."""
        if self.scan is None:
            return
        paired = self.odom.nearest(stamp_ns(self.scan.header.stamp), self.tolerance_ns)
        if paired is None and fallback:
            paired = self.odom.newest()
        if paired is None:
            return
        s = self.scan
        if not self.knows_lidar(paired[1].child_frame_id or self.base_frame, s.header.frame_id):
            return
        self.place_walls(paired[1])
        pose = odom_pose(paired[1])
        t = stamp_ns(s.header.stamp) * 1e-9
        ranges, increment = scan_ranges(s)
        seen_from = None
        tracker = self.layer.tracker
        if self.scan_age is not None and tracker.walls is not None:
            older = self.odom.back_from(paired[0], self.scan_age.max_lag)
            back = [(k, odom_pose(m)) for k, m in older]
            k, seen_from = self.scan_age.pick(
                back, self.layer.lidar, ranges, increment, tracker.walls, tracker.walls_pose
            )
            t = k * 1e-9
            if news := self.scan_age.news():
                self.get_logger().info(news)
        observation = (t, pose, ranges, increment, seen_from)
        self.layer.observe(*observation)
        self.last_observed = (stamp_ns(s.header.stamp), *observation)
        self.checked_stamp, self.scan = s.header.stamp, None
        if self.held is not None:  # the command of this step came first: check it now
            self.check_held()

    def knows_lidar(self, base: str, frame: str) -> bool:
        """The LiDAR's pose on the robot from TF (static: looked up once per scan frame);
        until it is known no scan is read and every command is stopped (fail safe)."""
        if frame == self.lidar_frame:
            return True
        at = self.tf.sensor_pose(base, frame)
        if at is None:
            self.no_lidar = f"no transform {base} -> {frame or '(empty frame_id)'} yet"
            return False
        self.layer.set_lidar(at.x, at.y, at.yaw)
        self.lidar_frame, self.no_lidar = frame, ""
        return True

    def on_command(self, msg: Twist) -> None:
        self.diag.seen("cmd_vel_nav")
        self.observe(fallback=True)
        newest = self.last_observed[0] if self.last_observed is not None else -1
        if self.lockstep and newest <= self.checked_ns:
            self.held = (msg, time.monotonic())  # its step's scan has not reached us yet
            return
        self.check_command(msg)

    def release_held(self) -> None:
        """Lockstep: a command whose scan never came is checked against what there is."""
        if self.held is not None and time.monotonic() - self.held[1] > self.hold_timeout:
            self.get_logger().warning(
                f"a command waited {self.hold_timeout:g} s for its step's scan: checked "
                "against the newest there is"
            )
            self.check_held()

    def check_held(self) -> None:
        held, self.held = self.held, None
        self.check_command(held[0])

    def check_command(self, msg: Twist) -> None:
        t0 = time.perf_counter()
        if self.last_observed is not None:
            self.checked_ns = self.last_observed[0]
        v, w = msg.linear.x, msg.angular.z
        if not (math.isfinite(v) and math.isfinite(w)):
            self.get_logger().warning(f"/cmd_vel_nav ({v}, {w}) is not finite: sending a stop")
            v, w = 0.0, 0.0
        out = self.layer.check(v, w)
        stale = self.stale_reason = self.stale_source()
        if stale:
            out = replace(out, v=0.0, w=0.0, decision=Decision.STOPPED, ttc_out=math.inf)
            self.stale_stops += 1
            self.get_logger().warning(f"stopping the robot: {stale}", throttle_duration_sec=2.0)
        self.pub.publish(out.v, out.w, self.checked_stamp)
        self.compute.append(time.perf_counter() - t0)
        state = SafetyState(decision=int(out.decision), v_in=v, w_in=w, v_out=out.v, w_out=out.w)
        state.reason = stale
        if self.checked_stamp is not None:
            state.header.stamp = self.checked_stamp
        state.header.frame_id = "base_footprint"
        state.ttc_in, state.ttc_out, state.clearance = out.ttc, out.ttc_out, out.clearance
        state.tracks = len(self.layer.moving)
        self.pub_state.publish(state)
        stopping = out.decision == Decision.STOPPED or out.v < 0.0
        if stopping and not self.stopping:
            self.publish_event(NavigationEvent.REVERSE if out.v < 0.0 else NavigationEvent.STOP)
        self.stopping = stopping

    def publish_event(self, event: int) -> None:
        msg = NavigationEvent(event=event)
        if self.checked_stamp is not None:
            msg.header.stamp = self.checked_stamp
        newest = self.odom.newest()
        if newest is not None:
            msg.header.frame_id = newest[1].header.frame_id
            msg.position = newest[1].pose.pose.position
        self.pub_event.publish(msg)

    def set_source_timeout(self, seconds: object) -> None:
        self.source_timeout_ns = int(nonnegative(seconds) * 1e9)

    def stale_source(self) -> str:
        """Why the sources cannot be trusted now ("" when they can)."""
        if self.no_lidar:
            return self.no_lidar
        now = self.get_clock().now().nanoseconds
        newest_odom = self.odom.newest()
        for name, stamp in (("scan", self.newest_scan),
                            ("odom", newest_odom[0] if newest_odom else -1)):  # fmt: skip
            if stamp < 0:
                return f"no message on '{self.resolve_topic_name(name)}' yet"
            if now - stamp > self.source_timeout_ns:
                return (
                    f"the newest on '{self.resolve_topic_name(name)}' is "
                    f"{(now - stamp) * 1e-9:.2f} s old "
                    f"(source_timeout {self.source_timeout_ns * 1e-9:g} s)"
                )
        return ""


def main(argv: list[str] | None = None) -> int:
    return run_node("collision_monitor", CollisionMonitorNode, argv)


if __name__ == "__main__":
    sys.exit(main())
