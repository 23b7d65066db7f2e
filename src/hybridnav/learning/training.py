"""The training loop: act, step, learn, log, evaluate, checkpoint; resumable exactly.

The environment is anything with `reset(seed) -> obs`, `send(action)` and
`receive() -> Step`: the ROS lockstep environment in `nodes/trainer_node.py`, or an
in-process one in tests. `send` returns at once, so the gradient update runs while
the simulator and the planning chain compute the next observation (design section 8).

Episode k of a run with seed s is scenario `episode_seed(s, k)`; evaluation uses its
own scenario seed. Checkpoints are taken at an episode end, so a resumed run
continues exactly where the saved one stood. Ctrl-C saves and exits.
"""

from __future__ import annotations

import csv
import math
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

import numpy as np
import torch

from hybridnav.learning.agents.checkpoint import OffPolicyAgent
from hybridnav.learning.agents.replay_buffer import ReplayBuffer
from hybridnav.records.atomic_write import write_json_atomic
from hybridnav.records.stop_signals import stop_signals_deferred
from hybridnav.world.scenario import episode_seed

EPISODE_FIELDS = [
    "global_step",
    "episode",
    "seed",
    "return",
    "outcome",
    "length",
    "path_length",
    "q_start",
    "discounted_return",
]
TRAIN_FIELDS = ["global_step", "critic_loss", "actor_loss", "q", "steps_per_s", "success_rate"]
EVAL_FIELDS = ["global_step", "episodes", "success", "collision", "timeout", "mean_return"]


@dataclass
class Step:
    obs: np.ndarray
    reward: float
    terminated: bool  # success or collision: no bootstrap
    truncated: bool  # timeout
    info: dict[str, Any] = field(default_factory=dict)  # outcome, path_length on the last step
    # the learner's trajectory ends here (stored without bootstrap) though the episode goes on:
    # a safety layer had to overrule the action (`RewardConfig.intervention_end`)
    absorbing: bool = False

    @property
    def done(self) -> bool:
        return self.terminated or self.truncated


class Env(Protocol):
    def reset(self, seed: int) -> np.ndarray: ...

    def send(self, action: np.ndarray) -> None: ...

    def receive(self) -> Step: ...


@dataclass
class RunConfig:
    total_steps: int
    seed: int = 0
    learning_starts: int = 5000
    buffer_size: int = 1_000_000
    log_every: int = 1000
    checkpoint_every: int = 10_000
    eval_every: int = 25_000
    eval_episodes: int = 20
    eval_seed: int = 1000
    gamma: float = 0.99
    progress: bool = True
    # before learning_starts: uniform random actions, or (a transferred policy) the policy's
    random_warmup: bool = True


def rates(outcomes: list[str]) -> dict[str, float]:
    n = max(len(outcomes), 1)
    return {k: outcomes.count(k.upper()) / n for k in ("success", "collision", "timeout")}


def evaluate(agent: OffPolicyAgent, env: Env, scenario_seed: int, episodes: int) -> dict:
    """Deterministic policy on episodes 0..n-1 of `scenario_seed`: rates and per-episode rows."""
    rows = []
    for k in range(episodes):
        seed = episode_seed(scenario_seed, k)
        obs, ret = env.reset(seed), 0.0
        while True:
            env.send(agent.act(obs, explore=False))
            st = env.receive()
            obs, ret = st.obs, ret + st.reward
            if st.done:
                break
        rows.append({"seed": seed, "return": ret, **st.info})
    outcomes = [r["outcome"] for r in rows]
    return {
        "episodes": episodes,
        **rates(outcomes),
        "mean_return": float(np.mean([r["return"] for r in rows])) if rows else 0.0,
        "rows": rows,
    }


class CsvLog:
    """Append-only CSV that, on resume, first drops the rows written after the checkpoint."""

    def __init__(self, path: Path, fields: list[str], keep_until: int | None) -> None:
        self.path, self.fields = path, fields
        rows = []
        if keep_until is not None and path.exists():
            with open(path, newline="") as f:
                rows = [r for r in csv.DictReader(f) if int(r["global_step"]) <= keep_until]
        self.file = open(path, "w", newline="")  # noqa: SIM115 (closed in close())
        self.writer = csv.DictWriter(self.file, fields, extrasaction="ignore")
        self.writer.writeheader()
        self.writer.writerows(rows)
        self.file.flush()

    def write(self, row: dict) -> None:
        self.writer.writerow(row)
        self.file.flush()

    def close(self) -> None:
        self.file.close()


class Trainer:
    def __init__(
        self,
        agent: OffPolicyAgent,
        env: Env,
        cfg: RunConfig,
        out: Path,
        eval_env: Env | None = None,
        meta: dict | None = None,
        progress_to: Callable[[float], None] | None = None,
    ) -> None:
        """`progress_to` is told the share of the run's steps done at each episode start (a
        curriculum over worlds listens)."""
        self.agent, self.env, self.cfg, self.out = agent, env, cfg, Path(out)
        self.progress_to = progress_to
        self.eval_env = eval_env or env
        self.meta = meta or {}
        self.out.mkdir(parents=True, exist_ok=True)
        # preallocated with np.zeros: pages are only committed as the buffer fills
        self.buffer = ReplayBuffer(agent.obs_size, agent.action_size, cfg.buffer_size)
        self.global_step, self.episode = 0, 0
        self.recent: deque[str] = deque(maxlen=100)
        self.action_rng = np.random.default_rng([cfg.seed, 7])  # warm-up actions
        self.saved_step = -1  # the step of the checkpoint on disk
        self.resumed = self.try_resume()
        self.tb = None

    @property
    def checkpoint_path(self) -> Path:
        return self.out / "checkpoint.pt"

    # -- persistence -----------------------------------------------------------------------
    def try_resume(self) -> bool:
        if not self.checkpoint_path.exists():
            return False
        agent, extra = type(self.agent).load(self.checkpoint_path)
        if (agent.obs_size, agent.action_size) != (self.agent.obs_size, self.agent.action_size):
            raise ValueError(
                f"{self.checkpoint_path}: observation size {agent.obs_size} does not match "
                f"this run's {self.agent.obs_size}; use another --out"
            )
        self.agent = agent
        self.global_step, self.episode = int(extra["global_step"]), int(extra["episode"])
        self.saved_step = self.global_step
        self.recent.extend(extra.get("recent", []))
        self.action_rng.bit_generator.state = extra["action_rng"]
        buf = self.out / "buffer.npz"
        if buf.exists():
            self.buffer.load(buf)
        return True

    def save(self) -> None:
        """Buffer and checkpoint of this step; a Ctrl-C meanwhile waits for both."""
        with stop_signals_deferred():
            self.buffer.save(self.out / "buffer.npz")
            self.agent.save(
                self.checkpoint_path,
                {
                    "global_step": self.global_step,
                    "episode": self.episode,
                    "recent": list(self.recent),
                    "action_rng": self.action_rng.bit_generator.state,
                    "meta": self.meta,
                },
            )
            self.saved_step = self.global_step

    # -- the loop --------------------------------------------------------------------------
    def _evaluate(self, logs: dict[str, CsvLog], bar: Any) -> None:
        """The periodic evaluation: a row of eval.csv, TensorBoard scalars, a line."""
        cfg = self.cfg
        ev = evaluate(self.agent, self.eval_env, cfg.eval_seed, cfg.eval_episodes)
        logs["eval"].write({"global_step": self.global_step, **ev})
        for k in ("success", "collision", "mean_return"):
            self.tb.add_scalar(f"eval/{k}", ev[k], self.global_step)
        bar.write(
            f"step {self.global_step}: eval success {ev['success']:.0%}, "
            f"collision {ev['collision']:.0%} ({cfg.eval_episodes} episodes)"
        )

    def run(self) -> dict:
        from torch.utils.tensorboard import SummaryWriter
        from tqdm import tqdm

        cfg = self.cfg
        keep = self.global_step if self.resumed else None
        logs = {
            "episodes": CsvLog(self.out / "episodes.csv", EPISODE_FIELDS, keep),
            "train": CsvLog(self.out / "train.csv", TRAIN_FIELDS, keep),
            "eval": CsvLog(self.out / "eval.csv", EVAL_FIELDS, keep),
        }
        self.tb = SummaryWriter(str(self.out / "tensorboard"), purge_step=self.global_step or None)
        bar = tqdm(
            total=cfg.total_steps,
            initial=self.global_step,
            disable=not cfg.progress,
            unit="step",
            dynamic_ncols=True,
        )
        next_ckpt = (self.global_step // cfg.checkpoint_every + 1) * cfg.checkpoint_every
        next_eval = (self.global_step // cfg.eval_every + 1) * cfg.eval_every
        last_info: dict[str, float] = {}
        t_log, s_log = time.perf_counter(), self.global_step
        interrupted = False
        try:
            while self.global_step < cfg.total_steps:
                seed = episode_seed(cfg.seed, self.episode)
                if self.progress_to is not None:
                    self.progress_to(self.global_step / cfg.total_steps)
                obs = self.env.reset(seed)
                q_start = self.agent.value(obs)
                ret, disc, length = 0.0, 0.0, 0
                while True:
                    if self.global_step < cfg.learning_starts and cfg.random_warmup:
                        action = self.action_rng.uniform(-1, 1, self.agent.action_size)
                        action = action.astype(np.float32)
                    else:
                        action = self.agent.act(obs, explore=True)
                    self.env.send(action)
                    # overlaps the simulator's step; a run resumed without its buffer (a
                    # committed checkpoint on a new machine) first refills learning_starts
                    if len(self.buffer) >= max(cfg.learning_starts, 1):
                        last_info = self.agent.update(
                            self.buffer.sample(self.agent.cfg.batch_size, self.agent.rng)
                        )
                    st = self.env.receive()
                    self.buffer.add(obs, action, st.reward, st.obs, st.terminated or st.absorbing)
                    obs = st.obs
                    disc += cfg.gamma**length * st.reward
                    ret, length = ret + st.reward, length + 1
                    self.global_step += 1
                    bar.update(1)
                    if self.global_step % cfg.log_every == 0:
                        now = time.perf_counter()
                        sps = (self.global_step - s_log) / max(now - t_log, 1e-9)
                        t_log, s_log = now, self.global_step
                        row = {
                            "global_step": self.global_step,
                            "critic_loss": last_info.get("critic_loss", math.nan),
                            "actor_loss": last_info.get("actor_loss", math.nan),
                            "q": last_info.get("q", math.nan),
                            "steps_per_s": sps,
                            "success_rate": rates(list(self.recent))["success"],
                        }
                        logs["train"].write(row)
                        for k, v in row.items():
                            if k != "global_step" and math.isfinite(v):
                                self.tb.add_scalar(f"train/{k}", v, self.global_step)
                    if st.done or self.global_step >= cfg.total_steps:
                        break
                if not st.done:  # the budget ran out mid-episode; a resume starts a new one
                    self.episode += 1
                    if cfg.eval_episodes > 0:  # the last periodic evaluation is not skipped
                        self._evaluate(logs, bar)
                    self.save()
                    break
                self.recent.append(st.info["outcome"])
                self.episode += 1
                logs["episodes"].write(
                    {
                        "global_step": self.global_step,
                        "episode": self.episode - 1,
                        "seed": seed,
                        "return": round(ret, 3),
                        "outcome": st.info["outcome"],
                        "length": length,
                        "path_length": round(st.info.get("path_length", math.nan), 3),
                        "q_start": round(q_start, 3),
                        "discounted_return": round(disc, 3),
                    }
                )
                self.tb.add_scalar("episode/return", ret, self.global_step)
                r = rates(list(self.recent))
                bar.set_postfix(success=f"{r['success']:.0%}", collision=f"{r['collision']:.0%}")
                due = self.global_step >= next_eval or self.global_step >= cfg.total_steps
                if due and cfg.eval_episodes > 0:
                    next_eval += cfg.eval_every
                    self._evaluate(logs, bar)
                if self.global_step >= next_ckpt or self.global_step >= cfg.total_steps:
                    next_ckpt += cfg.checkpoint_every
                    self.save()
        except KeyboardInterrupt:
            interrupted = True
            # not when a periodic save just wrote this step. A second signal (a campaign
            # passes its own on) waits for the save; one that came with the first (SIGTERM
            # to the process group and the campaign's SIGINT) is raised at once, before the
            # deferral is in place, and the save is tried again (it was skipped once)
            while self.saved_step != self.global_step:
                try:
                    with stop_signals_deferred():
                        bar.write(f"interrupted at step {self.global_step}: saving a checkpoint")
                        self.save()
                except KeyboardInterrupt:
                    continue
        finally:
            bar.close()
            for log in logs.values():
                log.close()
            self.tb.close()
        summary = {
            "global_step": self.global_step,
            "episodes": self.episode,
            "interrupted": interrupted,
            "recent": rates(list(self.recent)),
        }
        write_json_atomic(self.out / "progress.json", summary)
        return summary


def set_threads(n: int) -> None:
    """One torch thread per learner is faster here than two (design section 8)."""
    torch.set_num_threads(n)
