"""Training in one process: the loop's environment over the Gymnasium env starts the exact
scenario of an episode seed, ends episodes as the engine does, and a run resumes."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest
import torch

from hybridnav.learning.gym_ids import make_env
from hybridnav.learning.in_process import InProcessEnv, WorldMix, train_in_process
from hybridnav.world.scenario import episode_seed
from tests.script_module import load_script

REPO = Path(__file__).resolve().parents[2]


def test_reset_starts_the_scenario_of_that_episode_seed() -> None:
    env = InProcessEnv(make_env("dynamic_8x8", preset="quick"))
    seed = episode_seed(7, 3)
    env.reset(seed)
    first = (env.env.engine.scenario.start, env.env.engine.scenario.goal)
    env.reset(episode_seed(7, 4))
    env.reset(seed)
    assert (env.env.engine.scenario.start, env.env.engine.scenario.goal) == first
    assert env.env.engine.scenario.seed == seed


def test_steps_end_with_the_outcome_and_the_episode_length() -> None:
    env = InProcessEnv(make_env("static_4x4", preset="quick"))
    env.reset(episode_seed(0, 0))
    with pytest.raises(RuntimeError, match="before send"):
        env.receive()
    n = 0
    while True:
        env.send(np.array([1.0, 0.0], np.float32))  # full speed ahead, into something
        st, n = env.receive(), n + 1
        if st.done:
            break
        assert st.info == {}
    assert st.info["outcome"] in ("COLLISION", "TIMEOUT", "SUCCESS") and st.info["steps"] == n
    assert st.terminated == (st.info["outcome"] != "TIMEOUT")


def test_a_run_in_process_checkpoints_and_resumes(tmp_path: Path) -> None:
    kw = dict(algorithm="td3", preset="quick", world="static_4x4", planner=None, seed=3,
              out=tmp_path, progress=False)  # fmt: skip
    first = train_in_process(steps=300, **kw)
    assert first["global_step"] == 300 and not first["interrupted"]
    ckpt = torch.load(tmp_path / "checkpoint.pt", weights_only=True)
    assert ckpt["extra"]["meta"]["backend"].startswith("in-process")
    second = train_in_process(steps=500, **kw)
    assert second["global_step"] == 500
    with open(tmp_path / "train.csv") as f:
        steps = [int(r["global_step"]) for r in csv.DictReader(f)]
    assert steps == sorted(set(steps)) and steps[-1] <= 500


class _Counting:
    """A loop environment that records which episode seeds it was reset to."""

    def __init__(self) -> None:
        self.seeds: list[int] = []

    def reset(self, seed: int) -> np.ndarray:
        self.seeds.append(seed)
        return np.zeros(2, np.float32)

    def send(self, action: np.ndarray) -> None:
        pass

    def receive(self):
        return len(self.seeds)


def test_a_world_mix_plays_each_world_its_share_and_the_same_world_for_a_seed() -> None:
    envs = [_Counting(), _Counting(), _Counting()]
    mix = WorldMix(envs, [0.6, 0.3, 0.1], ["a", "b", "c"])  # type: ignore[arg-type]
    seeds = [episode_seed(5, k) for k in range(3000)]
    for s in seeds:
        mix.reset(s)
        assert mix.receive() == len(mix.current.seeds)  # steps go to the world just reset
    counts = [len(e.seeds) for e in envs]
    assert abs(counts[0] - 1800) < 120 and abs(counts[1] - 900) < 100 and abs(counts[2] - 300) < 60
    again = WorldMix([_Counting()] * 3, [0.6, 0.3, 0.1], ["a", "b", "c"])  # type: ignore[arg-type]
    assert [again.world_of(s) for s in seeds] == [mix.world_of(s) for s in seeds]


@pytest.mark.parametrize("shares", [[0.7, 0.4], [1.2, -0.2], [0.0, 1.0]])
def test_a_world_mix_whose_shares_are_not_a_split_of_one_is_refused(shares: list[float]) -> None:
    with pytest.raises(ValueError, match=r"world mix a=.*, b=.*: shares"):
        WorldMix([_Counting(), _Counting()], shares, ["a", "b"])  # type: ignore[arg-type]


def test_a_mixed_run_evaluates_on_its_own_world_and_records_the_mix(tmp_path: Path) -> None:
    summary = train_in_process(
        algorithm="td3", preset="quick", world="static_4x4", planner=None, seed=2, steps=400,
        out=tmp_path, progress=False, mix=[("dynamic_8x8", 0.5)],
    )  # fmt: skip
    assert summary["global_step"] == 400
    meta = torch.load(tmp_path / "checkpoint.pt", weights_only=True)["extra"]["meta"]
    assert meta["mix"] == "static_4x4=0.5, dynamic_8x8=0.5" and meta["world"] == "static_4x4"
    with open(tmp_path / "episodes.csv") as f:
        played = [int(r["seed"]) for r in csv.DictReader(f)]
    assert played == [episode_seed(2, k) for k in range(len(played))] and played


def test_launch_train_refuses_a_bad_world_mix_naming_it(tmp_path: Path, capsys) -> None:
    launch = load_script("launch")
    parser = launch.build_parser()
    args = parser.parse_args(
        ["train", "--mix", "worlds/static_4x4.yaml=0.2", "--out", str(tmp_path)]
    )
    assert launch.cmd_train(args) == 2  # a simulator node runs one world
    assert "--mix: needs --in-process" in capsys.readouterr().err
    bad = [("worlds/static_4x4.yaml", "expected WORLD_FILE=SHARE"),
           ("worlds/nowhere.yaml=0.2", "no world file worlds/nowhere.yaml")]  # fmt: skip
    for pair, says in bad:
        with pytest.raises(SystemExit, match=says):
            launch.world_mix([pair])
    assert launch.world_mix([str(REPO / "worlds/static_4x4.yaml=0.25")]) == [
        (str(REPO / "worlds/static_4x4.yaml"), 0.25)
    ]
