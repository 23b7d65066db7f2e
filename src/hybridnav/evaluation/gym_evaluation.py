"""Any agent on the fixed scenarios through the Gymnasium env: the same episodes as
`launch.py evaluate` (episode i of a scenario seed), in one process, so an SB3 or CleanRL
agent and a shipped policy are compared on equal terms."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

import gymnasium as gym
import numpy as np

from hybridnav.evaluation.outcome_rates import outcome_rates


def evaluate_in_env(
    env: gym.Env,
    act: Callable[[np.ndarray], np.ndarray],
    episodes: int = 100,
    scenario_seed: int = 1000,
    progress: Callable[[int, str], None] | None = None,
) -> dict[str, Any]:
    """Run `act` (observation -> normalised action) deterministically on episodes
    0..episodes-1 of `scenario_seed`; the outcomes, their rates with Wilson intervals, and
    the steps per second."""
    outcomes, steps, returns = [], [], []
    t0 = time.perf_counter()
    obs, info = env.reset(seed=scenario_seed)
    for ep in range(episodes):
        if ep:
            obs, info = env.reset()
        n, ret = 0, 0.0
        while True:
            obs, reward, terminated, truncated, info = env.step(act(obs))
            n, ret = n + 1, ret + float(reward)
            if terminated or truncated:
                break
        outcomes.append(info["outcome"])
        steps.append(n)
        returns.append(ret)
        if progress is not None:
            progress(ep, info["outcome"])
    wall = time.perf_counter() - t0
    return {
        "episodes": [
            {"episode": i, "outcome": o, "steps": s, "cumulative_reward": r}
            for i, (o, s, r) in enumerate(zip(outcomes, steps, returns, strict=True))
        ],
        "summary": outcome_rates(outcomes),
        "steps_per_s": sum(steps) / max(wall, 1e-9),
        "wall_s": wall,
    }
