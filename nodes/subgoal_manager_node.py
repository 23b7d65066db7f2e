#!/usr/bin/env python3
"""Sub-goal manager: /global_plan + /odom -> /subgoal (hybridnav_msgs/SubGoal) every period.

Publishes one sub-goal per /odom message (each control period in lockstep),
stamped with that odometry's stamp, so a consumer can match it to the scan of
the same step. Once a goal (`/navigation/goal`) is known, only a plan that ends at that goal
is used: an /odom that arrives before the new episode's plan is held and
answered when the plan comes, never with the previous episode's plan.

With `mover_horizon` > 0 it also follows the scan's moving clusters (the same
`ObstacleTracker` as the re-planning and collision monitors, from /scan alone) and
passes over a waypoint whose segment crosses a mover's path within that horizon
(`SubGoalSelector`); each scan is seen from the odometry nearest its stamp within
`transform_tolerance`; a cluster on /map's walls is never a mover (`track_map_margin`).
An /odom is answered with the tracks of the scans before it
(lockstep publishes a step's /odom just before its /scan, and with `wait_for_monitor`
the answer waits for the monitor's tick of a scan at most `transform_tolerance` older
than the odometry: the scan of the same step).

With `yield_horizon` > 0 a sub-goal also says `wait` while the robot, driven along the
plan at `yield_speed`, would meet a tracked mover within that horizon and its own spot is
clear of it (`hybridnav.planning.yielding.YieldRule`), and with `yield_room` > 0 only for a
meeting within that distance of a wall or still obstacle of /map: the controller then stops.
With `yield_refuge` > 0, where the robot's own spot is in the mover's way, the sub-goal is
first the way to a spot at most that far along it to step aside to, round corners and
through doors (no `wait`), then the wait there.
The robot's pose in the plan's frame is its odometry brought over by TF (`map -> odom`
at the odometry's stamp), the LiDAR's on the robot `base_footprint -> <the scan's
frame_id>` (`hybridnav_ros.tf_buffer`). The first sub-goal of each wait also goes out as
a YIELD on /navigation/events (hybridnav_msgs/NavigationEvent: a recovery, for the
navigator's feedback).
"""

from __future__ import annotations

import math
import sys

from geometry_msgs.msg import PoseStamped
from hybridnav_msgs.msg import EpisodeResult, NavigationEvent, SubGoal
from nav_msgs.msg import OccupancyGrid, Odometry, Path
from rclpy.clock import Clock, ClockType
from rclpy.qos import DurabilityPolicy, QoSProfile
from sensor_msgs.msg import LaserScan
from std_msgs.msg import Header

from hybridnav.planning.costmap import Costmap, CostmapConfig
from hybridnav.planning.obstacle_tracker import ObstacleTracker
from hybridnav.planning.scan_age import ScanAge
from hybridnav.planning.subgoals import SubGoalSelector
from hybridnav.planning.wall_distance import WallDistance
from hybridnav.planning.yielding import YieldRule
from hybridnav.task.observation import relative_target
from hybridnav.task.stamp_history import StampHistory
from hybridnav.task.transform_tree import Transform2D
from hybridnav_ros.conversions import (
    costmap_from_msg,
    grid_from_msg,
    scan_ranges,
    stamp_ns,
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
    "lookahead": (1.5, "farthest distance [m] of a sub-goal along the plan"),
    "reached_distance": (0.3, "a waypoint this close [m] counts as passed"),
    "goal_tolerance": (0.05, "a plan ending this close [m] to the goal is a plan for it"),
    "inflation_radius": (0.35, "inflation [m] of /map for line of sight (until /global_costmap)"),
    "mover_horizon": (
        0.0,
        "[s] keep the robot -> sub-goal segment off movers' paths this far ahead (0: off)",
    ),
    "mover_clearance": (0.3, "[m] the least distance from a mover's edge along its path"),
    "yield_horizon": (
        0.0,
        "[s] wait while going on along the plan would meet a mover this soon (0: never wait)",
    ),
    "yield_speed": (YieldRule.speed, "[m/s] the robot's assumed progress along the plan"),
    "yield_clearance": (YieldRule.clearance, "[m] from a mover's edge along the way ahead"),
    "yield_wait_clearance": (
        YieldRule.wait_clearance,
        "[m] from a mover's edge to where the robot may wait",
    ),
    "yield_max_wait": (YieldRule.max_wait, "[s] the longest wait, then as long without one"),
    "yield_room": (
        YieldRule.room,
        "[m] wait only for a meeting this near a wall of /map, a passage too narrow to share "
        "(0: anywhere)",
    ),
    "yield_refuge": (
        YieldRule.refuge_radius,
        "[m] where the robot's own spot is in the mover's path, step aside first to a safe "
        "spot at most this far along the way there (0: never)",
    ),
    "wait_for_monitor": (
        False,
        "answer an /odom only after the re-planning monitor's tick for it (and the plan it made)",
    ),
    **SENSOR_PARAMS,
    **FRAME_PARAMS,
    **TRACKER_PARAMS,
}


class SubGoalManagerNode(ManagedNode):
    def __init__(self) -> None:
        super().__init__("subgoal_manager")
        declare_parameters(self, PARAMS)

    def configure(self) -> None:
        p = self.parameters_now(PARAMS)
        self.selector = SubGoalSelector(
            lookahead=float(p["lookahead"]),
            reached=float(p["reached_distance"]),
            mover_horizon=float(p["mover_horizon"]),
            mover_clearance=float(p["mover_clearance"]),
        )
        self.yielding = YieldRule(
            horizon=float(p["yield_horizon"]),
            speed=float(p["yield_speed"]),
            clearance=float(p["yield_clearance"]),
            wait_clearance=float(p["yield_wait_clearance"]),
            max_wait=float(p["yield_max_wait"]),
            room=float(p["yield_room"]),
            refuge_radius=float(p["yield_refuge"]),
        )
        self.walls: WallDistance | None = None  # from /map: the yield rule's and the tracker's
        tracked = self.selector.mover_horizon > 0 or self.yielding.horizon > 0
        self.tracker = ObstacleTracker(tracker_config(p)) if tracked else None
        lag = int(p["scan_max_lag"])
        self.scan_age = ScanAge(max_lag=lag) if lag > 0 and self.tracker is not None else None
        self.tolerance_ns = int(float(p["transform_tolerance"]) * 1e9)
        self.poses: StampHistory[tuple[float, float, float]] = StampHistory()  # x, y, yaw
        self.tf = self.own(TfBuffer(self))
        self.base_frame = str(p["robot_base_frame"])
        self.transform_tolerance = float(p["transform_tolerance"])
        # this episode's sub-goals, those held back, and those that said wait
        self.held_back = self.answered = self.waits = 0
        self.tolerance = float(p["goal_tolerance"])
        self.inflation = float(p["inflation_radius"])
        self.frame = "map"
        self.goal: tuple[float, float] | None = None
        self.plan_end: tuple[float, float] | None = None
        # the newest /odom not answered yet (no current plan, the monitor's tick or the
        # `map -> odom` transform not come yet: a localiser behind on a loaded machine, a
        # /tf message lost). It is answered when what it waits for comes, and tried again
        # every 50 ms of wall time until then or until a newer /odom replaces it, so that a
        # lockstep chain, which steps only once this step is answered, never waits for an
        # answer that nothing will ask for again
        self.held: Odometry | None = None
        steady = Clock(clock_type=ClockType.STEADY_TIME)
        self.create_timer(0.05, self.retry_held, clock=steady)
        self.costmap: Costmap | None = None  # line of sight for sub-goals
        self.from_costmap = False
        self.ended_at: int | None = None  # stamp [ns] of the last episode result
        self.goal_stamp = -1  # an /odom older than the goal belongs to an earlier episode
        self.wait_for_monitor = bool(p["wait_for_monitor"])
        self.ticked = -1  # newest stamp the monitor has processed
        self.plan_stamp = -1  # stamp of the plan in use
        self.plan_needed = -1  # the monitor re-planned at this stamp: need a plan this new
        latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.create_subscription(Path, "global_plan", self.on_plan, latched)
        self.create_subscription(PoseStamped, "navigation/goal", self.on_goal, latched)
        self.create_subscription(Header, "navigation/goal_ended", self.on_goal_ended, 10)
        self.create_subscription(OccupancyGrid, "map", self.on_map, latched)
        self.create_subscription(OccupancyGrid, "global_costmap", self.on_costmap, latched)
        self.create_subscription(Odometry, "odom", self.on_odom, 10)
        self.create_subscription(EpisodeResult, "navigation/result", self.on_result, 10)
        self.create_subscription(Header, "navigation/monitor_tick", self.on_tick, 10)
        if self.tracker is not None:
            subscribe(self, LaserScan, "scan", self.on_scan, scan_qos(str(p["scan_qos"])))
        self.pub = self.create_publisher(SubGoal, "subgoal", 10)
        self.pub_event = self.create_publisher(NavigationEvent, "navigation/events", 10)
        self.waiting = False  # the last sub-goal said wait
        self.diag.watch("odom", *(["scan"] if self.tracker is not None else []))
        self.diag.add(lambda: (OK, "", {"goal": self.goal or "none", "waiting": self.waiting}))

    def on_scan(self, msg: LaserScan) -> None:
        """Track movers from the scan, seen from the LiDAR at the odometry nearest its stamp."""
        self.diag.seen("scan")
        stamp = stamp_ns(msg.header.stamp)
        paired = self.poses.nearest(stamp, self.tolerance_ns)
        if self.tracker is None or paired is None:
            return
        lidar = self.tf.sensor_pose(self.base_frame, msg.header.frame_id)
        if lidar is None:
            return
        ranges, increment = scan_ranges(msg)
        at = Transform2D(*paired[1]).compose(lidar)  # the LiDAR's pose in the map
        if self.scan_age is not None and self.walls is not None:
            back = self.poses.back_from(paired[0], self.scan_age.max_lag)
            lidar_pose = (lidar.x, lidar.y, lidar.yaw)
            stamp, pose = self.scan_age.pick(back, lidar_pose, ranges, increment, self.walls)
            at = Transform2D(*pose).compose(lidar)
            if news := self.scan_age.news():
                self.get_logger().info(news)
        self.tracker.update(stamp * 1e-9, (at.x, at.y, at.yaw), ranges, increment)

    def on_map(self, msg: OccupancyGrid) -> None:
        if self.tracker is not None:  # the yield rule's `room` and `refuge_radius` too
            self.walls = WallDistance(grid_from_msg(msg))
            self.tracker.walls = self.walls
        if not self.from_costmap:
            cfg = CostmapConfig(inflation_radius=self.inflation)
            self.costmap = Costmap(grid_from_msg(msg), cfg)

    def on_costmap(self, msg: OccupancyGrid) -> None:
        self.costmap, _ = costmap_from_msg(msg)
        self.from_costmap = True

    def on_tick(self, msg: Header) -> None:
        stamp = stamp_ns(msg.stamp)
        self.ticked = max(self.ticked, stamp)
        if msg.frame_id == "replanned":
            self.plan_needed = max(self.plan_needed, stamp)
        self.retry_held()

    def plan_is_current(self) -> bool:
        if self.plan_end is None or self.plan_stamp < self.plan_needed:
            return False
        if self.goal is None:  # no goal known: any plan, unless an episode ended since
            return self.ended_at is None
        return math.dist(self.plan_end, self.goal) <= self.tolerance

    def on_result(self, msg: EpisodeResult) -> None:
        """Episode over: wait for the next episode's goal and its plan."""
        self.end_goal(stamp_ns(msg.header.stamp))

    def on_goal_ended(self, msg: Header) -> None:
        """The navigator finished, cancelled or replaced the goal."""
        self.end_goal(stamp_ns(msg.stamp))

    def end_goal(self, stamp: int) -> None:
        self.goal, self.plan_end = None, None
        self.ended_at = max(self.ended_at or -1, stamp)
        self.yielding.reset()
        self.waiting = False
        if self.tracker is not None:
            self.tracker.reset()
            self.get_logger().info(
                f"episode over: {self.held_back} of {self.answered} sub-goals held back short "
                f"of a mover's path, {self.waits} said wait"
            )
            self.held_back = self.answered = self.waits = 0

    def on_goal(self, msg: PoseStamped) -> None:
        if self.ended_at is not None and stamp_ns(msg.header.stamp) <= self.ended_at:
            return  # the goal of an episode that has ended
        self.goal = (msg.pose.position.x, msg.pose.position.y)
        self.goal_stamp = stamp_ns(msg.header.stamp)
        self.waiting = False
        if self.plan_is_current():
            self.retry_held()

    def on_plan(self, msg: Path) -> None:
        if not msg.poses:
            return
        self.frame = msg.header.frame_id or "map"
        points = [(p.pose.position.x, p.pose.position.y) for p in msg.poses]
        self.selector.set_path(points)
        self.plan_end = points[-1]
        self.plan_stamp = stamp_ns(msg.header.stamp)
        if self.plan_is_current():
            self.retry_held()

    def retry_held(self) -> None:
        if self.held is not None:
            self.answer(self.held)

    def on_odom(self, msg: Odometry) -> None:
        self.diag.seen("odom")
        self.answer(msg)

    def answer(self, msg: Odometry) -> None:
        """This /odom's sub-goal, or hold it until what it needs has come."""
        pose = self.tf.robot_pose(self.frame, msg, self.transform_tolerance)
        if pose is None:
            self.held = msg
            return
        x, y, yaw = pose
        stamp = stamp_ns(msg.header.stamp)
        self.poses.add(stamp, pose)
        self.base_frame = msg.child_frame_id or self.base_frame  # the scan's frame hangs on it
        if stamp < self.goal_stamp:
            self.held = None  # an earlier episode's: never answered
            return
        if not self.plan_is_current() or (
            self.wait_for_monitor and self.ticked + self.tolerance_ns < stamp
        ):
            self.held = msg
            return
        self.held = None
        movers = self.tracker.moving() if self.tracker is not None else ()
        sg = self.selector.select((x, y), self.costmap, movers)
        if sg is None:
            return
        path, progress = self.selector.path, self.selector.progress
        yielding = self.yielding.should_wait(
            stamp * 1e-9, (x, y), path, progress, movers, self.walls
        )
        refuge = self.yielding.refuge if yielding else None
        wait = yielding and refuge is None
        target = sg.target if refuge is None else refuge
        self.answered += 1
        self.held_back += sg.held_back
        self.waits += wait
        out = SubGoal()
        out.header.stamp, out.header.frame_id = msg.header.stamp, self.frame
        out.target.x, out.target.y = float(target[0]), float(target[1])
        out.distance, out.angle = relative_target(x, y, yaw, *target)
        out.index, out.count, out.is_final = sg.index, sg.count, sg.is_final and refuge is None
        out.wait = wait
        self.pub.publish(out)
        if yielding and not self.waiting:
            event = NavigationEvent(header=out.header, event=NavigationEvent.YIELD)
            event.position.x, event.position.y = x, y
            self.pub_event.publish(event)
        self.waiting = yielding


def main(argv: list[str] | None = None) -> int:
    return run_node("subgoal_manager", SubGoalManagerNode, argv)


if __name__ == "__main__":
    sys.exit(main())
