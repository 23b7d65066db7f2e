"""The planner chain in one process: what the re-planning monitor, the planner server and the
sub-goal manager do over ROS, step by step, for the Gymnasium benchmark.

Per scan: the costmap marks and clears it; a new goal, no plan, the robot off the plan or
the rest of the plan blocked (at most once per `replan_interval`) asks the planner for a
route from the robot's position; a failed re-plan keeps the last plan in force, and only a
goal with no plan at all gets the goal alone as its plan. The sub-goal is the farthest
waypoint within `lookahead` in line of sight on the costmap. One difference from the ROS
chain: the sub-goal's line of sight is checked on this scan's costmap, where the sub-goal
manager sees the monitor's /global_costmap, published every 0.5 s and at each plan.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from hybridnav.planning.costmap import Costmap, CostmapConfig
from hybridnav.planning.obstacle_tracker import ObstacleTracker, Track
from hybridnav.planning.planner import (
    NARROW_INFLATION,
    NoPath,
    Point,
    narrow_map_costmap,
    plan_route,
)
from hybridnav.planning.planner_registry import default_replan_timeout, make_planner, query_seed
from hybridnav.planning.subgoals import ReplanTriggers, SubGoal, SubGoalSelector
from hybridnav.planning.wall_distance import WallDistance
from hybridnav.world.occupancy import Grid
from hybridnav.world.robot import LIDAR_OFFSET_X, lidar_origin


@dataclass(frozen=True)
class ChainConfig:
    """The defaults of the planner node (config/hybridnav.yaml) and the monitor's and sub-goal
    manager's parameters."""

    algorithm: str = "rrt"
    fallback_algorithm: str = "astar"  # the planner node's: for a query RRT gave up on
    lookahead: float = 1.5  # [m] a preset's `lookahead` (default: 3.0)
    reached_distance: float = 0.3
    max_deviation: float = 0.5
    inflation_radius: float = 0.35
    narrow_inflation_radius: float = NARROW_INFLATION  # the planner node's, for narrow doors
    mark_max_range: float = 3.0
    static_margin: float = 0.1  # scan hits this near the map's obstacles mark nothing
    replan_interval: float = 1.0  # [s] of sim time between two re-plans
    planning_timeout: float = 1.0  # [s] a first query for a goal
    replan_timeout: float = -1.0  # [s] a re-plan; negative: the algorithm's default
    waypoint_spacing: float = 0.25
    escape_distance: float = 0.3
    seed: int = 0  # the planner is seeded from this and the query's ends (negative: never)
    mover_horizon: float = 0.0  # [s] the sub-goal manager's (0: movers not tracked)
    mover_clearance: float = 0.3


@dataclass
class ChainStats:
    """One episode's planning account, as /navigation/planning_stats gives it (and, as the
    sub-goal manager logs it, the sub-goals held back short of a mover's path)."""

    calls: int = 0
    failed: int = 0
    replans: int = 0
    planning_time: float = 0.0  # [s] of wall time in the planner
    held_back: int = 0


class PlanningChain:
    def __init__(self, static: Grid, cfg: ChainConfig | None = None) -> None:
        self.cfg = cfg = cfg or ChainConfig()
        self.planner = make_planner(cfg.algorithm, cfg.waypoint_spacing)
        fallback = cfg.fallback_algorithm
        self.fallback = None if fallback in ("none", cfg.algorithm) else make_planner(fallback)
        self.replan_timeout = (
            cfg.replan_timeout
            if cfg.replan_timeout >= 0
            else default_replan_timeout(cfg.algorithm, cfg.planning_timeout)
        )
        cm_cfg = CostmapConfig(
            inflation_radius=cfg.inflation_radius,
            mark_max_range=cfg.mark_max_range,
            static_margin=cfg.static_margin,
        )
        self.costmap = Costmap(static, cm_cfg)
        self.map_costmap = Costmap(static, cm_cfg)  # never marked: the planner node's /map
        self.narrow_costmap = narrow_map_costmap(static, cfg.inflation_radius,
                                                 cfg.narrow_inflation_radius)  # fmt: skip
        self.triggers = ReplanTriggers(
            max_deviation=cfg.max_deviation,
            check_radius=cfg.mark_max_range + cfg.inflation_radius + 0.5,
            interval=cfg.replan_interval,
        )
        self.selector = SubGoalSelector(
            lookahead=cfg.lookahead,
            reached=cfg.reached_distance,
            mover_horizon=cfg.mover_horizon,
            mover_clearance=cfg.mover_clearance,
        )
        walls = WallDistance(static)  # clusters on the map's walls are never movers
        self.tracker = ObstacleTracker(walls=walls) if cfg.mover_horizon > 0 else None
        self.goal: Point | None = None
        self.reset((0.0, 0.0))

    def reset(self, goal: Point) -> None:
        """A new episode: forget its marks and plan; the first step plans for `goal`."""
        self.costmap.clear_marks()
        self.map_costmap.clear_marks()  # the static grid is read afresh, as the costmap's
        if self.narrow_costmap is not None:
            self.narrow_costmap.clear_marks()
        self.goal = goal
        self.path: list[Point] = []
        self.progress = 0
        self.planned = False
        self.last_request = -math.inf
        self.stats = ChainStats()
        self.selector.set_path([])
        if self.tracker is not None:
            self.tracker.reset()

    def step(
        self, t: float, pose: tuple[float, float, float], ranges: np.ndarray, angle_increment: float
    ) -> SubGoal:
        """The sub-goal for the robot at `pose` (x, y, yaw) with this scan (angle_min 0) at
        sim time `t`."""
        x, y, yaw = pose
        ranges = np.asarray(ranges, float)
        self.costmap.update_from_scan(
            x, y, yaw, ranges, 0.0, angle_increment, (LIDAR_OFFSET_X, 0.0)
        )
        reason = self.reason_to_plan((x, y), t)
        if reason is not None:
            self.plan((x, y), t, first=reason == "new goal")
        movers: list[Track] = []
        if self.tracker is not None:
            self.tracker.update(t, (*lidar_origin(x, y, yaw), yaw), ranges, angle_increment)
            movers = self.tracker.moving()
        sg = self.selector.select((x, y), self.costmap, movers)
        assert sg is not None  # a plan (or the goal alone) is always in force after a step
        self.stats.held_back += sg.held_back
        return sg

    def reason_to_plan(self, robot: Point, t: float) -> str | None:
        if not self.planned:
            return "new goal"
        reason, self.progress = self.triggers.due(
            robot, self.path, self.progress, self.costmap, t - self.last_request
        )
        return reason

    def plan(self, robot: Point, t: float, first: bool) -> None:
        cfg, goal = self.cfg, self.goal
        assert goal is not None
        if first and cfg.seed >= 0 and hasattr(self.planner, "reseed"):
            self.planner.reseed(query_seed(cfg.seed, robot, goal))
        timeout = cfg.planning_timeout if first else self.replan_timeout
        self.planned, self.last_request = True, t
        t0 = time.perf_counter()
        try:
            out = plan_route(self.planner, self.costmap, robot, goal, timeout, cfg.escape_distance,
                             static=self.map_costmap, fallback=self.fallback,
                             fallback_timeout=cfg.planning_timeout,
                             narrow=self.narrow_costmap)  # fmt: skip
        except Exception as exc:  # as the planner node: a planner bug is a failed query
            out = NoPath(f"planner error: {exc!r}")
        self.stats.planning_time += time.perf_counter() - t0
        self.stats.calls += 1
        self.stats.replans += not first
        if not isinstance(out, NoPath):
            self.set_path(list(out.points))
            return
        self.stats.failed += 1
        if not (self.path and not first):  # no plan at all: head for the goal for now
            self.set_path([goal])

    def set_path(self, points: list[Point]) -> None:
        self.path, self.progress = points, 0
        self.selector.set_path(points)
