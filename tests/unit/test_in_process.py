"""Training in one process: the loop's environment over the Gymnasium env starts the exact
scenario of an episode seed, ends episodes as the engine does, and a run resumes."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest
import torch

from hybridnav.learning.gym_ids import make_env
from hybridnav.learning.in_process import InProcessEnv, train_in_process
from hybridnav.world.scenario import episode_seed


def test_reset_starts_the_scenario_of_that_episode_seed() -> None:
    env = InProcessEnv(make_env("dynamic_8x8", preset="quick"))
    seed = episode_seed(7, 3)
    env.reset(seed)
    first = (env.env.engine.scenario.start, env.env.engine.scenario.goal)
    env.reset(episode_seed(7, 4))
    env.reset(seed)
    assert (env.env.engine.scenario.start, env.env.engine.scenario.goal) == first
    assert env.env.engine.scenario.seed == seed


def test_steps_end_with_the_outcome_and_the_episode_length() -> None:
    env = InProcessEnv(make_env("static_4x4", preset="quick"))
    env.reset(episode_seed(0, 0))
    with pytest.raises(RuntimeError, match="before send"):
        env.receive()
    n = 0
    while True:
        env.send(np.array([1.0, 0.0], np.float32))  # full speed ahead, into something
        st, n = env.receive(), n + 1
        if st.done:
            break
        assert st.info == {}
    assert st.info["outcome"] in ("COLLISION", "TIMEOUT", "SUCCESS") and st.info["steps"] == n
    assert st.terminated == (st.info["outcome"] != "TIMEOUT")


def test_a_run_in_process_checkpoints_and_resumes(tmp_path: Path) -> None:
    kw = dict(algorithm="td3", preset="quick", world="static_4x4", planner=None, seed=3,
              out=tmp_path, progress=False)  # fmt: skip
    first = train_in_process(steps=300, **kw)
    assert first["global_step"] == 300 and not first["interrupted"]
    ckpt = torch.load(tmp_path / "checkpoint.pt", weights_only=True)
    assert ckpt["extra"]["meta"]["backend"].startswith("in-process")
    second = train_in_process(steps=500, **kw)
    assert second["global_step"] == 500
    with open(tmp_path / "train.csv") as f:
        steps = [int(r["global_step"]) for r in csv.DictReader(f)]
    assert steps == sorted(set(steps)) and steps[-1] <= 500
