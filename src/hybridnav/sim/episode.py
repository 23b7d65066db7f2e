"""The episode engine: one reset and one step, shared by the ROS simulator node and the Env.

A step applies one command for one control period: the drive moves the robot,
sim time advances, moving obstacles take their pose at the new time, random
obstacles appear when due, the LiDAR scans, and collision, goal and timeout are
checked in that order of precedence. The reward is measured against the
sub-goal in force during the step (the final goal when none is given).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Literal

import numpy as np

from hybridnav.sim.drive import (
    BulletWheelDrive,
    Drive,
    KinematicDrive,
    Pose2,
    integrate_arc,
    wrap_angle,
)
from hybridnav.sim.lidar import AnalyticLidar, BulletLidar, LidarSpec, measured_ranges
from hybridnav.task.reward import Outcome, RewardConfig, step_reward
from hybridnav.world.robot import FOOTPRINT_RADIUS, LIDAR_OFFSET_X, MAX_ANGULAR, MAX_LINEAR, URDF
from hybridnav.world.scenario import Scenario, sample_scenario
from hybridnav.world.scene import Scene
from hybridnav.world.shapes import F, ShapeSet, signed_distance
from hybridnav.world.world_file import World


@dataclass(frozen=True)
class SimConfig:
    control_period: float = 0.1
    max_steps: int | None = None  # None: the world's max_episode_time (60 s by default)
    goal_tolerance: float = 0.2
    # collision: any surface within this distance of the LiDAR (design section 6) ...
    collision_distance: float = 0.2
    # ... or within the footprint radius of the robot centre, checked along the motion
    footprint_radius: float = FOOTPRINT_RADIUS
    collision_substeps: int = 4
    lidar: LidarSpec = field(default_factory=LidarSpec)
    lidar_backend: Literal["analytic", "pybullet"] = "analytic"
    drive: Literal["kinematic", "bullet"] = "kinematic"
    # slowest linear speed [m/s]: 0 is the design's action box; below 0 a slow reverse
    min_linear: float = 0.0
    wheel_accel_limit: float | None = None
    reward: RewardConfig = field(default_factory=RewardConfig)
    # sensor faults (design section 12), all seeded per episode and off by default; the LiDAR's
    # noise and dropped returns are in `lidar`
    scan_latency_periods: int = 0  # the scan reported is the one of this many steps before
    odom_drift: float = 0.0  # [rad/m] std of the odometry's heading bias, drawn per episode
    wheel_slip: float = 0.0  # each step the wheels slip by U(0, this) of the command
    # False: free-running (`launch.py bringup`): no success, timeout or collision ends the
    # episode; a step that would collide is not taken (the robot stands blocked), as a
    # bumper-stopped robot would, and `blocked_steps` counts them
    end_episodes: bool = True


def sanitize_command(
    v: float, w: float, min_linear: float = 0.0
) -> tuple[float, float, str | None]:
    """Clamp (v, w) to the action box (v from `min_linear`); a non-finite value becomes a
    zero command.

    Returns the command to apply and a description of what was wrong, if anything.
    """
    if not (math.isfinite(v) and math.isfinite(w)):
        return 0.0, 0.0, f"non-finite command v={v}, w={w}: applying zero velocity"
    cv = min(max(v, min_linear), MAX_LINEAR)
    cw = min(max(w, -MAX_ANGULAR), MAX_ANGULAR)
    note = None
    if (cv, cw) != (v, w):
        note = f"command v={v:.3f}, w={w:.3f} clamped to v={cv:.3f}, w={cw:.3f}"
    return cv, cw, note


@dataclass
class StepResult:
    t: float
    step: int
    pose: Pose2  # the truth, that the episode is judged on
    v: float
    w: float
    ranges: F  # what the LiDAR reports (REP-117 conventions)
    min_true_range: float
    clearance: float  # robot centre to the nearest surface, minus the footprint radius
    reward: float
    outcome: Outcome
    goal_distance: float
    path_length: float
    cumulative_reward: float
    odom: Pose2 | None = None  # what the wheel odometry says, where it drifts from `pose`

    @property
    def odometry(self) -> Pose2:
        """The pose a robot knows from its wheels: `pose` unless odometry faults are on."""
        return self.pose if self.odom is None else self.odom

    @property
    def done(self) -> bool:
        return self.outcome != Outcome.RUNNING


class EpisodeEngine:
    """Owns the scene, drive and LiDAR of one world; `reset` then `step` until done."""

    def __init__(self, world: World, cfg: SimConfig | None = None) -> None:
        self.world, self.cfg = world, cfg or SimConfig()
        limit = self.cfg.max_steps
        self.max_steps = (
            round(world.max_episode_time / self.cfg.control_period) if limit is None else limit
        )
        if not -MAX_LINEAR <= self.cfg.min_linear <= 0.0:
            raise ValueError(f"min_linear: expected a value in [{-MAX_LINEAR}, 0], got "
                             f"{self.cfg.min_linear}")  # fmt: skip
        self.scene = Scene.of(world)
        self._bullet = None
        needs_bullet = self.cfg.lidar_backend == "pybullet" or self.cfg.drive == "bullet"
        if needs_bullet:
            from hybridnav.sim.bullet_scene import BulletScene

            self._bullet = BulletScene(self.scene)
        self.lidar_analytic = AnalyticLidar(self.cfg.lidar)
        self.lidar_bullet = (
            BulletLidar(self.cfg.lidar, self._bullet.client)
            if self.cfg.lidar_backend == "pybullet"
            else None
        )
        if self.cfg.drive == "bullet":
            self.drive: Drive = BulletWheelDrive(
                self._bullet.client, str(URDF), self.cfg.wheel_accel_limit
            )
        else:
            self.drive = KinematicDrive(self.cfg.wheel_accel_limit)
        self.scenario: Scenario | None = None
        self.last: StepResult | None = None
        self.blocked_steps = 0  # free-running steps not taken: they would have collided
        self.appeared: set[int] = set()
        self.appeared_at: dict[int, float] = {}  # random obstacle -> sim time it appeared
        # other robots' bodies in the same world (`multi_robot`): seen, hit, and kept clear
        # of by an appearing box, as any obstacle (the analytic LiDAR only)
        self.others = ShapeSet.empty()
        self.rng = np.random.default_rng(0)
        self.faults = np.random.default_rng(0)  # dropped returns, slip, drift: apart from noise
        self.scans: list[F] = []  # the last scans measured, for the latency
        self.odom: Pose2 | None = None  # the odometry's pose, with drift or slip on
        self.heading_bias = 0.0  # [rad/m] this episode's odometry heading drift

    # -- state at the current time -------------------------------------------------------
    def shapes_now(self, t: float) -> ShapeSet:
        at = self.scene.at(t, self.appeared)
        return ShapeSet.concat(at, self.others) if len(self.others) else at

    def _update_appeared(self, t: float, pose: Pose2) -> None:
        for i, rb in enumerate(self.scene.random):
            if i in self.appeared or rb.appear_time > t:
                continue
            xs = np.array([pose.x, *self.others.circles[:, 0]])
            ys = np.array([pose.y, *self.others.circles[:, 1]])
            d = float(signed_distance(rb.shapes(), xs, ys).min())  # from every robot
            # never drop a box onto the robot, nor where turning in place would bring the LiDAR
            # within the collision distance of it
            reach = max(
                self.cfg.footprint_radius, self.cfg.collision_distance + abs(LIDAR_OFFSET_X)
            )
            if d > reach + 0.1:
                self.appeared.add(i)
                self.appeared_at[i] = t

    def _observe(
        self, t: float, step: int, pose: Pose2, substeps: list[Pose2]
    ) -> tuple[F, float, float, Outcome, float]:
        """Scan at t and judge the step: (true ranges, min range, clearance, outcome, d_goal)."""
        self._update_appeared(t, pose)
        shapes = self.shapes_now(t)
        if self.lidar_bullet is not None:
            self._bullet.update(t, self.appeared)
            true = self.lidar_bullet.true_ranges(pose.x, pose.y, pose.yaw)
        else:
            true = self.lidar_analytic.true_ranges(shapes, pose.x, pose.y, pose.yaw)
        xs = np.array([p.x for p in substeps] + [pose.x])
        ys = np.array([p.y for p in substeps] + [pose.y])
        sd = signed_distance(shapes, xs, ys)
        min_true = float(true.min()) if len(true) else math.inf
        gx, gy = self.scenario.goal
        dgoal = math.hypot(gx - pose.x, gy - pose.y)
        outcome = Outcome.RUNNING
        if step > 0:
            hit_lidar = min_true < self.cfg.collision_distance
            if hit_lidar or float(sd.min()) < self.cfg.footprint_radius:
                outcome = Outcome.COLLISION
            elif not self.cfg.end_episodes:
                pass
            elif dgoal < self.cfg.goal_tolerance:
                outcome = Outcome.SUCCESS
            elif step >= self.max_steps:
                outcome = Outcome.TIMEOUT
        return true, min_true, float(sd[-1]) - self.cfg.footprint_radius, outcome, dgoal

    def _result(
        self,
        t: float,
        step: int,
        substeps: list[Pose2],
        d_prev: float | None,
        target: tuple[float, float],
        path: float,
        cum_before: float,
    ) -> StepResult:
        """Observe at t and score the step against `target` (no reward when d_prev is None)."""
        pose = self.drive.pose
        true, min_true, clearance, outcome, dgoal = self._observe(t, step, pose, substeps)
        reward = 0.0
        if d_prev is not None:
            d_now = math.hypot(target[0] - pose.x, target[1] - pose.y)
            reward = step_reward(self.cfg.reward, outcome, d_prev, d_now, min_true)
        measured = measured_ranges(self.cfg.lidar, true, self.rng, self.faults)
        if self.cfg.scan_latency_periods > 0:
            self.scans = [*self.scans, measured][-(self.cfg.scan_latency_periods + 1) :]
            measured = self.scans[0]  # at the start, the first scan until enough are in
        return StepResult(
            t,
            step,
            pose,
            self.drive.v,
            self.drive.w,
            measured,
            min_true,
            clearance,
            reward,
            outcome,
            dgoal,
            path,
            cum_before + reward,
            self.odom,
        )

    # -- the two entry points ------------------------------------------------------------
    def reset(
        self,
        seed: int,
        start: tuple[float, float, float] | None = None,
        goal: tuple[float, float] | None = None,
    ) -> StepResult:
        """Start the episode of `seed` (raises SpawnError for a bad start or goal)."""
        scenario = sample_scenario(self.world, self.scene, seed, start, goal)
        self.scenario = scenario
        self.scene = Scene(self.world, self.scene.fixed, scenario.random)
        if self._bullet is not None:
            self._bullet.set_random(self.scene)
            self._bullet.update(0.0, set())
        self.appeared, self.appeared_at = set(), {}
        self.rng = np.random.default_rng([seed, 1])  # LiDAR noise, independent of the draws
        self.faults = np.random.default_rng([seed, 2])
        self.scans = []
        drifts = self.cfg.odom_drift > 0 or self.cfg.wheel_slip > 0
        self.odom = Pose2(*scenario.start) if drifts else None
        self.heading_bias = float(self.faults.normal(0.0, self.cfg.odom_drift)) if drifts else 0.0
        self.drive.reset(Pose2(*scenario.start))
        self.last = self._result(0.0, 0, [], None, scenario.goal, 0.0, 0.0)
        return self.last

    def step(self, v: float, w: float, subgoal: tuple[float, float] | None = None) -> StepResult:
        """Apply (v, w) for one control period. Non-finite commands raise ValueError."""
        if self.last is None or self.scenario is None:
            raise RuntimeError("step() before reset()")
        if self.last.done:
            raise RuntimeError(f"episode already ended ({self.last.outcome.name}); reset() first")
        if not (math.isfinite(v) and math.isfinite(w)):
            raise ValueError(f"non-finite command v={v}, w={w}")
        v, w, _ = sanitize_command(v, w, self.cfg.min_linear)
        prev, dt = self.last, self.cfg.control_period
        target = subgoal if subgoal is not None else self.scenario.goal
        d_prev = math.hypot(target[0] - prev.pose.x, target[1] - prev.pose.y)
        if self.odom is not None:  # the encoders count the command; the wheels may slip
            slip = 1.0 - float(self.faults.uniform(0.0, self.cfg.wheel_slip))
            moved = integrate_arc(self.odom, v, w, dt)
            bias = self.heading_bias * abs(v) * dt
            self.odom = Pose2(moved.x, moved.y, wrap_angle(moved.yaw + bias))
            self.drive.step(v * slip, w * slip, dt)
        else:
            self.drive.step(v, w, dt)
        pose = self.drive.pose
        n = self.cfg.collision_substeps
        substeps = [
            integrate_arc(prev.pose, self.drive.v, self.drive.w, dt * k / n) for k in range(1, n)
        ]
        t = (prev.step + 1) * dt
        path = prev.path_length + math.hypot(pose.x - prev.pose.x, pose.y - prev.pose.y)
        self.last = self._result(
            t, prev.step + 1, substeps, d_prev, target, path, prev.cumulative_reward
        )
        if not self.cfg.end_episodes and self.last.outcome == Outcome.COLLISION:
            self.blocked_steps += 1  # free-running: the robot stays where it was, stopped
            self.drive.reset(prev.pose)
            self.odom = prev.odom
            self.scans = self.scans[:-1]  # the step's scan, taken again from where it stands
            r = self._result(t, prev.step + 1, [], None, target, prev.path_length, 0.0)
            self.last = replace(
                r, outcome=Outcome.RUNNING, cumulative_reward=prev.cumulative_reward
            )
        return self.last

    def close(self) -> None:
        if self._bullet is not None:
            self._bullet.close()
