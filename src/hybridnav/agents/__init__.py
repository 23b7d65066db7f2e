"""Off-policy agents (TD3, DDPG, SAC) on the CPU, each one readable module.

Every agent works in the normalised action box [-1, 1]^n; `hybridnav.actions`
maps that to (v, w). They share one replay buffer, one network builder and one
checkpoint format, and offer the same small interface: `act`, `update`, `save`,
`load`.
"""

from hybridnav.agents.checkpoint import CheckpointError
from hybridnav.agents.ddpg import DDPG, DDPGConfig
from hybridnav.agents.replay_buffer import Batch, ReplayBuffer
from hybridnav.agents.sac import SAC, SACConfig
from hybridnav.agents.td3 import TD3, TD3Config

ALGORITHMS = {"td3": (TD3, TD3Config), "ddpg": (DDPG, DDPGConfig), "sac": (SAC, SACConfig)}

__all__ = [
    "ALGORITHMS",
    "DDPG",
    "SAC",
    "TD3",
    "Batch",
    "CheckpointError",
    "DDPGConfig",
    "ReplayBuffer",
    "SACConfig",
    "TD3Config",
]
