"""What a training run is built from: a preset, an algorithm and a seed make the agent and the
training loop's settings, the same for the ROS trainer node and the in-process trainer."""

from __future__ import annotations

from hybridnav.learning.agents.algorithms import ALGORITHMS
from hybridnav.learning.agents.checkpoint import OffPolicyAgent
from hybridnav.learning.presets import Preset
from hybridnav.learning.training import RunConfig
from hybridnav.records.provenance import git_commit


def make_agent(preset: Preset, algorithm: str, seed: int) -> OffPolicyAgent:
    """The agent with the preset's settings for `algorithm`; a bad name or key is a ValueError
    that names it."""
    if algorithm not in ALGORITHMS:
        raise ValueError(f"algorithm: {algorithm!r} is not one of {sorted(ALGORITHMS)}")
    agent_cls, cfg_cls = ALGORITHMS[algorithm]
    try:
        cfg = cfg_cls(**preset.agent.get(algorithm, {}))
    except TypeError as e:
        raise ValueError(f"preset {preset.name}: key 'agent.{algorithm}': {e}") from e
    return agent_cls(preset.observation.size, 2, cfg, seed=seed)


def run_config(
    preset: Preset, agent: OffPolicyAgent, steps: int, seed: int, progress: bool, transferred: bool
) -> RunConfig:
    """The loop's settings from the preset's `training`; a transferred policy (`init_from`)
    acts from the start instead of uniform random warm-up actions."""
    t = preset.training
    return RunConfig(
        total_steps=steps,
        seed=seed,
        learning_starts=t.learning_starts,
        buffer_size=t.buffer_size,
        log_every=t.log_every,
        checkpoint_every=t.checkpoint_every,
        eval_every=t.eval_every,
        eval_episodes=t.eval_episodes,
        eval_seed=t.eval_seed,
        gamma=agent.cfg.gamma,
        progress=progress,
        random_warmup=not transferred,
    )


def run_meta(
    preset: Preset,
    algorithm: str,
    hybrid: bool,
    world: str,
    seed: int,
    init_from: str | None,
    safety: bool,
    **extra: str,
) -> dict:
    """What the run's checkpoint and meta.json record about how it was trained."""
    return {
        "algorithm": algorithm,
        "preset": preset.to_dict(),
        "planner": "subgoals" if hybrid else "none",
        "world": str(world),
        "seed": int(seed),
        "init_from": init_from or "",
        "safety": "monitor" if safety else "off",
        **extra,
        "commit": git_commit(),
    }
