#!/usr/bin/env python3
"""Planner benchmark: every planner on both worlds, and RRT tree reuse against scratch.

For each planner and world: 200 seeded start/goal pairs (the episodes' own), success
rate, planning time median and p95, path length, smoothness (sum of absolute
heading changes), and whether every returned path is collision-free on the
inflated costmap. Then seeded blocked-path events: the robot has driven 1 m along
its RRT plan and an obstacle is seen on the rest of it; re-plan with the kept
tree and from scratch, side by side. Writes results/bench_planning.json.
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import statistics
import sys
from pathlib import Path

import numpy as np

from hybridnav.planning.astar_planner import AStarPlanner
from hybridnav.planning.costmap import Costmap
from hybridnav.planning.ompl_planners import OmplPlanner
from hybridnav.planning.planner import NoPath, path_is_free
from hybridnav.planning.planner import Path as PlanPath
from hybridnav.records.atomic_write import write_json_atomic
from hybridnav.records.provenance import measurement_context
from hybridnav.world.occupancy import rasterize
from hybridnav.world.scenario import episode_seed, sample_scenario
from hybridnav.world.scene import Scene
from hybridnav.world.world_file import load_world

REPO = Path(__file__).resolve().parents[1]

WORLDS = ["static_4x4", "dynamic_8x8"]
PLANNERS = ["rrt", "rrtconnect", "rrtstar", "prm", "astar"]


def make(name: str):
    return AStarPlanner() if name == "astar" else OmplPlanner(name)


def pairs(world_name: str, n: int) -> tuple[Costmap, list[tuple[tuple[float, float], ...]]]:
    world = load_world(REPO / "worlds" / f"{world_name}.yaml")
    scene = Scene.of(world)
    out = []
    for k in range(n):
        sc = sample_scenario(world, scene, episode_seed(2000, k))
        out.append((sc.start[:2], sc.goal))
    return Costmap(rasterize(world, scene.fixed, 0.05)), out


def p95(xs: list[float]) -> float:
    return float(np.percentile(xs, 95)) if xs else math.nan


def planner_stats(costmap: Costmap, queries, name: str, timeout: float) -> dict[str, object]:
    planner = make(name)
    times, lengths, smooth, free, refused, failed = [], [], [], 0, 0, 0
    for start, goal in queries:
        res = planner.plan(costmap, start, goal, timeout)
        if isinstance(res, NoPath):
            if "inflated obstacle" in res.reason:
                refused += 1  # a spawn closer to an obstacle than the inflation: not solvable
            else:
                failed += 1
            continue
        times.append(res.planning_time)
        lengths.append(res.length)
        smooth.append(res.smoothness)
        free += path_is_free(costmap, res.points)
    solvable = len(queries) - refused
    return {
        "queries": len(queries),
        "refused_start_or_goal_in_inflation": refused,
        "success_rate_of_solvable": len(times) / solvable if solvable else math.nan,
        "failed": failed,
        "all_paths_collision_free": free == len(times),
        "time_ms_median": statistics.median(times) * 1e3 if times else math.nan,
        "time_ms_p95": p95(times) * 1e3,
        "length_m_mean": statistics.fmean(lengths) if lengths else math.nan,
        "smoothness_rad_mean": statistics.fmean(smooth) if smooth else math.nan,
    }


def point_along(points: list[tuple[float, float]], distance: float) -> tuple[float, float]:
    for a, b in itertools.pairwise(points):
        seg = math.dist(a, b)
        if seg >= distance:
            f = distance / seg
            return a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])
        distance -= seg
    return points[-1]


def reuse_events(world_name: str, n: int, timeout: float) -> dict[str, object]:
    """Re-plan after the robot moved 1 m and an obstacle was seen ahead on its path."""
    base, queries = pairs(world_name, n)
    reuse_t, scratch_t, reused, path_reused = [], [], 0, 0
    for start, goal in queries:
        keep = OmplPlanner("rrt", reuse_tree=True)
        cm = Costmap(base.static, base.cfg)
        first = keep.plan(cm, start, goal, timeout)
        if not isinstance(first, PlanPath) or first.length < 3.0:
            continue
        robot = point_along(first.points, 1.0)
        block = point_along(first.points, first.length * 0.6)
        ranges = np.full(360, np.inf)
        ranges[0] = 0.6
        cm.update_from_scan(block[0] - 0.6, block[1], 0.0, ranges, 0.0, math.radians(1))
        if not cm.is_free(*robot):
            continue
        a = keep.plan(cm, robot, goal, timeout)
        b = OmplPlanner("rrt").plan(cm, robot, goal, timeout)
        if isinstance(a, PlanPath) and isinstance(b, PlanPath):
            reuse_t.append(a.planning_time)
            scratch_t.append(b.planning_time)
            reused += int(a.info["tree_reused"])
            path_reused += int(a.info["path_reused"])
    med_r, med_s = statistics.median(reuse_t), statistics.median(scratch_t)
    return {
        "events": len(reuse_t),
        "path_repaired_in": path_reused,
        "tree_kept_in": reused,
        "reuse_ms_median": med_r * 1e3,
        "scratch_ms_median": med_s * 1e3,
        "reuse_over_scratch": med_r / med_s,
    }


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--queries", type=int, default=200)
    ap.add_argument("--timeout", type=float, default=1.0)
    ap.add_argument("--out", default=str(REPO / "results" / "bench_planning.json"))
    ap.add_argument(
        "--reuse-only",
        action="store_true",
        help="measure only re-planning with reuse vs scratch, updating that entry of --out",
    )
    args = ap.parse_args()
    if args.reuse_only:
        result = json.loads(Path(args.out).read_text()) if Path(args.out).exists() else {}
        result.update(measurement_context())
        result["rrt_reuse_dynamic_8x8"] = reuse_events("dynamic_8x8", args.queries, args.timeout)
        print("reuse:", json.dumps(result["rrt_reuse_dynamic_8x8"]))
        print(f"wrote {write_json_atomic(args.out, result)}")
        return 0
    result: dict[str, object] = {
        **measurement_context(),
        "queries": args.queries,
        "timeout_s": args.timeout,
        "resolution_m": 0.05,
        "inflation_m": 0.35,
    }
    for world in WORLDS:
        costmap, queries = pairs(world, args.queries)
        result[world] = {}
        for name in PLANNERS:
            stats = planner_stats(costmap, queries, name, args.timeout)
            result[world][name] = stats
            print(
                f"{world:12s} {name:10s} success {stats['success_rate_of_solvable']:.3f} "
                f"median {stats['time_ms_median']:7.2f} ms  p95 {stats['time_ms_p95']:7.2f} ms "
                f"length {stats['length_m_mean']:.2f} m  free {stats['all_paths_collision_free']}"
            )
    result["rrt_reuse_dynamic_8x8"] = reuse_events("dynamic_8x8", args.queries, args.timeout)
    print("reuse:", json.dumps(result["rrt_reuse_dynamic_8x8"]))
    print(f"wrote {write_json_atomic(args.out, result)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
