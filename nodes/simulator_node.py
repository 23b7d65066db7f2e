#!/usr/bin/env python3
"""PyBullet TurtleBot3 Burger simulator: /scan, /odom, /tf, /clock, /map, /sim/reset.

With `publish_obstacles` it also publishes the ground truth of what moves and appears on
/sim/obstacles (visualization_msgs/MarkerArray, `hybridnav_ros.obstacle_markers`): with
every step while anything moves, else when a box appears. For bags, plots and the live
view only; no navigation node subscribes to it.

With `robots: N` (N > 1) one world holds N TurtleBot3s (`hybridnav.sim.multi_robot`): each
robot's topics go under its namespace (`robot1/scan`, `robot1/odom`, `robot1/tf`,
`robot1/tf_static`, `robot1/map`, `robot1/cmd_vel`, ... as a namespaced stack remapped the
Nav2 way reads them), its frames take the namespace as a prefix (`robot1/odom`), /clock and
`sim/reset` are one for all. Each robot is a moving obstacle in the others' scans and on
/sim/obstacles; a reset starts every robot's episode of the seed (`pair_mode`). In lockstep
one period passes once every robot still in its episode has sent its command.

Modes: `lockstep` (each /cmd_vel advances exactly one control period, then the
new /clock, /odom, /tf and /scan go out stamped with the new time) and
`realtime` (a wall-clock timer steps with the latest command at
`real_time_factor`). Sim time never goes backwards: each reset starts the next
episode one control period after the last one ended.
"""

from __future__ import annotations

import math
import sys
import time
from array import array
from pathlib import Path

import numpy as np
from geometry_msgs.msg import Pose2D, PoseStamped, Twist
from hybridnav_msgs.msg import EpisodeResult, FailureAnalysis, SubGoal
from hybridnav_msgs.srv import ResetEpisode
from nav_msgs.msg import OccupancyGrid, Odometry
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import MarkerArray

from hybridnav.evaluation.failure_analysis import FailureReport, Trace, analyse
from hybridnav.sim.episode import EpisodeEngine, SimConfig, StepResult, sanitize_command
from hybridnav.sim.lidar import LidarSpec
from hybridnav.sim.multi_robot import MODES, MultiRobotEngine
from hybridnav.task.reward import Outcome
from hybridnav.task.transform_tree import Transform2D
from hybridnav.world.map_file import MapError, load_map, world_from_map
from hybridnav.world.occupancy import rasterize
from hybridnav.world.robot import FOOTPRINT_RADIUS, LIDAR_HEIGHT, LIDAR_OFFSET_X, WHEEL_RADIUS
from hybridnav.world.scenario import SpawnError, episode_seed, unplaceable_episodes
from hybridnav.world.world_file import WorldError, load_world, parse_world
from hybridnav_ros.cmd_vel import STAMPED_PARAMS, subscribe_cmd_vel
from hybridnav_ros.conversions import grid_message, to_time, transform, yaw_quaternion
from hybridnav_ros.diagnostics import OK, Diagnostics
from hybridnav_ros.node_main import run_node
from hybridnav_ros.obstacle_markers import obstacle_markers
from hybridnav_ros.parameters import ANY, declare_parameters

PARAMS: dict[str, tuple] = {
    "world": ("worlds/static_4x4.yaml", "world file (hybridnav-world/1)"),
    "map": (
        "",
        "a map_server map (YAML + PGM/PNG) instead of `world`: its occupied cells become "
        "walls and it is published on /map as map_server publishes it",
    ),
    "robots": (
        1,
        "TurtleBot3s in the world; more than 1: each under its own namespace (robot_prefix + 1, "
        "+ 2, ...), one /clock and one sim/reset for all",
        (1, 2),
    ),
    "robot_prefix": ("robot", "robots > 1: robot i's namespace is this followed by i (robot1)"),
    "pair_mode": (
        "crossing",
        "robots 2: where robot 2 goes (hybridnav.sim.multi_robot.pair_scenario): crossing "
        "(across robot 1's route), head_on (robot 1's route reversed) or independent",
    ),
    "mode": ("lockstep", "lockstep: one control period per /cmd_vel; realtime: timer-driven"),
    "real_time_factor": (1.0, "realtime mode: sim seconds per wall second", (0.01, 1000.0)),
    "seed": (0, "scenario seed of the first episode (episode 0 of this seed)"),
    "control_period": (0.1, "seconds of sim time per step (10 Hz)", (0.001, 1.0)),
    "max_episode_steps": (
        0,
        "steps before an episode times out; 0: the world's max_episode_time (60 s unless the "
        "world file says otherwise) over control_period",
        (0, ANY),
    ),
    "lidar_noise_std": (0.0, "Gaussian range noise sigma [m] (LDS-01: 0.01)", (0.0, 1.0)),
    # sensor faults, seeded per episode, off by default (design section 12)
    "lidar_dropout": (0.0, "share of beams that return nothing (NaN), drawn per scan", (0.0, 1.0)),
    "scan_latency_periods": (
        0,
        "each /scan holds what the LiDAR measured this many control periods before (stamped "
        "when it is published, as a driver that stamps on arrival)",
        (0, 50),
    ),
    "odom_drift": (
        0.0,
        "[rad/m] std of the odometry's heading bias, drawn per episode: /odom and /tf drift "
        "from the truth as the robot drives",
        (0.0, 1.0),
    ),
    "wheel_slip": (
        0.0,
        "each step the wheels slip by U(0, this) of the command, which the odometry does not see",
        (0.0, 0.9),
    ),
    "lidar_beams": (360, "LiDAR samples over 360 deg", (1, 100_000)),
    "lidar_backend": ("analytic", "analytic (numpy, default) or pybullet (rayTestBatch)"),
    "drive": ("kinematic", "kinematic (exact arcs) or bullet (PyBullet wheels, validation)"),
    "min_linear": (
        0.0,
        "slowest linear speed [m/s] of /cmd_vel: 0 is the design's v >= 0; -0.1 a slow reverse",
    ),
    "wheel_accel_limit": (0.0, "wheel-rim acceleration limit [m/s^2]; 0 disables it"),
    "map_resolution": (0.05, "/map cell size [m]", (0.001, 10.0)),
    "cmd_timeout": (0.5, "realtime mode: a command older than this [s] becomes zero", (0.0, ANY)),
    "analysis_inflation": (
        0.35,
        "the planner's inflation [m], for the failure analysis of each failed episode",
    ),
    "check_episodes": (
        20,
        "episodes of the scenario seed drawn at load time: a world whose obstacles cannot be "
        "placed fails before the first episode, naming the episode and the reason (0: off)",
    ),
    "end_episodes": (
        True,
        "end an episode on success, collision or timeout (false: free-running, as `launch.py "
        "bringup` runs it: nothing ends, a step into an obstacle is not taken)",
    ),
    "publish_goal": (
        True,
        "publish each episode's goal on /navigation/goal (latched) for the planner chain",
    ),
    "publish_obstacles": (
        True,
        "publish moving obstacles and appeared boxes on /sim/obstacles (ground truth)",
    ),
    "publish_map_to_odom": (
        True,
        "publish an identity map -> odom on /tf_static (the simulator's odometry is exact); "
        "false when a localiser (AMCL, slam_toolbox) owns that transform",
    ),
    "odom_origin_x": (
        0.0,
        "[m] where the odom frame lies in the map (a robot's odometry starts where it was "
        "switched on): /odom and /tf give the pose from there, map -> odom says where it is",
    ),
    "odom_origin_y": (0.0, "[m] see odom_origin_x"),
    "odom_origin_yaw": (0.0, "[rad] see odom_origin_x"),
    **STAMPED_PARAMS,
    "map_frame": ("map", "frame of /map and of the episodes' goals (REP 105)"),
    "odom_frame": ("odom", "frame of /odom and the parent of the robot on /tf"),
    "robot_base_frame": ("base_footprint", "the robot's frame: /odom's child_frame_id"),
    "scan_frame": ("base_scan", "the LiDAR's frame: /scan's frame_id"),
}

OUTCOME_CODES = {
    Outcome.SUCCESS: EpisodeResult.SUCCESS,
    Outcome.COLLISION: EpisodeResult.COLLISION,
    Outcome.TIMEOUT: EpisodeResult.TIMEOUT,
    Outcome.ABORTED: EpisodeResult.ABORTED,
}


def fill_failure(msg: FailureAnalysis, rep: FailureReport) -> None:
    for name in ("hit_kind", "hit_id", "sector", "timeout_class"):
        setattr(msg, name, getattr(rep, name))
    for name in ("bearing_deg", "visible_s", "robot_speed", "obstacle_speed",
                 "robot_closing_speed", "obstacle_closing_speed"):  # fmt: skip
        setattr(msg, name, float(getattr(rep, name)))
    through = rep.subgoal_through_inflation
    msg.subgoal_through_inflation = -1 if through is None else int(through)


class RobotPorts:
    """One robot's topics, frames and episode account. `ns` "": the only robot, on the
    node's own names; "robot1": names under robot1/ (its tf and tf_static too)."""

    def __init__(self, node: SimulatorNode, index: int, ns: str, frames: dict[str, str],
                 latched: QoSProfile, stamped: bool) -> None:  # fmt: skip
        pre = f"{ns}/" if ns else ""
        self.name, self.frames = ns or "robot", frames
        self.pub_scan = node.create_publisher(LaserScan, pre + "scan", 10)
        self.pub_odom = node.create_publisher(Odometry, pre + "odom", 10)
        self.pub_tf = node.create_publisher(TFMessage, pre + "tf" if ns else "/tf", 10)
        static = pre + "tf_static" if ns else "/tf_static"
        self.pub_tf_static = node.create_publisher(TFMessage, static, latched)
        self.pub_map = node.create_publisher(OccupancyGrid, pre + "map", latched)
        self.pub_result = node.create_publisher(EpisodeResult, pre + "navigation/result", 10)
        self.pub_goal = node.create_publisher(PoseStamped, pre + "navigation/goal", latched)
        self.cmd_topic = pre + "cmd_vel"
        subscribe_cmd_vel(node, self.cmd_topic, stamped, lambda m: node.on_cmd_vel(index, m))
        node.create_subscription(SubGoal, pre + "subgoal", self.on_subgoal, 10)
        self.scan = node.scan_template(frames["scan"])
        self.new_episode()

    def new_episode(self) -> None:
        self.trace = Trace()
        self.min_range, self.turn_changes, self.last_w = math.inf, [], None
        self.subgoal: tuple[float, float] | None = None
        self.cmd, self.cmd_wall = (0.0, 0.0), 0.0
        self.pending: tuple[float, float] | None = None  # lockstep: this step's command
        self.reported = False  # its episode result has gone out

    def on_subgoal(self, msg: SubGoal) -> None:
        self.subgoal = (msg.target.x, msg.target.y)

    def turned(self, w: float) -> None:
        """The episode's smoothness: |w_t - w_(t-1)| of the commands."""
        if self.last_w is not None:
            self.turn_changes.append(abs(w - self.last_w))
        self.last_w = w


def robot_frames(p: dict, ns: str) -> dict[str, str]:
    """The frame ids of a robot: the parameters', under a namespace prefixed with it."""
    pre = f"{ns}/" if ns else ""
    base = pre + str(p["robot_base_frame"])
    prefix = base.rpartition("/")[0] + "/" if "/" in base else ""  # "robot1/": frame prefix
    return {"map": str(p["map_frame"]), "odom": pre + str(p["odom_frame"]), "base": base,
            "link": prefix + "base_link", "scan": pre + str(p["scan_frame"])}  # fmt: skip


class SimulatorNode(Node):
    def __init__(self) -> None:
        super().__init__("simulator")
        p = declare_parameters(self, PARAMS)
        self.map_file = load_map(p["map"]) if p["map"] else None  # MapError: main()
        if self.map_file is not None:
            doc = world_from_map(self.map_file.grid, Path(p["map"]).stem)
            self.world = parse_world(doc, p["map"])
        else:
            self.world = load_world(p["world"])  # WorldError is handled in main()
        if p["mode"] not in ("lockstep", "realtime"):
            raise ValueError(f"parameter mode: expected lockstep or realtime, got {p['mode']!r}")
        if p["pair_mode"] not in MODES:
            raise ValueError(
                f"parameter pair_mode: expected one of {', '.join(MODES)}, got {p['pair_mode']!r}"
            )
        accel = float(p["wheel_accel_limit"])
        self.cfg = SimConfig(
            control_period=float(p["control_period"]),
            max_steps=int(p["max_episode_steps"]) or None,
            lidar=LidarSpec(
                beams=int(p["lidar_beams"]),
                noise_std=float(p["lidar_noise_std"]),
                dropout=float(p["lidar_dropout"]),
            ),
            scan_latency_periods=int(p["scan_latency_periods"]),
            odom_drift=float(p["odom_drift"]),
            wheel_slip=float(p["wheel_slip"]),
            lidar_backend=p["lidar_backend"],
            drive=p["drive"],
            min_linear=float(p["min_linear"]),
            wheel_accel_limit=accel if accel > 0 else None,
            end_episodes=bool(p["end_episodes"]),
        )
        n_robots = int(p["robots"])
        self.pair_mode = p["pair_mode"]
        if n_robots > 1:
            if self.cfg.lidar_backend != "analytic":
                raise ValueError(
                    "parameter robots: more than one robot needs lidar_backend analytic (the "
                    f"others' bodies), got {self.cfg.lidar_backend}"
                )
            self.multi: MultiRobotEngine | None = MultiRobotEngine(self.world, n_robots, self.cfg)
            self.engines = self.multi.engines
        else:
            self.multi, self.engines = None, [EpisodeEngine(self.world, self.cfg)]
        self.engine = self.engines[0]  # robot 1's: its scene is the world's
        n = int(p["check_episodes"])
        bad = unplaceable_episodes(self.world, self.engine.scene, int(p["seed"]), n, True)
        if bad:
            self.close()
            raise SpawnError(
                f"world {p['map'] or p['world']}: of the first {n} episodes of scenario seed "
                f"{p['seed']}, "
                f"some cannot be placed (episode {bad[0].episode}: {bad[0].error}); "
                "scripts/check_world.py lists them"
            )
        self.mode = p["mode"]
        self.cmd_timeout = float(p["cmd_timeout"])
        self.publish_goal = bool(p["publish_goal"])
        self.publish_map_to_odom = bool(p["publish_map_to_odom"])
        origin = Transform2D(*(float(p[f"odom_origin_{k}"]) for k in ("x", "y", "yaw")))
        self.odom_origin = origin  # map -> odom
        self.map_in_odom = None if origin == Transform2D() else origin.inverse()
        self.analysis_inflation = float(p["analysis_inflation"])

        latched = QoSProfile(
            depth=1,
            durability=DurabilityPolicy.TRANSIENT_LOCAL,
            reliability=ReliabilityPolicy.RELIABLE,
        )
        self.pub_clock = self.create_publisher(Clock, "/clock", 10)
        self.publish_obstacles = bool(p["publish_obstacles"])
        self.pub_obstacles = self.create_publisher(MarkerArray, "sim/obstacles", 10)
        self.boxes_shown = -1  # appeared boxes in the last /sim/obstacles
        stamped = bool(p["enable_stamped_cmd_vel"])
        names = [""] if n_robots == 1 else [f"{p['robot_prefix']}{i + 1}" for i in range(n_robots)]
        self.robots = [RobotPorts(self, i, ns, robot_frames(p, ns), latched, stamped)
                       for i, ns in enumerate(names)]  # fmt: skip
        self.create_service(ResetEpisode, "sim/reset", self.on_reset)
        self.diag = Diagnostics(self)
        self.diag.watch(*(r.cmd_topic for r in self.robots))
        self.diag.add(self.health)

        self.clock_offset = 0.0  # sim time at the start of the current episode
        self.episode_id = 0
        self._warned: dict[str, float] = {}

        if self.map_file is not None:
            grid = self.map_file.grid
        else:
            grid = rasterize(self.world, self.engine.scene.fixed, float(p["map_resolution"]))
        for robot in self.robots:
            robot.pub_map.publish(grid_message(grid, robot.frames["map"], to_time(0.0)))
            self.publish_static_tf(robot)
        first = episode_seed(int(p["seed"]), 0)
        self.current_seed = first
        self.start_episode(self.reset_engines(first))
        if self.mode == "realtime":
            period = self.cfg.control_period / max(float(p["real_time_factor"]), 1e-6)
            self.create_timer(period, self.on_timer)
        robots = (
            "" if n_robots == 1 else f", {n_robots} robots ({', '.join(names)}, {self.pair_mode})"
        )
        self.get_logger().info(
            f"world '{self.world.name}' ({p['map'] or p['world']}), mode {self.mode}, "
            f"lidar {self.cfg.lidar.beams} beams ({self.cfg.lidar_backend}), drive {self.cfg.drive}"
            + robots
        )

    # -- helpers ---------------------------------------------------------------------------
    def warn_throttled(self, key: str, text: str, period: float = 2.0) -> None:
        now = time.monotonic()
        if now - self._warned.get(key, -math.inf) >= period:
            self._warned[key] = now
            self.get_logger().warning(text)

    def scan_template(self, frame: str) -> LaserScan:
        s = LaserScan()
        s.header.frame_id = frame
        spec = self.cfg.lidar
        s.angle_min, s.angle_increment = 0.0, spec.angle_increment
        s.angle_max = spec.angle_increment * (spec.beams - 1)
        s.time_increment = 0.0
        s.scan_time = self.cfg.control_period
        s.range_min, s.range_max = spec.range_min, spec.range_max
        return s

    def reset_engines(
        self,
        seed: int,
        start: tuple[float, float, float] | None = None,
        goal: tuple[float, float] | None = None,
    ) -> list[StepResult]:
        """Every robot's first observation of the episode of `seed` (SpawnError: none
        changed)."""
        if self.multi is None:
            return [self.engine.reset(seed, start, goal)]
        if start is not None or goal is not None:
            raise SpawnError(
                f"{len(self.robots)} robots: a reset takes no start or goal; each robot's comes "
                f"from the scenario seed (pair_mode {self.pair_mode})"
            )
        return self.multi.reset(seed, self.pair_mode)

    def close(self) -> None:
        if self.multi is not None:
            self.multi.close()
        else:
            self.engine.close()

    def publish_static_tf(self, robot: RobotPorts) -> None:
        """The robot's fixed frames (base_footprint -> base_link -> base_scan, as the
        TurtleBot3 description has them) and, with `publish_map_to_odom`, map -> odom."""
        stamp, f = to_time(0.0), robot.frames
        fixed = [
            transform(f["base"], f["link"], 0, 0, WHEEL_RADIUS, 0, stamp),
            transform(
                f["link"], f["scan"], LIDAR_OFFSET_X, 0, LIDAR_HEIGHT - WHEEL_RADIUS, 0, stamp
            ),
        ]
        if self.publish_map_to_odom:
            o = self.odom_origin
            fixed.insert(0, transform(f["map"], f["odom"], o.x, o.y, 0, o.yaw, stamp))
        robot.pub_tf_static.publish(TFMessage(transforms=fixed))

    def publish(self, results: list[StepResult]) -> None:
        """/clock first, then per robot its episode result if it ended, /odom, /tf and
        /scan, one stamp (a robot whose episode has ended stands, its sensors on)."""
        t = max(r.t for r in results)  # the ended robots' episode clocks have stopped
        stamp = to_time(self.clock_offset + t)
        self.pub_clock.publish(Clock(clock=stamp))
        for robot, r in zip(self.robots, results, strict=True):
            self.publish_robot(robot, r, stamp)
        if self.publish_obstacles:
            self.publish_obstacle_markers(results, t, stamp)

    def publish_robot(self, robot: RobotPorts, r: StepResult, stamp) -> None:
        if not np.isnan(r.ranges).all():  # dropped returns are NaN
            robot.min_range = min(robot.min_range, float(np.nanmin(r.ranges)))
        if r.done and not robot.reported:
            self.publish_result(robot, r, stamp)
        o = r.odometry  # what the wheels say: the truth unless odometry faults are on
        x, y, yaw = o.x, o.y, o.yaw
        if self.map_in_odom is not None:  # the odom frame's origin lies elsewhere
            at = self.map_in_odom.compose(Transform2D(x, y, yaw))
            x, y, yaw = at.x, at.y, at.yaw
        f = robot.frames
        odom = Odometry()
        odom.header.stamp, odom.header.frame_id = stamp, f["odom"]
        odom.child_frame_id = f["base"]
        odom.pose.pose.position.x, odom.pose.pose.position.y = x, y
        odom.pose.pose.orientation = yaw_quaternion(yaw)
        odom.twist.twist.linear.x, odom.twist.twist.angular.z = r.v, r.w
        robot.pub_odom.publish(odom)
        tf = transform(f["odom"], f["base"], x, y, 0.0, yaw, stamp)
        robot.pub_tf.publish(TFMessage(transforms=[tf]))
        scan = robot.scan
        scan.header.stamp = stamp
        scan.ranges = array("f", r.ranges.astype("float32").tobytes())
        robot.pub_scan.publish(scan)

    def publish_obstacle_markers(self, results: list[StepResult], t: float, stamp) -> None:
        e = self.engine
        first = all(r.step == 0 for r in results)
        moving = self.world.moving_obstacles or self.multi is not None  # robots move
        if first or moving or len(e.appeared_at) != self.boxes_shown:
            bots = []
            if self.multi is not None:
                at = zip(self.robots, results, strict=True)
                bots = [(b.name, r.pose.x, r.pose.y) for b, r in at]
            self.pub_obstacles.publish(
                obstacle_markers(e.scene, e.appeared_at, t, stamp, first, bots)
            )
            self.boxes_shown = len(e.appeared_at)

    def start_episode(self, results: list[StepResult]) -> None:
        """Each robot's goal on navigation/goal (so the planning chain can plan), then the
        first observations; all carry the episode's first stamp."""
        for robot, e, r in zip(self.robots, self.engines, results, strict=True):
            robot.new_episode()
            robot.trace.add(r.t, r.pose.x, r.pose.y, r.pose.yaw, r.v, r.w, None)
            if self.publish_goal:
                goal = PoseStamped()
                goal.header.stamp = to_time(self.clock_offset + r.t)
                goal.header.frame_id = robot.frames["map"]
                goal.pose.position.x, goal.pose.position.y = e.scenario.goal
                goal.pose.orientation.w = 1.0
                robot.pub_goal.publish(goal)
        self.publish(results)

    def publish_result(self, robot: RobotPorts, r: StepResult, stamp) -> None:
        robot.reported = True
        msg = EpisodeResult()
        msg.header.stamp, msg.header.frame_id = stamp, robot.frames["map"]
        msg.episode_id, msg.seed = self.episode_id, self.current_seed
        msg.outcome = OUTCOME_CODES[r.outcome]
        msg.steps, msg.sim_time = r.step, r.t
        msg.path_length, msg.cumulative_reward = r.path_length, r.cumulative_reward
        ch = robot.turn_changes
        msg.smoothness = sum(ch) / len(ch) if ch else math.nan
        msg.min_clearance = robot.min_range
        if r.outcome in (Outcome.COLLISION, Outcome.TIMEOUT):
            fill_failure(msg.failure, self.analyse(robot, r))
        robot.pub_result.publish(msg)
        who = "" if self.multi is None else f" {robot.name}"
        self.get_logger().info(
            f"episode {self.episode_id} (seed {self.current_seed}){who}: "
            f"{r.outcome.name} after {r.step} steps, {r.path_length:.2f} m"
        )

    def analyse(self, robot: RobotPorts, r: StepResult) -> FailureReport:
        """Why the episode failed, from its scene and trace (ground truth, for evaluation);
        a collision within reach of another robot's body was with that robot."""
        e = self.engine
        rep = analyse(
            e.scene, e.appeared_at, robot.trace, r.outcome.name, self.cfg.lidar,
            inflation=self.analysis_inflation,
        )  # fmt: skip
        if r.outcome == Outcome.COLLISION:
            for other, o in zip(self.robots, self.engines, strict=True):
                p = o.last.pose
                near = math.hypot(p.x - r.pose.x, p.y - r.pose.y) < 2 * FOOTPRINT_RADIUS + 0.05
                if other is not robot and near:
                    return FailureReport(r.outcome.name, hit_kind="robot", hit_id=other.name)
        return rep

    def advance(self, commands: list[tuple[float, float]]) -> None:
        """One control period for every robot still in its episode."""
        if all(e.last is None or e.last.done for e in self.engines):
            self.warn_throttled("ended", "episode has ended: call /sim/reset; /cmd_vel ignored")
            return
        running = [not e.last.done for e in self.engines]
        for robot, (_, w), moves in zip(self.robots, commands, running, strict=True):
            if moves:
                robot.turned(w)
        blocked = sum(e.blocked_steps for e in self.engines)
        if self.multi is None:
            v, w = commands[0]
            results = [self.engine.step(v, w, self.robots[0].subgoal)]
        else:
            results = self.multi.step(commands, [robot.subgoal for robot in self.robots])
        if sum(e.blocked_steps for e in self.engines) > blocked:
            self.warn_throttled("blocked", "the robot is against an obstacle: that step not taken")
        for robot, r, moves in zip(self.robots, results, running, strict=True):
            if moves:
                robot.trace.add(r.t, r.pose.x, r.pose.y, r.pose.yaw, r.v, r.w, robot.subgoal)
        self.publish(results)

    # -- callbacks -------------------------------------------------------------------------
    def health(self) -> tuple[bytes, str, dict[str, object]]:
        last = self.engine.last
        values = {"mode": self.mode, "episode": self.episode_id,
                  "step": last.step if last else 0}  # fmt: skip
        for robot, e in zip(self.robots, self.engines, strict=True):
            key = "outcome" if self.multi is None else f"{robot.name} outcome"
            values[key] = e.last.outcome.name if e.last else "none"
        return OK, "", values

    def on_cmd_vel(self, index: int, msg: Twist) -> None:
        robot = self.robots[index]
        self.diag.seen(robot.cmd_topic)
        v, w, problem = sanitize_command(msg.linear.x, msg.angular.z, self.cfg.min_linear)
        if problem is not None:
            self.warn_throttled("cmd", f"{robot.cmd_topic}: {problem}")
        robot.cmd, robot.cmd_wall = (v, w), time.monotonic()
        if self.mode != "lockstep":
            return
        robot.pending = (v, w)
        # one period once every robot still in its episode has sent this step's command
        waiting = [r.pending is None and not e.last.done
                   for r, e in zip(self.robots, self.engines, strict=True)]  # fmt: skip
        if not any(waiting):
            commands = [r.pending or (0.0, 0.0) for r in self.robots]
            for r in self.robots:
                r.pending = None
            self.advance(commands)

    def on_timer(self) -> None:
        now = time.monotonic()
        self.advance([r.cmd if now - r.cmd_wall <= self.cmd_timeout else (0.0, 0.0)
                      for r in self.robots])  # fmt: skip

    def on_reset(
        self, req: ResetEpisode.Request, res: ResetEpisode.Response
    ) -> ResetEpisode.Response:
        start = (req.start.x, req.start.y, req.start.theta) if req.use_start else None
        goal = (req.goal.x, req.goal.y) if req.use_goal else None
        previous = [e.last for e in self.engines]
        try:
            results = self.reset_engines(int(req.seed), start, goal)
        except SpawnError as exc:
            res.success, res.message = False, str(exc)
            self.get_logger().warning(f"/sim/reset refused: {exc}")
            return res  # sample_scenario raised before the engine changed: episode intact
        if previous[0] is not None:
            self.clock_offset += max(r.t for r in previous) + self.cfg.control_period
        self.episode_id += 1
        self.current_seed = int(req.seed)
        sc = self.engine.scenario
        res.success = True
        res.message = (
            f"episode {self.episode_id} of world '{self.world.name}', "
            f"seed {req.seed}, {len(sc.random)} random obstacle(s)"
        )
        res.start = Pose2D(x=sc.start[0], y=sc.start[1], theta=sc.start[2])
        res.goal = Pose2D(x=sc.goal[0], y=sc.goal[1], theta=0.0)
        for e in self.engines:
            (x, y, yaw), (gx, gy) = e.scenario.start, e.scenario.goal
            res.starts.append(Pose2D(x=x, y=y, theta=yaw))
            res.goals.append(Pose2D(x=gx, y=gy, theta=0.0))
        res.stamp = to_time(self.clock_offset + results[0].t)
        res.scan_subscribers = min(r.pub_scan.get_subscription_count() for r in self.robots)
        res.odom_subscribers = min(r.pub_odom.get_subscription_count() for r in self.robots)
        self.start_episode(results)
        return res


def main(argv: list[str] | None = None) -> int:
    # a malformed world or a bad parameter: exit code 2 and one line naming file and key
    return run_node(
        "simulator",
        SimulatorNode,
        argv,
        fatal=(WorldError, MapError, ValueError),
        on_exit=lambda node: node.close(),
    )


if __name__ == "__main__":
    sys.exit(main())
