"""Two robots in one world (issue 25): each sees the other in its scan, a contact is a
collision for both, a robot that has ended stands as an obstacle, the paired scenarios
are what their mode says, and one robot alone is exactly the single-robot engine."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from hybridnav.sim.episode import EpisodeEngine, SimConfig
from hybridnav.sim.multi_robot import MultiRobotEngine, pair_scenario
from hybridnav.task.reward import Outcome
from hybridnav.world.scene import Scene
from hybridnav.world.world_file import load_world, parse_world

REPO = Path(__file__).resolve().parents[2]
OPEN = {
    "format": "hybridnav-world/1",
    "name": "open_6x6",
    "arena": {"size": [6.0, 6.0], "wall_thickness": 0.15, "wall_height": 0.5},
    "walls": [],
    "static_obstacles": [],
    "moving_obstacles": [],
    "random_obstacles": [],
    "spawn": {
        "robot": {"regions": [{"type": "rect", "x": [-2.5, 2.5], "y": [-2.5, 2.5]}],
                  "clearance": 0.3},
        "goal": {"regions": [{"type": "rect", "x": [-2.5, 2.5], "y": [-2.5, 2.5]}],
                 "clearance": 0.3, "min_start_distance": 2.0},
    },
}  # fmt: skip


@pytest.fixture
def world():
    return parse_world(OPEN, "open_6x6")


def bearing_range(ranges: np.ndarray, increment: float, angle: float) -> float:
    """The range of the beam nearest `angle` (robot frame)."""
    return float(ranges[round((angle % (2 * math.pi)) / increment) % len(ranges)])


def test_head_on_robots_see_each_other_and_a_contact_ends_both(world) -> None:
    multi = MultiRobotEngine(world, 2)
    for seed in range(50):  # robot 1 within the LiDAR's 3.5 m
        first, second = multi.reset(seed, "head_on")
        a, b = first.pose, second.pose
        gap = math.hypot(a.x - b.x, a.y - b.y)
        if gap < 3.2:
            break
    inc = multi.engines[0].cfg.lidar.angle_increment
    ahead = bearing_range(first.ranges, inc, math.atan2(b.y - a.y, b.x - a.x) - a.yaw)
    assert ahead < gap  # robot 0's scan shows robot 1's body in front of it
    assert ahead == pytest.approx(gap - 0.105, abs=0.12)  # less the body and LiDAR offset
    scenario = multi.engines[0].scenario
    assert multi.engines[1].scenario.goal == pytest.approx(scenario.start[:2])
    for _ in range(400):  # robot 1 drives straight at robot 0, which turns to face it
        p = multi.engines[0].drive.pose
        err = math.remainder(math.atan2(b.y - p.y, b.x - p.x) - p.yaw, 2 * math.pi)
        r0, r1 = multi.step([(0.22 * (abs(err) < 0.3), max(-2.0, min(2.0, 3.0 * err))),
                             (0.22, 0.0)])  # fmt: skip
        if r0.done or r1.done:
            break
    assert r0.outcome == r1.outcome == Outcome.COLLISION


def test_a_robot_that_has_ended_stands_as_an_obstacle(world) -> None:
    multi = MultiRobotEngine(world, 2)
    multi.reset(0, "head_on")
    for _ in range(3):
        multi.step([(0.22, 0.0), (0.0, 0.0)])
    multi.engines[1].last = type(multi.engines[1].last)(
        **{**multi.engines[1].last.__dict__, "outcome": Outcome.SUCCESS}
    )  # robot 1 has ended here
    for _ in range(400):  # robot 0 drives at robot 1; robot 1's command is ignored
        p, q = multi.engines[0].drive.pose, multi.engines[1].drive.pose
        err = math.remainder(math.atan2(q.y - p.y, q.x - p.x) - p.yaw, 2 * math.pi)
        r0, r1 = multi.step([(0.22, max(-2.0, min(2.0, 3.0 * err))), (0.22, 0.0)])
        if r0.done:
            break
    assert r0.outcome == Outcome.COLLISION and r1.outcome == Outcome.SUCCESS
    assert (r1.pose.x, r1.pose.y) == (q.x, q.y)  # it did not move


def test_paired_scenarios_follow_their_mode(world) -> None:
    scene = Scene.of(world)
    for seed in range(5):
        first, cross = pair_scenario(world, scene, seed, "crossing")
        (sx, sy, _), (gx, gy) = first.start, first.goal
        (cx, cy, _), (hx, hy) = cross.start, cross.goal
        # the routes cross at robot 0's route's middle, at right angles
        assert (cx + hx) / 2 == pytest.approx((sx + gx) / 2, abs=1e-9)
        assert (gx - sx) * (hx - cx) + (gy - sy) * (hy - cy) == pytest.approx(0.0, abs=1e-9)
        _, other = pair_scenario(world, scene, seed, "independent")
        assert math.dist(other.start[:2], first.start[:2]) >= 0.51
    with pytest.raises(ValueError, match="unknown two-robot mode 'sideways'"):
        pair_scenario(world, scene, 0, "sideways")


def test_a_crossing_that_meets_a_wall_draws_robot_0_again() -> None:
    """In dynamic_8x8 the crossing of episode 0 of scenario seed 8 runs into a wall: robot
    0's route is drawn again, the same one each time, and the pair crosses."""
    from hybridnav.world.scenario import episode_seed, sample_scenario

    world = load_world(REPO / "worlds/dynamic_8x8.yaml")
    scene = Scene.of(world)
    seed = episode_seed(8, 0)
    first, cross = pair_scenario(world, scene, seed, "crossing")
    assert first.start != sample_scenario(world, scene, seed).start  # drawn again
    again = pair_scenario(world, scene, seed, "crossing")
    assert [(s.start, s.goal) for s in again] == [
        (first.start, first.goal),
        (cross.start, cross.goal),
    ]
    (sx, sy, _), (gx, gy) = first.start, first.goal
    (cx, cy, _), (hx, hy) = cross.start, cross.goal
    assert (gx - sx) * (hx - cx) + (gy - sy) * (hy - cy) == pytest.approx(0.0, abs=1e-9)


def test_one_robot_alone_is_the_single_robot_engine() -> None:
    world = load_world(REPO / "worlds/dynamic_8x8.yaml")
    single, multi = EpisodeEngine(world, SimConfig()), MultiRobotEngine(world, 1)
    a, (b,) = single.reset(3), multi.reset(3)
    rng = np.random.default_rng(0)
    for _ in range(60):
        v, w = float(rng.uniform(0, 0.22)), float(rng.uniform(-2, 2))
        a, (b,) = single.step(v, w), multi.step([(v, w)])
        assert a.pose == b.pose and np.array_equal(a.ranges, b.ranges, equal_nan=True)
        if a.done:
            break
    assert a.outcome == b.outcome
