"""The global planners by name, made the same way by the planner node and the in-process chain.

A planner is seeded at each first query for a goal from a seed and the query's ends, so
an episode plans the same whatever ran before it; a re-plan (the same goal again) gets a
short budget with the sampling planners, since a failed one must not hold the chain.
"""

from __future__ import annotations

import hashlib

from hybridnav.planning.astar_planner import AStarPlanner
from hybridnav.planning.ompl_planners import ALGORITHMS, OmplPlanner
from hybridnav.planning.planner import Planner, Point

PLANNERS = (*sorted(ALGORITHMS), "astar")
FAST_REPLAN_TIMEOUT = 0.04  # [s] RRT's p95 on a solvable dynamic_8x8 query is 16 ms


def make_planner(
    algorithm: str, waypoint_spacing: float = 0.25, reuse_tree: bool = True
) -> Planner:
    """`astar`, or one of OMPL's (`rrt`, `rrtconnect`, `rrtstar`, `prm`)."""
    if algorithm == "astar":
        return AStarPlanner()
    if algorithm in ALGORITHMS:
        return OmplPlanner(algorithm, waypoint_spacing=waypoint_spacing, reuse_tree=reuse_tree)
    raise ValueError(f"planner algorithm: unknown {algorithm!r}; one of {list(PLANNERS)}")


def default_replan_timeout(algorithm: str, timeout: float) -> float:
    """0.04 s for the tree planners; `timeout` for PRM and A*, whose solvable queries on
    dynamic_8x8 take 35-80 ms."""
    return FAST_REPLAN_TIMEOUT if algorithm in ("rrt", "rrtconnect", "rrtstar") else timeout


def query_seed(seed: int, start: Point, goal: Point) -> int:
    """A seed that depends only on `seed` and the query's ends (to the millimetre)."""
    ends = ",".join(f"{v:.3f}" for v in (*start, *goal))
    return int.from_bytes(hashlib.sha256(f"{seed}:{ends}".encode()).digest()[:4], "little")
