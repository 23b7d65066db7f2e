#!/usr/bin/env python3
"""Navigator: serves Nav2's `navigate_to_pose` and `navigate_through_poses`, and `goal_pose`.

bt_navigator's job, without a behaviour tree. A goal (nav2_msgs/action/NavigateToPose, a
NavigateThroughPoses list, or a geometry_msgs/PoseStamped on `goal_pose` as RViz's 2D Goal
Pose tool and Foxglove publish it: reliable, volatile, depth 5) is checked against `map`
(`hybridnav.planning.goal_validation`: finite, inside the map, clear of obstacles), then
handed to the planning chain on `navigation/goal` (latched), stamped with the newest
odometry's time: a goal is "now" when it arrives, whatever clock stamped it. The chain
(re-planning monitor, sub-goal manager, controller, collision monitor) plans and drives to
it. The controller's goal checker (`hybridnav.task.goal_checker`: within
`xy_goal_tolerance`, stopped; Nav2's controller server hosts its goal checker too) says
when the goal is reached, on `navigation/events`; then, on cancel, and on preemption by a
newer goal, the navigator publishes `navigation/goal_ended` (std_msgs/Header, frame_id
the outcome) and the controller stops. Nothing reaches the navigator per control step:
the chain tells it of events (hybridnav_msgs/NavigationEvent), and it reads the newest
odometry only when it needs the pose (`hybridnav_ros.latest_sample`).

Results follow Nav2: SUCCEEDED with error_code 0; a goal it cannot take is ABORTED with
one of Nav2 ComputePathToPose's codes, as bt_navigator passes them up (GOAL_OUTSIDE_MAP,
GOAL_OCCUPIED, TF_ERROR for a frame other than the map's, NO_VIAPOINTS_GIVEN) and a
message naming the reason; a preempted goal is ABORTED ("preempted"), a cancelled one
CANCELED. Feedback every `feedback_period` s of wall time (lockstep sim time may stand
still): current pose, navigation time and the estimate of what is left (sim time),
distance remaining along `global_plan`, and number_of_recoveries: the collision monitor's
stops and reverses (each onset, its STOP and REVERSE events), the yields to movers (the
sub-goal manager's YIELD events) and the re-plans (every `global_plan` for the goal after
its first: the monitor re-plans on a blocked route or when the robot left the plan).

Under a simulator an episode's end (`navigation/result`) ends the running goal: once the
controller's verdict on the episode's last odometry is in (REACHED: SUCCEEDED; NOT_REACHED:
ABORTED with the simulator's outcome), or after `verdict_wait` s without one.
"""

from __future__ import annotations

import itertools
import math
import sys
import time
from dataclasses import dataclass

from builtin_interfaces.msg import Duration
from geometry_msgs.msg import PoseStamped
from hybridnav_msgs.msg import EpisodeResult, NavigationEvent
from nav2_msgs.action import NavigateThroughPoses, NavigateToPose
from nav_msgs.msg import OccupancyGrid, Odometry, Path
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.action.server import ServerGoalHandle
from rclpy.clock import Clock, ClockType
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import Header

from hybridnav.planning.goal_validation import goal_problem, path_remaining
from hybridnav.task.reward import Outcome
from hybridnav.world.occupancy import Grid
from hybridnav_ros.conversions import grid_from_msg, ns_time, stamp_ns, yaw_quaternion
from hybridnav_ros.diagnostics import OK, WARN
from hybridnav_ros.latest_sample import LatestSample
from hybridnav_ros.lifecycle import ManagedNode
from hybridnav_ros.node_main import run_node
from hybridnav_ros.parameters import ANY, declare_parameters
from hybridnav_ros.tf_buffer import TfBuffer

# Nav2 Jazzy's ComputePathToPose error codes, which bt_navigator passes up as its own
UNKNOWN, TF_ERROR, GOAL_OUTSIDE_MAP, GOAL_OCCUPIED, NO_VIAPOINTS_GIVEN = 200, 202, 204, 206, 209
SUCCEEDED, ABORTED, CANCELED = "succeeded", "aborted", "canceled"
OUTCOMES = {o.value: o.name for o in Outcome}
RECOVERIES = (NavigationEvent.STOP, NavigationEvent.REVERSE, NavigationEvent.YIELD)
SAME_GOAL = 1e-6  # [m] an event's goal is the current waypoint when this near

PARAMS: dict[str, tuple] = {
    "goal_clearance": (
        0.2,
        "[m] a goal nearer than this to an occupied map cell is refused",
        (0.0, ANY),
    ),
    "feedback_period": (
        0.1,
        "[s] wall time between feedback messages (>= 5 Hz: <= 0.2)",
        (0.01, 10.0),
    ),
    "nominal_speed": (
        0.3,
        "[m/s] for estimated_time_remaining before the robot has moved",
        (0.001, ANY),
    ),
    "map_frame": ("map", "the frame goals must be given in (an empty frame_id means this one)"),
    "stamp_tolerance": (
        1.0,
        "[s] a goal stamped with this stack's clock, up to this far ahead of the newest "
        "odometry, starts at its stamp (a lockstep client names the episode's first "
        "observation); any other stamp (system time, zero) means now",
    ),
    "verdict_wait": (
        1.0,
        "[s] wall time a simulator's episode end waits for the controller's goal-checker "
        "verdict before it ends the goal without one",
    ),
}


@dataclass
class Job:
    """One goal being navigated: its waypoints (the current first) and its account."""

    waypoints: list[tuple[float, float]]
    handle: ServerGoalHandle | None  # None: a goal_pose message
    through: bool  # NavigateThroughPoses
    started_ns: int  # its sim time: observations older than this are not for it
    started_wall: float
    outcome: str | None = None
    error_code: int = 0
    error_msg: str = ""
    reported: bool = False  # its action result has been sent
    verdict_ns: int = -1  # the odometry stamp of the controller's NOT_REACHED verdict
    plans: int = 0
    recoveries: int = 0
    start_remaining: float | None = None  # distance remaining when the robot was first seen


class NavigatorNode(ManagedNode):
    def __init__(self) -> None:
        super().__init__("navigator")
        declare_parameters(self, PARAMS)

    def configure(self) -> None:
        p = self.parameters_now(PARAMS)
        self.clearance = float(p["goal_clearance"])
        self.nominal_speed = max(float(p["nominal_speed"]), 1e-3)
        self.frame = str(p["map_frame"])
        self.stamp_tolerance_ns = int(float(p["stamp_tolerance"]) * 1e9)
        self.verdict_wait = float(p["verdict_wait"])
        self.grid: Grid | None = None
        self.odom: LatestSample[Odometry] = self.own(LatestSample(self, Odometry, "odom"))
        self.tf = self.own(TfBuffer(self))  # for the pose in the map frame
        self.odom_ns = 0  # the stamp of the newest odometry taken
        self.last_end_ns = -1
        self.plan: list[tuple[float, float]] = []
        self.job: Job | None = None
        self.finishing: list[Job] = []  # cancelled, their action results not yet sent
        self.reporting: dict[int, Job] = {}  # by goal handle: results being sent
        latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)
        rviz = QoSProfile(
            depth=5,
            reliability=ReliabilityPolicy.RELIABLE,
            durability=DurabilityPolicy.VOLATILE,
        )
        self.pub_goal = self.create_publisher(PoseStamped, "navigation/goal", latched)
        self.pub_ended = self.create_publisher(Header, "navigation/goal_ended", 10)
        self.create_subscription(OccupancyGrid, "map", self.on_map, latched)
        self.create_subscription(Path, "global_plan", self.on_plan, latched)
        self.create_subscription(PoseStamped, "goal_pose", self.on_goal_pose, rviz)
        self.create_subscription(NavigationEvent, "navigation/events", self.on_event, 50)
        # a simulator's episode end (collision, timeout, its own success judgement) is the
        # world's verdict on the running goal: it ends it (ABORTED unless already reached)
        self.create_subscription(EpisodeResult, "navigation/result", self.on_world_end, 10)
        self.world_end: tuple[EpisodeResult, float] | None = None  # and its wall arrival
        self.servers = {
            action: ActionServer(
                self,
                action,
                name,
                execute_callback=self.report,
                goal_callback=self.on_goal_request,
                handle_accepted_callback=self.on_accepted,
                cancel_callback=self.on_cancel,
            )
            for action, name in ((NavigateToPose, "navigate_to_pose"),
                                 (NavigateThroughPoses, "navigate_through_poses"))
        }  # fmt: skip
        steady = Clock(clock_type=ClockType.STEADY_TIME)
        self.create_timer(float(p["feedback_period"]), self.on_timer, clock=steady)
        self.diag.add(self.health)
        self.get_logger().info("serving navigate_to_pose, navigate_through_poses and goal_pose")

    def health(self) -> tuple[bytes, str, dict[str, object]]:
        job = self.job
        running = job is not None and job.outcome is None
        values = {"goal": job.waypoints[-1] if running else "none",
                  "recoveries": job.recoveries if running else 0}  # fmt: skip
        return (WARN, "no map yet", values) if self.grid is None else (OK, "", values)

    def newest_odom(self) -> Odometry | None:
        msg = self.odom.take()
        if msg is not None:
            self.odom_ns = max(self.odom_ns, stamp_ns(msg.header.stamp))
        return msg

    # -- inputs ----------------------------------------------------------------------------
    def on_map(self, msg: OccupancyGrid) -> None:
        self.grid = grid_from_msg(msg)

    def on_plan(self, msg: Path) -> None:
        self.plan = [(q.pose.position.x, q.pose.position.y) for q in msg.poses]
        job = self.job
        if job is not None and self.plan and stamp_ns(msg.header.stamp) >= job.started_ns:
            job.plans += 1
            job.recoveries += job.plans > 1  # a re-plan for the same goal

    def on_event(self, msg: NavigationEvent) -> None:
        job, stamp = self.job, stamp_ns(msg.header.stamp)
        if job is None or job.outcome is not None or stamp < job.started_ns:
            return  # about a goal that has ended
        if msg.event in RECOVERIES:
            job.recoveries += 1
            return
        target = job.waypoints[0]
        if math.dist((msg.position.x, msg.position.y), target) > SAME_GOAL:
            return  # the verdict on a waypoint before this one
        if msg.event == NavigationEvent.REACHED:
            if len(job.waypoints) > 1:  # through poses: on to the next one
                job.waypoints.pop(0)
                self.newest_odom()
                self.publish_goal(job.waypoints[0], max(self.odom_ns, stamp))
            else:
                self.end(job, SUCCEEDED, 0, "")
        elif msg.event == NavigationEvent.NOT_REACHED:
            job.verdict_ns = stamp
        self.apply_world_end()

    def on_world_end(self, msg: EpisodeResult) -> None:
        self.world_end = (msg, time.monotonic())
        self.apply_world_end()

    def apply_world_end(self) -> None:
        """The simulator ended the episode: a goal still running ends ABORTED with the
        simulator's outcome once the controller's goal checker said it was not reached at
        the episode's last odometry (the result and the verdict come from two nodes, in
        either order; a REACHED has ended the goal SUCCEEDED already), or after
        `verdict_wait` s without a verdict."""
        if self.world_end is None:
            return
        res, arrived = self.world_end
        end_ns = stamp_ns(res.header.stamp)
        job = self.job
        running = job is not None and job.outcome is None and job.started_ns <= end_ns
        late = time.monotonic() - arrived > self.verdict_wait
        if running and job.verdict_ns < end_ns and not late:
            return
        self.world_end = None
        self.last_end_ns = max(self.last_end_ns, end_ns)
        if running:
            outcome = OUTCOMES.get(res.outcome, str(res.outcome))
            why = f"the simulator ended the episode: {outcome}"
            if job.verdict_ns < end_ns:
                why += f" (no goal-checker verdict from the controller in {self.verdict_wait} s)"
                self.get_logger().warning(why)
            self.end(job, ABORTED, UNKNOWN, why)

    def on_goal_request(self, _request: object) -> GoalResponse:
        """A goal is accepted only while the navigator is active (lifecycle)."""
        if self.active:
            return GoalResponse.ACCEPT
        self.get_logger().warning(f"goal refused: the navigator is {self.state_label}")
        return GoalResponse.REJECT

    def on_goal_pose(self, msg: PoseStamped) -> None:
        """A goal as RViz sends it: a NavigateToPose goal without a client."""
        if not self.active:
            self.get_logger().warning(f"goal_pose ignored: the navigator is {self.state_label}")
            return
        job = self.begin([msg], None, through=False)
        if job.outcome is not None:
            self.get_logger().warning(f"goal_pose refused: {job.error_msg}")

    # -- goals -----------------------------------------------------------------------------
    def validate(self, poses: list[PoseStamped]) -> tuple[int, str]:
        if not poses:
            return NO_VIAPOINTS_GIVEN, "no poses given"
        for k, pose in enumerate(poses):
            which = f"pose {k}: " if len(poses) > 1 else ""
            frame = pose.header.frame_id.lstrip("/")
            if frame not in ("", self.frame):
                return TF_ERROR, f"{which}frame '{frame}' is not the map frame '{self.frame}'"
            x, y = pose.pose.position.x, pose.pose.position.y
            if not (math.isfinite(x) and math.isfinite(y)):
                return UNKNOWN, f"{which}goal ({x}, {y}) is not finite"
            if self.grid is None:
                return UNKNOWN, "no map received yet on 'map'"
            problem = goal_problem(self.grid, x, y, self.clearance)
            if problem is not None:
                code = GOAL_OUTSIDE_MAP if "outside the map" in problem else GOAL_OCCUPIED
                return code, which + problem
        return 0, ""

    def begin(self, poses: list[PoseStamped], handle: ServerGoalHandle | None,
              through: bool) -> Job:  # fmt: skip
        """Take a new goal: refuse it with a reason, or preempt the running one with it."""
        code, why = self.validate(poses)
        self.newest_odom()
        asked = stamp_ns(poses[0].header.stamp) if poses else 0
        start = max(self.odom_ns, self.last_end_ns + 1)  # now, after the last goal's end
        if start < asked <= self.odom_ns + self.stamp_tolerance_ns:
            start = asked  # this clock's time, just ahead of the odometry seen so far
        job = Job([(q.pose.position.x, q.pose.position.y) for q in poses], handle, through,
                  start, time.monotonic())  # fmt: skip
        if code:
            job.outcome, job.error_code, job.error_msg = ABORTED, code, why
            self.finish(job)
            return job
        if self.job is not None and self.job.outcome is None:
            self.end(self.job, ABORTED, 0, "preempted by a newer goal", announce=False)
        self.job = job
        self.publish_goal(job.waypoints[0], job.started_ns)
        x, y = job.waypoints[-1]
        self.get_logger().info(f"goal ({x:.2f}, {y:.2f}) accepted ({len(poses)} pose(s))")
        return job

    def publish_goal(self, xy: tuple[float, float], stamp: int) -> None:
        msg = PoseStamped()
        msg.header.stamp = ns_time(stamp)
        msg.header.frame_id = self.frame
        msg.pose.position.x, msg.pose.position.y = xy
        msg.pose.orientation.w = 1.0
        self.pub_goal.publish(msg)

    def end(self, job: Job, outcome: str, code: int, why: str, announce: bool = True) -> None:
        """Finish `job`; with `announce` the chain hears of it (and the controller stops): a
        preempted goal is not announced, its successor replaces it."""
        job.outcome, job.error_code, job.error_msg = outcome, code, why
        if outcome == CANCELED:  # the cancel request's state change comes after this call
            self.finishing.append(job)
        else:
            self.finish(job)
        if announce:
            h = Header(frame_id=outcome)
            self.newest_odom()
            self.last_end_ns = max(self.odom_ns, self.last_end_ns + 1)
            h.stamp = ns_time(self.last_end_ns)
            self.pub_ended.publish(h)
        self.get_logger().info(f"goal {outcome}{': ' + why if why else ''}")

    def on_cancel(self, handle: ServerGoalHandle) -> CancelResponse:
        job = self.job
        if job is not None and job.handle is handle and job.outcome is None:
            self.end(job, CANCELED, 0, "")
        return CancelResponse.ACCEPT

    # An action goal is executing from its acceptance to its end, but no callback waits
    # for it: a coroutine awaiting the end would be resumed on every turn of the executor
    # (rclpy's Future.__await__ polls), which cost a whole core in lockstep. So the goal
    # is put in EXECUTING when accepted (the first half of ServerGoalHandle.execute()), and
    # its execute callback (`report`) is scheduled only once the job has an outcome (the
    # second half), and returns at once.
    def on_accepted(self, handle: ServerGoalHandle) -> None:
        handle._update_state(_rclpy.GoalEvent.EXECUTE)
        request = handle.request
        through = isinstance(request, NavigateThroughPoses.Goal)
        self.begin(list(request.poses) if through else [request.pose], handle, through)

    def finish(self, job: Job) -> None:
        """Send `job`'s result (its action's execute callback, `report`, runs next)."""
        if job.handle is None or job.reported:
            return
        job.reported = True
        action = NavigateThroughPoses if job.through else NavigateToPose
        self.reporting[id(job.handle)] = job
        self.servers[action].notify_execute(job.handle, None)

    def report(self, handle: ServerGoalHandle):
        job = self.reporting.pop(id(handle))
        action = NavigateThroughPoses if job.through else NavigateToPose
        if job.outcome == SUCCEEDED:
            handle.succeed()
        elif job.outcome == CANCELED and handle.is_cancel_requested:
            handle.canceled()
        else:
            handle.abort()
        return action.Result(error_code=job.error_code, error_msg=job.error_msg)

    # -- feedback --------------------------------------------------------------------------
    def on_timer(self) -> None:
        for ended in self.finishing:  # now: the cancel request has reached its state
            self.finish(ended)
        self.finishing = []
        self.apply_world_end()  # one whose verdict is late
        job = self.job
        odom = self.newest_odom()
        if job is None or job.outcome is not None or job.handle is None or odom is None:
            return
        pose = self.tf.robot_pose(self.frame, odom)
        if pose is None:
            return
        remaining = self.distance_remaining(job, pose[:2])
        elapsed = max(self.odom_ns - job.started_ns, 0) * 1e-9
        travelled = self.travelled(job, remaining)
        speed = travelled / elapsed if elapsed > 1.0 and travelled > 0.1 else self.nominal_speed
        fb = (NavigateThroughPoses if job.through else NavigateToPose).Feedback()
        fb.current_pose.header = odom.header
        fb.current_pose.header.frame_id = self.frame
        fb.current_pose.pose.position.x, fb.current_pose.pose.position.y = pose[:2]
        fb.current_pose.pose.orientation = yaw_quaternion(pose[2])
        fb.navigation_time = duration(elapsed)
        fb.estimated_time_remaining = duration(remaining / speed)
        fb.number_of_recoveries = min(job.recoveries, 32767)
        fb.distance_remaining = float(remaining)
        if job.through:
            fb.number_of_poses_remaining = len(job.waypoints)
        job.handle.publish_feedback(fb)

    def travelled(self, job: Job, remaining: float) -> float:
        """Progress so far: the distance remaining when first seen minus now's."""
        if job.start_remaining is None:
            job.start_remaining = remaining
        return max(job.start_remaining - remaining, 0.0)

    def distance_remaining(self, job: Job, robot: tuple[float, float]) -> float:
        """Along the plan when it leads to the current waypoint, then straight on."""
        target = job.waypoints[0]
        if self.plan and math.dist(self.plan[-1], target) < 0.05:
            d = path_remaining(self.plan, robot)
        else:
            d = math.dist(robot, target)
        return d + sum(math.dist(a, b) for a, b in itertools.pairwise(job.waypoints))


def duration(seconds: float) -> Duration:
    s = max(seconds, 0.0) if math.isfinite(seconds) else 0.0
    sec = int(s)
    return Duration(sec=sec, nanosec=int((s - sec) * 1e9))


def main(argv: list[str] | None = None) -> int:
    return run_node("navigator", NavigatorNode, argv)


if __name__ == "__main__":
    sys.exit(main())
