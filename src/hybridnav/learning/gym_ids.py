"""The worlds as Gymnasium ids: importing this module registers them.

    hybridnav/Static4x4-v0            hybridnav/Static4x4Hybrid-v0
    hybridnav/Dynamic8x8-v0           hybridnav/Dynamic8x8Hybrid-v0
    hybridnav/Warehouse10x10-v0       hybridnav/Warehouse10x10Hybrid-v0   (never trained on)
    hybridnav/Plaza9x9-v0             hybridnav/Plaza9x9Hybrid-v0         (never trained on)
    hybridnav/Office10x8-v0           hybridnav/Office10x8Hybrid-v0       (never trained on)
    hybridnav/Clinic10x9-v0           hybridnav/Clinic10x9Hybrid-v0       (never trained on)

`...Hybrid` puts the RRT planner chain in front of the policy (`planner="astar"` or
`"prm"` swaps it); the plain ids are the policy alone. Both take a training preset's
observation, reward and sub-goal lookahead (`preset="default"`, as the shipped policies;
`"paper"` is design section 6), so `gym.make("hybridnav.learning.gym_ids:hybridnav/
Dynamic8x8Hybrid-v0")` is the task the shipped `models/td3_rrt_default.pt` was trained on.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import gymnasium as gym

from hybridnav.learning.presets import load_preset
from hybridnav.planning.planning_chain import ChainConfig
from hybridnav.sim.episode import SimConfig
from hybridnav.sim.gym_env import NavigationEnv

WORLDS = Path(__file__).resolve().parents[3] / "worlds"
IDS = {
    "Static4x4": "static_4x4",
    "Dynamic8x8": "dynamic_8x8",
    "Warehouse10x10": "warehouse_10x10",
    "Plaza9x9": "plaza_9x9",
    "Office10x8": "office_10x8",
    "Clinic10x9": "clinic_10x9",
}


def make_env(
    world: str,
    planner: str | None = None,
    preset: str = "default",
    scenario_seed: int = 0,
    sim: SimConfig | None = None,
) -> NavigationEnv:
    """A `NavigationEnv` for a world name (`dynamic_8x8`) or file, set up as a preset says."""
    p = load_preset(preset)
    path = Path(world) if Path(world).suffix else WORLDS / f"{world}.yaml"
    sim = dataclasses.replace(sim or SimConfig(), reward=p.reward)
    chain = ChainConfig(lookahead=p.lookahead)
    return NavigationEnv(path, sim, p.observation, scenario_seed, planner, chain)


def register_all() -> None:
    for name, world in IDS.items():
        for suffix, planner in (("", None), ("Hybrid", "rrt")):
            env_id = f"hybridnav/{name}{suffix}-v0"
            if env_id not in gym.registry:
                gym.register(
                    env_id,
                    entry_point=make_env,
                    kwargs={"world": world, "planner": planner},
                    disable_env_checker=False,
                )


register_all()
