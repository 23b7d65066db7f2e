#!/usr/bin/env python3
"""How well the mover tracker sees movers through each sensor fault, against the ground truth.

The sub-goal manager and the yield rule act on `ObstacleTracker`'s moving tracks; a track
that moves where nothing moves (a phantom) makes the robot yield for nothing, and a mover it
misses or places late is one the robot drives into. This drives the robot through the
validation suite's worlds with movers (`suites/validation.yaml`) with the in-process planner
chain and a go-to-goal law on its sub-goals, feeds a tracker each scan as the sub-goal
manager does (from the LiDAR's pose at the step, whatever the scan's age), and compares
each step's moving tracks with the world's moving obstacles:

- phantom share: steps with a moving track no true mover is within `--match` m of;
- detection: of the steps where a mover is in clear view (the clean LiDAR returns from its
  surface, within 2.5 m), the share with a moving track within `--match` m of it;
- position and velocity error of the matched tracks (median, m and m/s);
each for two trackers fed the same scans: from the scan alone, and with the static map's
walls (`ObstacleTracker(walls=...)`, what the sub-goal manager runs once /map is in).

Conditions: clean, and each fault of `launch.py evaluate --sim-set` alone and all together.
Writes results/tracker_faults.json (date, commit). In process, no ROS: some minutes.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import statistics
import sys
from pathlib import Path

import numpy as np

from hybridnav.planning.obstacle_tracker import ObstacleTracker
from hybridnav.planning.planning_chain import ChainConfig, PlanningChain
from hybridnav.planning.wall_distance import WallDistance
from hybridnav.records.atomic_write import write_json_atomic
from hybridnav.records.provenance import measurement_context, repo_relative
from hybridnav.sim.episode import EpisodeEngine, SimConfig
from hybridnav.sim.go_to_goal import go_to_goal
from hybridnav.world.occupancy import rasterize
from hybridnav.world.robot import lidar_origin
from hybridnav.world.scenario import episode_seed
from hybridnav.world.scene import moving_position
from hybridnav.world.world_file import CylinderShape, load_world

REPO = Path(__file__).resolve().parents[1]

CONDITIONS: dict[str, dict[str, float]] = {
    "clean": {},
    "lidar_noise_std=0.01": {"noise_std": 0.01},
    "lidar_dropout=0.05": {"dropout": 0.05},
    "scan_latency_periods=1": {"scan_latency_periods": 1},
    "all three": {"noise_std": 0.01, "dropout": 0.05, "scan_latency_periods": 1},
}
VIEW_RANGE = 2.5  # [m] a mover farther than this is not counted as one to detect


def sim_config(faults: dict[str, float]) -> SimConfig:
    cfg = SimConfig()
    lidar = dataclasses.replace(
        cfg.lidar, noise_std=faults.get("noise_std", 0.0), dropout=faults.get("dropout", 0.0)
    )
    latency = int(faults.get("scan_latency_periods", 0))
    return dataclasses.replace(cfg, lidar=lidar, scan_latency_periods=latency)


def movers_at(world, t: float, dt: float = 0.05) -> list[tuple[float, float, float, float, float]]:
    """(x, y, radius, vx, vy) of every moving obstacle at t."""
    out = []
    for ob in world.moving_obstacles:
        x, y = moving_position(ob, t)
        x1, y1 = moving_position(ob, t + dt)
        r = ob.shape.radius if isinstance(ob.shape, CylinderShape) else max(ob.shape.size) / 2
        out.append((x, y, r, (x1 - x) / dt, (y1 - y) / dt))
    return out


def in_view(engine: EpisodeEngine, pose, truth: list, t: float) -> list[bool]:
    """Per mover: the clean LiDAR returns from its surface (some beam ends within 5 cm of
    it), within VIEW_RANGE."""
    ox, oy = lidar_origin(pose.x, pose.y, pose.yaw)
    ranges = engine.lidar_analytic.true_ranges(engine.shapes_now(t), pose.x, pose.y, pose.yaw)
    a = pose.yaw + np.arange(len(ranges)) * engine.cfg.lidar.angle_increment
    ok = np.isfinite(ranges)
    px, py = ox + ranges[ok] * np.cos(a[ok]), oy + ranges[ok] * np.sin(a[ok])
    return [
        math.hypot(x - ox, y - oy) - r <= VIEW_RANGE
        and bool((np.abs(np.hypot(px - x, py - y) - r) < 0.05).any())
        for x, y, r, *_ in truth
    ]


class Tally:
    """One tracker's account against the ground truth, step by step."""

    def __init__(self, tracker: ObstacleTracker) -> None:
        self.tracker = tracker
        self.steps = self.phantom_steps = self.in_view = self.detected = 0
        self.pos_err: list[float] = []
        self.vel_err: list[float] = []

    def add(self, truth: list, seen: list[bool], match: float) -> None:
        moving = self.tracker.moving()
        self.steps += 1
        self.phantom_steps += any(
            all(math.hypot(tr.x - m[0], tr.y - m[1]) > match for m in truth) for tr in moving
        )
        for m, visible in zip(truth, seen, strict=True):
            if not visible:
                continue
            self.in_view += 1
            near = [tr for tr in moving if math.hypot(tr.x - m[0], tr.y - m[1]) <= match]
            if near:
                tr = min(near, key=lambda tr: math.hypot(tr.x - m[0], tr.y - m[1]))
                self.detected += 1
                self.pos_err.append(math.hypot(tr.x - m[0], tr.y - m[1]))
                self.vel_err.append(math.hypot(tr.vx - m[3], tr.vy - m[4]))

    def summary(self) -> dict:
        med = statistics.median
        return {
            "steps": self.steps,
            "phantom_share": self.phantom_steps / max(self.steps, 1),
            "mover_in_view_steps": self.in_view,
            "detection": self.detected / max(self.in_view, 1),
            "position_error_median": med(self.pos_err) if self.pos_err else None,
            "velocity_error_median": med(self.vel_err) if self.vel_err else None,
        }


def run_condition(
    worlds: list[Path], faults: dict, episodes: int, seed: int, match: float
) -> dict[str, dict]:
    """Both trackers, the scan alone and with the static map, fed the same scans."""
    tallies: dict[str, list[Tally]] = {"scan alone": [], "with map": []}
    for path in worlds:
        world = load_world(path)
        engine = EpisodeEngine(world, sim_config(faults))
        grid = rasterize(world, engine.scene.fixed)
        chain = PlanningChain(grid, ChainConfig())
        inc, range_max = engine.cfg.lidar.angle_increment, engine.cfg.lidar.range_max
        here = {
            "scan alone": Tally(ObstacleTracker(range_max=range_max)),
            "with map": Tally(ObstacleTracker(range_max=range_max, walls=WallDistance(grid))),
        }
        for k in range(episodes):
            r = engine.reset(episode_seed(seed, k))
            chain.reset(engine.scenario.goal)
            for tally in here.values():
                tally.tracker.reset()
            while not r.done:
                pose = r.pose
                sg = chain.step(r.t, (pose.x, pose.y, pose.yaw), r.ranges, inc)
                origin = (*lidar_origin(pose.x, pose.y, pose.yaw), pose.yaw)
                for tally in here.values():  # as the sub-goal manager does
                    tally.tracker.update(r.t, origin, r.ranges, inc)
                if r.step >= 5:
                    truth = movers_at(world, r.t)
                    seen = in_view(engine, pose, truth, r.t)
                    for tally in here.values():
                        tally.add(truth, seen, match)
                r = engine.step(*go_to_goal(pose.x, pose.y, pose.yaw, *sg.target))
        for name, tally in here.items():
            tallies[name].append(tally)
    return {name: pooled(ts) for name, ts in tallies.items()}


def pooled(tallies: list[Tally]) -> dict:
    """The worlds' tallies as one."""
    out = Tally(tallies[0].tracker)
    for t in tallies:
        out.steps += t.steps
        out.phantom_steps += t.phantom_steps
        out.in_view += t.in_view
        out.detected += t.detected
        out.pos_err += t.pos_err
        out.vel_err += t.vel_err
    return out.summary()


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--episodes", type=int, default=6, help="per world and condition")
    ap.add_argument("--scenario-seed", type=int, default=7000)
    ap.add_argument("--match", type=float, default=0.5, help="[m] a track this near a mover")
    ap.add_argument("--out", type=Path, default=REPO / "results" / "tracker_faults.json")
    args = ap.parse_args()
    import yaml

    suite = yaml.safe_load((REPO / "suites" / "validation.yaml").read_text())
    worlds = [REPO / w["world"] for w in suite["worlds"]]
    worlds = [w for w in worlds if load_world(w).moving_obstacles]
    out = {**measurement_context(), "worlds": [repo_relative(w) for w in worlds],
           "episodes_per_world": args.episodes, "scenario_seed": args.scenario_seed,
           "match": args.match, "conditions": {}}  # fmt: skip
    for name, faults in CONDITIONS.items():
        res = run_condition(worlds, faults, args.episodes, args.scenario_seed, args.match)
        out["conditions"][name] = res
        for variant, r in res.items():
            print(f"{name:24s} {variant:10s} phantom {r['phantom_share']:.3f}  detection "
                  f"{r['detection']:.3f}  position {r['position_error_median']:.3f} m  "
                  f"velocity {r['velocity_error_median']:.3f} m/s", flush=True)  # fmt: skip
    write_json_atomic(args.out, out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
