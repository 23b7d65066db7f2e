"""Sub-goal sequencing along a known path and each re-plan trigger."""

from __future__ import annotations

from collections import deque

import numpy as np
import pytest

from hybridnav.planning.costmap import Costmap, CostmapConfig
from hybridnav.planning.obstacle_tracker import Track
from hybridnav.planning.subgoals import ReplanTriggers, SubGoalSelector, segment_distance
from hybridnav.world.occupancy import OCCUPIED, Grid

PATH = [(float(x), 0.0) for x in np.arange(0.0, 3.01, 0.25)]  # 13 waypoints along +x


def empty_costmap() -> Costmap:
    return Costmap(
        Grid(np.zeros((80, 100), np.int8), 0.05, (-1.0, -2.0)), CostmapConfig(inflation_radius=0.1)
    )


def test_subgoal_advances_along_the_path_and_ends_final() -> None:
    sel = SubGoalSelector(lookahead=1.0)
    sel.set_path(PATH)
    indices = []
    for x in np.arange(0.0, 3.01, 0.1):
        sg = sel.select((float(x), 0.05))
        indices.append(sg.index)
        assert sg.target[0] - x <= 1.0 + 1e-9
    assert indices == sorted(indices)  # never goes back
    assert indices[0] == 3  # the farthest waypoint within 1.0 m of (0, 0.05)
    assert sg.is_final and sg.index == 12 and sg.count == 13


def test_subgoal_needs_line_of_sight() -> None:
    cm = empty_costmap()
    row, col = cm.static.cell_of(0.5, 0.3)
    cm.static.data[row - 2 : row + 3, col - 2 : col + 3] = OCCUPIED
    path = [(0.0, 0.0), (0.0, 0.6), (1.0, 0.6)]
    sel = SubGoalSelector(lookahead=2.0)
    sel.set_path(path)
    sg = sel.select((0.0, 0.0), cm)
    assert sg.index == 1  # (1.0, 0.6) is within reach but behind the obstacle


def mover(x: float, y: float, vx: float, vy: float, radius: float = 0.15) -> Track:
    return Track(0, x, y, radius, deque(), vx=vx, vy=vy, hits=8)


def test_segment_distance() -> None:
    assert segment_distance((0, 0), (2, 0), (1, -1), (1, 1)) == 0.0  # crossing
    assert segment_distance((0, 0), (2, 0), (3, -1), (3, 1)) == pytest.approx(1.0)
    assert segment_distance((0, 0), (2, 0), (1, 0.5), (1, 2)) == pytest.approx(0.5)


def test_a_subgoal_is_not_placed_across_a_movers_path() -> None:
    """A mover 1 m to the side, crossing the path at x = 1.2 within the 2 s horizon: the
    sub-goal stops short of its path (its edge plus the clearance); without the horizon, or
    for a mover that drives away, the 1.5 m lookahead alone decides."""
    crossing = [mover(1.2, -1.0, 0.0, 0.5)]
    away = [mover(1.2, -1.0, 0.0, -0.5)]
    sel = SubGoalSelector(lookahead=1.5, mover_horizon=2.0, mover_clearance=0.25)
    sel.set_path(PATH)
    held = sel.select((0.0, 0.0), movers=crossing)
    assert held.target == (0.75, 0.0) and held.held_back
    free = sel.select((0.0, 0.0), movers=away)
    assert free.target == (1.5, 0.0) and not free.held_back
    plain = SubGoalSelector(lookahead=1.5)
    plain.set_path(PATH)
    assert plain.select((0.0, 0.0), movers=crossing).target == (1.5, 0.0)


def test_when_no_subgoal_is_clear_of_movers_line_of_sight_decides() -> None:
    ahead = [mover(0.3, 0.0, 0.3, 0.0)]  # on the path, just ahead, driving along it
    sel = SubGoalSelector(lookahead=1.5, mover_horizon=2.0)
    sel.set_path(PATH)
    assert sel.select((0.0, 0.0), movers=ahead).target == (1.5, 0.0)


def test_replan_triggers() -> None:
    trig = ReplanTriggers(max_deviation=0.5)
    cm = empty_costmap()
    assert trig.check((1.0, 0.2), PATH, 4, cm) is None
    assert "deviation" in trig.check((1.0, 0.7), PATH, 4, cm)
    # an obstacle seen by the scan blocks the path when its inflation reaches it ...
    cm.mark(2.0, 0.3)
    assert trig.check((1.0, 0.0), PATH, 4, cm) is None  # 0.3 m away: beyond the inflation
    cm.mark(2.0, 0.08)
    assert trig.check((1.0, 0.0), PATH, 4, cm) == "remaining path blocked"
    cm.clear_marks()
    # ... and so does an obstacle on the map
    row, col = cm.static.cell_of(2.0, 0.0)
    cm.static.data[row, col] = OCCUPIED
    cm.clear_marks()
    assert trig.check((1.0, 0.0), PATH, 4, cm) == "remaining path blocked"
    assert trig.check((1.0, 0.0), [], 0, cm) == "no plan"


def test_blocking_is_checked_only_within_the_check_radius() -> None:
    cm = empty_costmap()
    cm.mark(2.75, 0.0)  # on the path, 2.75 m ahead of the robot
    assert ReplanTriggers(check_radius=None).check((0.0, 0.0), PATH, 0, cm) is not None
    assert ReplanTriggers(check_radius=1.0).check((0.0, 0.0), PATH, 0, cm) is None
    assert ReplanTriggers(check_radius=1.0).check((2.0, 0.0), PATH, 8, cm) is not None


def test_a_replan_is_due_only_an_interval_after_the_last_and_advances_the_progress() -> None:
    trig = ReplanTriggers(max_deviation=0.5, interval=1.0)
    cm = empty_costmap()
    off_plan = (2.0, 0.7)  # beside waypoint 8, 0.7 m off the path
    assert trig.due(off_plan, PATH, 2, cm, since_last=0.4) == (None, 2)  # too soon: no change
    reason, progress = trig.due(off_plan, PATH, 2, cm, since_last=1.0)
    assert "deviation" in reason and progress == 8  # the nearest waypoint counts as passed
    assert trig.due((2.0, 0.1), PATH, 8, cm, since_last=5.0) == (None, 8)
    assert trig.due((0.0, 0.0), PATH, 8, cm, since_last=5.0)[1] == 8  # progress never goes back
