"""A score that rewards arriving soon, beside the success rate (issue 26's suite).

Two navigators that both arrive differ in how long they take; the cluttered-field
benchmarks score each episode `success * t_opt / clip(t, 2 t_opt, 8 t_opt)`, where `t_opt`
is the shortest path's length (A* on the static map, at the robot's collision distance)
over the robot's top speed: an arrival within twice the optimal time scores 0.5, one at
eight times or later 0.125, a failure 0. The same A* lengths give the detour share that
`check_world.py` reports (path over straight line).
"""

from __future__ import annotations

import math

from hybridnav.planning.astar_planner import AStarPlanner
from hybridnav.planning.costmap import Costmap, CostmapConfig
from hybridnav.planning.planner import Path as PlanPath
from hybridnav.planning.planner import plan_with_escape
from hybridnav.sim.episode import SimConfig
from hybridnav.world.occupancy import rasterize
from hybridnav.world.robot import MAX_LINEAR
from hybridnav.world.scene import Scene
from hybridnav.world.world_file import World

ROBOT_INFLATION = SimConfig().collision_distance  # [m] 0.2: a robot centre closer collides


def astar_lengths(
    world: World,
    pairs: list[tuple[tuple[float, float], tuple[float, float]]],
    inflation: float = ROBOT_INFLATION,
) -> list[float | None]:
    """The A* path length from each start to its goal on the world's static map (None: no
    path), the costmap built once."""
    scene = Scene.of(world)
    cm = Costmap(rasterize(world, scene.fixed, 0.05), CostmapConfig(inflation_radius=inflation))
    planner = AStarPlanner()
    out: list[float | None] = []
    for start, goal in pairs:
        path = plan_with_escape(planner, cm, start, goal, 5.0, 0.3)
        out.append(path.length if isinstance(path, PlanPath) else None)
    return out


def optimal_time(length: float, max_speed: float = MAX_LINEAR) -> float:
    return length / max_speed


def time_score(success: bool, t: float, t_opt: float | None) -> float:
    """success * t_opt / clip(t, 2 t_opt, 8 t_opt); 0 without an optimal time."""
    if not success or t_opt is None or not t_opt > 0 or not math.isfinite(t):
        return 0.0
    return t_opt / min(max(t, 2 * t_opt), 8 * t_opt)
