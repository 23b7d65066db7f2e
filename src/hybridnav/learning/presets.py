"""Training presets (`config/presets/*.yaml`): the task's knobs in one validated file.

`paper` is design section 6 exactly; `default` adds the levers design section 10
found necessary; `quick` is for tests. A preset names observation, reward, agent,
training and planning settings; anything left out keeps the dataclass default.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from hybridnav.task.observation import ObservationSpec
from hybridnav.task.reward import RewardConfig

PRESET_DIR = Path(__file__).resolve().parents[3] / "config" / "presets"


@dataclass
class TrainConfig:
    learning_starts: int = 5000  # uniform random actions before the first update
    buffer_size: int = 1_000_000
    log_every: int = 1000  # steps between train.csv rows
    checkpoint_every: int = 10_000  # steps between checkpoints (taken at an episode end)
    eval_every: int = 25_000  # steps between evaluations on the fixed scenario set
    eval_episodes: int = 20
    final_eval_episodes: int = 100
    eval_seed: int = 1000  # scenario seed of the evaluation set (never trained on)
    torch_threads: int = 1


@dataclass
class TransferConfig:
    steps: int = 50_000  # steps in the source world before the target world
    world: str = "worlds/static_4x4.yaml"


@dataclass
class Preset:
    name: str
    observation: ObservationSpec = field(default_factory=ObservationSpec)
    reward: RewardConfig = field(default_factory=RewardConfig)
    agent: dict[str, dict[str, Any]] = field(default_factory=dict)  # per algorithm overrides
    training: TrainConfig = field(default_factory=TrainConfig)
    transfer: TransferConfig = field(default_factory=TransferConfig)
    lookahead: float = 1.5  # sub-goal manager lookahead [m]

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


def _build(cls: type, data: Any, where: str):
    if data is None:
        return cls()
    if not isinstance(data, dict):
        raise ValueError(f"{where}: expected a mapping, got {type(data).__name__}")
    known = {f.name for f in dataclasses.fields(cls)}
    unknown = sorted(set(data) - known)
    if unknown:
        raise ValueError(f"{where}: unknown key(s) {unknown}; known: {sorted(known)}")
    try:
        return cls(**data)
    except (TypeError, ValueError) as e:
        raise ValueError(f"{where}: {e}") from e


def load_preset(name_or_path: str | Path) -> Preset:
    """A preset by name (`paper`, `default`, `quick`) or by path to a YAML file."""
    path = Path(name_or_path)
    if not path.suffix:
        path = PRESET_DIR / f"{name_or_path}.yaml"
    if not path.is_file():
        names = sorted(p.stem for p in PRESET_DIR.glob("*.yaml"))
        raise ValueError(f"{path}: no such preset (presets: {names})")
    try:
        data = yaml.safe_load(path.read_text()) or {}
    except yaml.YAMLError as e:
        raise ValueError(f"{path}: not valid YAML: {e}") from e
    sections = {"observation", "reward", "agent", "training", "transfer", "lookahead"}
    unknown = sorted(set(data) - sections)
    if unknown:
        raise ValueError(f"{path}: unknown key(s) {unknown}; known: {sorted(sections)}")
    agent = data.get("agent") or {}
    if not isinstance(agent, dict) or not all(isinstance(v, dict) for v in agent.values()):
        raise ValueError(f"{path}: key 'agent': expected algorithm -> mapping of settings")
    return Preset(
        name=path.stem,
        observation=_build(ObservationSpec, data.get("observation"), f"{path}: key 'observation'"),
        reward=_build(RewardConfig, data.get("reward"), f"{path}: key 'reward'"),
        agent=agent,
        training=_build(TrainConfig, data.get("training"), f"{path}: key 'training'"),
        transfer=_build(TransferConfig, data.get("transfer"), f"{path}: key 'transfer'"),
        lookahead=float(data.get("lookahead", 1.5)),
    )
