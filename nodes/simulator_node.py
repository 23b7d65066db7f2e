#!/usr/bin/env python3
"""PyBullet TurtleBot3 Burger simulator: /scan, /odom, /tf, /clock, /map, /sim/reset.

With `publish_obstacles` it also publishes the ground truth of what moves and appears on
/sim/obstacles (visualization_msgs/MarkerArray, `hybridnav_ros.obstacle_markers`): with
every step while anything moves, else when a box appears. For bags, plots and the live
view only; no navigation node subscribes to it.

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
from hybridnav.task.reward import Outcome
from hybridnav.task.transform_tree import Transform2D
from hybridnav.world.map_file import MapError, load_map, world_from_map
from hybridnav.world.occupancy import rasterize
from hybridnav.world.robot import LIDAR_HEIGHT, LIDAR_OFFSET_X, WHEEL_RADIUS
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
        self.engine = EpisodeEngine(self.world, self.cfg)
        n = int(p["check_episodes"])
        bad = unplaceable_episodes(self.world, self.engine.scene, int(p["seed"]), n, True)
        if bad:
            self.engine.close()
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
        base = str(p["robot_base_frame"])
        prefix = base.rpartition("/")[0] + "/" if "/" in base else ""  # "robot1/": frame prefix
        self.frames = {"map": str(p["map_frame"]), "odom": str(p["odom_frame"]), "base": base,
                       "link": prefix + "base_link", "scan": str(p["scan_frame"])}  # fmt: skip
        self.analysis_inflation = float(p["analysis_inflation"])
        self.trace = Trace()

        latched = QoSProfile(
            depth=1,
            durability=DurabilityPolicy.TRANSIENT_LOCAL,
            reliability=ReliabilityPolicy.RELIABLE,
        )
        self.pub_clock = self.create_publisher(Clock, "/clock", 10)
        self.pub_scan = self.create_publisher(LaserScan, "scan", 10)
        self.pub_odom = self.create_publisher(Odometry, "odom", 10)
        self.pub_tf = self.create_publisher(TFMessage, "/tf", 10)
        self.pub_tf_static = self.create_publisher(TFMessage, "/tf_static", latched)
        self.pub_map = self.create_publisher(OccupancyGrid, "map", latched)
        self.pub_result = self.create_publisher(EpisodeResult, "navigation/result", 10)
        self.pub_goal = self.create_publisher(PoseStamped, "navigation/goal", latched)
        self.publish_obstacles = bool(p["publish_obstacles"])
        self.pub_obstacles = self.create_publisher(MarkerArray, "sim/obstacles", 10)
        self.boxes_shown = -1  # appeared boxes in the last /sim/obstacles
        subscribe_cmd_vel(self, "cmd_vel", bool(p["enable_stamped_cmd_vel"]), self.on_cmd_vel)
        self.create_subscription(SubGoal, "subgoal", self.on_subgoal, 10)
        self.create_service(ResetEpisode, "sim/reset", self.on_reset)
        self.diag = Diagnostics(self)
        self.diag.watch("cmd_vel")
        self.diag.add(self.health)

        self.clock_offset = 0.0  # sim time at the start of the current episode
        self.episode_id = 0
        self.subgoal: tuple[float, float] | None = None
        self.cmd = (0.0, 0.0)
        self.cmd_wall = 0.0
        self._warned: dict[str, float] = {}
        self._scan = self._scan_template()

        if self.map_file is not None:
            grid = self.map_file.grid
        else:
            grid = rasterize(self.world, self.engine.scene.fixed, float(p["map_resolution"]))
        self.pub_map.publish(grid_message(grid, self.frames["map"], to_time(0.0)))
        self.publish_static_tf()
        first = episode_seed(int(p["seed"]), 0)
        self.current_seed = first
        self.start_episode(self.engine.reset(first))
        if self.mode == "realtime":
            period = self.cfg.control_period / max(float(p["real_time_factor"]), 1e-6)
            self.create_timer(period, self.on_timer)
        self.get_logger().info(
            f"world '{self.world.name}' ({p['map'] or p['world']}), mode {self.mode}, "
            f"lidar {self.cfg.lidar.beams} beams ({self.cfg.lidar_backend}), drive {self.cfg.drive}"
        )

    # -- helpers ---------------------------------------------------------------------------
    def warn_throttled(self, key: str, text: str, period: float = 2.0) -> None:
        now = time.monotonic()
        if now - self._warned.get(key, -math.inf) >= period:
            self._warned[key] = now
            self.get_logger().warning(text)

    def _scan_template(self) -> LaserScan:
        s = LaserScan()
        s.header.frame_id = self.frames["scan"]
        spec = self.cfg.lidar
        s.angle_min, s.angle_increment = 0.0, spec.angle_increment
        s.angle_max = spec.angle_increment * (spec.beams - 1)
        s.time_increment = 0.0
        s.scan_time = self.cfg.control_period
        s.range_min, s.range_max = spec.range_min, spec.range_max
        return s

    def publish_static_tf(self) -> None:
        """The robot's fixed frames (base_footprint -> base_link -> base_scan, as the
        TurtleBot3 description has them) and, with `publish_map_to_odom`, map -> odom."""
        stamp, f = to_time(0.0), self.frames
        fixed = [
            transform(f["base"], f["link"], 0, 0, WHEEL_RADIUS, 0, stamp),
            transform(
                f["link"], f["scan"], LIDAR_OFFSET_X, 0, LIDAR_HEIGHT - WHEEL_RADIUS, 0, stamp
            ),
        ]
        if self.publish_map_to_odom:
            o = self.odom_origin
            fixed.insert(0, transform(f["map"], f["odom"], o.x, o.y, 0, o.yaw, stamp))
        self.pub_tf_static.publish(TFMessage(transforms=fixed))

    def publish(self, r: StepResult) -> None:
        """/clock first, the episode result if it ended, then /odom, /tf, /scan, one stamp."""
        stamp = to_time(self.clock_offset + r.t)
        if not np.isnan(r.ranges).all():  # dropped returns are NaN
            self.min_range = min(self.min_range, float(np.nanmin(r.ranges)))
        self.pub_clock.publish(Clock(clock=stamp))
        if r.done:
            self.publish_result(r, stamp)
        o = r.odometry  # what the wheels say: the truth unless odometry faults are on
        x, y, yaw = o.x, o.y, o.yaw
        if self.map_in_odom is not None:  # the odom frame's origin lies elsewhere
            at = self.map_in_odom.compose(Transform2D(x, y, yaw))
            x, y, yaw = at.x, at.y, at.yaw
        odom = Odometry()
        odom.header.stamp, odom.header.frame_id = stamp, self.frames["odom"]
        odom.child_frame_id = self.frames["base"]
        odom.pose.pose.position.x, odom.pose.pose.position.y = x, y
        odom.pose.pose.orientation = yaw_quaternion(yaw)
        odom.twist.twist.linear.x, odom.twist.twist.angular.z = r.v, r.w
        self.pub_odom.publish(odom)
        f = self.frames
        tf = transform(f["odom"], f["base"], x, y, 0.0, yaw, stamp)
        self.pub_tf.publish(TFMessage(transforms=[tf]))
        scan = self._scan
        scan.header.stamp = stamp
        scan.ranges = array("f", r.ranges.astype("float32").tobytes())
        self.pub_scan.publish(scan)
        if self.publish_obstacles:
            self.publish_obstacle_markers(r, stamp)

    def publish_obstacle_markers(self, r: StepResult, stamp) -> None:
        e = self.engine
        first = r.step == 0
        if first or self.world.moving_obstacles or len(e.appeared_at) != self.boxes_shown:
            self.pub_obstacles.publish(obstacle_markers(e.scene, e.appeared_at, r.t, stamp, first))
            self.boxes_shown = len(e.appeared_at)

    def start_episode(self, r: StepResult) -> None:
        """The episode's goal on /navigation/goal (so the planning chain can plan), then its first
        observation; both carry the episode's first stamp."""
        self.min_range, self.turn_changes, self.last_w = math.inf, [], None
        self.trace = Trace()
        self.trace.add(r.t, r.pose.x, r.pose.y, r.pose.yaw, r.v, r.w, None)
        if self.publish_goal:
            goal = PoseStamped()
            goal.header.stamp = to_time(self.clock_offset + r.t)
            goal.header.frame_id = self.frames["map"]
            goal.pose.position.x, goal.pose.position.y = self.engine.scenario.goal
            goal.pose.orientation.w = 1.0
            self.pub_goal.publish(goal)
        self.publish(r)

    def publish_result(self, r: StepResult, stamp) -> None:
        msg = EpisodeResult()
        msg.header.stamp, msg.header.frame_id = stamp, self.frames["map"]
        msg.episode_id, msg.seed = self.episode_id, self.current_seed
        msg.outcome = OUTCOME_CODES[r.outcome]
        msg.steps, msg.sim_time = r.step, r.t
        msg.path_length, msg.cumulative_reward = r.path_length, r.cumulative_reward
        ch = self.turn_changes
        msg.smoothness = sum(ch) / len(ch) if ch else math.nan
        msg.min_clearance = self.min_range
        if r.outcome in (Outcome.COLLISION, Outcome.TIMEOUT):
            fill_failure(msg.failure, self.analyse(r))
        self.pub_result.publish(msg)
        self.get_logger().info(
            f"episode {self.episode_id} (seed {self.current_seed}): "
            f"{r.outcome.name} after {r.step} steps, {r.path_length:.2f} m"
        )

    def analyse(self, r: StepResult) -> FailureReport:
        """Why the episode failed, from its scene and trace (ground truth, for evaluation)."""
        e = self.engine
        return analyse(
            e.scene, e.appeared_at, self.trace, r.outcome.name, self.cfg.lidar,
            inflation=self.analysis_inflation,
        )  # fmt: skip

    def advance(self, v: float, w: float) -> None:
        last = self.engine.last
        if last is None or last.done:
            self.warn_throttled("ended", "episode has ended: call /sim/reset; /cmd_vel ignored")
            return
        if self.last_w is not None:
            self.turn_changes.append(abs(w - self.last_w))
        self.last_w = w
        blocked = self.engine.blocked_steps
        r = self.engine.step(v, w, self.subgoal)
        if self.engine.blocked_steps > blocked:
            self.warn_throttled("blocked", "the robot is against an obstacle: that step not taken")
        self.trace.add(r.t, r.pose.x, r.pose.y, r.pose.yaw, r.v, r.w, self.subgoal)
        self.publish(r)

    # -- callbacks -------------------------------------------------------------------------
    def health(self) -> tuple[bytes, str, dict[str, object]]:
        last = self.engine.last
        values = {"mode": self.mode, "episode": self.episode_id,
                  "step": last.step if last else 0,
                  "outcome": last.outcome.name if last else "none"}  # fmt: skip
        return OK, "", values

    def on_cmd_vel(self, msg: Twist) -> None:
        self.diag.seen("cmd_vel")
        v, w, problem = sanitize_command(msg.linear.x, msg.angular.z, self.cfg.min_linear)
        if problem is not None:
            self.warn_throttled("cmd", f"/cmd_vel: {problem}")
        self.cmd, self.cmd_wall = (v, w), time.monotonic()
        if self.mode == "lockstep":
            self.advance(v, w)

    def on_timer(self) -> None:
        v, w = self.cmd
        if time.monotonic() - self.cmd_wall > self.cmd_timeout:
            v, w = 0.0, 0.0
        self.advance(v, w)

    def on_subgoal(self, msg: SubGoal) -> None:
        self.subgoal = (msg.target.x, msg.target.y)

    def on_reset(
        self, req: ResetEpisode.Request, res: ResetEpisode.Response
    ) -> ResetEpisode.Response:
        start = (req.start.x, req.start.y, req.start.theta) if req.use_start else None
        goal = (req.goal.x, req.goal.y) if req.use_goal else None
        previous = self.engine.last
        try:
            r = self.engine.reset(int(req.seed), start, goal)
        except SpawnError as exc:
            res.success, res.message = False, str(exc)
            self.get_logger().warning(f"/sim/reset refused: {exc}")
            return res  # sample_scenario raised before the engine changed: episode intact
        if previous is not None:
            self.clock_offset += previous.t + self.cfg.control_period
        self.episode_id += 1
        self.current_seed = int(req.seed)
        self.subgoal = None
        self.cmd = (0.0, 0.0)
        sc = self.engine.scenario
        res.success = True
        res.message = (
            f"episode {self.episode_id} of world '{self.world.name}', "
            f"seed {req.seed}, {len(sc.random)} random obstacle(s)"
        )
        res.start = Pose2D(x=sc.start[0], y=sc.start[1], theta=sc.start[2])
        res.goal = Pose2D(x=sc.goal[0], y=sc.goal[1], theta=0.0)
        res.stamp = to_time(self.clock_offset + r.t)
        res.scan_subscribers = self.pub_scan.get_subscription_count()
        res.odom_subscribers = self.pub_odom.get_subscription_count()
        self.start_episode(r)
        return res


def main(argv: list[str] | None = None) -> int:
    # a malformed world or a bad parameter: exit code 2 and one line naming file and key
    return run_node(
        "simulator",
        SimulatorNode,
        argv,
        fatal=(WorldError, MapError, ValueError),
        on_exit=lambda node: node.engine.close(),
    )


if __name__ == "__main__":
    sys.exit(main())
