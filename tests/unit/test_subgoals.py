"""Sub-goal sequencing along a known path and each re-plan trigger."""

from __future__ import annotations

import numpy as np

from hybridnav.planning.costmap import Costmap, CostmapConfig
from hybridnav.planning.subgoals import ReplanTriggers, SubGoalSelector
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
