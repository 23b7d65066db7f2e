"""The checkpoint format the three agents share, and the base class that writes it.

A checkpoint is one `torch.save` file of plain containers (no pickled classes): the
algorithm, its config, observation and action sizes, update counters, every network
and target, every optimiser, the RNG states, and whatever the trainer adds under
`extra`. It is written to a sibling and renamed, and read with `weights_only=True`,
so a crash never leaves half a file and a file from elsewhere cannot run code.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any, ClassVar, Self

import numpy as np
import torch
from torch import nn

from hybridnav.records.atomic_write import replace_atomic

FORMAT = "hybridnav-checkpoint/1"


class CheckpointError(ValueError):
    """A checkpoint that is missing, unreadable, or made for something else."""


def read_checkpoint(path: str | Path) -> dict[str, Any]:
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"{path}: no such checkpoint")
    try:
        data = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as e:  # torch raises many types for a damaged file
        raise CheckpointError(f"{path}: not a readable checkpoint ({type(e).__name__}: {e})") from e
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise CheckpointError(f"{path}: not a {FORMAT} file")
    return data


@dataclasses.dataclass
class AgentConfig:
    """Hyperparameters the three agents share (design section 6); each adds its own."""

    learning_rate: float = 3e-4
    gamma: float = 0.99
    tau: float = 0.005
    batch_size: int = 256
    hidden: tuple[int, ...] = (256, 128)

    def __post_init__(self) -> None:
        self.hidden = tuple(self.hidden)  # a checkpoint or YAML gives a list


class OffPolicyAgent:
    """What TD3, DDPG and SAC have in common: sizes, RNGs, counters, save and load.

    A subclass sets `algorithm` and `config_type`, builds its networks in `__init__`
    and lists them in `modules` and `optimizers`."""

    algorithm: ClassVar[str]
    config_type: ClassVar[type]

    def __init__(self, obs_size: int, action_size: int, config: Any, seed: int = 0) -> None:
        self.obs_size, self.action_size, self.cfg = int(obs_size), int(action_size), config
        self.updates = 0
        self.rng = np.random.default_rng(seed)  # exploration noise and replay sampling
        torch.manual_seed(seed)

    def modules(self) -> dict[str, nn.Module]:
        raise NotImplementedError

    def optimizers(self) -> dict[str, torch.optim.Optimizer]:
        raise NotImplementedError

    def extra_state(self) -> dict[str, torch.Tensor]:
        """Learnable tensors outside any module (SAC's log alpha)."""
        return {}

    # -- persistence ------------------------------------------------------------------
    def save(self, path: str | Path, extra: dict[str, Any] | None = None) -> Path:
        data = {
            "format": FORMAT,
            "algorithm": self.algorithm,
            "config": dataclasses.asdict(self.cfg),
            "obs_size": self.obs_size,
            "action_size": self.action_size,
            "updates": self.updates,
            "modules": {k: m.state_dict() for k, m in self.modules().items()},
            "optimizers": {k: o.state_dict() for k, o in self.optimizers().items()},
            "tensors": {k: t.detach().clone() for k, t in self.extra_state().items()},
            "rng": {"numpy": self.rng.bit_generator.state, "torch": torch.get_rng_state()},
            "extra": extra or {},
        }
        path = Path(path)
        with replace_atomic(path) as tmp:
            torch.save(data, tmp)
        return path

    @classmethod
    def load(cls, path: str | Path, weights_only_networks: bool = False) -> tuple[Self, dict]:
        """The agent saved at `path` and the trainer's `extra`. With `weights_only_networks`,
        only the networks and targets are restored (transfer: fresh optimisers and counters)."""
        return cls.from_checkpoint(read_checkpoint(path), path, weights_only_networks)

    @classmethod
    def from_checkpoint(
        cls, data: dict[str, Any], path: str | Path, weights_only_networks: bool = False
    ) -> tuple[Self, dict]:
        """`load` for a checkpoint already read (`path` only names it in errors)."""
        if data.get("algorithm") != cls.algorithm:
            raise CheckpointError(
                f"{path}: holds a {data.get('algorithm')!r} agent, not {cls.algorithm!r}"
            )
        try:
            cfg = cls.config_type(**data["config"])
            agent = cls(data["obs_size"], data["action_size"], cfg)
            agent.restore(data, weights_only_networks)
        except (KeyError, TypeError, RuntimeError, ValueError) as e:
            raise CheckpointError(f"{path}: does not match this {cls.algorithm} ({e})") from e
        return agent, data.get("extra", {})

    def restore(self, data: dict[str, Any], weights_only_networks: bool = False) -> None:
        for k, m in self.modules().items():
            m.load_state_dict(data["modules"][k])
        if weights_only_networks:
            return
        for k, o in self.optimizers().items():
            o.load_state_dict(data["optimizers"][k])
        with torch.no_grad():
            for k, t in self.extra_state().items():
                t.copy_(data["tensors"][k])
        self.updates = int(data["updates"])
        self.rng.bit_generator.state = data["rng"]["numpy"]
        torch.set_rng_state(data["rng"]["torch"])

    def init_from(self, path: str | Path) -> None:
        """Transfer: copy networks and targets from another checkpoint of the same shape."""
        data = read_checkpoint(path)
        if data.get("algorithm") != self.algorithm:
            raise CheckpointError(
                f"{path}: holds {data.get('algorithm')!r}, not {self.algorithm!r}"
            )
        if (data.get("obs_size"), data.get("action_size")) != (self.obs_size, self.action_size):
            raise CheckpointError(
                f"{path}: observation/action sizes {data.get('obs_size')}/"
                f"{data.get('action_size')} differ from {self.obs_size}/{self.action_size}"
            )
        try:
            self.restore(data, weights_only_networks=True)
        except (KeyError, RuntimeError) as e:
            raise CheckpointError(f"{path}: networks do not match ({e})") from e
