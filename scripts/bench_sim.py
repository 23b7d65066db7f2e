#!/usr/bin/env python3
"""Simulator speed: control steps per second of the core alone and through ROS lockstep.

Core: the episode engine on one core (CPU affinity pinned), 180 and 360 beams,
both LiDAR backends, median of several runs. ROS: the simulator node as its own
process and this process as the lockstep client (send /cmd_vel, wait for /scan
and /odom of the new stamp). Also the success rate of the drive-at-the-goal
heuristic on 100 seeded episodes of each world. Writes results/bench_sim.json.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import tempfile
import time
from pathlib import Path

from hybridnav.records.atomic_write import write_json_atomic
from hybridnav.records.provenance import measurement_context
from hybridnav.sim.episode import EpisodeEngine, SimConfig
from hybridnav.sim.go_to_goal import go_to_goal
from hybridnav.sim.lidar import LidarSpec
from hybridnav.world.scenario import episode_seed
from hybridnav.world.world_file import load_world
from hybridnav_ros.process_group import process_group, ros_args

REPO = Path(__file__).resolve().parents[1]

DYNAMIC = REPO / "worlds" / "dynamic_8x8.yaml"
STATIC = REPO / "worlds" / "static_4x4.yaml"


def core_rate(beams: int, backend: str, steps: int) -> float:
    engine = EpisodeEngine(
        load_world(DYNAMIC), SimConfig(lidar=LidarSpec(beams=beams), lidar_backend=backend)
    )
    k = 0
    r = engine.reset(episode_seed(0, k))
    t0 = time.perf_counter()
    for _ in range(steps):
        if r.done:
            k += 1
            r = engine.reset(episode_seed(0, k))
        gx, gy = engine.scenario.goal
        r = engine.step(*go_to_goal(r.pose.x, r.pose.y, r.pose.yaw, gx, gy))
    rate = steps / (time.perf_counter() - t0)
    engine.close()
    return rate


def heuristic(world_path: Path, episodes: int) -> dict[str, float]:
    engine = EpisodeEngine(load_world(world_path))
    counts = {"SUCCESS": 0, "COLLISION": 0, "TIMEOUT": 0}
    for k in range(episodes):
        r = engine.reset(episode_seed(1000, k))
        gx, gy = engine.scenario.goal
        while not r.done:
            r = engine.step(*go_to_goal(r.pose.x, r.pose.y, r.pose.yaw, gx, gy))
        counts[r.outcome.name] += 1
    return {f"{k.lower()}_rate": v / episodes for k, v in counts.items()} | {"episodes": episodes}


def detour_fraction(world_path: Path, episodes: int, factor: float = 1.3) -> dict[str, float]:
    """Share of seeded episodes whose A* path (inflation 0.35 m) is >= factor x straight line."""
    from hybridnav.planning.astar_planner import AStarPlanner
    from hybridnav.planning.costmap import Costmap
    from hybridnav.planning.planner import NoPath
    from hybridnav.world.occupancy import rasterize
    from hybridnav.world.scenario import sample_scenario
    from hybridnav.world.scene import Scene

    world = load_world(world_path)
    scene = Scene.of(world)
    costmap = Costmap(rasterize(world, scene.fixed, 0.05))
    planner, ratios, unplannable = AStarPlanner(), [], 0
    for k in range(episodes):
        sc = sample_scenario(world, scene, episode_seed(1000, k))
        res = planner.plan(costmap, sc.start[:2], sc.goal, 10.0)
        if isinstance(res, NoPath):
            unplannable += 1  # start or goal within the inflation (spawn clearance is 0.3 m)
            continue
        straight = ((sc.goal[0] - sc.start[0]) ** 2 + (sc.goal[1] - sc.start[1]) ** 2) ** 0.5
        ratios.append(res.length / straight)
    return {
        "episodes": episodes,
        "planned": len(ratios),
        "unplannable": unplannable,
        f"fraction_path_ge_{factor}x_straight": sum(r >= factor for r in ratios) / len(ratios),
        "median_path_over_straight": statistics.median(ratios),
    }


def drive_steps(client, steps: int) -> None:
    """Lockstep steps with a fixed arc command, starting a new episode whenever one ends."""
    from hybridnav_ros.lockstep import EpisodeEndedError

    k = len(client.results) + 1000
    client.reset(episode_seed(0, k))
    done_steps = 0
    while done_steps < steps:
        try:
            client.step(0.3, 0.4)
            done_steps += 1
        except EpisodeEndedError:
            k += 1
            client.reset(episode_seed(0, k))


def ros_rate(steps: int, beams: int) -> float:
    import rclpy
    from rclpy.context import Context

    from hybridnav_ros.lockstep import LockstepClient

    with process_group(Path(tempfile.mkdtemp(prefix="bench_sim_"))) as group:
        sim = group.start(
            "simulator",
            REPO / "nodes" / "simulator_node.py",
            ros_args({"world": str(DYNAMIC), "lidar_beams": beams}),
        )
        ctx = Context()
        rclpy.init(context=ctx, domain_id=group.domain_id)
        node = rclpy.create_node("bench_sim_client", context=ctx)
        client = LockstepClient(node)
        try:
            client.wait_connected(30)
            drive_steps(client, 50)  # warm-up
            t0 = time.perf_counter()
            drive_steps(client, steps)
            rate = steps / (time.perf_counter() - t0)
        finally:
            client.close()
            node.destroy_node()
            ctx.try_shutdown()
        if sim.poll() is not None:
            raise RuntimeError(f"simulator died with exit code {sim.poll()}:\n{sim.log_tail()}")
    return rate


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=3000)
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--episodes", type=int, default=100)
    ap.add_argument("--out", default=str(REPO / "results" / "bench_sim.json"))
    args = ap.parse_args()

    result: dict[str, object] = {
        **measurement_context(),
        "machine": {
            "cpus": os.cpu_count(),
            "python": platform.python_version(),
            "platform": platform.platform(),
        },
        "steps_per_run": args.steps,
        "runs": args.runs,
    }
    affinity = os.sched_getaffinity(0)
    os.sched_setaffinity(0, {min(affinity)})  # the core alone, on one core
    core = {}
    for backend in ("analytic", "pybullet"):
        for beams in (180, 360):
            rates = [core_rate(beams, backend, args.steps) for _ in range(args.runs)]
            core[f"{backend}_{beams}"] = {
                "median_steps_per_s": statistics.median(rates),
                "runs": rates,
            }
            print(f"core {backend:8s} {beams} beams: {statistics.median(rates):7.0f} steps/s")
    os.sched_setaffinity(0, affinity)
    result["core"] = core
    a, p = core["analytic_360"]["median_steps_per_s"], core["pybullet_360"]["median_steps_per_s"]
    result["analytic_over_pybullet_360"] = a / p

    ros = [ros_rate(args.steps, 360) for _ in range(max(1, args.runs // 2))]
    result["ros_lockstep_360"] = {"median_steps_per_s": statistics.median(ros), "runs": ros}
    print(f"ROS lockstep 360 beams: {statistics.median(ros):7.0f} steps/s")

    result["drive_at_goal_heuristic"] = {
        "static_4x4": heuristic(STATIC, args.episodes),
        "dynamic_8x8": heuristic(DYNAMIC, args.episodes),
    }
    print("drive-at-goal heuristic:", json.dumps(result["drive_at_goal_heuristic"]))
    result["detour_need_dynamic_8x8"] = detour_fraction(DYNAMIC, 200)
    print("detours:", json.dumps(result["detour_need_dynamic_8x8"]))
    print(f"wrote {write_json_atomic(args.out, result)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
