"""Training across many worlds (issue 26): the pool reads a generated tree with its
difficulties, the curriculum lets harder worlds in as the run goes on, an episode's world
and sensor faults follow from its seed alone, and a pooled run with faults trains and
resumes in the same worlds."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest
import torch

from hybridnav.learning.in_process import train_in_process
from hybridnav.learning.world_pool import Curriculum, PoolWorld, WorldPool, pool_worlds
from hybridnav.sim.episode import SimConfig
from hybridnav.sim.gym_env import NavigationEnv
from hybridnav.sim.sensor_faults import FaultDistribution, SensorFaults
from hybridnav.world.scenario import episode_seed
from tests.script_module import load_script

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def tree(tmp_path_factory) -> Path:
    """Two families at two difficulties, one world each, as `--family all` would write."""
    out = tmp_path_factory.mktemp("pool")
    gen = load_script("generate_worlds")
    for j, (family, d) in enumerate([("cluttered", 0.1), ("cluttered", 0.7), ("rooms", 0.4)]):
        assert gen.write_family(family, 1, j, d, 3, out / family / f"d{round(d * 100):03d}") == 0
    return out


def test_the_pool_reads_every_world_with_its_index_difficulty_sorted(tree: Path) -> None:
    worlds = pool_worlds(tree)
    assert [w.difficulty for w in worlds] == [0.1, 0.4, 0.7]
    assert all(w.path.suffix == ".yaml" and w.path.exists() for w in worlds)
    with pytest.raises(ValueError, match="not a directory"):
        pool_worlds(tree / "nowhere")
    (tree / "rooms" / "d040" / "index.json").write_text("{")
    try:
        with pytest.raises(ValueError, match=r"rooms/d040/index.json: not a generate_worlds"):
            pool_worlds(tree)
    finally:
        gen = load_script("generate_worlds")
        assert gen.write_family("rooms", 1, 2, 0.4, 3, tree / "rooms" / "d040") == 0


def test_the_script_spreads_difficulties_and_refuses_a_bad_range() -> None:
    gen = load_script("generate_worlds")
    assert gen.difficulties("0.1:0.8", 4) == [0.1, 0.33, 0.57, 0.8]
    assert gen.difficulties("0.5", 3) == [0.5]
    with pytest.raises(ValueError, match=r"--difficulty 0\.8:0\.1"):
        gen.difficulties("0.8:0.1", 2)


class Recorder:
    """A stand-in world env that records what it was asked (the pool's own logic only)."""

    def __init__(self, name: str, log: list) -> None:
        self.name, self.log = name, log

    def reset(self, seed: int) -> np.ndarray:
        self.log.append(("reset", self.name, seed))
        return np.zeros(3, np.float32)

    def close(self) -> None:
        self.log.append(("close", self.name))


def test_the_curriculum_opens_harder_worlds_as_the_run_goes_on() -> None:
    worlds = [PoolWorld(Path(f"w{d}.yaml"), d) for d in (0.1, 0.1, 0.5, 0.9)]
    pool = WorldPool(worlds, lambda p: Recorder(p, []), Curriculum(ramp=0.5))
    seen = []
    for progress in (0.0, 0.25, 0.5, 1.0):
        pool.set_progress(progress)
        seen.append(pool.eligible())
    assert seen == [2, 3, 4, 4]
    pool.set_progress(0.0)
    assert {pool.world_of(s) for s in range(200)} == {0, 1}
    pool.set_progress(1.0)
    assert {pool.world_of(s) for s in range(200)} == {0, 1, 2, 3}
    assert pool.world_of(17) == pool.world_of(17)
    assert Curriculum(ramp=0.0).cap(0.0, 0.1, 0.9) == 0.9


def test_the_pool_keeps_at_most_open_max_worlds_open_and_closes_the_oldest() -> None:
    log: list = []
    worlds = [PoolWorld(Path(f"w{i}.yaml"), 0.0) for i in range(4)]
    pool = WorldPool(worlds, lambda p: Recorder(p, log), Curriculum(0.0), open_max=2)
    for seed in range(60):
        pool.reset(seed)
        assert len(pool.open) <= 2
    closed = [e for e in log if e[0] == "close"]
    assert closed and sum(pool.played) == 60
    pool.close()
    assert not pool.open


def test_faults_follow_from_the_seed_and_reach_the_engine() -> None:
    dist = FaultDistribution()
    draws = [dist.draw(s) for s in range(400)]
    assert draws[5] == dist.draw(5)
    noise = [d.noise_std for d in draws]
    assert 0.3 < np.mean([n > 0 for n in noise]) < 0.7 and max(noise) <= dist.noise_std
    assert {d.scan_latency_periods for d in draws} == {0, 1}
    assert all(d.wheel_slip == 0.0 for d in draws)  # no slip without a localiser (module doc)
    env = NavigationEnv(REPO / "worlds/static_4x4.yaml", SimConfig())
    try:
        faults = SensorFaults(noise_std=0.01, dropout=0.2, scan_latency_periods=1)
        env.reset(options={"episode_seed": 3, "faults": faults})
        assert env.engine.cfg.lidar.dropout == 0.2 and env.engine.cfg.scan_latency_periods == 1
        ranges = env.engine.last.ranges
        assert np.isnan(ranges).mean() > 0.1  # about a fifth of the beams return nothing
        env.reset(options={"episode_seed": 3})
        assert env.engine.cfg == env.sim and not np.isnan(env.engine.last.ranges).any()
    finally:
        env.close()


def test_a_pooled_run_with_faults_trains_and_resumes_in_the_same_worlds(
    tree: Path, tmp_path: Path
) -> None:
    kw = dict(algorithm="td3", preset="quick", world="static_4x4", planner=None, seed=4,
              out=tmp_path, progress=False, worlds=tree, worlds_share=0.6,
              curriculum=Curriculum(0.5), faults=FaultDistribution())  # fmt: skip
    first = train_in_process(steps=300, **kw)
    assert first["global_step"] >= 300
    second = train_in_process(steps=600, **kw)
    assert second["global_step"] >= 600
    meta = torch.load(tmp_path / "checkpoint.pt", weights_only=True)["extra"]["meta"]
    assert meta["mix"] == f"static_4x4=0.4, pool {tree}=0.6"
    assert "3 worlds, curriculum ramp 0.5" in meta["worlds"]
    assert "noise_std" in meta["sensor_faults"]
    with open(tmp_path / "episodes.csv") as f:
        rows = list(csv.DictReader(f))
    assert rows and all(int(r["seed"]) == episode_seed(4, int(r["episode"])) for r in rows)


def test_launch_train_refuses_worlds_or_faults_through_ros(tmp_path: Path, capsys) -> None:
    launch = load_script("launch")
    args = launch.build_parser().parse_args(
        ["train", "--worlds", str(tmp_path), "--sensor-faults", "--out", str(tmp_path)]
    )
    assert launch.cmd_train(args) == 2
    assert "--worlds, --sensor-faults: needs --in-process" in capsys.readouterr().err
