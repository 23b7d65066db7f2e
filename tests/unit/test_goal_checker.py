"""The navigation stack's own arrival rule, goal validation against the map, and the
simulator's free-running mode (what `launch.py bringup` runs)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hybridnav.planning.goal_validation import goal_problem, path_remaining
from hybridnav.task.goal_checker import GoalChecker
from hybridnav.world.occupancy import Grid


def test_reached_needs_the_tolerance_and_a_stopped_robot() -> None:
    c = GoalChecker()  # Nav2's defaults
    assert c.xy_goal_tolerance == 0.25
    assert c.reached(1.0, 0.1, (1.0, 0.3), 0.1, 0.2)
    assert not c.reached(1.0, 0.0, (1.0, 0.3), 0.1, 0.2)  # 0.3 m away
    assert not c.reached(1.0, 0.1, (1.0, 0.3), 0.4, 0.0)  # still driving
    assert not c.reached(1.0, 0.1, (1.0, 0.3), 0.0, 1.0)  # still turning
    any_speed = GoalChecker(0.2, math.inf, math.inf)  # the experiments' rule
    assert any_speed.reached(0.0, 0.19, (0.0, 0.0), 0.5, 2.0)
    with pytest.raises(ValueError, match="xy_goal_tolerance"):
        GoalChecker(0.0)
    with pytest.raises(ValueError, match="trans_stopped_velocity"):
        GoalChecker(0.25, math.nan)


def grid_with_box() -> Grid:
    data = np.zeros((40, 40), np.int8)  # 2 x 2 m at 0.05 m, origin (-1, -1)
    data[18:22, 18:22] = 100  # a 0.2 m box at the centre
    return Grid(data, 0.05, (-1.0, -1.0))


def test_a_goal_is_refused_with_its_reason() -> None:
    g = grid_with_box()
    assert goal_problem(g, 0.6, 0.6, 0.2) is None
    assert "not finite" in goal_problem(g, math.nan, 0.0, 0.2)
    assert "outside the map [-1.00, 1.00] x [-1.00, 1.00]" in goal_problem(g, 1.5, 0.0, 0.2)
    assert "in an obstacle" in goal_problem(g, 0.0, 0.0, 0.2)
    near = goal_problem(g, 0.2, 0.0, 0.2)  # 0.1 m from the box's edge
    assert near is not None and "m from an obstacle" in near
    assert goal_problem(g, 0.4, 0.0, 0.2) is None


def test_distance_remaining_runs_along_the_plan_from_the_nearest_point() -> None:
    plan = [(0.0, 0.0), (2.0, 0.0), (2.0, 2.0)]
    assert path_remaining(plan, (0.0, 0.0)) == pytest.approx(4.0)
    assert path_remaining(plan, (1.0, 0.5)) == pytest.approx(0.5 + 1.0 + 2.0)
    assert path_remaining(plan, (2.0, 1.0)) == pytest.approx(1.0)
    assert path_remaining([(1.0, 1.0)], (0.0, 1.0)) == pytest.approx(1.0)


def test_free_running_never_ends_and_a_step_into_a_wall_is_not_taken() -> None:
    from hybridnav.sim.episode import EpisodeEngine, SimConfig
    from hybridnav.task.reward import Outcome
    from hybridnav.world.world_file import load_world
    from tests.unit.synthetic_worlds import REPO

    world = load_world(REPO / "worlds/static_4x4.yaml")
    engine = EpisodeEngine(world, SimConfig(end_episodes=False, max_steps=5))
    try:
        engine.reset(0, start=(1.2, 0.0, 0.0), goal=(1.5, -0.5))  # heading for the +x wall
        xs = []
        for _ in range(40):
            r = engine.step(0.5, 0.0)
            assert r.outcome == Outcome.RUNNING  # no timeout after 5 steps, no collision end
            xs.append(r.pose.x)
        assert engine.blocked_steps > 20
        assert max(xs) < 2.0 - 0.075 - 0.1  # never into the wall (inner face at 1.925 m)
        assert r.v == 0.0  # blocked: stopped
    finally:
        engine.close()
