#!/usr/bin/env python3
"""Ship a finished training run: the policy file, its JSON card, and its learning curves.

    python scripts/ship_model.py runs/td3_rrt_default --name td3_rrt_default

Copies RUN/checkpoint.pt to models/NAME.pt, writes models/NAME.json (algorithm,
steps, seed, world, commit, preset, training wall time, and the evaluation on the
fixed 100-scenario set from RUN/final_eval.json, also split by whether an episode
needs a detour: an A* path at least 1.3x the straight line, design section 5), and
copies the CSV learning curves to results/learning_curves/NAME_*.csv.

    python scripts/ship_model.py runs/td3_rrt_worlds --name td3_rrt_worlds \
        --evaluation results/issue26/td3_pool_seed11_280k_alone_dynamic_8x8.json

`--evaluation` takes the evaluation from a `launch.py evaluate` summary instead (a run
trained in process across worlds has no final_eval.json of the fixed set): its episodes'
seeds and outcomes, and the command that ran it.
"""

from __future__ import annotations

import argparse
import json
import math
import shutil
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "src"))

from hybridnav.learning.training import rates  # noqa: E402
from hybridnav.records.atomic_write import write_json_atomic  # noqa: E402
from hybridnav.records.provenance import repo_relative  # noqa: E402

DETOUR_RATIO = 1.3


def detour_ratios(world_path: str, seeds: list[int], inflation: float = 0.35) -> list[float | None]:
    """A* path length over the straight line for the episode of each seed (None: no A* path
    at `inflation`, the planners' 0.35 m by default)."""
    from hybridnav.evaluation.time_score import astar_lengths
    from hybridnav.world.scenario import sample_scenario
    from hybridnav.world.scene import Scene
    from hybridnav.world.world_file import load_world

    world = load_world(world_path)
    scene = Scene.of(world)
    pairs = []
    for seed in seeds:
        sc = sample_scenario(world, scene, seed)
        pairs.append(((sc.start[0], sc.start[1]), sc.goal))
    lengths = astar_lengths(world, pairs, inflation)
    return [
        None if n is None else n / max(math.dist(a, b), 1e-9)
        for n, (a, b) in zip(lengths, pairs, strict=True)
    ]


def logged_training(train_csv: Path) -> tuple[int, float]:
    """Steps and seconds of a training loop from its train.csv (steps between rows over their
    steps/s), so runs that were stopped and resumed count only the time they trained; rows
    a resume wrote again count once."""
    import csv

    steps, seconds, prev = 0, 0.0, 0
    with open(train_csv, newline="") as f:
        for row in csv.DictReader(f):
            step, sps = int(row["global_step"]), float(row["steps_per_s"])
            if step > prev and sps > 0:
                steps, seconds, prev = steps + step - prev, seconds + (step - prev) / sps, step
    return steps, seconds


def train_wall_s(run: Path) -> float | None:
    """Training wall time from train.csv (evaluations excluded)."""
    path = run / "train.csv"
    return round(logged_training(path)[1], 1) if path.exists() else None


def final_eval(summary_path: Path) -> dict:
    """An `evaluate` summary in final_eval.json's shape: one row per episode (seed,
    outcome), the mean return, and where it came from."""
    summary = json.loads(summary_path.read_text())
    episodes = summary["episodes"]
    rows = [{"seed": e["seed"], "outcome": e["outcome"]} for e in episodes]
    mean = sum(e["cumulative_reward"] for e in episodes) / max(len(episodes), 1)
    return {"rows": rows, "mean_return": mean, "command": summary.get("command"),
            "file": str(summary_path)}  # fmt: skip


def outcome_rates(rows: list[dict]) -> dict:
    return {"episodes": len(rows), **rates([r["outcome"] for r in rows])}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", type=Path)
    ap.add_argument("--name", required=True)
    ap.add_argument("--notes", default="")
    ap.add_argument(
        "--evaluation", type=Path, metavar="SUMMARY.json",
        help="a `launch.py evaluate` summary to take the evaluation from (default: "
        "RUN/final_eval.json)",
    )  # fmt: skip
    args = ap.parse_args(argv)
    import torch

    run = args.run
    ev = final_eval(args.evaluation) if args.evaluation else json.loads(
        (run / "final_eval.json").read_text())  # fmt: skip
    ckpt = torch.load(run / "checkpoint.pt", map_location="cpu", weights_only=True)
    meta = ckpt["extra"]["meta"]
    world = meta["world"]
    rows = ev["rows"]
    for r, ratio in zip(rows, detour_ratios(world, [int(r["seed"]) for r in rows]), strict=True):
        r["detour_ratio"] = ratio
    detour = [
        r for r in rows if r["detour_ratio"] is not None and r["detour_ratio"] >= DETOUR_RATIO
    ]
    direct = [r for r in rows if r not in detour]
    source = run / "source"
    card = {
        "name": args.name,
        "algorithm": meta["algorithm"],
        "planner": meta["planner"],
        "preset": meta["preset"]["name"],
        "world": repo_relative(world),
        "steps": int(ckpt["extra"]["global_step"]),
        "transfer_source_steps": (
            json.loads((source / "progress.json").read_text())["global_step"]
            if (source / "progress.json").exists()
            else 0
        ),
        "seed": meta["seed"],
        "commit": meta["commit"],
        "training_wall_s": train_wall_s(run),
        "transfer_source_wall_s": train_wall_s(source),
        "evaluation": {
            "scenario_seed": meta["preset"]["training"]["eval_seed"],
            **outcome_rates(rows),
            "needs_detour": outcome_rates(detour),
            "direct": outcome_rates(direct),
            "mean_return": ev["mean_return"],
            **({"command": ev["command"], "file": ev["file"]} if "file" in ev else {}),
        },
        "observation_size": int(ckpt["obs_size"]),
        "notes": args.notes,
    }
    models = REPO / "models"
    shutil.copyfile(run / "checkpoint.pt", models / f"{args.name}.pt")
    write_json_atomic(models / f"{args.name}.json", card)
    curves = REPO / "results" / "learning_curves"
    curves.mkdir(parents=True, exist_ok=True)
    for stage, d in (("", run), ("source_", source)):
        for f in ("episodes.csv", "eval.csv", "train.csv"):
            if (d / f).exists():
                shutil.copyfile(d / f, curves / f"{args.name}_{stage}{f}")
    e = card["evaluation"]
    print(
        f"{args.name}: success {e['success']:.0%}, collision {e['collision']:.0%}, "
        f"timeout {e['timeout']:.0%} over {e['episodes']}; needs detour: "
        f"{e['needs_detour']['success']:.0%} of {e['needs_detour']['episodes']}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
