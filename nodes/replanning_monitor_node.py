#!/usr/bin/env python3
"""Re-planning monitor: keeps /global_costmap and asks /plan_path for a new route when needed.

/map plus the obstacles the scan sees (marked at the hits, cleared along the beams,
so moving obstacles leave no trail; with `track_moving` the hits of a scan cluster that
the obstacle tracker sees moving are not marked at all, so a passing cylinder does not
wall off the route) is the costmap; it is published on
/global_costmap, which the planner plans on. On every scan the monitor checks the
re-plan triggers (design section 4, paper section 3.5): a new goal (/goal_pose, which
the simulator sends at each episode start), no plan, the robot off the plan by more
than `max_deviation`, or the rest of the plan blocked by a seen obstacle. It then
calls /plan_path from the robot's current pose. When a re-plan finds nothing, the
last plan stays in force (the planner answers a re-plan within its short
`replan_timeout`, so the chain is not held); only when a goal has no plan at all does
the monitor publish a plan that is only the goal (the controller heads for it). Either
way it tries again after `replan_interval`. Re-plans per episode go to /navigation/replans and
the planner's wall time per call to /navigation/planning_time; when an episode ends, its
account (calls, failed calls, re-plans, time per call) goes to /navigation/planning_stats.

After each scan it publishes /navigation/monitor_tick (std_msgs/Header, the scan's
stamp; frame_id "replanned" when a new plan was made for it), only once any re-plan
it asked for is answered. A sub-goal manager with `wait_for_monitor` answers an /odom
only after its tick, so in lockstep a box seen at step t is in the plan at step t. A call
with no answer in `plan_call_timeout` wall seconds (a hung planner, a lost answer) counts
as a plan not found, so the ticks, and a lockstep chain, go on.

Poses come from TF (`hybridnav_ros.tf_buffer`): the robot's in the map's frame is its
odometry brought over by `map -> odom` at the odometry's stamp, and the LiDAR's on the
robot is `base_footprint -> <the scan's frame_id>` (REP 105); without them it waits and
says which transform is missing.
"""

from __future__ import annotations

import math
import sys
import time
from collections import Counter

import numpy as np
from geometry_msgs.msg import PoseStamped
from hybridnav_msgs.msg import EpisodeResult, PlanningStats
from nav_msgs.msg import OccupancyGrid, Odometry, Path
from nav_msgs.srv import GetPlan
from rclpy.clock import Clock, ClockType
from rclpy.qos import DurabilityPolicy, QoSProfile
from sensor_msgs.msg import LaserScan
from std_msgs.msg import Float64, Header, UInt32

from hybridnav.planning.costmap import Costmap, CostmapConfig
from hybridnav.planning.obstacle_tracker import ObstacleTracker
from hybridnav.planning.scan_age import ScanAge
from hybridnav.planning.subgoals import ReplanTriggers
from hybridnav.planning.wall_distance import WallDistance
from hybridnav.task.stamp_history import StampHistory
from hybridnav.task.transform_tree import Transform2D
from hybridnav_ros.conversions import (
    grid_from_msg,
    grid_message,
    ns_time,
    scan_ranges,
    stamp_ns,
    yaw_quaternion,
)
from hybridnav_ros.diagnostics import OK
from hybridnav_ros.lifecycle import ManagedNode
from hybridnav_ros.node_main import run_node
from hybridnav_ros.parameters import (
    FRAME_PARAMS,
    SENSOR_PARAMS,
    TRACKER_PARAMS,
    declare_parameters,
    tracker_config,
)
from hybridnav_ros.qos import scan_qos, subscribe
from hybridnav_ros.tf_buffer import TfBuffer

PARAMS: dict[str, tuple] = {
    "max_deviation": (0.5, "re-plan when the robot is farther than this [m] from the plan"),
    "inflation_radius": (0.35, "costmap inflation [m]; must exceed the 0.2 m collision rule"),
    "mark_max_range": (3.0, "scan hits closer than this [m] mark obstacles"),
    "static_margin": (
        CostmapConfig.static_margin,
        "scan hits this near /map's obstacles [m] are the map seen again and mark nothing (a "
        "shelf's face marked a hair outside it blocked plans along the aisle); 0: they mark",
    ),
    "replan_interval": (1.0, "least sim time [s] between two re-plans (a new goal waits not)"),
    "costmap_period": (0.5, "sim time [s] between /global_costmap updates"),
    "plan_call_timeout": (
        10.0,
        "wall seconds a /plan_path call may take; then it counts as a failed plan and the chain "
        "goes on (a hung planner or a lost answer would stop a lockstep chain for good); keep "
        "it well above the planner's planning_timeout",
    ),
    "track_moving": (
        False,
        "follow small scan clusters from scan to scan and leave those that move unmarked "
        "(off: alone it routes through the cylinders' ring; see NOTES.md)",
    ),
    **SENSOR_PARAMS,
    **FRAME_PARAMS,
    **TRACKER_PARAMS,
}


class ReplanningMonitorNode(ManagedNode):
    def __init__(self) -> None:
        super().__init__("replanning_monitor")
        declare_parameters(self, PARAMS)

    def configure(self) -> None:
        p = self.parameters_now(PARAMS)
        self.cm_cfg = CostmapConfig(
            inflation_radius=float(p["inflation_radius"]),
            mark_max_range=float(p["mark_max_range"]),
            static_margin=float(p["static_margin"]),
        )
        # scan marks lie within mark_max_range of the LiDAR: farther path cannot become blocked
        self.triggers = ReplanTriggers(
            max_deviation=float(p["max_deviation"]),
            check_radius=float(p["mark_max_range"]) + float(p["inflation_radius"]) + 0.5,
            interval=float(p["replan_interval"]),
        )
        self.costmap_period = float(p["costmap_period"])
        self.tracker = ObstacleTracker(tracker_config(p)) if bool(p["track_moving"]) else None
        lag = int(p["scan_max_lag"])
        self.scan_age = ScanAge(max_lag=lag) if lag > 0 else None
        self.walls: WallDistance | None = None  # /map's: where the scans fit
        self.costmap: Costmap | None = None
        self.frame = "map"
        self.odom: Odometry | None = None  # the newest
        self.odoms: StampHistory[Odometry] = StampHistory()
        self.tf = self.own(TfBuffer(self))
        self.base_frame = str(p["robot_base_frame"])
        self.tolerance = float(p["transform_tolerance"])
        self.tolerance_ns = int(float(p["transform_tolerance"]) * 1e9)
        self.goal: tuple[float, float] | None = None
        self.goal_stamp = -1  # ns
        self.ended_at = -1  # stamp [ns] of the last episode result: older goals are stale
        # the /goal_pose (position, stamp) of the last request: a new message is a new goal,
        # even at the same place
        self.planned_goal: tuple[tuple[float, float], int] | None = None
        self.path: list[tuple[float, float]] = []
        self.progress = 0
        self.pending = None  # the /plan_path future in flight
        self.pending_since = 0.0  # its perf_counter time
        self.call_timeout = float(p["plan_call_timeout"])
        self.last_request = -math.inf  # sim time [s]
        self.last_costmap = -math.inf
        self.replans = 0  # this episode, after its first plan
        self.reasons: Counter[str] = Counter()  # why this episode's re-plans were asked for
        self.failed = 0  # plan calls of this episode that found no path
        self.call_times: list[float] = []  # wall time of each plan call of this episode
        self.call_stamps: list[float] = []  # sim time of each, from the /odom it planned from
        self.failed_time = 0.0
        self.untold: list[int] = []  # scan stamps whose tick waits for the plan in flight
        # the newest scan that came before any goal: a goal that arrives after the first
        # observation (the navigator's, in lockstep) is planned from that scan, marked first
        self.goalless_scan: LaserScan | None = None

        latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.create_subscription(OccupancyGrid, "map", self.on_map, latched)
        self.create_subscription(PoseStamped, "navigation/goal", self.on_goal, latched)
        self.create_subscription(Header, "navigation/goal_ended", self.on_goal_ended, 10)
        self.create_subscription(Path, "global_plan", self.on_plan, latched)
        self.create_subscription(Odometry, "odom", self.on_odom, 10)
        subscribe(self, LaserScan, "scan", self.on_scan, scan_qos(str(p["scan_qos"])))
        self.create_subscription(EpisodeResult, "navigation/result", self.on_result, 10)
        self.pub_costmap = self.create_publisher(OccupancyGrid, "global_costmap", latched)
        self.pub_plan = self.create_publisher(Path, "global_plan", latched)
        self.pub_replans = self.create_publisher(UInt32, "navigation/replans", 10)
        self.pub_time = self.create_publisher(Float64, "navigation/planning_time", 10)
        self.pub_tick = self.create_publisher(Header, "navigation/monitor_tick", 10)
        self.pub_stats = self.create_publisher(PlanningStats, "navigation/planning_stats", 10)
        self.client = self.create_client(GetPlan, "plan_path")
        # wall clock: in lockstep sim time stands still while a call is in flight
        self.create_timer(0.2, self.check_call, clock=Clock(clock_type=ClockType.STEADY_TIME))
        self.diag.watch("scan", "odom")
        self.diag.add(lambda: (OK, "", {"goal": self.goal or "none", "plan calls": len(
            self.call_times), "waiting for a plan": self.pending is not None}))  # fmt: skip

    # -- inputs ----------------------------------------------------------------------------
    def on_map(self, msg: OccupancyGrid) -> None:
        self.frame = msg.header.frame_id or "map"
        self.costmap = Costmap(grid_from_msg(msg), self.cm_cfg)
        self.walls = WallDistance(self.costmap.static)
        if self.tracker is not None:  # a cluster on the map's walls is marked, never a mover
            self.tracker.walls = self.walls
        self.publish_costmap(msg.header.stamp)

    def on_goal(self, msg: PoseStamped) -> None:
        if msg.header.frame_id not in ("", self.frame):
            self.get_logger().warning(
                f"/navigation/goal in frame '{msg.header.frame_id}' ignored: only "
                f"'{self.frame}' is known"
            )
            return
        x, y = msg.pose.position.x, msg.pose.position.y
        if not (math.isfinite(x) and math.isfinite(y)):
            self.get_logger().warning(f"/navigation/goal ({x}, {y}) ignored: not finite")
            return
        stamp = stamp_ns(msg.header.stamp)
        if stamp <= self.ended_at:
            return  # the goal of an episode that has ended
        self.goal, self.goal_stamp = (x, y), stamp
        if self.tracker is not None:
            self.tracker.reset()
        # the account is per goal
        self.call_times, self.call_stamps, self.failed, self.failed_time = [], [], 0, 0.0
        odom, scan, self.goalless_scan = self.odom, self.goalless_scan, None
        if scan is not None and stamp_ns(scan.header.stamp) >= stamp and self.pending is None:
            self.process_scan(scan)  # marks it, then plans for the goal from it
            if self.pending is not None:
                return
        if odom is not None and stamp_ns(odom.header.stamp) >= stamp and self.pending is None:
            self.request_plan(odom, "new goal", stamp * 1e-9)

    def on_plan(self, msg: Path) -> None:
        self.path = [(p.pose.position.x, p.pose.position.y) for p in msg.poses]
        self.progress = 0

    def on_odom(self, msg: Odometry) -> None:
        self.diag.seen("odom")
        self.odom = msg
        self.odoms.add(stamp_ns(msg.header.stamp), msg)

    def on_result(self, msg: EpisodeResult) -> None:
        """Episode over: report its planning, forget its obstacles, plan and count; the next goal
        starts afresh."""
        self.pub_stats.publish(
            PlanningStats(
                header=msg.header, calls=len(self.call_times), failed=self.failed,
                replans=self.replans, time_per_call=self.call_times, failed_time=self.failed_time,
                call_stamps=self.call_stamps,
            )
        )  # fmt: skip
        if self.reasons:
            why = ", ".join(f"{n} {r}" for r, n in self.reasons.most_common())
            self.get_logger().info(f"episode over: {self.replans} re-plan(s), asked for: {why}")
        self.call_times, self.call_stamps, self.failed_time = [], [], 0.0
        self.forget(stamp_ns(msg.header.stamp))

    def on_goal_ended(self, msg: Header) -> None:
        """The navigator finished, cancelled or replaced the goal: stop planning for it."""
        self.forget(stamp_ns(msg.stamp))

    def forget(self, stamp: int) -> None:
        if self.costmap is not None:
            self.costmap.clear_marks()
        self.path, self.planned_goal, self.replans, self.failed = [], None, 0, 0
        self.reasons.clear()
        self.goal, self.ended_at = None, max(self.ended_at, stamp)

    # -- the work --------------------------------------------------------------------------
    def publish_costmap(self, stamp) -> None:
        self.pub_costmap.publish(grid_message(self.costmap.as_grid(), self.frame, stamp))

    def tick(self, stamp: int, replanned: bool) -> None:
        h = Header(frame_id="replanned" if replanned else "")
        h.stamp = ns_time(stamp)
        self.pub_tick.publish(h)

    def on_scan(self, msg: LaserScan) -> None:
        self.diag.seen("scan")
        stamp = stamp_ns(msg.header.stamp)
        self.untold.append(stamp)
        self.process_scan(msg)
        if self.pending is None:  # else the plan in flight tells them
            for s in self.untold:
                self.tick(s, False)
            self.untold = []

    def process_scan(self, msg: LaserScan) -> None:
        if self.goal is None:
            self.goalless_scan = msg
        # the odometry nearest the scan (a simulator publishes a step's /odom just before its
        # /scan, with the same stamp; real drivers stamp each their own way)
        paired = self.odoms.nearest(stamp_ns(msg.header.stamp), self.tolerance_ns)
        if self.costmap is None or paired is None or self.goal is None:
            return
        odom = paired[1]
        pose = self.tf.robot_pose(self.frame, odom, self.tolerance)
        lidar = self.tf.sensor_pose(odom.child_frame_id or self.base_frame, msg.header.frame_id)
        if pose is None or lidar is None:
            return
        ranges, increment = scan_ranges(msg)
        t = stamp_ns(msg.header.stamp) * 1e-9
        x, y, yaw = seen = pose  # where the scan was measured from: marked from there
        if self.scan_age is not None and self.walls is not None:
            back = []
            for k, m in self.odoms.back_from(paired[0], self.scan_age.max_lag):
                p = self.tf.robot_pose(self.frame, m, self.tolerance)
                if p is None:
                    break
                back.append((k, p))
            k, seen = self.scan_age.pick(
                back, (lidar.x, lidar.y, lidar.yaw), ranges, increment, self.walls
            )
            x, y, yaw, t = *seen, k * 1e-9
            if news := self.scan_age.news():
                self.get_logger().info(news)
        unmarked = None
        if self.tracker is not None:
            at = Transform2D(x, y, yaw).compose(lidar)  # the LiDAR's pose in the map
            self.tracker.update(t, (at.x, at.y, at.yaw), ranges, increment)
            unmarked = np.zeros(len(ranges), bool)
            for _, beams in self.tracker.moving_beams():
                unmarked[beams] = True
        self.costmap.update_from_scan(
            x, y, yaw, ranges, lidar.yaw, increment, (lidar.x, lidar.y), unmarked
        )
        now = stamp_ns(msg.header.stamp) * 1e-9
        if now - self.last_costmap >= self.costmap_period:
            self.publish_costmap(msg.header.stamp)
            self.last_costmap = now
        if self.pending is not None or stamp_ns(odom.header.stamp) < self.goal_stamp:
            return
        reason = self.reason_to_plan(pose[:2], now)
        if reason is not None:
            self.request_plan(odom, reason, now, pose)

    def reason_to_plan(self, robot: tuple[float, float], now: float) -> str | None:
        if self.planned_goal != (self.goal, self.goal_stamp):
            return "new goal"
        reason, self.progress = self.triggers.due(
            robot, self.path, self.progress, self.costmap, now - self.last_request
        )
        return reason

    def request_plan(
        self, odom: Odometry, reason: str, now: float, pose: tuple | None = None
    ) -> None:
        """Plan from the robot's pose in the map's frame at `odom` (`pose`, when known)."""
        if not self.client.service_is_ready() or self.costmap is None:
            self.get_logger().warning(f"cannot plan ({reason}): no /plan_path or /map yet")
            return
        pose = pose or self.tf.robot_pose(self.frame, odom, self.tolerance)
        if pose is None:
            return
        self.publish_costmap(odom.header.stamp)  # plan on what the monitor knows now
        self.last_costmap = now
        req = GetPlan.Request()
        req.start.header.frame_id = req.goal.header.frame_id = self.frame
        req.start.header.stamp = req.goal.header.stamp = odom.header.stamp
        req.start.pose.position.x, req.start.pose.position.y = pose[0], pose[1]
        req.start.pose.orientation = yaw_quaternion(pose[2])
        req.goal.pose.position.x, req.goal.pose.position.y = self.goal
        req.goal.pose.orientation.w = 1.0
        first = reason == "new goal"
        if first:
            self.replans = 0
            self.reasons.clear()
        else:
            self.reasons[reason] += 1
        self.planned_goal, self.last_request = (self.goal, self.goal_stamp), now
        t0 = self.pending_since = time.perf_counter()
        self.pending = self.client.call_async(req)
        self.pending.add_done_callback(lambda f: self.on_planned(f, reason, first, t0, req))

    def check_call(self) -> None:
        """Give up a call in flight for longer than plan_call_timeout: cancelled, it ends in
        on_planned as a plan not found (the last plan stays in force, or the goal alone)."""
        future = self.pending
        if future is None or time.perf_counter() - self.pending_since < self.call_timeout:
            return
        self.get_logger().warning(
            f"/plan_path gave no answer in {self.call_timeout:g} s (plan_call_timeout): "
            "counted as a failed plan"
        )
        self.client.remove_pending_request(future)
        future.cancel()

    def on_planned(self, future, reason: str, first: bool, t0: float, req) -> None:
        self.pending = None
        replanned = True
        try:
            replanned = self.handle_plan(future, reason, first, t0, req)
        finally:
            if self.pending is None:
                # the plan is stamped with its request's odometry: a later stamp (in real
                # time scans come while a plan is in flight) needs no newer plan than that
                asked = stamp_ns(req.start.header.stamp)
                for s in self.untold:
                    self.tick(s, replanned and s <= asked)
                self.untold = []

    def handle_plan(self, future, reason: str, first: bool, t0: float, req) -> bool:
        """True when a new plan is in force (the planner's, or the goal-only fallback)."""
        goal = (req.goal.pose.position.x, req.goal.pose.position.y)
        if goal != self.goal:
            # a goal came while this plan was in flight: plan for it now, from the newest /odom
            # (in lockstep no new scan comes before the episode's first sub-goal)
            odom = self.odom
            ready = self.goal is not None and odom is not None
            if ready and stamp_ns(odom.header.stamp) >= self.goal_stamp:
                self.request_plan(odom, "new goal", stamp_ns(odom.header.stamp) * 1e-9)
            return False
        took = time.perf_counter() - t0
        self.pub_time.publish(Float64(data=took))
        self.call_times.append(took)
        self.call_stamps.append(stamp_ns(req.start.header.stamp) * 1e-9)
        if not first:
            self.replans += 1
            self.pub_replans.publish(UInt32(data=self.replans))
        res = future.result()
        if res is not None and res.plan.poses:
            self.get_logger().debug(f"planned ({reason}): {len(res.plan.poses)} waypoints")
            return True  # the planner publishes /global_plan itself
        self.failed += 1
        self.failed_time += took
        if self.path and not first:
            self.get_logger().debug(f"no plan ({reason}): the last plan stays in force")
            return False
        self.get_logger().warning(f"no plan ({reason}): heading straight for the goal for now")
        fallback = Path()
        fallback.header = req.goal.header
        fallback.poses = [req.goal]
        self.pub_plan.publish(fallback)
        return True


def main(argv: list[str] | None = None) -> int:
    return run_node("replanning_monitor", ReplanningMonitorNode, argv)


if __name__ == "__main__":
    sys.exit(main())
