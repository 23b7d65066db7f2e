"""Yielding to movers: a robot at a corridor's doorway waits for a walker that would meet it
on the way, not for one walking away nor where the walker is coming at it, a wait ends
after `max_wait`, and with a `room` only a meeting near a wall is waited for."""

from __future__ import annotations

import itertools
import math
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
    assert rule.way_is_safe([(0.0, 0.0), refuge], coming)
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


def corridor_with_alcove() -> Grid:
    """A 1 m corridor along y = 0 (too narrow to step aside in) with a 0.7 m alcove off its
    south side at x = 0.65 .. 1.35, behind a robot at the origin going west."""
    grid = Grid(np.full((120, 120), OCCUPIED, np.int8), 0.05, (-3.0, -3.0))
    xs, ys = grid.cell_centers()
    grid.data[np.abs(ys) < 0.5] = 0
    grid.data[(xs > 0.65) & (xs < 1.35) & (ys > -1.55) & (ys < 0.0)] = 0
    return grid


def test_a_refuge_round_a_corner_is_reached_along_the_way_that_bends() -> None:
    """The walker comes down the corridor at the robot; the only spot off its line is in the
    alcove behind, which the straight line from the robot would reach through the alcove's
    corner: the way goes back along the corridor, then in, and the robot heads for the
    farthest point of it it can drive to straight."""
    walls = WallDistance(corridor_with_alcove())
    coming = [walker(-2.5, 0.3)]
    rule = YieldRule(horizon=6.0, room=1.2, refuge_radius=2.0)
    assert rule.should_wait(10.0, (0.0, 0.0), MIDDLE_PLAN, 0, coming, walls)
    assert rule.route is not None and rule.refuge is not None
    spot = rule.route[-1]
    assert 0.65 < spot[0] < 1.35 and spot[1] < -0.4  # in the alcove, off the walker's line
    assert walls(*spot) >= rule.wall_margin and rule.safe_to_wait(spot, coming)
    assert rule.way_is_safe(rule.route, coming)
    assert all(walls(*p) >= rule.pass_margin for p in rule.route[1:])
    length = sum(math.dist(a, b) for a, b in itertools.pairwise(rule.route))
    assert length <= 2.0 * np.sqrt(2) + 0.1  # within the radius, in wavefront steps
    # not straight there (it would graze the corner): first east along the corridor
    assert rule.refuge != spot and abs(rule.refuge[1]) < 0.3 and rule.refuge[0] > 0.3
    # at the alcove's mouth it heads for the spot; once there it waits where it stands
    assert rule.should_wait(10.1, (1.0, -0.05), MIDDLE_PLAN, 0, coming, walls)
    assert rule.refuge == spot
    assert rule.should_wait(10.2, spot, MIDDLE_PLAN, 0, coming, walls)
    assert rule.refuge is None and rule.route is None
    # a radius short of the alcove leaves no refuge (and no wait: the monitor has it)
    near = YieldRule(horizon=6.0, room=1.2, refuge_radius=0.5)
    assert not near.should_wait(10.0, (0.0, 0.0), MIDDLE_PLAN, 0, coming, walls)
    assert near.refuge is None


def test_no_refuge_where_the_walker_gets_to_the_way_first() -> None:
    """The same alcove ahead of the robot, the walker coming from beyond it: the robot gets
    to the alcove's mouth only after the walker, so there is no refuge; farther off, there is."""
    walls = WallDistance(corridor_with_alcove())
    rule = YieldRule(horizon=6.0, room=1.2, refuge_radius=2.0)
    east = [(0.0, 0.0), (1.0, 0.0), (2.0, 0.0), (3.0, 0.0)]
    ahead = [walker(1.3, -0.3)]  # east of the robot, coming west past the alcove's mouth
    assert rule.would_meet(path_ahead((0.0, 0.0), east, 0, 2.4), ahead, walls)
    assert not rule.should_wait(10.0, (0.0, 0.0), east, 0, ahead, walls)
    assert rule.refuge is None and rule.route is None
    # with the walker farther off, the robot gets there first
    assert rule.should_wait(10.0, (0.0, 0.0), east, 0, [walker(2.8, -0.3)], walls)
    assert rule.route is not None and 0.65 < rule.route[-1][0] < 1.35


def test_a_route_whose_next_point_is_where_the_robot_stands_heads_there() -> None:
    rule = YieldRule(horizon=6.0, refuge_radius=2.0)
    rule.route = [(0.0, 0.0), (0.0, 0.0)]
    assert rule.heading_for((0.0, 0.0), WallDistance(corridor_with_alcove())) == (0.0, 0.0)
