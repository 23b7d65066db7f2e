"""DDPG (Lillicrap et al. 2016): one critic, actor and targets updated every step.

The paper's baseline; the same networks and hyperparameters as TD3 where they
overlap, without twin critics, delay or target smoothing.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from hybridnav.learning.agents.checkpoint import AgentConfig
from hybridnav.learning.agents.deterministic import DeterministicAgent
from hybridnav.learning.agents.networks import soft_update
from hybridnav.learning.agents.replay_buffer import Batch


@dataclass
class DDPGConfig(AgentConfig):
    exploration_noise: float = 0.1


class DDPG(DeterministicAgent):
    algorithm = "ddpg"
    config_type = DDPGConfig
    critics = 1

    def update(self, b: Batch) -> dict[str, float]:
        self.updates += 1
        c = self.cfg
        with torch.no_grad():
            q_next = self.critic_target(b.next_obs, self.actor_target(b.next_obs))[0]
            target = b.rewards + c.gamma * (1.0 - b.dones) * q_next
        q = self.critic(b.obs, b.actions)[0]
        critic_loss = ((q - target) ** 2).mean()
        self.critic_opt.zero_grad(set_to_none=True)
        critic_loss.backward()
        self.critic_opt.step()
        actor_loss = self.actor_step(b.obs)
        soft_update(self.actor_target, self.actor, c.tau)
        soft_update(self.critic_target, self.critic, c.tau)
        return {"critic_loss": critic_loss.item(), "actor_loss": actor_loss, "q": q.mean().item()}
