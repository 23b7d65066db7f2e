"""Training in one process: the same loop, agent, preset and scenarios as the ROS trainer node,
on the Gymnasium `NavigationEnv` (the same core: episode engine, observation builder, planner
chain) instead of the simulator and planning nodes over DDS.

Why: through ROS every step passes through five processes and their messages over DDS;
here a run is one process that needs neither, so several runs share the cores with less
overhead, and a run can go on where ROS is not installed (`scripts/bench_train.py`
measures both ways: steps per second and CPU time per step). What it leaves out:
the collision monitor in the loop (`--safety monitor` needs the nodes) and the chain's
timing through DDS (the in-process chain checks the sub-goal on this step's costmap, the
nodes on the last one published; on the 100 fixed scenarios the shipped policy measured
61/31/8 in process, `results/gym_td3_rrt_default_dynamic8x8hybrid_seed1000.json`, and
62/31/7 through ROS). The run directory and checkpoint are the ROS trainer's, so a run can
go on either way, and `launch.py train --in-process` still evaluates it through ROS.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from hybridnav.learning.gym_ids import make_env
from hybridnav.learning.presets import load_preset
from hybridnav.learning.run_setup import make_agent, run_config, run_meta
from hybridnav.learning.training import Step, Trainer, set_threads
from hybridnav.sim.gym_env import NavigationEnv


class InProcessEnv:
    """The training loop's environment over a `NavigationEnv`: `reset(seed)` starts exactly
    the scenario of that episode seed, `send` steps the engine, `receive` returns the step."""

    def __init__(self, env: NavigationEnv) -> None:
        self.env = env
        self.last: Step | None = None

    def reset(self, seed: int) -> np.ndarray:
        obs, _ = self.env.reset(options={"episode_seed": seed})
        return obs

    def send(self, action: np.ndarray) -> None:
        obs, reward, terminated, truncated, info = self.env.step(action)
        done = terminated or truncated
        end = {k: info[k] for k in ("outcome", "path_length", "steps")} if done else {}
        self.last = Step(obs, float(reward), bool(terminated), bool(truncated), end)

    def receive(self) -> Step:
        if self.last is None:
            raise RuntimeError("receive() before send()")
        step, self.last = self.last, None
        return step


def train_in_process(
    *,
    algorithm: str,
    preset: str,
    world: str,
    planner: str | None,
    steps: int,
    seed: int,
    out: Path,
    init_from: str | None = None,
    progress: bool = True,
) -> dict:
    """One training stage (as `nodes/trainer_node.py` runs it) to `steps` total steps in
    `out`, resumed when `out` holds a checkpoint; the loop's summary (progress.json)."""
    p = load_preset(preset)
    set_threads(p.training.torch_threads)
    agent = make_agent(p, algorithm, seed)
    out.mkdir(parents=True, exist_ok=True)
    if init_from and not (out / "checkpoint.pt").exists():
        agent.init_from(init_from)
    env = InProcessEnv(make_env(world, planner=planner, preset=preset))
    cfg = run_config(p, agent, steps, seed, progress=progress, transferred=bool(init_from))
    meta = run_meta(p, algorithm, bool(planner), world, seed, init_from, safety=False,
                    backend=f"in-process ({planner or 'no'} planner)")  # fmt: skip
    try:
        return Trainer(agent, env, cfg, out, meta=meta).run()
    finally:
        env.env.close()
