#!/usr/bin/env python3
"""Training speed: our TD3 update against Stable-Baselines3's, and ROS-driven training.

1. Gradient updates per second, our TD3 vs SB3's TD3 with the same networks (256-128),
   batch (256) and observation size (the default preset's), one torch thread, rounds
   interleaved in one process so both see the same machine.
2. End-to-end ROS training steps per second (one update per step), through
   `scripts/launch.py train` with the default preset's task and agent: TD3 alone and
   TD3 + RRT (planner, sub-goal manager and monitor as processes); and the same with
   `--in-process` (one process, no nodes). Each also gives the CPU seconds per step of
   all its processes together, since through ROS one run spreads over both cores.

Writes results/bench_train.json.
"""

from __future__ import annotations

import csv
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "src"))

from hybridnav.learning.presets import load_preset  # noqa: E402
from hybridnav.records.atomic_write import write_json_atomic  # noqa: E402
from hybridnav.records.provenance import measurement_context  # noqa: E402


def bench_updates(obs_size: int, rounds: int = 20, updates: int = 50) -> dict:
    import gymnasium as gym
    import torch
    from stable_baselines3 import TD3 as SB3TD3

    from hybridnav.learning.agents.replay_buffer import ReplayBuffer
    from hybridnav.learning.agents.td3 import TD3

    torch.set_num_threads(1)

    class Env(gym.Env):
        observation_space = gym.spaces.Box(0, 1, (obs_size,), np.float32)
        action_space = gym.spaces.Box(-1, 1, (2,), np.float32)

        def reset(self, seed=None, options=None):
            return np.zeros(obs_size, np.float32), {}

        def step(self, a):
            return np.random.rand(obs_size).astype(np.float32), 0.0, False, False, {}

    sb3 = SB3TD3(
        "MlpPolicy",
        Env(),
        policy_kwargs={"net_arch": [256, 128]},
        batch_size=256,
        learning_starts=0,
        buffer_size=20_000,
        device="cpu",
        seed=0,
    )
    sb3.learn(2000)  # fills its buffer
    ours = TD3(obs_size, 2, seed=0)
    rb = ReplayBuffer(obs_size, 2, 20_000)
    rng = np.random.default_rng(0)
    for _ in range(2000):
        rb.add(rng.random(obs_size), rng.uniform(-1, 1, 2), rng.random(), rng.random(obs_size), 0)
    for _ in range(50):  # warm-up both
        ours.update(rb.sample(256, ours.rng))
    sb3.train(gradient_steps=50, batch_size=256)
    rows = []
    for _ in range(rounds):  # short interleaved rounds: both sides see the same machine
        t = time.perf_counter()
        sb3.train(gradient_steps=updates, batch_size=256)
        sb3_rate = updates / (time.perf_counter() - t)
        t = time.perf_counter()
        for _ in range(updates):
            ours.update(rb.sample(256, ours.rng))
        our_rate = updates / (time.perf_counter() - t)
        rows.append({"sb3_updates_per_s": sb3_rate, "ours_updates_per_s": our_rate})
    ratios = [r["ours_updates_per_s"] / r["sb3_updates_per_s"] for r in rows]
    best_ours = max(r["ours_updates_per_s"] for r in rows)
    best_sb3 = max(r["sb3_updates_per_s"] for r in rows)
    return {
        "best_round_ratio": best_ours / best_sb3,  # least disturbed rounds of each side
        "obs_size": obs_size,
        "batch_size": 256,
        "hidden": [256, 128],
        "rounds": rows,
        "ours_updates_per_s_median": statistics.median(r["ours_updates_per_s"] for r in rows),
        "sb3_updates_per_s_median": statistics.median(r["sb3_updates_per_s"] for r in rows),
        "ratio_median": statistics.median(ratios),
        "ratio_min": min(ratios),
        "target_ratio": 1.3,
    }


def bench_ros(
    planner: str, steps: int, learning_starts: int, tree: Path = REPO, in_process: bool = False
) -> dict:
    """Steps per second of `launch.py train` in the checkout `tree` (this one by default),
    through ROS or `--in-process`, and the CPU seconds per step of all its processes."""
    data = yaml.safe_load((tree / "config" / "presets" / "default.yaml").read_text())
    data["training"].update(
        learning_starts=learning_starts,
        log_every=500,
        eval_every=10**9,
        checkpoint_every=10**9,
        final_eval_episodes=0,
        buffer_size=steps,
    )
    with tempfile.TemporaryDirectory() as tmp:
        preset = Path(tmp) / "bench.yaml"
        preset.write_text(yaml.safe_dump(data))
        out = Path(tmp) / "run"
        cmd = [
            sys.executable, str(tree / "scripts/launch.py"), "train", "--algorithm", "td3",
            "--planner", planner, "--world", str(tree / "worlds/dynamic_8x8.yaml"),
            "--steps", str(steps), "--preset", str(preset), "--out", str(out),
            *(["--in-process"] if in_process else []),
        ]  # fmt: skip
        env = dict(os.environ, PYTHONPATH=str(tree / "src"))
        t0, cpu0 = time.perf_counter(), children_cpu()
        run = subprocess.run(cmd, capture_output=True, text=True, timeout=3600, cwd=tree, env=env)
        wall, cpu = time.perf_counter() - t0, children_cpu() - cpu0
        if run.returncode != 0:
            raise RuntimeError(f"training run failed: {run.stderr[-2000:]}")
        with open(out / "train.csv") as f:
            rows = [r for r in csv.DictReader(f) if int(r["global_step"]) > learning_starts + 500]
    rates = [float(r["steps_per_s"]) for r in rows]
    return {
        "planner": planner,
        "backend": "in-process" if in_process else "ros",
        "steps": steps,
        "learning_starts": learning_starts,
        "steps_per_s_with_updates_median": statistics.median(rates),
        "steps_per_s_with_updates_min": min(rates),
        "wall_s_incl_startup": round(wall, 1),
        "cpu_ms_per_step_incl_startup": round(1000 * cpu / steps, 2),
        "target_steps_per_s": 150,
    }


def children_cpu() -> float:
    """User + system CPU seconds of the finished child processes (and theirs) so far."""
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return ru.ru_utime + ru.ru_stime


def main() -> int:
    context = measurement_context()
    obs_size = load_preset("default").observation.size
    updates = bench_updates(obs_size)
    print(
        f"TD3 updates/s: ours {updates['ours_updates_per_s_median']:.0f}, "
        f"SB3 {updates['sb3_updates_per_s_median']:.0f}, ratio {updates['ratio_median']:.2f}"
    )
    ros = []
    for planner in ("none", "rrt"):
        for in_process in (False, True):  # side by side, one after the other
            r = bench_ros(planner, steps=6000, learning_starts=1000, in_process=in_process)
            ros.append(r)
            print(
                f"training ({r['backend']}, {planner}): "
                f"{r['steps_per_s_with_updates_median']:.0f} steps/s, "
                f"{r['cpu_ms_per_step_incl_startup']:.1f} CPU ms a step"
            )
    write_json_atomic(
        REPO / "results" / "bench_train.json",
        {**context, "updates": updates, "ros_training": ros},
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
