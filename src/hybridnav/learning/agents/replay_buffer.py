"""A replay buffer of preallocated numpy arrays (a ring), sampled into torch tensors."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from hybridnav.records.atomic_write import replace_atomic


@dataclass
class Batch:
    obs: torch.Tensor
    actions: torch.Tensor
    rewards: torch.Tensor  # (B, 1)
    next_obs: torch.Tensor
    dones: torch.Tensor  # (B, 1): 1 where the episode *terminated* (no bootstrap)


class ReplayBuffer:
    def __init__(self, obs_size: int, action_size: int, capacity: int) -> None:
        self.capacity, self.pos, self.size = int(capacity), 0, 0
        self.obs = np.zeros((self.capacity, obs_size), np.float32)
        self.next_obs = np.zeros((self.capacity, obs_size), np.float32)
        self.actions = np.zeros((self.capacity, action_size), np.float32)
        self.rewards = np.zeros((self.capacity, 1), np.float32)
        self.dones = np.zeros((self.capacity, 1), np.float32)

    def __len__(self) -> int:
        return self.size

    def add(
        self, obs: np.ndarray, action: np.ndarray, reward: float, next_obs: np.ndarray, done: bool
    ) -> None:
        i = self.pos
        self.obs[i], self.actions[i], self.next_obs[i] = obs, action, next_obs
        self.rewards[i, 0], self.dones[i, 0] = reward, float(done)
        self.pos = (i + 1) % self.capacity
        self.size = min(self.size + 1, self.capacity)

    def sample(self, batch_size: int, rng: np.random.Generator) -> Batch:
        idx = rng.integers(0, self.size, batch_size)
        t = torch.from_numpy
        return Batch(
            t(self.obs[idx]),
            t(self.actions[idx]),
            t(self.rewards[idx]),
            t(self.next_obs[idx]),
            t(self.dones[idx]),
        )

    # -- persistence: plain arrays in an .npz, never pickles ---------------------------
    def save(self, path: Path) -> None:
        n = self.size
        with replace_atomic(Path(path)) as tmp, open(tmp, "wb") as f:
            np.savez(
                f,
                obs=self.obs[:n],
                next_obs=self.next_obs[:n],
                actions=self.actions[:n],
                rewards=self.rewards[:n],
                dones=self.dones[:n],
                pos=np.array([self.pos, self.size, self.capacity]),
            )

    def load(self, path: Path) -> None:
        try:
            with np.load(Path(path), allow_pickle=False) as z:
                pos, size, capacity = (int(v) for v in z["pos"])
                if z["obs"].shape[1:] != self.obs.shape[1:]:
                    raise ValueError(f"obs {z['obs'].shape[1:]}, expected {self.obs.shape[1:]}")
                if capacity != self.capacity:  # a ring that never wrapped moves over as is
                    if size >= capacity or size > self.capacity:
                        raise ValueError(
                            f"a full ring of capacity {capacity} cannot become {self.capacity}"
                        )
                    pos = size % self.capacity
                for name in ("obs", "next_obs", "actions", "rewards", "dones"):
                    getattr(self, name)[:size] = z[name]
        except (OSError, KeyError, ValueError) as e:
            raise ValueError(f"{path}: not a usable replay buffer: {e}") from e
        self.pos, self.size = pos, size
