"""Training episodes drawn from a pool of many worlds (a directory `generate_worlds.py` wrote,
or any directory of world files), with a curriculum over their difficulty (issue 26).

Why: a policy trained in one floor plan learns that floor plan. Drawing every episode from
a different world of varied families and densities is how the open learned navigators that
arrive in unseen worlds are trained; starting with the easy ones and letting the harder in
as the run goes on keeps the first episodes from being all collisions.

The world of an episode is chosen from its episode seed and the run's progress alone, so a
resumed run (which resumes at a checkpoint's step) plays the same worlds again. At most
`open_max` worlds are open at once (each holds a physics scene and a planner chain); the
one used longest ago is closed to make room.
"""

from __future__ import annotations

import json
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

import numpy as np

from hybridnav.learning.training import Step


class PoolEnv(Protocol):
    def reset(self, seed: int) -> np.ndarray: ...

    def send(self, action: np.ndarray) -> None: ...

    def receive(self) -> Step: ...

    def close(self) -> None: ...


@dataclass(frozen=True)
class PoolWorld:
    path: Path
    difficulty: float  # 0 (easy) .. 1 (hard); 0 where no index says


def pool_worlds(root: Path) -> list[PoolWorld]:
    """Every world file under `root`, each with the difficulty an `index.json` beside it
    gives (as `generate_worlds.py` writes), sorted by difficulty then path."""
    root = Path(root)
    if not root.is_dir():
        raise ValueError(f"--worlds {root}: not a directory of world files")
    difficulty: dict[Path, float] = {}
    for index in root.rglob("index.json"):
        try:
            doc = json.loads(index.read_text())
            for w in doc["worlds"]:
                difficulty[(index.parent / w["file"]).resolve()] = float(
                    w.get("difficulty", doc.get("difficulty", 0.0))
                )
        except (json.JSONDecodeError, KeyError, TypeError, ValueError) as exc:
            raise ValueError(f"{index}: not a generate_worlds.py index ({exc})") from None
    worlds = [PoolWorld(p, difficulty.get(p.resolve(), 0.0)) for p in sorted(root.rglob("*.yaml"))]
    if not worlds:
        raise ValueError(f"--worlds {root}: no world files (*.yaml) in it")
    return sorted(worlds, key=lambda w: (w.difficulty, str(w.path)))


@dataclass(frozen=True)
class Curriculum:
    """The hardest difficulty allowed rises linearly from the pool's easiest to its hardest
    over the first `ramp` of the run (0: every world from the start)."""

    ramp: float = 0.5

    def cap(self, progress: float, lo: float, hi: float) -> float:
        if self.ramp <= 0:
            return hi
        return lo + (hi - lo) * min(1.0, max(0.0, progress) / self.ramp)


class WorldPool:
    """The training loop's environment over many worlds: `reset(seed)` plays the episode of
    `seed` in a world drawn uniformly among those the curriculum allows now."""

    def __init__(
        self,
        worlds: list[PoolWorld],
        make_env: Callable[[str], PoolEnv],
        curriculum: Curriculum | None = None,
        open_max: int = 8,
    ) -> None:
        if not worlds:
            raise ValueError("WorldPool: no worlds")
        self.worlds, self.make_env = worlds, make_env
        self.curriculum = curriculum or Curriculum()
        self.open_max = max(1, open_max)
        self.open: OrderedDict[int, PoolEnv] = OrderedDict()
        self.progress = 0.0
        self.current: PoolEnv | None = None
        self.played: list[int] = [0] * len(worlds)  # episodes per world, for the run's log

    def set_progress(self, progress: float) -> None:
        """The share of the run's steps done (the trainer calls it at every episode start)."""
        self.progress = progress

    def eligible(self) -> int:
        """How many of the (sorted) worlds the curriculum allows now (at least one)."""
        d = [w.difficulty for w in self.worlds]
        cap = self.curriculum.cap(self.progress, d[0], d[-1])
        return max(1, sum(x <= cap + 1e-9 for x in d))

    def world_of(self, seed: int) -> int:
        return int(np.random.default_rng([seed, 12]).integers(self.eligible()))

    def _env(self, i: int) -> PoolEnv:
        if i in self.open:
            self.open.move_to_end(i)
            return self.open[i]
        while len(self.open) >= self.open_max:
            _, old = self.open.popitem(last=False)
            old.close()
        env = self.open[i] = self.make_env(str(self.worlds[i].path))
        return env

    def reset(self, seed: int) -> np.ndarray:
        i = self.world_of(seed)
        self.played[i] += 1
        self.current = self._env(i)
        return self.current.reset(seed)

    def send(self, action: np.ndarray) -> None:
        if self.current is None:
            raise RuntimeError("send() before reset()")
        self.current.send(action)

    def receive(self) -> Step:
        if self.current is None:
            raise RuntimeError("receive() before reset()")
        return self.current.receive()

    def close(self) -> None:
        for env in self.open.values():
            env.close()
        self.open.clear()
