"""TD3 (Fujimoto et al. 2018), as design section 6 sets it.

Twin critics (the smaller target value is used), delayed actor and target
updates, target policy smoothing (clipped Gaussian noise on the target action),
soft (Polyak) target updates. Actions are in [-1, 1]^n.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from hybridnav.learning.agents.checkpoint import AgentConfig
from hybridnav.learning.agents.deterministic import DeterministicAgent
from hybridnav.learning.agents.networks import soft_update
from hybridnav.learning.agents.replay_buffer import Batch


@dataclass
class TD3Config(AgentConfig):
    policy_noise: float = 0.2  # target smoothing noise (normalised action units) ...
    noise_clip: float = 0.5  # ... clipped to this
    policy_delay: int = 2  # critic updates per actor update
    exploration_noise: float = 0.1  # Gaussian noise on the acting policy
    # > 0: TD3+BC's actor loss, the actor kept near the buffer's actions (2.5 in its paper)
    bc_lambda: float = 0.0


class TD3(DeterministicAgent):
    algorithm = "td3"
    config_type = TD3Config
    critics = 2

    def target_q(self, b: Batch) -> torch.Tensor:
        c = self.cfg
        with torch.no_grad():
            noise = (torch.randn_like(b.actions) * c.policy_noise).clamp(
                -c.noise_clip, c.noise_clip
            )
            next_action = (self.actor_target(b.next_obs) + noise).clamp(-1.0, 1.0)
            q_next = self.critic_target(b.next_obs, next_action).min(0).values
            return b.rewards + c.gamma * (1.0 - b.dones) * q_next

    def update(self, b: Batch) -> dict[str, float]:
        self.updates += 1
        target = self.target_q(b)
        q = self.critic(b.obs, b.actions)  # (2, B, 1)
        critic_loss = ((q - target) ** 2).mean(dim=(1, 2)).sum()  # MSE of Q1 plus MSE of Q2
        self.critic_opt.zero_grad(set_to_none=True)
        critic_loss.backward()
        self.critic_opt.step()
        info = {"critic_loss": critic_loss.item(), "q": q[0].mean().item()}
        if self.updates % self.cfg.policy_delay == 0:
            info["actor_loss"] = self.actor_step(b.obs, b.actions, self.cfg.bc_lambda)
            soft_update(self.actor_target, self.actor, self.cfg.tau)
            soft_update(self.critic_target, self.critic, self.cfg.tau)
        return info
