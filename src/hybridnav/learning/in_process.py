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
from hybridnav.learning.world_pool import Curriculum, PoolEnv, WorldPool, pool_worlds
from hybridnav.sim.gym_env import NavigationEnv
from hybridnav.sim.sensor_faults import FaultDistribution


class InProcessEnv:
    """The training loop's environment over a `NavigationEnv`: `reset(seed)` starts exactly
    the scenario of that episode seed (with the sensor faults `faults` draws for that seed,
    when given), `send` steps the engine, `receive` returns the step."""

    def __init__(self, env: NavigationEnv, faults: FaultDistribution | None = None) -> None:
        self.env, self.faults = env, faults
        self.last: Step | None = None

    def reset(self, seed: int) -> np.ndarray:
        options: dict = {"episode_seed": seed}
        if self.faults is not None:
            options["faults"] = self.faults.draw(seed)
        obs, _ = self.env.reset(options=options)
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

    def close(self) -> None:
        self.env.close()


class WorldMix:
    """Episodes drawn from several worlds, so that a policy does not fit one floor plan:
    episode seed s plays world i with probability `shares[i]`, chosen from s alone, so a
    resumed run (and any replay of an episode seed) plays the same world again."""

    def __init__(self, envs: list[PoolEnv], shares: list[float], names: list[str]) -> None:
        if not (len(envs) == len(shares) == len(names)) or not envs:
            raise ValueError("WorldMix: one share and one name per world")
        if any(not 0.0 < w <= 1.0 for w in shares) or abs(sum(shares) - 1.0) > 1e-6:
            listed = ", ".join(f"{n}={w:g}" for n, w in zip(names, shares, strict=True))
            raise ValueError(f"world mix {listed}: shares must be in (0, 1] and add up to 1")
        self.envs, self.names = envs, names
        self.cumulative = np.cumsum(shares)
        self.current = envs[0]

    def world_of(self, seed: int) -> int:
        """The index of the world that episode seed `seed` plays."""
        u = np.random.default_rng([seed, 11]).random()
        return int(min(np.searchsorted(self.cumulative, u, side="right"), len(self.envs) - 1))

    def reset(self, seed: int) -> np.ndarray:
        self.current = self.envs[self.world_of(seed)]
        return self.current.reset(seed)

    def send(self, action: np.ndarray) -> None:
        self.current.send(action)

    def receive(self) -> Step:
        return self.current.receive()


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
    mix: list[tuple[str, float]] | None = None,
    worlds: Path | None = None,
    worlds_share: float = 0.75,
    curriculum: Curriculum | None = None,
    faults: FaultDistribution | None = None,
) -> dict:
    """One training stage (as `nodes/trainer_node.py` runs it) to `steps` total steps in
    `out`, resumed when `out` holds a checkpoint; the loop's summary (progress.json).

    `mix` [(world, share), ...] trains on those worlds too, and `worlds` (a directory) on a
    `WorldPool` of its worlds with `curriculum` for `worlds_share` of the episodes; `world`
    takes the share left over. `faults` draws sensor faults for every training episode. The
    periodic evaluations stay on `world` alone, without faults."""
    p = load_preset(preset)
    set_threads(p.training.torch_threads)
    agent = make_agent(p, algorithm, seed)
    out.mkdir(parents=True, exist_ok=True)
    if init_from and not (out / "checkpoint.pt").exists():
        agent.init_from(init_from)
    mix = list(mix or [])

    def open_env(w: str) -> InProcessEnv:
        return InProcessEnv(make_env(w, planner=planner, preset=preset), faults)

    names = [Path(world).stem] + [Path(w).stem for w, _ in mix]
    main = open_env(world)
    envs: list[PoolEnv] = [main] + [open_env(w) for w, _ in mix]
    shares = [s for _, s in mix]
    pool = None
    if worlds is not None:
        pool = WorldPool(pool_worlds(worlds), open_env, curriculum)
        envs, names, shares = [*envs, pool], [*names, f"pool {worlds}"], [*shares, worlds_share]
    shares = [1.0 - sum(shares), *shares]
    env = WorldMix(envs, shares, names) if len(envs) > 1 else envs[0]
    cfg = run_config(p, agent, steps, seed, progress=progress, transferred=bool(init_from))
    extra = {}
    if len(envs) > 1:
        extra["mix"] = ", ".join(f"{n}={s:g}" for n, s in zip(names, shares, strict=True))
    if pool is not None:
        ramp = pool.curriculum.ramp
        extra["worlds"] = f"{worlds} ({len(pool.worlds)} worlds, curriculum ramp {ramp:g})"
    if faults is not None:
        extra["sensor_faults"] = str(faults)
    meta = run_meta(p, algorithm, bool(planner), world, seed, init_from, safety=False,
                    backend=f"in-process ({planner or 'no'} planner)", **extra)  # fmt: skip
    eval_env = InProcessEnv(main.env)  # the same world without faults
    try:
        trainer = Trainer(agent, env, cfg, out, eval_env=eval_env, meta=meta,
                          progress_to=pool.set_progress if pool else None)  # fmt: skip
        return trainer.run()
    finally:
        for e in envs:
            e.close()
