"""A smoke training run through ROS (simulator, planner chain and trainer as processes)."""

from __future__ import annotations

import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.integration


def train(out: Path, steps: int) -> subprocess.CompletedProcess:
    cmd = [
        sys.executable, str(REPO / "scripts/launch.py"), "train", "--algorithm", "td3",
        "--planner", "rrt", "--world", str(REPO / "worlds/static_4x4.yaml"),
        "--steps", str(steps), "--preset", "quick", "--seed", "3", "--out", str(out),
    ]  # fmt: skip
    return subprocess.run(cmd, capture_output=True, text=True, timeout=600)


def test_hybrid_training_through_ros_writes_metrics_and_resumes(tmp_path: Path) -> None:
    out = tmp_path / "run"
    first = train(out, 1500)
    assert first.returncode == 0, first.stderr[-3000:]
    for name in ("checkpoint.pt", "buffer.npz", "episodes.csv", "train.csv", "eval.csv"):
        assert (out / name).is_file(), name
    assert list((out / "tensorboard").iterdir()), "no TensorBoard event file"
    with open(out / "episodes.csv") as f:
        episodes = list(csv.DictReader(f))
    assert episodes and {"return", "outcome", "length", "path_length"} <= set(episodes[0])
    with open(out / "train.csv") as f:
        rows = list(csv.DictReader(f))
    assert [int(r["global_step"]) for r in rows] == list(range(200, 1501, 200))
    assert float(rows[-1]["steps_per_s"]) > 0 and rows[-1]["critic_loss"] != "nan"
    final = json.loads((out / "final_eval.json").read_text())  # the quick preset: 3 episodes
    assert final["episodes"] == 3 and len(final["rows"]) == 3 and final["global_step"] == 1500
    assert "final evaluation: 3 episodes" in first.stdout

    second = train(out, 2000)
    assert second.returncode == 0, second.stderr[-3000:]
    assert "resuming" in second.stderr and "at step 1500" in second.stderr
    with open(out / "train.csv") as f:
        steps = [int(r["global_step"]) for r in csv.DictReader(f)]
    assert steps == list(range(200, 2001, 200))  # no rows lost, none twice


def test_training_with_the_collision_monitor_in_the_loop(tmp_path: Path) -> None:
    """`--safety monitor`: the agent's commands reach the simulator only through the collision
    monitor node, whose /safety/state for each one prices the change (intervention_penalty)
    and, past intervention_end, ends the learner's trajectory there (SAILR); a trainer not
    wired to it would wait for observations or states that never come."""
    import torch

    preset = tmp_path / "loop.yaml"
    text = (REPO / "config/presets/quick.yaml").read_text()
    preset.write_text(
        text.replace(
            "reward: {step_penalty: 1.0}",
            "reward: {step_penalty: 1.0, intervention_penalty: 5.0, intervention_end: 0.25}",
        )
    )
    out = tmp_path / "run"
    cmd = [
        sys.executable, str(REPO / "scripts/launch.py"), "train", "--algorithm", "td3",
        "--planner", "rrt", "--world", str(REPO / "worlds/dynamic_8x8.yaml"), "--steps", "600",
        "--preset", str(preset), "--seed", "3", "--safety", "monitor", "--final-eval", "0",
        "--out", str(out),
    ]  # fmt: skip
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr[-3000:]
    meta = torch.load(out / "checkpoint.pt", weights_only=True)["extra"]["meta"]
    assert meta["safety"] == "monitor"
    assert meta["preset"]["reward"]["intervention_penalty"] == 5.0
    log = (out / "logs" / "collision_monitor.log").read_text()
    assert "min time to collision" in log
    with open(out / "episodes.csv") as f:
        assert list(csv.DictReader(f)), "no episode finished"
    # random actions in the dynamic world: the monitor overrules some, and those end the
    # learner's trajectory (stored terminal) without ending the episode
    ended = json.loads((out / "progress.json").read_text())["interventions_ended"]
    with open(out / "episodes.csv") as f:
        terminal = sum(r["outcome"] in ("SUCCESS", "COLLISION") for r in csv.DictReader(f))
    with np.load(out / "buffer.npz") as buffer:
        dones = int(buffer["dones"].sum())
    assert ended > 0 and dones == terminal + ended, (ended, terminal, dones)


def test_training_in_process_then_the_final_evaluation_through_ros(tmp_path: Path) -> None:
    """`train --in-process`: no nodes while training, the same run directory, and the final
    evaluation by `evaluate` over the real chain."""
    out = tmp_path / "run"
    cmd = [
        sys.executable, str(REPO / "scripts/launch.py"), "train", "--in-process",
        "--algorithm", "td3", "--planner", "rrt", "--world", str(REPO / "worlds/static_4x4.yaml"),
        "--steps", "600", "--preset", "quick", "--seed", "3", "--final-eval", "1",
        "--out", str(out),
    ]  # fmt: skip
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr[-3000:]
    assert not (out / "logs" / "trainer.log").exists()  # no trainer node ran
    final = json.loads((out / "final_eval.json").read_text())
    assert final["global_step"] == 600 and final["episodes"] == 1
    summary = json.loads((out / "final_eval" / "summary.json").read_text())
    assert summary["mode"] and summary["episodes"][0]["outcome"] in (
        "SUCCESS",
        "COLLISION",
        "TIMEOUT",
    )
    refused = subprocess.run([*cmd, "--safety", "monitor"], capture_output=True, text=True)
    assert refused.returncode == 2 and "--in-process runs no collision monitor" in refused.stderr
