"""A Gymnasium `Env` over the episode engine, so Stable-Baselines3 and friends plug in.

The observation is `build_observation` with the final goal as the sub-goal
(TD3 alone); the action is (v, w) in the robot's action box.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np

from hybridnav.sim.episode import EpisodeEngine, SimConfig, StepResult
from hybridnav.task.observation import ObservationSpec, build_observation, relative_target
from hybridnav.world.robot import MAX_ANGULAR, MAX_LINEAR
from hybridnav.world.scenario import episode_seed
from hybridnav.world.world_file import World, load_world


class NavigationEnv(gym.Env):
    metadata: ClassVar[dict[str, list[str]]] = {"render_modes": []}

    def __init__(
        self,
        world: World | str | Path,
        sim: SimConfig | None = None,
        obs: ObservationSpec | None = None,
        scenario_seed: int = 0,
    ) -> None:
        self.world = world if isinstance(world, World) else load_world(world)
        self.engine = EpisodeEngine(self.world, sim)
        self.obs_spec = obs or ObservationSpec()
        self.scenario_seed, self.episode = scenario_seed, 0
        self.action_space = gym.spaces.Box(
            np.array([0.0, -MAX_ANGULAR], np.float32),
            np.array([MAX_LINEAR, MAX_ANGULAR], np.float32),
        )
        low = np.zeros(self.obs_spec.size, np.float32)
        low[-1] = -1.0
        self.observation_space = gym.spaces.Box(low, np.ones(self.obs_spec.size, np.float32))

    def _obs(self, r: StepResult) -> np.ndarray:
        gx, gy = self.engine.scenario.goal
        d, a = relative_target(r.pose.x, r.pose.y, r.pose.yaw, gx, gy)
        return build_observation(
            self.obs_spec, r.ranges, self.engine.cfg.lidar.angle_increment, d, a
        )

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        if seed is not None:
            self.scenario_seed, self.episode = seed, 0
        r = self.engine.reset(episode_seed(self.scenario_seed, self.episode))
        self.episode += 1
        return self._obs(r), {"episode_seed": self.engine.scenario.seed}

    def step(self, action):
        v, w = (float(a) for a in np.asarray(action, float).reshape(2))
        r = self.engine.step(v, w)
        terminated = r.outcome.name in ("SUCCESS", "COLLISION")
        truncated = r.outcome.name == "TIMEOUT"
        return self._obs(r), r.reward, terminated, truncated, {"outcome": r.outcome.name}

    def close(self) -> None:
        self.engine.close()
