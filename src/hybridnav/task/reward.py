"""The task's reward (paper section 3.3, design section 6) and its presets' extras."""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum


class Outcome(IntEnum):
    """Matches hybridnav_msgs/EpisodeResult's constants."""

    RUNNING = -1
    SUCCESS = 0
    COLLISION = 1
    TIMEOUT = 2
    ABORTED = 3


@dataclass(frozen=True)
class RewardConfig:
    goal: float = 100.0
    collision: float = -120.0
    timeout: float = -120.0
    progress_gain: float = 300.0
    # not in the paper: a per-step cost (design section 10 found -1 needed to learn)
    step_penalty: float = 0.0
    # not in the paper: a cost for closeness, proximity_gain * (proximity_range - min range)
    # per step while the nearest LiDAR range is under proximity_range [m] (Cimurs et al.
    # use gain 0.5 below 1 m); 0 turns it off
    proximity_gain: float = 0.0
    proximity_range: float = 0.0
    # not in the paper: with the collision monitor in the training loop (`launch.py train
    # --safety monitor`), a cost per unit of how far it moved the command (the distance in the
    # normalised [-1, 1]^2 action square), so the policy learns to need it less; 0: none
    intervention_penalty: float = 0.0
    # not in the paper: SAILR's form (Wagener et al. 2021), with the monitor in the loop: a
    # change of at least this much (normalised units) ends the learner's trajectory there,
    # priced as a collision, while the episode goes on under the monitor; 0: off
    intervention_end: float = 0.0


def ends_at_intervention(cfg: RewardConfig, intervention: float) -> bool:
    """True when the safety layer's change to the step's action ends the learner's trajectory
    (SAILR: the state-action the layer had to overrule is valued as a collision)."""
    return cfg.intervention_end > 0.0 and intervention >= cfg.intervention_end


def step_reward(
    cfg: RewardConfig,
    outcome: Outcome,
    d_prev: float,
    d_now: float,
    min_range: float = float("inf"),
    intervention: float = 0.0,
) -> float:
    """Reward of one step; d_prev and d_now are distances to the *same* sub-goal
    (the one in force during the step), so switching sub-goals is never lost progress;
    `min_range` is the nearest LiDAR range after the step [m]; `intervention` how far a
    safety layer moved the step's action (normalised units; priced on every step)."""
    cost = cfg.intervention_penalty * intervention
    if outcome == Outcome.SUCCESS:
        return cfg.goal - cost
    if outcome == Outcome.COLLISION:
        return cfg.collision - cost
    if outcome == Outcome.TIMEOUT:
        return cfg.timeout - cost
    near = max(0.0, cfg.proximity_range - min_range) if cfg.proximity_gain else 0.0
    progress = cfg.progress_gain * (d_prev - d_now)
    return progress - cfg.step_penalty - cfg.proximity_gain * near - cost
