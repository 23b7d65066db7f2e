"""The navigation task as a Gymnasium `Env`, so any Stable-Baselines3 or CleanRL agent trains on
it and compares with the shipped policies on the same fixed scenarios.

The same core as the ROS chain, in one process: the episode engine (scenario sampling,
kinematics, LiDAR, collisions, the preset's reward), the observation builder the
controller uses, and with `planner` set the planner chain (costmap from the scans, re-plan
triggers, OMPL RRT / PRM or A*, sub-goals along the plan); without it the sub-goal is the
goal (TD3 alone). The action is the agents' normalised [-1, 1]^2 (`task.actions`), so a
shipped policy's `act(obs)` can be fed back as it is. Episode `i` after `reset(seed=s)` is
episode `i` of scenario seed `s`: `reset(seed=1000)` and 100 episodes is the evaluation set
of `launch.py evaluate`. `hybridnav.learning.gym_ids` registers the worlds as Gymnasium ids.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np

from hybridnav.planning.planning_chain import ChainConfig, PlanningChain
from hybridnav.sim.episode import EpisodeEngine, SimConfig, StepResult
from hybridnav.task.actions import to_command
from hybridnav.task.observation import ObservationBuilder, ObservationSpec, relative_target
from hybridnav.world.occupancy import rasterize
from hybridnav.world.scenario import episode_seed
from hybridnav.world.world_file import World, load_world


def observation_bounds(spec: ObservationSpec) -> tuple[np.ndarray, np.ndarray]:
    """Scans and distances lie in [0, 1], angles and the previous action in [-1, 1]."""
    low = np.zeros(spec.size, np.float32)
    n = spec.sectors * spec.frames
    low[n + 1] = -1.0  # the sub-goal's angle
    i = n + 2
    if spec.goal_input:
        low[i + 1] = -1.0
        i += 2
    if spec.previous_action:
        low[i : i + 2] = -1.0
    return low, np.ones(spec.size, np.float32)


class NavigationEnv(gym.Env):
    metadata: ClassVar[dict[str, list[str]]] = {"render_modes": []}

    def __init__(
        self,
        world: World | str | Path,
        sim: SimConfig | None = None,
        obs: ObservationSpec | None = None,
        scenario_seed: int = 0,
        planner: str | None = None,
        chain: ChainConfig | None = None,
    ) -> None:
        """`planner`: rrt, rrtconnect, rrtstar, prm or astar for the hybrid; None for the
        policy alone. `chain` overrides the planner chain's settings (its `algorithm` is
        `planner`)."""
        self.world = world if isinstance(world, World) else load_world(world)
        self.engine = EpisodeEngine(self.world, sim)
        self.sim = self.engine.cfg  # the faults of an episode's `options` go on top of this
        self.obs_spec = obs or ObservationSpec()
        self.builder = ObservationBuilder(self.obs_spec)
        self.chain: PlanningChain | None = None
        if planner is not None:
            cfg = dataclasses.replace(chain or ChainConfig(), algorithm=planner)
            self.chain = PlanningChain(rasterize(self.world, self.engine.scene.fixed), cfg)
        self.scenario_seed, self.episode = scenario_seed, 0
        self.action_space = gym.spaces.Box(-1.0, 1.0, (2,), np.float32)
        self.observation_space = gym.spaces.Box(*observation_bounds(self.obs_spec))
        self.action = np.zeros(2, np.float32)
        self.target = (0.0, 0.0)

    def _observe(self, r: StepResult) -> np.ndarray:
        """Pick the sub-goal for this step (the chain's, or the goal) and build the observation."""
        goal = self.engine.scenario.goal
        o = r.odometry  # the robot knows its pose from its wheels (the truth, faults off)
        pose = (o.x, o.y, o.yaw)
        inc = self.engine.cfg.lidar.angle_increment
        if self.chain is not None:
            self.target = self.chain.step(r.t, pose, r.ranges, inc).target
        else:
            self.target = goal
        d, a = relative_target(*pose, *self.target)
        to_goal = relative_target(*pose, *goal)
        obs = self.builder.build(r.ranges, inc, d, a, to_goal, self.action)
        return np.clip(obs, self.observation_space.low, self.observation_space.high)

    def _info(self, r: StepResult) -> dict[str, Any]:
        info: dict[str, Any] = {
            "episode_seed": self.engine.scenario.seed,
            "outcome": r.outcome.name,
            "subgoal": self.target,
            "path_length": r.path_length,
            "steps": r.step,
        }
        if self.chain is not None:  # its wall time is in self.chain.stats, not here (not seeded)
            st = self.chain.stats
            info["planning"] = {"calls": st.calls, "failed": st.failed, "replans": st.replans}
        return info

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        """`options={"episode_seed": s}` starts exactly the scenario of episode seed `s` (as a
        training run's episode k is `episode_seed(run seed, k)`), leaving the count alone;
        `options={"faults": SensorFaults(...)}` gives this episode those sensor faults (an
        episode without them has the sensors of the `sim` the env was made with)."""
        super().reset(seed=seed)
        faults = (options or {}).get("faults")
        self.engine.cfg = faults.applied_to(self.sim) if faults is not None else self.sim
        if seed is not None:
            self.scenario_seed, self.episode = seed, 0
        if options and "episode_seed" in options:
            r = self.engine.reset(int(options["episode_seed"]))
        else:
            r = self.engine.reset(episode_seed(self.scenario_seed, self.episode))
            self.episode += 1
        self.builder.reset()
        self.action = np.zeros(2, np.float32)
        if self.chain is not None:
            self.chain.reset(self.engine.scenario.goal)
        return self._observe(r), self._info(r)

    def step(self, action):
        self.action = np.clip(np.asarray(action, np.float32).reshape(2), -1.0, 1.0)
        r = self.engine.step(*to_command(self.action), subgoal=self.target)
        terminated = r.outcome.name in ("SUCCESS", "COLLISION")
        truncated = r.outcome.name == "TIMEOUT"
        return self._observe(r), r.reward, terminated, truncated, self._info(r)

    def close(self) -> None:
        self.engine.close()
