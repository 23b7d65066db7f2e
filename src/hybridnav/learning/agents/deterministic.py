"""The part TD3 and DDPG share: a deterministic actor, `n` critics, their targets, acting."""

from __future__ import annotations

import copy

import numpy as np
import torch

from hybridnav.learning.agents.checkpoint import OffPolicyAgent
from hybridnav.learning.agents.networks import Actor, CriticEnsemble, adam


class DeterministicAgent(OffPolicyAgent):
    critics = 2

    def __init__(self, obs_size: int, action_size: int, config=None, seed: int = 0) -> None:
        super().__init__(obs_size, action_size, config or self.config_type(), seed)
        c = self.cfg
        self.actor = Actor(obs_size, action_size, c.hidden)
        self.critic = CriticEnsemble(obs_size, action_size, self.critics, c.hidden)
        self.actor_target = copy.deepcopy(self.actor).requires_grad_(False)
        self.critic_target = copy.deepcopy(self.critic).requires_grad_(False)
        self.actor_opt = adam(self.actor.parameters(), c.learning_rate)
        self.critic_opt = adam(self.critic.parameters(), c.learning_rate)

    def modules(self):
        return {
            "actor": self.actor,
            "critic": self.critic,
            "actor_target": self.actor_target,
            "critic_target": self.critic_target,
        }

    def optimizers(self):
        return {"actor": self.actor_opt, "critic": self.critic_opt}

    @torch.no_grad()
    def act(self, obs: np.ndarray, explore: bool = False) -> np.ndarray:
        a = self.actor(torch.as_tensor(obs, dtype=torch.float32).unsqueeze(0))[0].numpy()
        if explore:
            a = a + self.rng.normal(0.0, self.cfg.exploration_noise, a.shape)
        return np.clip(a, -1.0, 1.0).astype(np.float32)

    def actor_step(
        self, obs: torch.Tensor, actions: torch.Tensor | None = None, bc_lambda: float = 0.0
    ) -> float:
        """One actor step on -Q1(s, pi(s)); the backward stops at the actor's parameters.
        With `bc_lambda` > 0, TD3+BC's loss instead (Fujimoto and Gu 2021): -bc_lambda Q1 /
        mean |Q1| + (pi(s) - a)^2, which keeps the actor near the buffer's `actions`; without
        them it fails rather than quietly taking the plain loss."""
        if bc_lambda > 0 and actions is None:
            raise ValueError(
                f"bc_lambda {bc_lambda:g}: TD3+BC's actor loss needs the batch's actions"
            )
        self.critic.requires_grad_(False)
        pi = self.actor(obs)
        q = self.critic(obs, pi, first=1)
        if bc_lambda > 0:
            scale = bc_lambda / q.abs().mean().detach().clamp_min(1e-6)
            loss = -scale * q.mean() + ((pi - actions) ** 2).mean()
        else:
            loss = -q.mean()
        self.actor_opt.zero_grad(set_to_none=True)
        loss.backward()
        self.actor_opt.step()
        self.critic.requires_grad_(True)
        return loss.item()

    @torch.no_grad()
    def value(self, obs: np.ndarray) -> float:
        """Q1(s, pi(s)): the critic's estimate of the return from `obs` (design section 7)."""
        s = torch.as_tensor(obs, dtype=torch.float32).unsqueeze(0)
        return float(self.critic(s, self.actor(s), first=1)[0, 0, 0])
