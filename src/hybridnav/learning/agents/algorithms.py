"""The agents by the name a preset or the command line gives them."""

from hybridnav.learning.agents.ddpg import DDPG, DDPGConfig
from hybridnav.learning.agents.sac import SAC, SACConfig
from hybridnav.learning.agents.td3 import TD3, TD3Config

ALGORITHMS = {"td3": (TD3, TD3Config), "ddpg": (DDPG, DDPGConfig), "sac": (SAC, SACConfig)}
