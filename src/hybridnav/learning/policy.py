"""A trained policy as the controller uses it: the actor and the observation it was trained on.

A training checkpoint (`models/*.pt`) records its preset; the controller builds
observations with that preset's `ObservationSpec`, so the policy sees exactly
what it saw in training. A missing file says how to train one.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hybridnav.learning.agents.algorithms import ALGORITHMS
from hybridnav.learning.agents.checkpoint import CheckpointError, OffPolicyAgent, read_checkpoint
from hybridnav.task.observation import ObservationSpec

TRAIN_HINT = (
    "train one with: python scripts/launch.py train --algorithm td3 --planner rrt --transfer "
    "--world worlds/dynamic_8x8.yaml --preset default --out runs/td3_rrt "
    "(then copy runs/td3_rrt/checkpoint.pt to models/)"
)


@dataclass
class Policy:
    agent: OffPolicyAgent
    spec: ObservationSpec
    meta: dict

    def act(self, obs: np.ndarray) -> np.ndarray:
        return self.agent.act(obs, explore=False)


def load_policy(path: str | Path) -> Policy:
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"{path}: no such policy file; {TRAIN_HINT}")
    data = read_checkpoint(path)
    algo = data.get("algorithm")
    if algo not in ALGORITHMS:
        raise CheckpointError(f"{path}: unknown algorithm {algo!r}")
    agent, extra = ALGORITHMS[algo][0].from_checkpoint(data, path)
    try:
        spec = ObservationSpec(**extra["meta"]["preset"]["observation"])
    except (KeyError, TypeError, ValueError) as e:
        raise CheckpointError(f"{path}: records no usable observation spec ({e})") from e
    if spec.size != agent.obs_size:
        raise CheckpointError(
            f"{path}: observation spec size {spec.size} != network input {agent.obs_size}"
        )
    return Policy(agent, spec, extra["meta"])
