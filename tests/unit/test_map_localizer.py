"""The scan matcher that owns map -> odom: its field, one fit, and a drifting odometry."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hybridnav.planning.map_localizer import (
    LocalizerConfig,
    MapLocalizer,
    SignedWallDistance,
)
from hybridnav.sim.drive import Pose2, integrate_arc
from hybridnav.task.transform_tree import Transform2D
from hybridnav.world.occupancy import OCCUPIED, Grid
from hybridnav.world.robot import LIDAR_OFFSET_X as LIDAR_X
from tests.unit.test_safety import INC, map_of, scan, scene, wall

# a 5 x 5 m room with a pillar and a block: walls in every direction
ROOM = scene(
    circles=[(0.8, 0.9, 0.25)],
    boxes=[wall((-2.5, 2.5), (2.5, 2.5)), wall((-2.5, -2.5), (2.5, -2.5)),
           wall((-2.5, -2.5), (-2.5, 2.5)), wall((2.5, -2.5), (2.5, 2.5)),
           (-1.0, -1.2, 0.8, 0.4, 0.3)],
)  # fmt: skip


def lidar_pose(p: Pose2) -> tuple[float, float, float]:
    return p.x + LIDAR_X * math.cos(p.yaw), p.y + LIDAR_X * math.sin(p.yaw), p.yaw


def test_the_field_is_zero_on_a_wall_face_positive_off_it_and_negative_inside() -> None:
    grid = Grid(np.zeros((120, 120), np.int8), 0.05, (-3.0, -3.0))
    grid.data[60:62, :] = OCCUPIED  # a wall 0.1 m thick: 0 <= y < 0.1
    field = SignedWallDistance(grid)
    pts = np.array([[0.0, 0.1], [0.0, 0.3], [0.0, 1.0], [0.0, 0.05], [0.0, -0.5]])
    d, g = field.values_and_gradients(pts)
    assert d[0] == pytest.approx(0.0, abs=1e-9)
    assert d[1] == pytest.approx(0.2) and d[2] == pytest.approx(0.9)
    assert d[3] == pytest.approx(-0.025) and d[4] == pytest.approx(0.5)
    assert g[1] == pytest.approx((0.0, 1.0))  # away from the wall
    assert g[4] == pytest.approx((0.0, -1.0))
    off, _ = field.values_and_gradients(np.array([[10.0, 0.0]]))
    assert np.isnan(off[0])  # off the map: no distance


def test_a_scan_fits_back_to_where_it_was_taken_from_a_pose_off_by_10_cm() -> None:
    truth = Pose2(0.3, -0.4, 0.7)
    loc = MapLocalizer(map_of(ROOM), lidar=(LIDAR_X, 0.0, 0.0))
    local = np.column_stack(
        (scan(ROOM, truth) * np.cos(np.arange(360) * INC),
         scan(ROOM, truth) * np.sin(np.arange(360) * INC))
    )  # fmt: skip
    x, y, yaw = lidar_pose(truth)
    fit = loc.fit(local, (x + 0.08, y - 0.06, yaw + 0.05))
    assert fit.accepted, fit.reason
    # within the map's cells: its rasterised walls lie up to a cell off the true faces
    assert math.dist(fit.pose[:2], (x, y)) < 0.035
    assert abs(fit.pose[2] - yaw) < 0.02
    assert fit.rms < 0.03


def drive(world, bias: float, steps: int, loc: MapLocalizer, start: Pose2, w_of) -> list[float]:
    """Drive `steps` at 0.3 m/s with odometry whose heading drifts by `bias` rad a metre;
    the localiser's error [m] after each scan."""
    truth, odom, errors = start, start, []
    for k in range(steps):
        w = w_of(k)
        truth = integrate_arc(truth, 0.3, w, 0.1)
        moved = integrate_arc(odom, 0.3, w, 0.1)
        odom = Pose2(moved.x, moved.y, moved.yaw + bias * 0.03)
        loc.update((odom.x, odom.y, odom.yaw), scan(world, truth), INC, w)
        est = loc.robot_in_map((odom.x, odom.y, odom.yaw))
        errors.append(math.dist(est[:2], (truth.x, truth.y)))
    return errors


def test_a_drifting_odometry_is_held_to_the_map() -> None:
    """0.1 rad of heading error a metre: round a 0.8 m circle twice (10 m), the odometry
    ends 0.7 m off, the map pose within a few cm."""
    start = Pose2(-1.0, 0.3, -math.pi / 2)
    loc = MapLocalizer(map_of(ROOM), lidar=(LIDAR_X, 0.0, 0.0))
    errors = drive(ROOM, 0.1, 335, loc, start, lambda k: 0.375)
    assert max(errors) < 0.06, max(errors)
    assert loc.fits == 335
    free = MapLocalizer(map_of(ROOM), LocalizerConfig(gain=0.0))  # the odometry alone
    assert max(drive(ROOM, 0.1, 335, free, start, lambda k: 0.375)) > 0.6


def test_along_an_empty_corridor_the_prior_holds_what_the_walls_do_not_tell() -> None:
    """Between two straight walls the along-axis position is not observable: the fit leaves
    it where odometry says (no wandering), and still corrects the lateral offset."""
    straight = scene(boxes=[wall((-3, 0.55), (3, 0.55)), wall((-3, -0.55), (3, -0.55))])
    truth = Pose2(0.0, 0.1, 0.0)
    loc = MapLocalizer(map_of(straight), LocalizerConfig(gain=1.0), initial=(0.2, -0.1, 0.0))
    fit = loc.update((truth.x, truth.y, truth.yaw), scan(straight, truth), INC)
    assert fit.accepted, fit.reason
    c = loc.correction
    assert c.y == pytest.approx(0.0, abs=0.04)  # lateral: corrected (to the map's cells)
    assert c.x == pytest.approx(0.2, abs=0.05)  # along: as predicted


def test_a_mover_off_the_walls_is_left_out_of_the_fit() -> None:
    truth = Pose2(0.3, -0.4, 0.7)
    crowded = scene(
        circles=[(0.8, 0.9, 0.25), (1.2, -0.1, 0.2), (0.0, 0.6, 0.2)],
        boxes=list(ROOM.boxes),
    )
    loc = MapLocalizer(map_of(ROOM), LocalizerConfig(gain=1.0), lidar=(LIDAR_X, 0.0, 0.0))
    loc.update((truth.x, truth.y, truth.yaw), scan(crowded, truth), INC)
    est = loc.robot_in_map((truth.x, truth.y, truth.yaw))
    assert math.dist(est[:2], (truth.x, truth.y)) < 0.03  # as without the movers


def test_refused_fits_keep_map_to_odom() -> None:
    truth = Pose2(0.3, -0.4, 0.7)
    loc = MapLocalizer(map_of(ROOM), initial=(0.05, 0.0, 0.0))
    empty = loc.update((truth.x, truth.y, truth.yaw), np.full(360, np.inf), INC)
    assert not empty.accepted and "points on the walls" in empty.reason
    turning = loc.update((truth.x, truth.y, truth.yaw), scan(ROOM, truth), INC, turn_rate=2.0)
    assert not turning.accepted and turning.reason == "turning"
    assert (loc.correction.x, loc.correction.y, loc.correction.yaw) == (0.05, 0.0, 0.0)
    assert loc.refused == 2 and loc.fits == 0


def test_an_odometry_jump_is_a_new_start_and_an_initial_pose_sets_it() -> None:
    loc = MapLocalizer(map_of(ROOM), initial=(0.1, 0.0, 0.0))
    loc.correction = Transform2D(0.4, 0.3, 0.2)  # what a drifting episode left
    p = Pose2(-1.0, 1.0, 0.0)
    loc.update((p.x, p.y, p.yaw), np.full(360, np.inf), INC)
    assert loc.restarts == 0
    loc.update((1.5, -1.5, 0.0), np.full(360, np.inf), INC)  # 3.5 m away: the next episode
    assert loc.restarts == 1 and loc.correction.x == pytest.approx(0.1)
    loc.set_pose((0.5, 0.5, 1.0), (1.5, -1.5, 0.0))
    assert loc.robot_in_map((1.5, -1.5, 0.0)) == pytest.approx((0.5, 0.5, 1.0))
