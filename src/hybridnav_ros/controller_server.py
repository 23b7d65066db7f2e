"""The controller server: /scan + /odom + /subgoal -> /cmd_vel, with a local controller.

What nodes/td3_controller_node.py (the trained policy) and nodes/dwa_controller_node.py
(the dynamic window approach) run, as Nav2's controller server runs its controller plugin:
the node is the same, only `controller` differs (td3 | dwa).

Behind the collision monitor (`cmd_topic` /cmd_vel_nav) the monitor sends the /cmd_vel.
Within `goal_approach` metres of the final goal a go-to-goal law replaces the policy
(`hybridnav.task.goal_approach`: the trained policies rock in place there), and a
controller that stalls elsewhere (`stall_window` commands in a row all but stopped) gets
that law on its sub-goal for a moment (`hybridnav.task.stall_recovery`). A sub-goal
that says `wait` (the sub-goal manager's yielding to a mover) gets a zero twist instead
of the policy's, outside that radius.

The robot's pose in the goal's frame is its odometry brought over by TF (`map -> odom` at
the odometry's stamp, `hybridnav_ros.tf_buffer`).

The goal checker lives here, as in Nav2's controller server (`hybridnav.task.goal_checker`):
within `xy_goal_tolerance` of the goal the command is a zero twist, and on the first
odometry that finds the robot there and stopped (`trans_stopped_velocity`,
`rot_stopped_velocity`) it publishes REACHED on `navigation/events`
(hybridnav_msgs/NavigationEvent), where the navigator ends the goal. When a simulator ends
the episode (`navigation/result`) first, the episode's last odometry gets a verdict either
way: NOT_REACHED when it was not reached. The tolerances can be set live.

Acts once per scan: when the odometry and (with `use_subgoals`) the sub-goal nearest the
scan's stamp within `transform_tolerance` are in (a simulator stamps all three alike, real
drivers do not), it builds the observation with the same `ObservationBuilder` training
used (the spec is read from the policy file; the scan brought to its layout by
`hybridnav.task.laser_scan`: REP 117 values, any beam count and angle_min) and
publishes the command. The scan is subscribed with `scan_qos` (sensor data by default, as
LiDAR drivers publish). Fail safe: when the scan or sub-goal is older than
`input_timeout` it publishes a zero twist and warns, on every odometry (so also in
lockstep, where that zero twist steps the simulator on with the robot stopped) and, with
`watchdog`, on a sim-time timer (a realtime simulator, or a robot, keeps running).
When an episode ends it publishes its account on /navigation/control_stats
(hybridnav_msgs/ControlStats): commands sent, the median latency from the scan's arrival
to /cmd_vel, and the controller's own compute (from the last input's arrival, scan,
odometry or sub-goal, to /cmd_vel). In the hybrid the difference is the wait for the
planning chain's sub-goal.
"""

from __future__ import annotations

import math
import time
from dataclasses import replace

import numpy as np
from geometry_msgs.msg import PoseStamped
from hybridnav_msgs.msg import ControlStats, EpisodeResult, NavigationEvent, SubGoal
from nav_msgs.msg import Odometry
from rclpy.qos import DurabilityPolicy, QoSProfile
from sensor_msgs.msg import LaserScan
from std_msgs.msg import Header

from hybridnav.learning.agents.checkpoint import CheckpointError
from hybridnav.learning.policy import load_policy
from hybridnav.learning.training import set_threads
from hybridnav.planning.dwa import DwaController
from hybridnav.task.actions import from_command, to_command
from hybridnav.task.goal_approach import GoalApproach
from hybridnav.task.goal_checker import GoalChecker
from hybridnav.task.observation import ObservationBuilder, relative_target
from hybridnav.task.stall_recovery import StallRecovery
from hybridnav.task.stamp_history import StampHistory
from hybridnav_ros.cmd_vel import STAMPED_PARAMS, CmdVelPublisher
from hybridnav_ros.conversions import ns_time, scan_ranges, stamp_ns
from hybridnav_ros.diagnostics import OK
from hybridnav_ros.lifecycle import ManagedNode
from hybridnav_ros.node_main import run_node
from hybridnav_ros.parameters import ANY, SENSOR_PARAMS, declare_parameters, nonnegative
from hybridnav_ros.qos import scan_qos, subscribe
from hybridnav_ros.tf_buffer import TfBuffer

PARAMS: dict[str, tuple] = {
    "controller": (
        "td3",
        "td3: the trained policy; dwa: the dynamic window approach (hybridnav.planning.dwa), "
        "a classical baseline on the same inputs (nodes/dwa_controller_node.py)",
    ),
    "policy": ("models/td3_rrt_worlds.pt", "trained policy file (scripts/launch.py train)"),
    "use_subgoals": (True, "act towards /subgoal (false: towards /navigation/goal, TD3 alone)"),
    "input_timeout": (
        0.5,
        "sim seconds after which a stale scan or sub-goal stops the robot",
        (0.0, ANY),
    ),
    "watchdog": (True, "also check stale inputs on a 0.1 s sim-time timer (needs /clock)"),
    **SENSOR_PARAMS,
    **STAMPED_PARAMS,
    "cmd_topic": ("cmd_vel", "where commands go: /cmd_vel, or /cmd_vel_nav behind the monitor"),
    "publish_stop": (
        True,
        "on the navigator's goal end publish a zero twist (false in lockstep, where no command "
        "means no motion and a late one would step the next episode)",
    ),
    "xy_goal_tolerance": (
        0.25,
        "[m] the goal checker: a goal this near is reached once the robot is stopped, and "
        "within it the command is a zero twist (Nav2's default; the experiments: 0.2)",
        (1e-6, ANY),
    ),
    "trans_stopped_velocity": (
        0.25,
        "[m/s] at or below: stopped, for the goal checker (the experiments: 1e9, any speed)",
        (1e-9, ANY),
    ),
    "rot_stopped_velocity": (
        0.25,
        "[rad/s] at or below: stopped, for the goal checker",
        (1e-9, ANY),
    ),
    "goal_approach": (
        GoalApproach.radius,
        "metres from the final goal within which a go-to-goal law replaces the policy "
        "(hybridnav.task.goal_approach); 0 turns it off",
    ),
    "stall_window": (
        StallRecovery.window,
        f"commands in a row slower than {StallRecovery.still_speed} m/s (waits apart) after "
        "which the controller counts as stalled and the goal approach's law drives at the "
        f"sub-goal for {StallRecovery.steps} commands (hybridnav.task.stall_recovery); 0 "
        "turns it off",
        (0, 1000),
    ),
}


class ControllerNode(ManagedNode):
    NAME = "td3_controller"
    TABLE = PARAMS  # its parameters (the DWA node's says controller: dwa)

    def __init__(self) -> None:
        super().__init__(self.NAME)
        live = {
            name: lambda v, name=name: self.set_checker(**{name: nonnegative(v)})
            for name in ("xy_goal_tolerance", "trans_stopped_velocity", "rot_stopped_velocity")
        }
        live["input_timeout"] = self.set_input_timeout
        declare_parameters(self, self.TABLE, live=live)

    def configure(self) -> None:
        p = self.parameters_now(self.TABLE)
        set_threads(1)
        if p["controller"] not in ("td3", "dwa"):
            raise ValueError(f"parameter controller: expected td3 or dwa, got {p['controller']!r}")
        self.dwa = DwaController() if p["controller"] == "dwa" else None
        self.policy = None if self.dwa is not None else load_policy(str(p["policy"]))
        self.builder = None if self.policy is None else ObservationBuilder(self.policy.spec)
        self.use_subgoals = bool(p["use_subgoals"])
        self.set_input_timeout(p["input_timeout"])
        self.approach = GoalApproach(radius=float(p["goal_approach"]))
        self.stall = StallRecovery(window=int(p["stall_window"]))
        self.publish_stop = bool(p["publish_stop"])
        self.checker = GoalChecker(
            float(p["xy_goal_tolerance"]),
            float(p["trans_stopped_velocity"]),
            float(p["rot_stopped_velocity"]),
        )
        self.reached = False  # the goal checker has said REACHED for the goal
        self.verdict_due: int | None = None  # an episode end's stamp, waiting for its odometry
        self.newest_odom = -1
        self.scan: LaserScan | None = None
        self.scan_wall = 0.0
        self.tolerance = float(p["transform_tolerance"])
        self.tolerance_ns = int(self.tolerance * 1e9)
        self.tf = self.own(TfBuffer(self))
        self.last_pose: tuple[Odometry | None, tuple | None] = (None, None)
        self.odom: StampHistory[Odometry] = StampHistory()
        self.subgoals: StampHistory[SubGoal] = StampHistory()
        self.stopped_at = -1  # stamp of the last odometry the fail-safe stop answered
        self.goal: tuple[float, float] | None = None
        self.goal_stamp = -1
        self.goal_frame = "map"
        self.ended_at = -1
        self.acted = -1  # stamp of the last observation acted on
        self.action = np.zeros(2, np.float32)
        self.latencies: list[float] = []
        self.compute: list[float] = []
        latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.pub = CmdVelPublisher(self, str(p["cmd_topic"]), bool(p["enable_stamped_cmd_vel"]))
        self.pub_stats = self.create_publisher(ControlStats, "navigation/control_stats", 10)
        self.pub_event = self.create_publisher(NavigationEvent, "navigation/events", 10)
        self.episode_latencies: list[float] = []
        self.episode_compute: list[float] = []
        self.episode_waits = 0
        subscribe(self, LaserScan, "scan", self.on_scan, scan_qos(str(p["scan_qos"])))
        self.create_subscription(Odometry, "odom", self.on_odom, 10)
        self.create_subscription(SubGoal, "subgoal", self.on_subgoal, 10)
        self.create_subscription(PoseStamped, "navigation/goal", self.on_goal, latched)
        self.create_subscription(Header, "navigation/goal_ended", self.on_goal_ended, 10)
        self.create_subscription(EpisodeResult, "navigation/result", self.on_result, 10)
        if bool(p["watchdog"]):
            self.create_timer(0.1, self.watchdog)  # sim time: ticks with /clock
        self.diag.watch("scan", "odom", *(["subgoal"] if self.use_subgoals else []))
        self.diag.add(
            lambda: (OK, "", {"goal": self.goal or "none", "commands": len(self.latencies)})
        )
        what = (
            "the dynamic window approach"
            if self.policy is None
            else f"policy {p['policy']} ({self.policy.meta.get('algorithm')}, "
            f"{self.policy.spec.size} inputs)"
        )
        self.get_logger().info(f"{what}, sub-goals {'on' if self.use_subgoals else 'off'}")

    def set_input_timeout(self, seconds: object) -> None:
        self.timeout_ns = int(nonnegative(seconds) * 1e9)

    def set_checker(self, **change: float) -> None:
        """A live change of the goal checker's tolerances (from the next odometry on; before
        configure, the value is read there)."""
        if hasattr(self, "checker"):
            self.checker = replace(self.checker, **change)

    def on_inactive(self) -> None:
        """Deactivated: a zero command (where stops are published: in real time), so that the
        robot does not go on with the last one."""
        if self.publish_stop:
            self.pub.publish(0.0, 0.0, self.get_clock().now().to_msg())

    # -- inputs ----------------------------------------------------------------------------
    def on_goal(self, msg: PoseStamped) -> None:
        stamp = stamp_ns(msg.header.stamp)
        if stamp > self.ended_at:
            self.goal, self.goal_stamp = (msg.pose.position.x, msg.pose.position.y), stamp
            self.reached, self.verdict_due = False, None
            self.goal_frame = msg.header.frame_id or "map"
            if self.builder is not None:
                self.builder.reset()
            if self.dwa is not None:
                self.dwa.reset()
            self.approach.reset()
            self.stall.reset()
            self.action = np.zeros(2, np.float32)
            self.try_act()  # the goal may come after the episode's first observation

    def on_goal_ended(self, msg: Header) -> None:
        """The navigator finished, cancelled or replaced the goal: stop now."""
        self.ended_at, self.goal = max(self.ended_at, stamp_ns(msg.stamp)), None
        self.verdict_due = None
        if self.publish_stop:
            self.pub.publish(0.0, 0.0, msg.stamp)

    def on_result(self, msg: EpisodeResult) -> None:
        self.ended_at = stamp_ns(msg.header.stamp)
        if self.goal is not None:  # the goal checker's verdict on the episode's last odometry
            self.verdict_due = self.ended_at
            if self.newest_odom >= self.ended_at:
                self.give_verdict()
        lat, comp = self.episode_latencies, self.episode_compute
        stats = ControlStats(header=msg.header, steps=len(lat), compute_total=float(sum(comp)))
        stats.latency_median = float(np.median(lat)) if lat else math.nan
        stats.compute_median = float(np.median(comp)) if comp else math.nan
        stats.waits = self.episode_waits
        self.pub_stats.publish(stats)
        self.episode_latencies, self.episode_compute, self.episode_waits = [], [], 0

    def on_odom(self, msg: Odometry) -> None:
        self.diag.seen("odom")
        stamp = stamp_ns(msg.header.stamp)
        self.odom.add(stamp, msg)
        self.newest_odom = max(self.newest_odom, stamp)
        self.check_goal(stamp, msg)
        if self.verdict_due is not None and stamp >= self.verdict_due:
            self.give_verdict()
        if not self.try_act():
            self.check_inputs(stamp, odom_stamp=stamp)

    # -- the goal checker ------------------------------------------------------------------
    def map_pose(self, msg: Odometry) -> tuple[float, float, float] | None:
        """The robot's pose in the goal's frame at this odometry (the last one's remembered:
        the goal checker and the policy ask for the same; a failed lookup is not, so the
        next input of the step asks TF again, where a late `map -> odom` may have come)."""
        if self.last_pose[0] is not msg or self.last_pose[1] is None:
            self.last_pose = (msg, self.tf.robot_pose(self.goal_frame, msg, self.tolerance))
        return self.last_pose[1]

    def check_goal(self, stamp: int, msg: Odometry) -> None:
        """REACHED, once per goal, at the first odometry within the tolerance and stopped
        (up to an ended episode's last one)."""
        due = self.verdict_due
        if self.goal is None or self.reached or stamp < self.goal_stamp:
            return
        if (due is not None and stamp > due) or (due is None and stamp <= self.ended_at):
            return
        pose, t = self.map_pose(msg), msg.twist.twist
        if pose is not None and self.checker.reached(*pose[:2], self.goal, t.linear.x, t.angular.z):
            self.reached = True
            self.publish_event(NavigationEvent.REACHED, stamp)

    def give_verdict(self) -> None:
        """The episode ended (a simulator's result) without REACHED: say so, and let the goal go."""
        if not self.reached:
            self.publish_event(NavigationEvent.NOT_REACHED, self.verdict_due)
        self.goal, self.verdict_due = None, None

    def publish_event(self, event: int, stamp: int) -> None:
        msg = NavigationEvent(event=event)
        msg.header.stamp = ns_time(stamp)
        msg.header.frame_id = self.goal_frame
        msg.position.x, msg.position.y = self.goal
        self.pub_event.publish(msg)

    def on_subgoal(self, msg: SubGoal) -> None:
        self.diag.seen("subgoal")
        self.subgoals.add(stamp_ns(msg.header.stamp), msg)
        self.try_act()

    def on_scan(self, msg: LaserScan) -> None:
        self.diag.seen("scan")
        self.scan, self.scan_wall = msg, time.perf_counter()
        self.try_act()

    # -- acting ----------------------------------------------------------------------------
    def try_act(self) -> bool:
        """Act on the newest scan if its inputs are in; True when a command went out."""
        t_ready = time.perf_counter()  # called as each input arrives: the last one is now
        scan, goal = self.scan, self.goal
        if scan is None or goal is None:
            return False
        stamp = stamp_ns(scan.header.stamp)
        if stamp <= self.acted or stamp < self.goal_stamp or stamp <= self.ended_at:
            return False
        paired = self.odom.nearest(stamp, self.tolerance_ns)
        if paired is None or paired[0] <= self.stopped_at:
            return False  # no odometry yet, or the fail-safe stop answered this step's
        pose = self.map_pose(paired[1])
        if pose is None:
            return False
        x, y, yaw = pose
        wait = False
        if self.use_subgoals:
            found = self.subgoals.nearest(stamp, self.tolerance_ns)
            if found is None or found[0] < self.goal_stamp:
                return False
            sg = found[1]
            target, wait = (sg.target.x, sg.target.y), sg.wait
        else:
            target = goal
        d, a = relative_target(x, y, yaw, *target)
        to_goal = relative_target(x, y, yaw, *goal)
        ranges, increment = scan_ranges(scan)
        if self.dwa is not None:
            v, w = (0.0, 0.0) if wait else self.dwa.command(ranges, increment, d, a)
        else:
            obs = self.builder.build(ranges, increment, d, a, to_goal, self.action)
            v, w = (0.0, 0.0) if wait else to_command(self.policy.act(obs))
        v, w = self.stall.command(d, a, v, w, waiting=wait)
        v, w = self.approach.command(*to_goal, v, w)
        if self.checker.within(x, y, goal):
            v, w = 0.0, 0.0  # arrived: stand still for the goal checker
        self.episode_waits += wait and (v, w) == (0.0, 0.0)
        self.action = from_command(v, w)
        self.acted = stamp
        self.pub.publish(v, w, scan.header.stamp)
        now = time.perf_counter()
        latency, compute = now - self.scan_wall, now - t_ready
        self.latencies.append(latency)
        self.compute.append(compute)
        self.episode_latencies.append(latency)
        self.episode_compute.append(compute)
        return True

    def watchdog(self) -> None:
        self.check_inputs(self.get_clock().now().nanoseconds)

    def check_inputs(self, now: int, odom_stamp: int | None = None) -> None:
        """Zero twist when the scan or sub-goal is older than `input_timeout` at `now`; from
        an odometry (`odom_stamp`), it answers that step, so the scan of the same step, if
        it comes after all, is not acted on as well (in lockstep each command is a step)."""
        if self.goal is None or now <= self.ended_at:
            return
        scan = stamp_ns(self.scan.header.stamp) if self.scan is not None else -1
        newest_sg = self.subgoals.newest() if self.use_subgoals else (now, None)
        sg = newest_sg[0] if newest_sg is not None else -1
        # an episode's inputs are never older than its start
        age = now - max(min(scan, sg), self.goal_stamp)
        if age > self.timeout_ns:
            if odom_stamp is not None:
                self.stopped_at = odom_stamp
            self.pub.publish(0.0, 0.0, ns_time(now))
            self.get_logger().warning(
                f"inputs {age * 1e-9:.2f} s old (> {self.timeout_ns * 1e-9:.2f} s): "
                "stopping the robot",
                throttle_duration_sec=2.0,
            )


def report(node: ControllerNode) -> None:
    if node.latencies:
        lat, comp = np.array(node.latencies) * 1e3, np.array(node.compute) * 1e3
        node.get_logger().info(
            f"{len(lat)} steps, latency scan->cmd_vel median {np.median(lat):.2f} ms "
            f"(p95 {np.percentile(lat, 95):.2f}); own compute median {np.median(comp):.2f} ms"
        )


def main(argv: list[str] | None = None, node_class: type[ControllerNode] = ControllerNode) -> int:
    return run_node(
        node_class.NAME, node_class, argv, fatal=(ValueError, CheckpointError), on_exit=report
    )
