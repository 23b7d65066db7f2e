"""The suite's time score: success * t_opt / clip(t, 2 t_opt, 8 t_opt), t_opt from A*."""

from __future__ import annotations

import math

import pytest

from hybridnav.evaluation.time_score import astar_lengths, optimal_time, time_score
from hybridnav.world.world_file import load_world


def test_the_score_is_clipped_between_two_and_eight_optimal_times() -> None:
    assert time_score(True, 5.0, 10.0) == 0.5  # faster than 2 t_opt counts as 2 t_opt
    assert time_score(True, 40.0, 10.0) == 0.25
    assert time_score(True, 500.0, 10.0) == 0.125  # slower than 8 t_opt counts as 8 t_opt
    assert time_score(False, 20.0, 10.0) == 0.0
    assert time_score(True, 20.0, None) == 0.0  # no optimal path: nothing to compare with
    assert optimal_time(1.0) == pytest.approx(2.0)  # 0.5 m/s


def test_astar_lengths_go_round_walls_and_say_when_there_is_no_way() -> None:
    world = load_world("worlds/dynamic_8x8.yaml")
    pairs = [((-3.0, 3.0), (-2.5, 3.0)), ((-3.0, 3.0), (3.0, -3.0)), ((-3.0, 3.0), (0.0, 0.0))]
    near, far, inside = astar_lengths(world, pairs)
    assert near == pytest.approx(0.5, abs=0.06)
    assert far is not None and far > 1.3 * math.dist(*pairs[1])  # round the interior walls
    assert inside is None  # the goal is inside the central cylinder
