"""Yielding to movers: a robot at a corridor's doorway waits for a walker that would meet it
on the way, not for one walking away nor where the walker is coming at it, a wait ends
after `max_wait`, and with a `room` only a meeting near a wall is waited for."""

from __future__ import annotations

from collections import deque

import numpy as np
import pytest

from hybridnav.planning.obstacle_tracker import Track
from hybridnav.planning.wall_distance import WallDistance
from hybridnav.planning.yielding import YieldRule, along, path_ahead
from hybridnav.world.occupancy import OCCUPIED, Grid

DOORWAY = (0.0, -0.7)  # the robot, in a doorway of a corridor along y = 0, going west
PLAN = [(0.0, -0.5), (0.0, 0.0), (-0.5, 0.0), (-1.0, 0.0), (-1.5, 0.0), (-2.0, 0.0), (-3.0, 0.0)]


def walker(x: float, vx: float, y: float = 0.0) -> Track:
    return Track(ident=1, x=x, y=y, radius=0.17, history=deque(maxlen=8), vx=vx, vy=0.0)


def test_the_way_ahead_is_the_plan_cut_at_that_length() -> None:
    way = path_ahead(DOORWAY, PLAN, 0, 1.2)
    assert way[0] == DOORWAY and way[1:3] == PLAN[:2]
    assert way[-1] == pytest.approx((-0.5, 0.0))  # 0.2 + 0.5 + 0.5
    assert path_ahead(DOORWAY, PLAN, 7, 2.0) == [DOORWAY]  # past the last waypoint
    pts = along(way, np.array([0.0, 0.7, 5.0]))
    np.testing.assert_allclose(pts, [[0.0, -0.7], [0.0, 0.0], [-0.5, 0.0]], atol=1e-12)


def test_a_robot_in_the_doorway_waits_for_a_walker_that_would_meet_it_head_on() -> None:
    rule = YieldRule(horizon=6.0)
    assert rule.should_wait(10.0, DOORWAY, PLAN, 0, [walker(-2.0, 0.3)])


def test_no_wait_for_a_walker_ahead_going_away_nor_for_no_walker() -> None:
    rule = YieldRule(horizon=6.0)
    assert not rule.should_wait(10.0, DOORWAY, PLAN, 0, [walker(-1.0, -0.3)])
    assert not rule.should_wait(10.0, DOORWAY, PLAN, 0, [])


def test_no_wait_where_the_walker_is_coming_at_the_robot() -> None:
    rule = YieldRule(horizon=6.0)
    in_corridor = (0.0, 0.0)  # waiting here would be waiting to be hit
    assert not rule.safe_to_wait(in_corridor, [walker(-2.0, 0.3)])
    assert not rule.should_wait(10.0, in_corridor, PLAN, 1, [walker(-2.0, 0.3)])
    # a walker going by 0.45 m from the robot's centre (0.28 m from its edge) leaves it alone
    assert rule.safe_to_wait((0.0, -0.45), [walker(-2.0, 0.3)])
    assert not rule.safe_to_wait((0.0, -0.40), [walker(-2.0, 0.3)])


def test_never_waits_with_no_horizon() -> None:
    assert not YieldRule(horizon=0.0).should_wait(10.0, DOORWAY, PLAN, 0, [walker(-2.0, 0.3)])


def test_a_wait_lasts_at_most_max_wait_then_as_long_without_one() -> None:
    rule = YieldRule(horizon=6.0, max_wait=2.0)
    coming = [walker(-2.0, 0.3)]
    waits = [rule.should_wait(t / 10, DOORWAY, PLAN, 0, coming) for t in range(0, 60)]
    assert all(waits[:20]) and not any(waits[20:40]) and all(waits[40:59])
    rule.reset()
    assert rule.should_wait(0.0, DOORWAY, PLAN, 0, coming)


def corridor_map(half_width: float | None) -> Grid:
    """A 6 x 6 m map, with walls along y = +-half_width (None: an open room)."""
    grid = Grid(np.zeros((120, 120), np.int8), 0.05, (-3.0, -3.0))
    if half_width is not None:
        _, ys = grid.cell_centers()
        grid.data[np.abs(np.abs(ys) - half_width) < 0.05] = OCCUPIED
    return grid


def test_the_wall_distance_is_read_from_the_map() -> None:
    walls = WallDistance(corridor_map(0.7))
    assert walls(0.0, 0.0) == pytest.approx(0.65, abs=0.05)
    assert walls(0.0, 0.69) == pytest.approx(0.0, abs=0.05)
    assert walls(9.0, 0.0) == 0.0  # off the map
    pts = np.array([[0.0, 0.0], [0.0, 0.69], [9.0, 0.0], [-1.3, 0.31]])
    np.testing.assert_array_equal(walls.at(pts), [walls(*p) for p in pts])


def test_with_a_room_it_waits_for_a_meeting_in_a_corridor_but_not_in_the_open() -> None:
    rule = YieldRule(horizon=6.0, room=0.8)
    coming = [walker(-2.0, 0.3)]
    corridor, room = WallDistance(corridor_map(0.7)), WallDistance(corridor_map(None))
    assert rule.should_wait(10.0, DOORWAY, PLAN, 0, coming, corridor)
    assert not rule.should_wait(10.0, DOORWAY, PLAN, 0, coming, room)
    assert rule.should_wait(10.0, DOORWAY, PLAN, 0, coming)  # no map: anywhere


MIDDLE_PLAN = [(0.0, 0.0), (-1.0, 0.0), (-2.0, 0.0), (-3.0, 0.0)]  # west, down the middle


def test_a_robot_in_the_walkers_way_steps_aside_to_a_refuge_then_waits_there() -> None:
    """The walker comes down the middle of a 2 m corridor, at the robot: waiting where it
    stands would be waiting to be hit, so the robot first goes to the nearest safe spot
    off the walker's line, clear of the walls, then waits there."""
    rule = YieldRule(horizon=6.0, room=1.2, refuge_radius=1.0)
    coming = [walker(-2.5, 0.3)]
    walls = WallDistance(corridor_map(1.0))
    assert rule.should_wait(10.0, (0.0, 0.0), MIDDLE_PLAN, 0, coming, walls)
    refuge = rule.refuge
    assert refuge is not None and np.hypot(*refuge) <= 1.0 + 1e-9
    assert rule.safe_to_wait(refuge, coming) and walls(*refuge) >= rule.wall_margin
    assert rule.reachable_safely((0.0, 0.0), refuge, coming)
    # on its way there the refuge holds; once there, the robot waits where it stands
    half = (refuge[0] / 2, refuge[1] / 2)
    assert rule.should_wait(10.1, half, MIDDLE_PLAN, 0, coming, walls)
    assert rule.refuge in (refuge, None)
    assert rule.should_wait(10.2, refuge, MIDDLE_PLAN, 0, coming, walls)
    assert rule.refuge is None


def test_no_refuge_in_a_corridor_too_narrow_nor_without_a_radius() -> None:
    coming = [walker(-2.5, 0.3)]
    narrow = WallDistance(corridor_map(0.55))
    rule = YieldRule(horizon=6.0, room=1.2, refuge_radius=1.0)
    assert not rule.should_wait(10.0, (0.0, 0.0), MIDDLE_PLAN, 0, coming, narrow)
    assert rule.refuge is None
    wide = WallDistance(corridor_map(1.0))
    plain = YieldRule(horizon=6.0, room=1.2)
    assert not plain.should_wait(10.0, (0.0, 0.0), MIDDLE_PLAN, 0, coming, wide)
    assert plain.refuge is None
