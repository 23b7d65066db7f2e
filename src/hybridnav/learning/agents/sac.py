"""SAC (Haarnoja et al. 2018) with automatic entropy tuning.

Twin critics and their soft targets, a squashed Gaussian actor, and a learned
temperature alpha that drives the policy's entropy towards -|A|.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

import numpy as np
import torch

from hybridnav.learning.agents.checkpoint import AgentConfig, OffPolicyAgent
from hybridnav.learning.agents.networks import CriticEnsemble, GaussianActor, adam, soft_update
from hybridnav.learning.agents.replay_buffer import Batch


@dataclass
class SACConfig(AgentConfig):
    initial_alpha: float = 1.0
    target_entropy: float | None = None  # None: -action_size


class SAC(OffPolicyAgent):
    algorithm = "sac"
    config_type = SACConfig

    def __init__(
        self, obs_size: int, action_size: int, config: SACConfig | None = None, seed: int = 0
    ) -> None:
        super().__init__(obs_size, action_size, config or SACConfig(), seed)
        c = self.cfg
        self.actor = GaussianActor(obs_size, action_size, c.hidden)
        self.critic = CriticEnsemble(obs_size, action_size, 2, c.hidden)
        self.critic_target = copy.deepcopy(self.critic).requires_grad_(False)
        self.log_alpha = torch.tensor([float(np.log(c.initial_alpha))], requires_grad=True)
        self.target_entropy = (
            -float(action_size) if c.target_entropy is None else float(c.target_entropy)
        )
        self.actor_opt = adam(self.actor.parameters(), c.learning_rate)
        self.critic_opt = adam(self.critic.parameters(), c.learning_rate)
        self.alpha_opt = adam([self.log_alpha], c.learning_rate)

    def modules(self):
        return {"actor": self.actor, "critic": self.critic, "critic_target": self.critic_target}

    def optimizers(self):
        return {"actor": self.actor_opt, "critic": self.critic_opt, "alpha": self.alpha_opt}

    def extra_state(self):
        return {"log_alpha": self.log_alpha}

    @torch.no_grad()
    def act(self, obs: np.ndarray, explore: bool = False) -> np.ndarray:
        s = torch.as_tensor(obs, dtype=torch.float32).unsqueeze(0)
        a, _ = self.actor(s, deterministic=not explore)
        return a[0].numpy().astype(np.float32)

    def update(self, b: Batch) -> dict[str, float]:
        self.updates += 1
        c = self.cfg
        alpha = self.log_alpha.exp().detach()
        with torch.no_grad():
            next_a, next_logp = self.actor(b.next_obs)
            q_next = self.critic_target(b.next_obs, next_a).min(0).values - alpha * next_logp
            target = b.rewards + c.gamma * (1.0 - b.dones) * q_next
        q = self.critic(b.obs, b.actions)
        critic_loss = ((q - target) ** 2).mean(dim=(1, 2)).sum()
        self.critic_opt.zero_grad(set_to_none=True)
        critic_loss.backward()
        self.critic_opt.step()

        self.critic.requires_grad_(False)
        a, logp = self.actor(b.obs)
        actor_loss = (alpha * logp - self.critic(b.obs, a).min(0).values).mean()
        self.actor_opt.zero_grad(set_to_none=True)
        actor_loss.backward()
        self.actor_opt.step()
        self.critic.requires_grad_(True)

        alpha_loss = -(self.log_alpha * (logp.detach() + self.target_entropy)).mean()
        self.alpha_opt.zero_grad(set_to_none=True)
        alpha_loss.backward()
        self.alpha_opt.step()
        soft_update(self.critic_target, self.critic, c.tau)
        return {
            "critic_loss": critic_loss.item(),
            "actor_loss": actor_loss.item(),
            "q": q[0].mean().item(),
            "alpha": float(alpha),
        }

    @torch.no_grad()
    def value(self, obs: np.ndarray) -> float:
        s = torch.as_tensor(obs, dtype=torch.float32).unsqueeze(0)
        a, _ = self.actor(s, deterministic=True)
        return float(self.critic(s, a, first=1)[0, 0, 0])
