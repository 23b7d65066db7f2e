"""TD3, DDPG and SAC: they learn a tiny task; the update's pieces; checkpoints."""

from __future__ import annotations

import copy
import csv
import os
import signal
import threading
from pathlib import Path

import numpy as np
import pytest
import torch

from hybridnav.learning.agents.checkpoint import CheckpointError
from hybridnav.learning.agents.ddpg import DDPG
from hybridnav.learning.agents.networks import CriticEnsemble, soft_update
from hybridnav.learning.agents.replay_buffer import ReplayBuffer
from hybridnav.learning.agents.sac import SAC
from hybridnav.learning.agents.td3 import TD3, TD3Config
from hybridnav.learning.training import RunConfig, Step, Trainer


class PointGoal:
    """A point in the unit square must reach the origin; action = velocity in [-1, 1]^2 x 0.1."""

    def __init__(self) -> None:
        self.rng = np.random.default_rng(0)
        self.p = np.zeros(2)

    def reset(self, seed: int) -> np.ndarray:
        self.rng = np.random.default_rng(seed % 2**32)
        self.p, self.t = self.rng.uniform(-1, 1, 2), 0
        return self.p.astype(np.float32)

    def send(self, action: np.ndarray) -> None:
        before = np.linalg.norm(self.p)
        self.p = np.clip(self.p + 0.1 * np.asarray(action), -1.5, 1.5)
        self.t += 1
        d = np.linalg.norm(self.p)
        done = d < 0.15
        reward = 10.0 if done else 10 * (before - d) - 0.1
        self.step = Step(self.p.astype(np.float32), reward, done, self.t >= 50 and not done)
        if self.step.done:
            self.step.info = {"outcome": "SUCCESS" if done else "TIMEOUT", "path_length": 0.0}

    def receive(self) -> Step:
        return self.step


@pytest.mark.parametrize("cls", [TD3, DDPG, SAC])
def test_agent_solves_the_point_goal_task(cls, tmp_path: Path) -> None:
    torch.set_num_threads(1)
    agent = cls(2, 2, seed=1)
    agent.cfg.batch_size = 64
    steps = 4000
    if cls is DDPG:  # measured: DDPG solved 1 of 3 seeds at 4k steps, 3 of 3 with these
        agent.cfg.exploration_noise, steps = 0.2, 8000
    env = PointGoal()
    cfg = RunConfig(
        total_steps=steps, learning_starts=300, buffer_size=10_000, eval_every=10**9,
        checkpoint_every=10**9, eval_episodes=0, progress=False, seed=1,
    )  # fmt: skip
    Trainer(agent, env, cfg, tmp_path).run()
    from hybridnav.learning.training import evaluate

    ev = evaluate(agent, env, scenario_seed=99, episodes=20)
    assert ev["success"] >= 0.9, ev


def batch(n: int = 8, obs: int = 3) -> ReplayBuffer:
    rb = ReplayBuffer(obs, 2, 100)
    rng = np.random.default_rng(0)
    for i in range(n):
        rb.add(rng.random(obs), rng.uniform(-1, 1, 2), float(i), rng.random(obs), i % 3 == 0)
    return rb


def test_td3_target_uses_clipped_noise_and_the_smaller_critic() -> None:
    agent = TD3(3, 2, TD3Config(policy_noise=10.0, noise_clip=0.5), seed=0)
    b = batch().sample(8, np.random.default_rng(1))
    torch.manual_seed(5)
    noise = (torch.randn_like(b.actions) * 10.0).clamp(-0.5, 0.5)
    a = (agent.actor_target(b.next_obs) + noise).clamp(-1, 1)
    q = agent.critic_target(b.next_obs, a)
    expected = b.rewards + 0.99 * (1 - b.dones) * torch.minimum(q[0], q[1])
    torch.manual_seed(5)
    assert torch.allclose(agent.target_q(b), expected)


def test_td3_actor_and_targets_move_every_second_update_only() -> None:
    agent = TD3(3, 2, seed=0)
    rb = batch()
    actor0 = copy.deepcopy(agent.actor.state_dict())
    target0 = copy.deepcopy(agent.critic_target.state_dict())
    info = agent.update(rb.sample(8, agent.rng))
    assert "actor_loss" not in info
    assert all(torch.equal(actor0[k], v) for k, v in agent.actor.state_dict().items())
    assert all(torch.equal(target0[k], v) for k, v in agent.critic_target.state_dict().items())
    info = agent.update(rb.sample(8, agent.rng))
    assert "actor_loss" in info
    assert not all(torch.equal(actor0[k], v) for k, v in agent.actor.state_dict().items())


def test_td3_bc_pulls_the_actor_towards_the_buffers_actions() -> None:
    agent = TD3(3, 2, TD3Config(bc_lambda=1e-3), seed=0)  # the Q term all but off
    b = batch().sample(16, agent.rng)

    def gap() -> float:
        with torch.no_grad():
            return float(((agent.actor(b.obs) - b.actions) ** 2).mean())

    before = gap()
    for _ in range(100):
        agent.actor_step(b.obs, b.actions, agent.cfg.bc_lambda)
    assert gap() < 0.5 * before
    plain = TD3(3, 2, seed=0)  # bc_lambda 0: the loss is -Q1 alone, the actions unused
    with torch.no_grad():
        q = float(plain.critic(b.obs, plain.actor(b.obs), first=1).mean())
    assert plain.actor_step(b.obs, b.actions) == pytest.approx(-q, rel=1e-6)
    with pytest.raises(ValueError, match=r"bc_lambda 0\.001: .* needs the batch's actions"):
        agent.actor_step(b.obs, None, agent.cfg.bc_lambda)


def test_soft_update_is_polyak_averaging() -> None:
    a, b = CriticEnsemble(2, 1, 2, (4,)), CriticEnsemble(2, 1, 2, (4,))
    before = [p.clone() for p in a.parameters()]
    soft_update(a, b, 0.1)
    for p0, p, q in zip(before, a.parameters(), b.parameters(), strict=True):
        assert torch.allclose(p, 0.9 * p0 + 0.1 * q)


def test_actor_update_leaves_critic_gradients_alone() -> None:
    agent = TD3(3, 2, seed=0)
    rb = batch()
    agent.update(rb.sample(8, agent.rng))
    agent.critic.zero_grad(set_to_none=True)
    agent.actor_step(rb.sample(8, agent.rng).obs)
    assert all(p.grad is None for p in agent.critic.parameters())
    assert all(p.requires_grad for p in agent.critic.parameters())


@pytest.mark.parametrize("cls", [TD3, DDPG, SAC])
def test_save_and_load_continue_identically(cls, tmp_path: Path) -> None:
    agent = cls(3, 2, seed=3)
    rb = batch(20)
    for _ in range(3):
        agent.update(rb.sample(8, agent.rng))
    agent.save(tmp_path / "a.pt")
    twin, _ = cls.load(tmp_path / "a.pt")
    obs = np.array([0.1, 0.2, 0.3], np.float32)
    assert np.array_equal(agent.act(obs), twin.act(obs))
    rng = torch.get_rng_state()  # the agents share torch's global generator in one process
    la = agent.update(rb.sample(8, agent.rng))
    torch.set_rng_state(rng)
    lb = twin.update(rb.sample(8, twin.rng))
    assert la == lb
    rng = torch.get_rng_state()
    a = agent.act(obs, explore=True)
    torch.set_rng_state(rng)
    assert np.array_equal(a, twin.act(obs, explore=True))


def test_corrupt_missing_and_mismatched_checkpoints_say_so(tmp_path: Path) -> None:
    with pytest.raises(CheckpointError, match="no such checkpoint"):
        TD3.load(tmp_path / "missing.pt")
    bad = tmp_path / "bad.pt"
    bad.write_bytes(b"not a checkpoint at all")
    with pytest.raises(CheckpointError, match=r"bad\.pt: not a readable checkpoint"):
        TD3.load(bad)
    TD3(3, 2).save(tmp_path / "td3.pt")
    with pytest.raises(CheckpointError, match="holds a 'td3' agent, not 'sac'"):
        SAC.load(tmp_path / "td3.pt")
    with pytest.raises(CheckpointError, match="sizes 3/2 differ from 5/2"):
        TD3(5, 2).init_from(tmp_path / "td3.pt")
    truncated = tmp_path / "truncated.pt"
    truncated.write_bytes((tmp_path / "td3.pt").read_bytes()[:500])
    with pytest.raises(CheckpointError, match="not a readable checkpoint"):
        TD3.load(truncated)


def test_transfer_copies_networks_but_not_counters(tmp_path: Path) -> None:
    src = TD3(3, 2, seed=1)
    rb = batch()
    for _ in range(4):
        src.update(rb.sample(8, src.rng))
    src.save(tmp_path / "src.pt")
    dst = TD3(3, 2, seed=2)
    dst.init_from(tmp_path / "src.pt")
    assert dst.updates == 0
    for k, v in src.actor_target.state_dict().items():
        assert torch.equal(v, dst.actor_target.state_dict()[k])


def test_training_resumes_exactly(tmp_path: Path) -> None:
    def run(out: Path, steps: int) -> None:
        agent = TD3(2, 2, seed=4)
        agent.cfg.batch_size = 16
        cfg = RunConfig(
            total_steps=steps, learning_starts=50, buffer_size=1000, eval_every=10**9,
            checkpoint_every=10**9, progress=False, seed=4,
        )  # fmt: skip
        Trainer(agent, PointGoal(), cfg, out).run()

    run(tmp_path / "straight", 400)
    run(tmp_path / "split", 200)
    run(tmp_path / "split", 400)
    a, _ = TD3.load(tmp_path / "straight" / "checkpoint.pt")
    b, _ = TD3.load(tmp_path / "split" / "checkpoint.pt")
    for k, v in a.actor.state_dict().items():
        assert torch.equal(v, b.actor.state_dict()[k])


class Overruled(PointGoal):
    """PointGoal where every 5th step of an episode is overruled by a safety layer: the
    learner's trajectory ends there (absorbing), the episode goes on."""

    def send(self, action: np.ndarray) -> None:
        super().send(action)
        if not self.step.done and self.t % 5 == 0:
            self.step = Step(self.step.obs, -120.0, False, False, absorbing=True)


def test_an_absorbing_step_is_stored_terminal_and_the_episode_goes_on(tmp_path: Path) -> None:
    env = Overruled()
    cfg = RunConfig(
        total_steps=200, learning_starts=10**9, buffer_size=1000, eval_every=10**9,
        checkpoint_every=10**9, eval_episodes=0, progress=False, seed=2,
    )  # fmt: skip
    trainer = Trainer(TD3(2, 2, seed=0), env, cfg, tmp_path)
    trainer.run()
    n = trainer.buffer.size
    rewards, dones = trainer.buffer.rewards[:n, 0], trainer.buffer.dones[:n, 0]
    assert n == 200
    assert np.all(dones[rewards == -120.0] == 1.0) and (rewards == -120.0).sum() > 10
    lengths = [int(r.split(",")[5]) for r in (tmp_path / "episodes.csv").read_text().split()[1:]]
    assert max(lengths) > 5  # an episode went on past its first absorbing step


class TimesOut(PointGoal):
    """PointGoal whose goal is never reached: every episode is a 50-step timeout."""

    def send(self, action: np.ndarray) -> None:
        self.t += 1
        timeout = self.t >= 50
        self.step = Step(self.p.astype(np.float32), -0.1, False, timeout)
        if timeout:
            self.step.info = {"outcome": "TIMEOUT", "path_length": 0.0}


def test_a_budget_that_ends_mid_episode_still_gets_its_last_evaluation(tmp_path: Path) -> None:
    cfg = RunConfig(
        total_steps=125, learning_starts=10**9, buffer_size=1000, eval_every=10**9,
        checkpoint_every=10**9, eval_episodes=1, progress=False, seed=2,
    )  # fmt: skip
    Trainer(TD3(2, 2, seed=0), TimesOut(), cfg, tmp_path).run()
    rows = (tmp_path / "eval.csv").read_text().split()[1:]
    assert [int(r.split(",")[0]) for r in rows] == [125]


class CtrlC(PointGoal):
    """PointGoal where a Ctrl-C comes after the 120th command."""

    sent = 0

    def send(self, action: np.ndarray) -> None:
        super().send(action)
        self.sent += 1
        if self.sent == 120:
            self.stop()

    def stop(self) -> None:
        os.kill(os.getpid(), signal.SIGINT)


class TermAndCtrlC(CtrlC):
    """SIGTERM and SIGINT together, as when a campaign's process group is stopped with
    `kill -TERM -- -PID` (the group's SIGTERM and the campaign's own SIGINT at once)."""

    def stop(self) -> None:
        # held pending for this thread (a process-wide kill may go to a torch thread and run
        # at once), then delivered together, as signals that came while the run was in C
        # code: the first handler raises, the second runs at the next check
        both = {signal.SIGINT, signal.SIGTERM}
        signal.pthread_sigmask(signal.SIG_BLOCK, both)
        signal.pthread_kill(threading.get_ident(), signal.SIGTERM)
        signal.pthread_kill(threading.get_ident(), signal.SIGINT)
        signal.pthread_sigmask(signal.SIG_UNBLOCK, both)


def stopped_run(env: CtrlC, tmp_path: Path, prepare=lambda trainer: None) -> None:
    """A 300-step run that `env` stops after 120 commands (`prepare` sees its trainer
    first) ends without a KeyboardInterrupt, with its buffer and checkpoint of that step."""
    cfg = RunConfig(
        total_steps=300, learning_starts=10**9, buffer_size=1000, eval_every=10**9,
        checkpoint_every=10**9, eval_episodes=0, progress=False, seed=2,
    )  # fmt: skip
    trainer = Trainer(TD3(2, 2, seed=0), env, cfg, tmp_path)
    prepare(trainer)
    try:
        summary = trainer.run()
    except KeyboardInterrupt:
        pytest.fail("the second signal stopped the run before it saved")
    assert summary["interrupted"] and 100 < summary["global_step"] < 300
    _, extra = TD3.load(tmp_path / "checkpoint.pt")
    assert extra["global_step"] == summary["global_step"]
    again = ReplayBuffer(2, 2, 1000)
    again.load(tmp_path / "buffer.npz")
    assert len(again) == summary["global_step"]


def test_a_second_ctrl_c_while_the_run_saves_waits_for_the_save(tmp_path: Path) -> None:
    """A campaign passes a terminal's Ctrl-C on to its run, which has it already: the second
    signal comes while the run saves, and the run still stops with its buffer and checkpoint
    of the step it stopped at (before, the save broke off and the steps since the last
    periodic checkpoint were lost)."""

    def hit_again_in_save(trainer: Trainer) -> None:
        save = trainer.buffer.save

        def hit_again(path: Path) -> None:
            os.kill(os.getpid(), signal.SIGINT)
            save(path)

        trainer.buffer.save = hit_again  # type: ignore[method-assign]

    stopped_run(CtrlC(), tmp_path, hit_again_in_save)


def test_a_second_ctrl_c_as_the_run_says_it_saves_waits_for_the_save(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The second signal comes while the run writes "interrupted at step N" (before its
    save starts; seen in the paper-world campaign, where ddpg_seed2 lost its 8k steps)."""
    from tqdm import tqdm

    write = tqdm.write

    def hit_again(cls: type, s: str, *args, **kwargs) -> None:
        if s.startswith("interrupted"):
            os.kill(os.getpid(), signal.SIGINT)
        write(s, *args, **kwargs)

    monkeypatch.setattr(tqdm, "write", classmethod(hit_again))
    stopped_run(CtrlC(), tmp_path)


def test_two_signals_at_once_still_save_the_step(tmp_path: Path) -> None:
    """The first signal's KeyboardInterrupt stops the loop and the second one is raised as
    the run begins to save, before its save defers signals (ddpg_seed2 in the paper-world
    campaign stopped at 268,253 with the checkpoint of 260,372): the save is tried again."""

    def stop(_signum: int, _frame: object) -> None:
        raise KeyboardInterrupt  # as launch.py's handlers do for SIGTERM

    before = signal.signal(signal.SIGTERM, stop)
    try:
        stopped_run(TermAndCtrlC(), tmp_path)
    finally:
        signal.signal(signal.SIGTERM, before)


def test_a_run_resumed_without_its_buffer_refills_it_before_it_learns(tmp_path: Path) -> None:
    """A committed checkpoint goes on on a new machine without buffer.npz (not committed):
    no update samples an empty buffer; learning starts again after learning_starts steps."""

    def run(steps: int) -> Trainer:
        cfg = RunConfig(
            total_steps=steps, learning_starts=100, buffer_size=1000, eval_every=10**9,
            checkpoint_every=10**9, eval_episodes=0, progress=False, seed=2, log_every=50,
        )  # fmt: skip
        trainer = Trainer(TD3(2, 2, seed=0), PointGoal(), cfg, tmp_path)
        trainer.run()
        return trainer

    run(300)
    (tmp_path / "buffer.npz").unlink()
    again = run(500)
    assert again.global_step == 500 and len(again.buffer) == 200
    with open(tmp_path / "train.csv") as f:
        rows = {int(r["global_step"]): r for r in csv.DictReader(f)}
    assert rows[350]["critic_loss"] == "nan"  # refilling: no update yet
    assert rows[450]["critic_loss"] != "nan"
