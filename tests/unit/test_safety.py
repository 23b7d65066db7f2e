"""The obstacle tracker and the steering collision monitor, on scripted scenes ray-cast here."""

from __future__ import annotations

import math
from collections import deque

import numpy as np
import pytest

from hybridnav.planning.obstacle_tracker import (
    ObstacleTracker,
    Track,
    TrackerConfig,
    cluster_scan,
)
from hybridnav.planning.wall_distance import WallDistance
from hybridnav.safety.collision_monitor import (
    CollisionMonitor,
    Decision,
    MovingPoints,
    SafetyConfig,
    receding,
)
from hybridnav.safety.safety_layer import SafetyLayer
from hybridnav.sim.drive import Pose2, integrate_arc
from hybridnav.world.occupancy import OCCUPIED, Grid
from hybridnav.world.robot import LIDAR_OFFSET_X
from hybridnav.world.shapes import ShapeSet, ray_distances, segment_box, signed_distance

BEAMS = 360
INC = 2 * math.pi / BEAMS


def scene(circles=(), boxes=()) -> ShapeSet:
    c = np.array(circles, float).reshape(-1, 3)
    b = np.array(boxes, float).reshape(-1, 5)
    return ShapeSet(c, np.full(len(c), 0.5), b, np.full(len(b), 0.5))


def wall(p0, p1) -> np.ndarray:
    return segment_box(p0, p1, 0.1)


def lidar_at(p: Pose2) -> tuple[float, float]:
    return p.x + LIDAR_OFFSET_X * math.cos(p.yaw), p.y + LIDAR_OFFSET_X * math.sin(p.yaw)


def scan(shapes: ShapeSet, p: Pose2) -> np.ndarray:
    lx, ly = lidar_at(p)
    a = p.yaw + np.arange(BEAMS) * INC
    r = ray_distances(shapes, lx, ly, np.column_stack((np.cos(a), np.sin(a))), 3.5)
    return np.where(r < 0.12, 0.12, r)


def clearance(shapes: ShapeSet, p: Pose2) -> float:
    lx, ly = lidar_at(p)
    return float(signed_distance(shapes, np.array([lx]), np.array([ly]))[0])


# -- the tracker -----------------------------------------------------------------------------
def test_clusters_split_a_wall_from_a_cylinder_in_front_of_it():
    shapes = scene(circles=[(1.0, 0.0, 0.15)], boxes=[wall((2.0, -2.0), (2.0, 2.0))])
    p = Pose2(0.0, 0.0, 0.0)
    cl = cluster_scan((*lidar_at(p), 0.0), scan(shapes, p), INC, 0.12)
    sizes = sorted(len(c) for c in cl.points)
    assert len(cl.points) == 3  # the cylinder, and the wall on either side of its shadow
    assert sizes[0] >= 5


def test_tracker_estimates_a_crossing_cylinders_velocity_and_calls_a_wall_static():
    tracker = ObstacleTracker()
    p = Pose2(0.0, 0.0, 0.0)
    for k in range(12):  # the robot drives at 0.2 m/s; the cylinder crosses at 0.3 m/s
        t = 0.1 * k
        shapes = scene(circles=[(1.5, 1.0 - 0.3 * t, 0.15)], boxes=[wall((3.0, -3), (3.0, 3))])
        tracker.update(t, (*lidar_at(p), p.yaw), scan(shapes, p), INC)
        p = integrate_arc(p, 0.2, 0.0, 0.1)
    moving = tracker.moving()
    assert len(moving) == 1
    assert [tr for tr, _beams in tracker.moving_beams()] == moving
    tr = moving[0]
    assert tr.vx == pytest.approx(0.0, abs=0.05) and tr.vy == pytest.approx(-0.3, abs=0.05)


def test_a_static_box_seen_from_a_moving_robot_is_not_moving():
    tracker = ObstacleTracker()
    p = Pose2(0.0, 0.0, 0.3)
    shapes = scene(boxes=[(1.2, 0.8, 0.15, 0.15, 0.4)])
    for k in range(15):
        tracker.update(0.1 * k, (*lidar_at(p), p.yaw), scan(shapes, p), INC)
        p = integrate_arc(p, 0.3, 0.8, 0.1)
    assert tracker.moving() == []


def map_of(shapes: ShapeSet) -> Grid:
    """A 6 x 6 m map (0.05 m cells) of the shapes, as the static map would hold them."""
    grid = Grid(np.zeros((120, 120), np.int8), 0.05, (-3.0, -3.0))
    xs, ys = grid.cell_centers()
    inside = signed_distance(shapes, xs.ravel(), ys.ravel()) <= 0.025
    grid.data[inside.reshape(grid.data.shape)] = OCCUPIED
    return grid


# a corridor (walls 0.55 m either side) with an opening on the right from x = 0.5 to 1.5: the
# near end of the wall beyond it grows into view as the robot goes by
CORRIDOR = scene(boxes=[wall((-3, 0.55), (3, 0.55)), wall((-3, -0.55), (0.5, -0.55)),
                        wall((1.5, -0.55), (3, -0.55))])  # fmt: skip


def phantom_steps(tracker: ObstacleTracker) -> int:
    """Steps a weaving robot (0.4 m/s, turning at +-1 rad/s) sees a mover in CORRIDOR."""
    p, steps = Pose2(-2.0, 0.2, 0.0), 0
    for k in range(40):
        tracker.update(0.1 * k, (*lidar_at(p), p.yaw), scan(CORRIDOR, p), INC)
        steps += bool(tracker.moving())
        p = integrate_arc(p, 0.4, 1.0 if k % 10 < 5 else -1.0, 0.1)
    return steps


def test_a_wall_seen_growing_into_view_seems_to_move_unless_the_map_has_it():
    assert phantom_steps(ObstacleTracker()) >= 5  # the wall's end "moves" at 0.2-0.5 m/s
    assert phantom_steps(ObstacleTracker(walls=WallDistance(map_of(CORRIDOR)))) == 0


def test_with_the_map_a_cylinder_crossing_near_walls_is_still_a_mover():
    walls = WallDistance(map_of(CORRIDOR))
    tracker, p = ObstacleTracker(walls=walls), Pose2(-2.0, 0.0, 0.0)
    for k in range(12):  # a walker 0.3 m off the right wall, coming down the corridor
        shapes = ShapeSet.concat(CORRIDOR, scene(circles=[(0.5 - 0.4 * 0.1 * k, -0.1, 0.15)]))
        tracker.update(0.1 * k, (*lidar_at(p), p.yaw), scan(shapes, p), INC)
        p = integrate_arc(p, 0.2, 0.0, 0.1)
    (tr,) = tracker.moving()
    assert tr.vx == pytest.approx(-0.4, abs=0.05) and tr.vy == pytest.approx(0.0, abs=0.05)


def steps_tracked(cfg: TrackerConfig, table: ShapeSet, walker_at) -> int:
    """Of 20 steps, those the tracker (with `table` on its map) has a mover within 0.2 m of a
    walker (r 0.15) at `walker_at(k)` (x, y), as the robot at the origin looks on."""
    tracker = ObstacleTracker(cfg, walls=WallDistance(map_of(table)))
    p, steps = Pose2(0.0, 0.0, 0.0), 0
    for k in range(20):
        x, y = walker_at(k)
        ranges = scan(ShapeSet.concat(table, scene([(x, y, 0.15)])), p)
        tracker.update(0.1 * k, (*lidar_at(p), 0.0), ranges, INC)
        steps += any(math.hypot(t.x - x, t.y - y) < 0.2 for t in tracker.moving())
    return steps


TABLE = scene(circles=[(1.0, 0.3, 0.17)])  # a still round table on the map


def past_the_table(speed: float):
    """A walker going away from the robot, 0.02 m off TABLE at the seventh step: side by side
    at one range, so their points run into each other."""
    return lambda k: (1.0 + speed * 0.1 * (k - 7), -0.04)


def test_with_the_map_cut_out_a_walker_passing_a_table_stays_a_mover():
    """Whole clusters: beside the table the walker's points join the table's into one cluster
    too wide to be a mover, and the track is lost; cut out, its own points remain."""
    whole, cut = (
        steps_tracked(TrackerConfig(cut_map=c, min_speed_with_map=0.15), TABLE, past_the_table(0.4))
        for c in (False, True)
    )
    assert cut >= 16 and whole <= cut - 4


def test_with_the_map_cut_out_a_walker_partly_behind_a_table_is_followed():
    """A walker crossing 0.4 m behind a table: a cluster beside a nearer beam is partly hidden
    and not followed, unless that beam is the map's own table."""
    table = scene(circles=[(1.2, 0.0, 0.2)])
    whole, cut = (
        steps_tracked(TrackerConfig(cut_map=c), table, lambda k: (1.8, 0.04 * (k - 10)))
        for c in (False, True)
    )
    assert whole == 0 and cut >= 6


def test_with_the_map_a_slow_walker_is_a_mover_from_min_speed_with_map():
    slow = TrackerConfig(cut_map=True, min_speed_with_map=0.1)
    assert steps_tracked(slow, TABLE, past_the_table(0.12)) >= 8  # once its velocity is fitted
    fast_only = TrackerConfig(cut_map=True, min_speed_with_map=0.15)
    assert steps_tracked(fast_only, TABLE, past_the_table(0.12)) == 0
    # without the map the floor stays min_speed (still shapes seen from a moving robot drift)
    track = Track(0, 0.0, 0.0, 0.1, deque(), vx=0.12, hits=5)
    assert ObstacleTracker(slow, walls=WallDistance(map_of(TABLE))).is_moving(track)
    assert not ObstacleTracker(slow).is_moving(track)


def test_with_the_map_a_cart_seen_along_its_side_is_a_mover_up_to_max_extent_with_map():
    """A cart 0.7 x 0.45 m crossing 1 m in front of the robot at 0.4 m/s, its long side
    facing it: wider than `max_extent`, it is structure to a tracker without the map, and a
    mover to one whose map's walls are cut out, up to `max_extent_with_map`."""
    far = scene(circles=[(-2.0, 2.0, 0.2)])  # the map's one still shape, out of the way

    def tracked(cfg: TrackerConfig, walls: WallDistance | None) -> int:
        tracker, p, steps = ObstacleTracker(cfg, walls=walls), Pose2(0.0, 0.0, 0.0), 0
        for k in range(20):
            y = -0.4 + 0.04 * k
            cart = scene(boxes=[(1.0, y, 0.225, 0.35, 0.0)])
            tracker.update(0.1 * k, (*lidar_at(p), 0.0), scan(ShapeSet.concat(far, cart), p), INC)
            steps += any(abs(t.vy - 0.4) < 0.1 and abs(t.y - y) < 0.2 for t in tracker.moving())
        return steps

    walls = WallDistance(map_of(far))
    wide = TrackerConfig(cut_map=True, max_extent_with_map=0.9)
    assert tracked(wide, walls) >= 12  # once its velocity is fitted
    assert tracked(TrackerConfig(cut_map=True, max_extent_with_map=0.6), walls) == 0
    assert tracked(wide, None) == 0  # without the map: max_extent


def test_the_map_is_read_in_the_trackers_own_frame_through_walls_pose():
    tracker = ObstacleTracker(walls=WallDistance(map_of(CORRIDOR)))
    on_wall = np.array([[0.0, 0.55], [0.1, 0.55]])  # map frame: on the left wall
    assert tracker.on_map(on_wall)
    # a frame at map (1, 0) turned a quarter left: its (px, py) is the map's (1 - py, px)
    tracker.walls_pose = (1.0, 0.0, math.pi / 2)
    in_frame = np.array([[0.55, 1.0], [0.55, 0.9]])  # those points, in that frame
    assert tracker.on_map(in_frame)
    assert not tracker.on_map(on_wall)


def test_a_late_scan_is_brought_into_the_robots_frame_of_now():
    """A scan measured one step ago (the robot has since driven and turned), placed with
    `seen_from`, lies where the wall is; placed as if measured now, it does not."""
    shapes = scene(boxes=[wall((1.0, -2), (1.0, 2))])  # its face at x = 0.95
    old = Pose2(0.0, 0.0, 0.0)
    new = integrate_arc(old, 0.5, 1.5, 0.1)

    def world_x(layer: SafetyLayer) -> np.ndarray:
        c, s = math.cos(new.yaw), math.sin(new.yaw)
        return new.x + c * layer.static[:, 0] - s * layer.static[:, 1]

    late, naive = SafetyLayer(), SafetyLayer()
    ranges = scan(shapes, old)
    late.observe(0.1, (new.x, new.y, new.yaw), ranges, INC, seen_from=(old.x, old.y, old.yaw))
    naive.observe(0.1, (new.x, new.y, new.yaw), ranges, INC)
    assert np.allclose(world_x(late), 0.95, atol=1e-6)
    assert np.abs(world_x(naive) - 0.95).max() > 0.04


# -- the monitor's decisions ----------------------------------------------------------------
def verdict(shapes: ShapeSet, p: Pose2, v: float, w: float, moving=()):
    layer = SafetyLayer()
    layer.observe(0.0, (p.x, p.y, p.yaw), scan(shapes, p), INC)
    layer.moving += list(moving)
    return layer.check(v, w)


def test_a_clear_command_passes():
    shapes = scene(boxes=[wall((3.0, -3), (3.0, 3))])
    out = verdict(shapes, Pose2(0, 0, 0), 0.5, 0.3)
    assert out.decision == Decision.PASS and (out.v, out.w) == (0.5, 0.3)


def test_driving_at_a_wall_is_slowed_to_a_speed_that_stays_clear():
    # a dead end: the end wall's face 0.5 m ahead of the centre, side walls 0.25 m away
    shapes = scene(boxes=[wall((0.55, -1), (0.55, 1)), wall((-2, 0.3), (0.6, 0.3)),
                          wall((-2, -0.3), (0.6, -0.3))])  # fmt: skip
    out = verdict(shapes, Pose2(0, 0, 0), 0.5, 0.0)
    assert out.decision == Decision.SLOWED and 0 < out.v < 0.5 and out.w == 0.0
    assert out.ttc < 1.0 <= out.ttc_out


def test_boxed_in_the_robot_stops_rather_than_drive_or_turn_into_a_wall():
    shapes = scene(boxes=[wall((0.24, -1), (0.24, 1)), wall((-1, 0.23), (1, 0.23)),
                          wall((-1, -0.23), (1, -0.23))])  # fmt: skip
    out = verdict(shapes, Pose2(0, 0, 0), 0.5, 0.0)
    assert out.decision == Decision.STOPPED


def test_rotation_in_place_swings_the_lidar_and_counts():
    # a wall 0.245 m to the left of the LiDAR: turning right swings the LiDAR, which sits
    # behind the centre, towards it, to 0.245 - 0.032 (inside the 0.22 m stop distance)
    shapes = scene(boxes=[wall((-2, 0.295), (2, 0.295))])
    p = Pose2(0, 0, 0)
    mon = CollisionMonitor()
    layer = SafetyLayer()
    layer.observe(0.0, (0, 0, 0), scan(shapes, p), INC)
    ttc, _, now = mon.time_to_collision(
        np.array([0.0, 0.0]), np.array([-2.0, 2.0]), layer.static, []
    )
    assert now == pytest.approx(0.245, abs=0.005)
    assert ttc[0] < 1.0 <= ttc[1]  # right: into the wall; left: away (for a while)


def test_a_start_inside_the_stop_zone_may_turn_and_drive_away_but_not_closer():
    shapes = scene(boxes=[wall((-2, 0.22), (2, 0.22))])  # LiDAR 0.17 m from the wall
    out = verdict(shapes, Pose2(0, 0, 0), 0.0, -2.0)  # turning right swings it closer
    assert out.decision != Decision.PASS
    p = Pose2(0, 0, 0)
    before = clearance(shapes, p)
    for _ in range(10):
        p = integrate_arc(p, out.v, out.w, 0.1)
        assert clearance(shapes, p) >= before - 0.005


def test_a_stopped_robot_with_a_cylinder_coming_from_the_side_moves_out_of_its_way():
    cyl = scene(circles=[(0.0, 0.6, 0.15)])
    pts = np.column_stack((0.15 * np.cos(np.linspace(-2.5, -0.6, 20)),
                           0.6 + 0.15 * np.sin(np.linspace(-2.5, -0.6, 20))))  # fmt: skip
    out = verdict(scene(), Pose2(0, 0, 0), 0.0, 0.0, [MovingPoints(pts, (0.0, -0.3))])
    assert clearance(cyl, Pose2(0, 0, 0)) > 0.4  # not too close: about to be
    assert out.decision != Decision.PASS and out.v > 0 and out.ttc_out >= 2.0


def test_with_a_reverse_allowed_a_robot_in_a_narrow_corridor_backs_away_from_a_cart():
    # walls 0.27 m either side: no room to turn out; a cylinder comes head-on at 0.3 m/s
    shapes = scene(boxes=[wall((-3, 0.32), (3, 0.32)), wall((-3, -0.32), (3, -0.32))])
    arc = np.linspace(2.3, 4.0, 20)
    pts = np.column_stack((0.8 + 0.15 * np.cos(arc), 0.15 * np.sin(arc)))
    cart = [MovingPoints(pts, (-0.3, 0.0))]
    p = Pose2(0, 0, 0)
    outs = {}
    for back in (0.0, 0.2):
        layer = SafetyLayer(SafetyConfig(min_linear=-back))
        layer.observe(0.0, (0, 0, 0), scan(shapes, p), INC)
        layer.moving += cart
        outs[back] = layer.check(0.3, 0.0)
    assert outs[0.0].ttc_out < 2.0  # forward only: nothing stays clear of the cart
    assert outs[0.2].v < 0 and outs[0.2].ttc_out >= 2.0  # backing up does


def test_following_a_cart_closely_passes_unless_it_may_turn_back():
    # a cart 0.45 m ahead (surface), driving away at 0.3 m/s; the robot follows at 0.3 m/s
    arc = np.linspace(2.3, 4.0, 20)
    pts = np.column_stack((0.6 + 0.15 * np.cos(arc), 0.15 * np.sin(arc)))
    cart = [MovingPoints(pts, (0.3, 0.0))]
    outs = {}
    for turn_back in (0.0, 1.0):
        layer = SafetyLayer(SafetyConfig(turn_back_ttc=turn_back))
        layer.observe(0.0, (0, 0, 0), scan(scene(), Pose2(0, 0, 0)), INC)
        layer.moving += cart
        outs[turn_back] = layer.check(0.3, 0.0)
    assert outs[0.0].decision == Decision.PASS  # constant velocity: it stays ahead
    assert outs[1.0].decision != Decision.PASS and outs[1.0].v < 0.3  # it might come back


def test_only_a_receding_mover_may_turn_back_when_asked():
    """turn_back_min_recede: the cart ahead that drives away may turn back, and the check
    keeps its distance from it; one that crosses the robot's path is predicted as it moves."""
    arc = np.linspace(2.3, 4.0, 20)
    ahead = np.column_stack((0.6 + 0.15 * np.cos(arc), 0.15 * np.sin(arc)))
    # the other has just crossed the robot's path ahead, to its left, and drives on
    away = MovingPoints(ahead, (0.3, 0.0))
    across = MovingPoints(ahead + np.array([0.0, 0.4]), (0.0, 0.3))
    assert receding(away) == pytest.approx(0.3, abs=0.01) and receding(across) == 0.0

    def check(cart: MovingPoints, min_recede: float):
        layer = SafetyLayer(SafetyConfig(turn_back_ttc=1.0, turn_back_min_recede=min_recede))
        layer.observe(0.0, (0, 0, 0), scan(scene(), Pose2(0, 0, 0)), INC)
        layer.moving += [cart]
        return layer.check(0.3, 0.0)

    assert check(away, 0.1).decision != Decision.PASS  # followed: it may come back
    crossing = {m: check(across, m) for m in (-1.0, 0.1)}
    assert crossing[-1.0].decision != Decision.PASS  # every mover: coming back, it would block
    assert crossing[0.1].decision == Decision.PASS  # it goes on to the left, out of the way


# -- closed loop: a robot driving straight across a cylinder's path ------------------------
def drive_across(with_layer: bool) -> tuple[float, SafetyLayer]:
    """The robot drives straight along +x at 0.3 m/s; a cylinder comes from its left and
    crosses its path where the robot would be. Returns the least LiDAR clearance."""
    layer = SafetyLayer()
    p = Pose2(-1.5, 0.0, 0.0)
    least = math.inf
    for k in range(80):
        t = 0.1 * k
        walls = [wall((-3.5, -3.5), (-3.5, 3.5)), wall((3.5, -3.5), (3.5, 3.5))]
        shapes = scene(circles=[(0.0, 1.5 - 0.3 * t, 0.15)], boxes=walls)
        least = min(least, clearance(shapes, p))
        v, w = 0.3, 0.0
        if with_layer:
            layer.observe(t, (p.x, p.y, p.yaw), scan(shapes, p), INC)
            out = layer.check(v, w)
            v, w = out.v, out.w
        p = integrate_arc(p, v, w, 0.1)
    return least, layer


def test_without_the_layer_the_crossing_cylinder_hits_the_robot():
    least, _ = drive_across(with_layer=False)
    assert least < 0.2


def test_with_the_layer_it_does_not_and_the_interventions_are_counted():
    least, layer = drive_across(with_layer=True)
    assert least >= 0.2
    changed = sum(n for d, n in layer.counts.items() if d != Decision.PASS)
    assert changed > 0 and layer.counts[Decision.PASS] > changed


def walker_in_a_corridor(cmd: tuple[float, float], y0: float) -> tuple[float, float]:
    """A corridor 1.3 m wide; a walker (r 0.15 m) comes down it at 0.24 m/s, 0.1 m off its
    middle, and does not give way; the policy asks for the same twist all along. Too narrow
    to pass the walker with the margins: what the layer sends is judged by the collision
    rule. Returns the least LiDAR clearance to the walls and to the walker over 10 s."""
    layer = SafetyLayer()
    p = Pose2(-0.5, y0, 0.0)
    walls = [wall((-5, 0.725), (5, 0.725)), wall((-5, -0.725), (5, -0.725))]
    least_wall = least_walker = math.inf
    for k in range(100):
        t = 0.1 * k
        walker = (2.0 - 0.24 * t, 0.1, 0.15)
        least_wall = min(least_wall, clearance(scene(boxes=walls), p))
        least_walker = min(least_walker, clearance(scene(circles=[walker]), p))
        layer.observe(t, (p.x, p.y, p.yaw), scan(scene(circles=[walker], boxes=walls), p), INC)
        out = layer.check(*cmd)
        p = integrate_arc(p, out.v, out.w, 0.1)
    return least_wall, least_walker


@pytest.mark.parametrize("cmd, y0", [((0.5, 0.0), 0.4), ((0.5, 2.0), 0.4), ((0.3, 1.0), 0.3)])
def test_with_no_room_for_the_margins_it_neither_drives_into_a_wall_nor_a_walker(cmd, y0):
    # as recorded in a generated corridors world: choosing by the margins alone (which all
    # twists broke), the layer sent these into the wall or the walker (0.135 m, 0.15 m,
    # 0.179 m); by the time to contact, none comes within the 0.2 m rule
    least_wall, least_walker = walker_in_a_corridor(cmd, y0)
    assert least_wall >= 0.2 and least_walker >= 0.2


def test_a_robot_wedged_just_outside_the_stop_distance_is_let_go_after_a_while():
    # as recorded in a fixed-scenario timeout: a box corner 0.226 m from the LiDAR, 72 deg
    # to the left, and the policy asking again and again for a hard right turn at full
    # speed, whose arc first swings the LiDAR a centimetre closer
    lx, ly = lidar_at(Pose2(0, 0, 0))
    a = math.radians(72)
    shapes = scene(circles=[(lx + 0.326 * math.cos(a), ly + 0.326 * math.sin(a), 0.1)])
    layer = SafetyLayer()
    layer.observe(0.0, (0, 0, 0), scan(shapes, Pose2(0, 0, 0)), INC)
    decisions = [layer.check(0.5, -2.0).decision for _ in range(12)]
    assert decisions[:10] == [Decision.STOPPED] * 10
    assert decisions[10] == Decision.PASS  # stuck: still points may come within 0.205 m
    p = Pose2(0, 0, 0)
    for _ in range(10):  # and that arc stays outside the 0.2 m rule
        p = integrate_arc(p, 0.5, -2.0, 0.1)
        assert clearance(shapes, p) > 0.2


def test_the_lidar_pose_comes_from_where_tf_puts_it() -> None:
    """split_scan and the roll-outs take the LiDAR's pose on the robot (the node reads it
    from TF); the TurtleBot3's, given explicitly, changes nothing."""
    import math

    import numpy as np

    from hybridnav.safety.collision_monitor import split_scan
    from hybridnav.safety.safety_layer import SafetyLayer
    from hybridnav.world.robot import LIDAR_OFFSET_X

    ranges = np.full(360, np.inf)
    ranges[0] = 1.0
    static, _ = split_scan(ranges, math.radians(1), {}, (0.1, 0.05, math.pi / 2))
    assert np.allclose(static, [[0.1, 1.05]])  # beam 0 looks along the robot's +y
    wall = np.full(360, np.inf)
    wall[:40] = wall[-40:] = 0.6
    verdicts = []
    for lidar in (None, (LIDAR_OFFSET_X, 0.0, 0.0), (0.3, 0.0, 0.0)):
        layer = SafetyLayer()
        if lidar is not None:
            layer.set_lidar(*lidar)
        layer.observe(0.0, (0.0, 0.0, 0.0), wall, math.radians(1))
        verdicts.append(layer.check(0.5, 0.0))
    assert verdicts[0] == verdicts[1]
    assert layer.monitor.lidar == (0.3, 0.0)
    # turning in place, a LiDAR 0.3 m ahead of the centre sweeps a circle of that radius
    from hybridnav.safety.collision_monitor import lidar_paths

    path = lidar_paths(np.array([0.0]), np.array([1.0]), np.array([0.0, math.pi / 2]), (0.3, 0))
    assert np.allclose(path[0], [[0.3, 0.0], [0.0, 0.3]])


def test_a_robot_stuck_askew_in_a_door_backs_up_to_gain_room() -> None:
    """As recorded in a validation corridors timeout: the jamb's corner 0.225 m from the
    LiDAR, front right, and the policy asking again and again for a left arc past it at full
    speed. Held there (stopped or crawling) for `stuck_steps`, the monitor backs the robot
    up, the twist that leaves it the most room; with `recovery_steps` 0 it stays put."""
    lx, ly = lidar_at(Pose2(0, 0, 0))
    a = math.radians(-30)
    shapes = scene(circles=[(lx + 0.275 * math.cos(a), ly + 0.275 * math.sin(a), 0.05)])
    outs = {}
    for steps in (10, 0):
        layer = SafetyLayer(SafetyConfig(min_linear=-0.1, recovery_steps=steps))
        layer.observe(0.0, (0, 0, 0), scan(shapes, Pose2(0, 0, 0)), INC)
        outs[steps] = [layer.check(0.5, 0.67) for _ in range(14)]
    held = outs[10][:10]
    assert all(o.decision != Decision.PASS and abs(o.v) < 0.05 for o in held)
    assert all(o.v < -0.05 for o in outs[10][10:])  # backing up
    p = integrate_arc(Pose2(0, 0, 0), outs[10][10].v, outs[10][10].w, 1.0)
    assert clearance(shapes, p) > clearance(shapes, Pose2(0, 0, 0)) + 0.05
    assert all(abs(o.v) < 0.05 for o in outs[0])  # no recovery: held for good
