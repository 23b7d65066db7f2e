"""The training environment in-process: the episode engine behind the `training.Env` calls.

TD3 alone (the sub-goal is the final goal). The ROS environment in
`hybridnav_ros.ros_env` gives the same observations and rewards through the nodes;
this one serves unit tests and quick experiments without DDS.
"""

from __future__ import annotations

import numpy as np

from hybridnav.actions import to_command
from hybridnav.episode import EpisodeEngine, SimConfig, StepResult
from hybridnav.observation import ObservationBuilder, ObservationSpec, relative_target
from hybridnav.reward import Outcome, RewardConfig
from hybridnav.training import Step
from hybridnav.world import World


class EngineEnv:
    def __init__(
        self, world: World, obs: ObservationSpec, reward: RewardConfig, sim: SimConfig | None = None
    ) -> None:
        sim = sim or SimConfig()
        self.engine = EpisodeEngine(world, SimConfig(**{**sim.__dict__, "reward": reward}))
        self.builder = ObservationBuilder(obs)
        self.action = np.zeros(2, np.float32)

    def _obs(self, r: StepResult) -> np.ndarray:
        gx, gy = self.engine.scenario.goal
        d, a = relative_target(r.pose.x, r.pose.y, r.pose.yaw, gx, gy)
        inc = self.engine.cfg.lidar.angle_increment
        return self.builder.build(r.ranges, inc, d, a, (d, a), self.action)

    def reset(self, seed: int) -> np.ndarray:
        self.builder.reset()
        self.action = np.zeros(2, np.float32)
        return self._obs(self.engine.reset(seed))

    def send(self, action: np.ndarray) -> None:
        self.action = np.asarray(action, np.float32)
        self._last = self.engine.step(*to_command(action))

    def receive(self) -> Step:
        r = self._last
        info = {}
        if r.done:
            info = {"outcome": r.outcome.name, "path_length": r.path_length, "steps": r.step}
        return Step(
            self._obs(r),
            r.reward,
            r.outcome in (Outcome.SUCCESS, Outcome.COLLISION),
            r.outcome == Outcome.TIMEOUT,
            info,
        )
