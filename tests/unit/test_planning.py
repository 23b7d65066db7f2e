"""Planners on small synthetic grids and on the shipped worlds; costmap layers."""

from __future__ import annotations

import heapq
import itertools
import math

import numpy as np
import pytest

from hybridnav.planning.astar_planner import AStarPlanner, grid_astar
from hybridnav.planning.costmap import Costmap, CostmapConfig
from hybridnav.planning.ompl_planners import OmplPlanner
from hybridnav.planning.planner import (
    NoPath,
    Path,
    narrow_map_costmap,
    path_is_free,
    plan_route,
    plan_with_escape,
    resample,
    shortcut,
)
from hybridnav.world.occupancy import OCCUPIED, Grid, rasterize
from hybridnav.world.robot import LIDAR_OFFSET_X as LIDAR_X
from hybridnav.world.scenario import episode_seed, sample_scenario
from hybridnav.world.scene import Scene
from hybridnav.world.world_file import load_world

PLANNERS = ["rrt", "rrtconnect", "rrtstar", "prm", "astar"]


def make(name: str):
    return AStarPlanner() if name == "astar" else OmplPlanner(name)


def wall_grid(gap: bool) -> Costmap:
    """4 x 4 m, a wall across the middle (x = 0) with or without a gap at the top."""
    data = np.zeros((80, 80), np.int8)
    data[:, 38:42] = OCCUPIED
    if gap:
        data[60:75, 38:42] = 0
    return Costmap(Grid(data, 0.05, (-2.0, -2.0)), CostmapConfig(inflation_radius=0.15))


@pytest.mark.parametrize("name", PLANNERS)
def test_finds_a_path_through_the_gap(name: str) -> None:
    cm = wall_grid(gap=True)
    res = make(name).plan(cm, (-1.5, -1.5), (1.5, -1.5), 2.0)
    assert isinstance(res, Path), getattr(res, "reason", "")
    assert res.points[0] == (-1.5, -1.5) and res.points[-1] == (1.5, -1.5)
    assert path_is_free(cm, res.points)
    assert max(p[1] for p in res.points) > 0.9  # it went through the gap


@pytest.mark.parametrize("name", PLANNERS)
def test_reports_no_path_when_there_is_none(name: str) -> None:
    res = make(name).plan(wall_grid(gap=False), (-1.5, -1.5), (1.5, -1.5), 0.2)
    assert isinstance(res, NoPath) and "no path" in res.reason


def corridor(marked: bool) -> Costmap:
    """6 x 2 m, walls along both long sides; `marked`: a scan saw a body across the middle."""
    data = np.zeros((40, 120), np.int8)
    data[:4], data[-4:] = OCCUPIED, OCCUPIED
    cm = Costmap(Grid(data, 0.05, (-3.0, -1.0)), CostmapConfig(inflation_radius=0.15))
    if marked:
        marks = np.zeros(data.shape, bool)
        marks[4:36:3, 60] = True  # hits 15 cm apart: with the inflation, a wall of them
        cm.set_marks(marks)
    return cm


def test_free_regions_join_or_not() -> None:
    assert corridor(False).joined((-2.5, 0.0), (2.5, 0.0))
    assert not corridor(True).joined((-2.5, 0.0), (2.5, 0.0))
    assert corridor(True).joined((-2.5, 0.0), (-1.0, 0.3))
    assert not corridor(False).joined((-2.5, 0.0), (-2.5, 0.95))  # in the wall's inflation
    assert not corridor(False).joined((-2.5, 0.0), (9.0, 0.0))  # off the map


@pytest.mark.parametrize("name", ["rrt", "astar"])
def test_a_route_the_scan_cuts_is_planned_on_the_map_alone(name: str) -> None:
    """A walker fills the corridor: no search on the marked costmap can succeed, so the route
    comes from the map alone, at once, and says so; without the map it is refused at once."""
    marked, alone = corridor(True), corridor(False)
    out = plan_route(make(name), marked, (-2.5, 0.0), (2.5, 0.0), 1.0, 0.3, static=alone)
    assert isinstance(out, Path), getattr(out, "reason", "")
    assert out.info.get("static_map") == 1.0
    assert path_is_free(alone, out.points) and not path_is_free(marked, out.points)
    refused = plan_route(make(name), marked, (-2.5, 0.0), (2.5, 0.0), 1.0, 0.3)
    assert isinstance(refused, NoPath) and "no free cells join start" in refused.reason
    # a route the marks leave open is planned on the costmap, as before
    near = plan_route(make(name), marked, (-2.5, 0.0), (-1.0, 0.3), 1.0, 0.3, static=alone)
    assert isinstance(near, Path) and "static_map" not in near.info
    assert path_is_free(marked, near.points)


@pytest.mark.parametrize("name", ["rrt", "astar"])
def test_a_gap_beside_a_box_the_inflation_shuts_is_planned_on_the_seen_obstacles(name) -> None:
    """A 0.4 m box in the middle of a 1.6 m corridor leaves 0.6 m on each side: the 0.35 m
    inflation shuts both, the map alone plans through the box, and the seen obstacles at the
    narrow inflation (0.25 m) plan round it (the school's dropped bag)."""
    data = np.zeros((40, 120), np.int8)
    data[:4], data[-4:] = OCCUPIED, OCCUPIED  # free y in [-0.8, 0.8)
    grid = Grid(data, 0.05, (-3.0, -1.0))
    alone = Costmap(grid, CostmapConfig(inflation_radius=0.35))
    seen = Costmap(grid, CostmapConfig(inflation_radius=0.35))
    marks = np.zeros(data.shape, bool)
    marks[16:24, 56:64] = True  # the box: x and y in [-0.2, 0.2)
    seen.set_marks(marks)
    hard = seen.lethal()
    narrow = narrow_map_costmap(Grid(np.where(hard, OCCUPIED, 0).astype(np.int8), 0.05,
                                     (-3.0, -1.0)), 0.35, 0.25)  # fmt: skip
    assert narrow is not None
    ends = (-2.5, 0.0), (2.5, 0.0)
    assert not seen.joined(*ends) and alone.joined(*ends) and narrow.joined(*ends)
    out = plan_route(make(name), seen, *ends, 1.0, 0.3, hard, static=alone,
                     fallback=make("astar"), narrow_seen=lambda: narrow)  # fmt: skip
    assert isinstance(out, Path), getattr(out, "reason", "")
    assert out.info.get("narrow_seen") == 1.0 and path_is_free(narrow, out.points)
    assert all(abs(y) > 0.3 for x, y in out.points if abs(x) < 0.1)  # beside the box
    through = plan_route(make(name), seen, *ends, 1.0, 0.3, hard, static=alone)
    assert isinstance(through, Path) and through.info.get("static_map") == 1.0


class GivesUp:
    """A sampling planner out of time: every query fails."""

    name = "gives_up"
    calls = 0

    def plan(self, costmap: Costmap, start, goal, timeout: float) -> NoPath:
        self.calls += 1
        return NoPath("gives_up: no path within the timeout")


def test_a_query_the_planner_gives_up_on_goes_to_the_fallback_where_free_cells_join() -> None:
    cm = wall_grid(gap=True)
    first = GivesUp()
    out = plan_route(first, cm, (-1.5, -1.5), (1.5, -1.5), 0.04, 0.3, fallback=make("astar"))
    assert isinstance(out, Path) and out.info.get("fallback") == 1.0 and first.calls == 1
    assert path_is_free(cm, out.points)
    # where nothing joins the ends, neither is asked; without a fallback the failure stands
    shut = wall_grid(gap=False)
    cut = plan_route(first, shut, (-1.5, -1.5), (1.5, -1.5), 0.04, 0.3, fallback=make("astar"))
    assert isinstance(cut, NoPath) and first.calls == 1
    alone = plan_route(first, cm, (-1.5, -1.5), (1.5, -1.5), 0.04, 0.3)
    assert isinstance(alone, NoPath) and "gives_up" in alone.reason


def door_grid() -> Grid:
    """4 x 4 m, a wall across the middle (x = 0) with a 0.6 m door: passable for a robot
    whose collision distance is 0.2 m, shut at the planner's 0.35 m inflation."""
    data = np.zeros((80, 80), np.int8)
    data[:, 38:42] = OCCUPIED
    data[46:58, 38:42] = 0  # y in [0.3, 0.9)
    return Grid(data, 0.05, (-2.0, -2.0))


@pytest.mark.parametrize("name", ["rrt", "astar"])
def test_a_door_the_full_inflation_shuts_is_planned_at_the_narrow_one(name: str) -> None:
    grid = door_grid()
    full = Costmap(grid, CostmapConfig(inflation_radius=0.35))
    narrow = narrow_map_costmap(grid, 0.35, 0.25)
    assert narrow is not None and not full.joined((-1.5, -1.5), (1.5, -1.5))
    out = plan_route(make(name), full, (-1.5, -1.5), (1.5, -1.5), 1.0, 0.3, static=full,
                     fallback=make("astar"), narrow=narrow)  # fmt: skip
    assert isinstance(out, Path), getattr(out, "reason", "")
    assert out.info.get("narrow") == 1.0 and path_is_free(narrow, out.points)
    assert all(0.3 <= y < 0.9 for x, y in out.points if abs(x) < 0.1)  # through the door
    # without it the walls cut the route off; a radius not inside (0, inflation) is off
    cut = plan_route(make(name), full, (-1.5, -1.5), (1.5, -1.5), 1.0, 0.3, static=full)
    assert isinstance(cut, NoPath) and "at inflation 0.35 m" in cut.reason
    assert narrow_map_costmap(grid, 0.35, 0.0) is None
    assert narrow_map_costmap(grid, 0.35, 0.4) is None
    # a route the full inflation leaves open never takes the narrow door
    wide = wall_grid(gap=True)
    out = plan_route(make(name), wide, (-1.5, -1.5), (1.5, -1.5), 1.0, 0.3, narrow=narrow)
    assert isinstance(out, Path) and "narrow" not in out.info


def test_a_goal_in_an_alcove_the_full_inflation_fills_is_planned_at_the_narrow_one() -> None:
    """A 0.6 m alcove: at 0.35 m no free cell is within the escape distance of the goal."""
    data = np.full((80, 80), OCCUPIED, np.int8)
    data[:, :38] = 0  # open to the west
    data[46:58, 38:] = 0  # the alcove, y in [0.3, 0.9), to the east
    grid = Grid(data, 0.05, (-2.0, -2.0))
    full = Costmap(grid, CostmapConfig(inflation_radius=0.35))
    goal = (1.5, 0.6)
    out = plan_route(make("astar"), full, (-1.5, 0.6), goal, 1.0, 0.3, static=full,
                     narrow=narrow_map_costmap(grid, 0.35, 0.25))  # fmt: skip
    assert isinstance(out, Path) and out.info.get("narrow") == 1.0, getattr(out, "reason", "")
    assert out.points[-1] == goal
    alone = plan_route(make("astar"), full, (-1.5, 0.6), goal, 1.0, 0.3, static=full)
    assert isinstance(alone, NoPath)


def test_a_route_the_walls_cut_is_refused_naming_both_ends() -> None:
    out = plan_route(make("rrt"), wall_grid(gap=False), (-1.5, -1.5), (1.5, -1.5), 1.0, 0.3,
                     static=wall_grid(gap=False))  # fmt: skip
    assert isinstance(out, NoPath)
    assert "start (-1.50, -1.50) and goal (1.50, -1.50) at inflation 0.15 m" in out.reason


@pytest.mark.parametrize("name", PLANNERS)
def test_bad_requests_name_the_reason(name: str) -> None:
    cm = wall_grid(gap=True)
    p = make(name)
    assert "outside the map" in p.plan(cm, (-5.0, 0.0), (1.5, 0.0), 0.2).reason
    assert "inflated obstacle" in p.plan(cm, (-1.5, 0.0), (0.0, 0.0), 0.2).reason
    assert "not finite" in p.plan(cm, (math.nan, 0.0), (1.5, 0.0), 0.2).reason
    # the planner node plans through plan_with_escape, which must not trip over it first
    out = plan_with_escape(p, cm, (-1.5, 1.0), (math.inf, 0.0), 0.2, 0.3)
    assert isinstance(out, NoPath) and "goal (inf, 0.0) is not finite" in out.reason


@pytest.mark.parametrize("name", ["rrt", "rrtconnect", "prm", "astar"])
def test_paths_on_the_dynamic_world_are_collision_free(name: str) -> None:
    world = load_world("worlds/dynamic_8x8.yaml")
    scene = Scene.of(world)
    cm = Costmap(rasterize(world, scene.fixed, 0.05))
    planner = make(name)
    found = 0
    for k in range(15):
        sc = sample_scenario(world, scene, episode_seed(5, k))
        res = planner.plan(cm, sc.start[:2], sc.goal, 2.0)
        if isinstance(res, NoPath):
            # spawn clearance < inflation is allowed; so is a sampling planner's 2 s of wall
            # time running out on a loaded host (PRM did once, beside two evaluations)
            timed_out = name != "astar" and "within the timeout" in res.reason
            assert "inflated obstacle" in res.reason or timed_out, res.reason
            continue
        assert path_is_free(cm, res.points)
        found += 1
    assert found >= 12  # alone every planner finds all 15: the check is of paths


def dijkstra(blocked: np.ndarray, s: tuple[int, int], g: tuple[int, int]) -> float:
    h, w = blocked.shape
    dist = {s: 0.0}
    heap = [(0.0, s)]
    while heap:
        d, (r, c) = heapq.heappop(heap)
        if (r, c) == g:
            return d
        if d > dist[(r, c)]:
            continue
        for dr in (-1, 0, 1):
            for dc in (-1, 0, 1):
                nr, nc = r + dr, c + dc
                if (dr or dc) and 0 <= nr < h and 0 <= nc < w and not blocked[nr, nc]:
                    if dr and dc and (blocked[r + dr, c] or blocked[r, c + dc]):
                        continue
                    nd = d + math.hypot(dr, dc)
                    if nd < dist.get((nr, nc), math.inf):
                        dist[(nr, nc)] = nd
                        heapq.heappush(heap, (nd, (nr, nc)))
    return math.inf


def test_astar_length_equals_dijkstra() -> None:
    rng = np.random.default_rng(0)
    for _ in range(20):
        blocked = rng.random((25, 25)) < 0.25
        blocked[0, 0] = blocked[24, 24] = False
        cells = grid_astar(blocked, (0, 0), (24, 24), math.inf)
        ref = dijkstra(blocked, (0, 0), (24, 24))
        if cells is None:
            assert ref == math.inf
            continue
        length = sum(math.dist(a, b) for a, b in itertools.pairwise(cells))
        assert length == pytest.approx(ref)


def test_shortcut_never_creates_a_collision_and_resample_keeps_ends() -> None:
    cm = wall_grid(gap=True)
    rng = np.random.default_rng(1)
    res = OmplPlanner("rrt", simplify=False, waypoint_spacing=0).plan(
        cm, (-1.5, -1.5), (1.5, -1.5), 2.0
    )
    for _ in range(10):
        middle = list(res.points[1:-1])
        rng.shuffle(middle)  # scrambled waypoints: shortcut may only keep free segments
        scrambled = [res.points[0], *middle, res.points[-1]]
        short = shortcut(cm, scrambled)
        assert short[0] == scrambled[0] and short[-1] == scrambled[-1]
        free = [cm.segment_free(*a, *b) for a, b in itertools.pairwise(scrambled)]
        kept_bad = [(a, b) for a, b in itertools.pairwise(short) if not cm.segment_free(*a, *b)]
        # a segment shortcut made is always free; only original unfree hops may remain
        assert all((a, b) in itertools.pairwise(scrambled) for a, b in kept_bad)
        assert len(short) <= len(scrambled) and (all(free) <= path_is_free(cm, short))
    pts = resample([(0.0, 0.0), (1.0, 0.0), (1.0, 1.0)], 0.25)
    assert pts[0] == (0.0, 0.0) and pts[-1] == (1.0, 1.0)
    gaps = [math.dist(a, b) for a, b in itertools.pairwise(pts)]
    assert max(gaps) <= 0.25 + 1e-9 and len(pts) == 9


def test_costmap_marks_scan_hits_and_clears_them_again() -> None:
    cm = Costmap(
        Grid(np.zeros((80, 80), np.int8), 0.05, (-2.0, -2.0)), CostmapConfig(inflation_radius=0.2)
    )
    ranges = np.full(360, np.inf)
    ranges[0] = 1.0  # something 1 m ahead of a robot at the origin facing +x
    cm.update_from_scan(0.0, 0.0, 0.0, ranges, 0.0, math.radians(1))
    assert not cm.is_free(1.0, 0.0) and not cm.is_free(0.85, 0.0) and cm.is_free(0.5, 0.0)
    ranges[0] = np.inf  # it moved away: the beam now clears the cell
    cm.update_from_scan(0.0, 0.0, 0.0, ranges, 0.0, math.radians(1))
    assert cm.is_free(1.0, 0.0) and not cm.marks.any()


def test_a_beam_with_no_return_neither_marks_nor_clears() -> None:
    cm = Costmap(
        Grid(np.zeros((80, 80), np.int8), 0.05, (-2.0, -2.0)), CostmapConfig(inflation_radius=0.2)
    )
    ranges = np.full(360, np.inf)
    ranges[0] = 1.0
    cm.update_from_scan(0.0, 0.0, 0.0, ranges, 0.0, math.radians(1))
    # REP 117 "no return" (hybridnav.task.laser_scan) on every beam: nothing known
    cm.update_from_scan(0.0, 0.0, 0.0, np.full(360, np.nan), 0.0, math.radians(1))
    assert not cm.is_free(1.0, 0.0)
    cm.update_from_scan(0.0, 0.0, 0.0, np.full(360, np.inf), 0.0, math.radians(1))
    assert cm.is_free(1.0, 0.0)  # free to range: cleared


def test_beams_of_a_moving_obstacle_clear_but_do_not_mark() -> None:
    cm = Costmap(
        Grid(np.zeros((80, 80), np.int8), 0.05, (-2.0, -2.0)), CostmapConfig(inflation_radius=0.2)
    )
    ranges = np.full(360, np.inf)
    ranges[0], ranges[90] = 1.0, 1.0  # one hit ahead, one to the left
    cm.update_from_scan(0.0, 0.0, 0.0, ranges, 0.0, math.radians(1))
    ranges[0] = 0.5  # the one ahead moved closer and is tracked as moving
    moving = np.zeros(360, bool)
    moving[0] = True
    cm.update_from_scan(0.0, 0.0, 0.0, ranges, 0.0, math.radians(1), unmarked=moving)
    assert cm.is_free(0.5, 0.0) and cm.is_free(1.0, 0.0)  # not marked, and its old mark cleared
    assert not cm.is_free(0.0, 1.0)  # the still one stays


def sampled_clearing(cm: Costmap, ox: float, oy: float, angles, length) -> np.ndarray:
    """The marks after clearing by sampling every beam every half cell up to half a cell
    short of its end, every sample computed: what `Costmap` computes only where it matters."""
    res, marks = cm.resolution, cm.marks.copy()
    h, w = marks.shape
    steps = np.arange(0.0, cm.cfg.clear_max_range, res / 2)
    for b, (a, n) in enumerate(zip(angles, np.searchsorted(steps, length - res), strict=True)):
        d = steps[:n]
        px = ox + np.cos(angles)[b] * d
        py = oy + np.sin(angles)[b] * d
        cols = np.floor((px - cm.origin[0]) / res).astype(int)
        rows = np.floor((py - cm.origin[1]) / res).astype(int)
        keep = (rows >= 0) & (rows < h) & (cols >= 0) & (cols < w)
        marks[rows[keep], cols[keep]] = False
        assert a == angles[b]
    return marks


def test_clearing_only_near_the_marks_equals_sampling_every_beam() -> None:
    """Random marks, scans of any layout (beam counts, angle_min, a negative increment,
    no-return, too-close and out-of-range readings): the same cells cleared, exactly."""
    rng, cleared = np.random.default_rng(7), 0
    for trial in range(60):
        cm = Costmap(Grid(np.zeros((90, 70), np.int8), 0.05, (-2.0, -1.5)))
        cm.marks = rng.random(cm.marks.shape) < rng.choice([0.01, 0.05, 0.3])
        beams = int(rng.choice([7, 90, 360, 720]))
        inc = (-1 if trial % 3 == 0 else 1) * rng.uniform(0.5, 1.0) * 2 * math.pi / beams
        ranges = rng.uniform(0.0, 4.0, beams)
        ranges[rng.random(beams) < 0.1] = np.inf
        ranges[rng.random(beams) < 0.05] = np.nan
        ranges[rng.random(beams) < 0.05] = -np.inf
        x, y, yaw = rng.uniform(-1.5, 1.5), rng.uniform(-1.0, 2.0), rng.uniform(-4, 4)
        angle_min = rng.uniform(-math.pi, math.pi)
        angles = yaw + angle_min + inc * np.arange(beams)
        hit = np.isfinite(ranges) & (ranges > 0)
        length = np.where(hit, ranges, cm.cfg.clear_max_range)
        length = np.where((ranges == -np.inf) | np.isnan(ranges), 0.0, np.minimum(length, 3.5))
        expected = sampled_clearing(cm, x, y, angles, length)
        marks = cm.marks.copy()
        cm._clear_along_beams(marks, x, y, angles, length)
        assert np.array_equal(marks, expected), trial
        cleared += int((marks != cm.marks).any())
    assert cleared >= 40  # the comparison is not of nothing cleared


def test_hits_on_the_maps_obstacles_mark_nothing_a_box_beside_them_does() -> None:
    """A wall's face is hit a hair outside its cells; marked, it would inflate one cell past
    the map's own inflation, onto a plan along it. Hits within `static_margin` of the map's
    obstacles mark nothing; a box 0.3 m from the wall is marked."""
    static = Grid(np.zeros((40, 40), np.int8), 0.05, (0.0, 0.0))
    static.data[:, 30:] = OCCUPIED  # a wall from x = 1.5 m on
    beams = np.full(360, np.inf)
    beams[0] = 1.5 - 0.5 - 0.004  # from the LiDAR at (0.5, 1.0), looking at the face
    for margin, marked in ((0.1, False), (0.0, True)):
        cm = Costmap(static, CostmapConfig(inflation_radius=0.35, static_margin=margin))
        cm.update_from_scan(0.5 - LIDAR_X, 1.0, 0.0, beams, 0.0, math.radians(1), (LIDAR_X, 0.0))
        assert cm.marks.any() == marked
        assert cm.is_free(1.17, 1.0) != marked  # just outside the map's inflation
    box = beams.copy()
    box[0] = 1.2 - 0.5  # something 0.3 m before the wall
    cm = Costmap(static, CostmapConfig(inflation_radius=0.35))
    cm.update_from_scan(0.5 - LIDAR_X, 1.0, 0.0, box, 0.0, math.radians(1), (LIDAR_X, 0.0))
    assert cm.marks.sum() == 1 and not cm.is_free(1.0, 1.0)


def test_static_cells_are_never_cleared() -> None:
    world = load_world("worlds/static_4x4.yaml")
    cm = Costmap(rasterize(world, Scene.of(world).fixed, 0.05))
    cm.update_from_scan(-1.0, 0.0, 0.0, np.full(360, np.inf), 0.0, math.radians(1))
    assert not cm.is_free(0.0, 0.0)  # the central cylinder stays


def test_rrt_tree_reuse_after_the_robot_moved() -> None:
    world = load_world("worlds/dynamic_8x8.yaml")
    cm = Costmap(rasterize(world, Scene.of(world).fixed, 0.05))
    p = OmplPlanner("rrt", reuse_tree=True, repair_path=False)
    first = p.plan(cm, (-3.0, 3.0), (3.0, -3.0), 2.0)
    assert isinstance(first, Path) and first.info["tree_reused"] == 0.0
    again = p.plan(cm, (-3.2, 2.5), (3.0, -3.0), 2.0)
    assert isinstance(again, Path) and again.info["tree_reused"] == 1.0
    assert path_is_free(cm, again.points)


def test_rrt_tree_reuse_survives_a_stale_tree() -> None:
    world = load_world("worlds/dynamic_8x8.yaml")
    cm = Costmap(rasterize(world, Scene.of(world).fixed, 0.05))
    p = OmplPlanner("rrt", reuse_tree=True, simplify=False, waypoint_spacing=0, repair_path=False)
    goal = (3.0, -3.0)

    def check(res: Path | NoPath, start: tuple[float, float]) -> None:
        assert isinstance(res, Path)
        assert res.points[0] == start and res.points[-1] == goal
        assert path_is_free(cm, res.points)
        # unsimplified, every hop is one RRT edge (range 0.5 m), the ends included
        assert max(math.dist(a, b) for a, b in itertools.pairwise(res.points)) <= 0.5 + 1e-6

    first = p.plan(cm, (-3.0, 3.0), goal, 2.0)
    check(first, (-3.0, 3.0))
    # an obstacle appears on the middle of that path: the old tree is now partly invalid
    mx, my = first.points[len(first.points) // 2]
    ranges = np.full(360, np.inf)
    ranges[0] = 0.5  # seen from 0.5 m to its west
    cm.update_from_scan(mx - 0.5, my, 0.0, ranges, 0.0, math.radians(1))
    assert not path_is_free(cm, first.points)
    results = []
    for start in [(-3.2, 2.5), (-3.4, 2.0), (-3.0, 1.5)]:
        results.append(p.plan(cm, start, goal, 2.0))
        check(results[-1], start)
    assert results[-1].info["tree_reused"] == 1.0  # the tree is kept again after the repair


def test_rrt_repairs_only_the_blocked_part_of_its_last_path() -> None:
    world = load_world("worlds/dynamic_8x8.yaml")
    cm = Costmap(rasterize(world, Scene.of(world).fixed, 0.05))
    p = OmplPlanner("rrt", reuse_tree=True)
    goal = (3.0, -3.0)
    first = p.plan(cm, (-3.0, 3.0), goal, 2.0)
    assert isinstance(first, Path)
    moved = first.points[2]
    same = p.plan(cm, moved, goal, 2.0)  # nothing changed: the rest of the path is kept
    assert isinstance(same, Path) and same.info["path_reused"] == 1.0
    # the same route (resampling from a new start shifts waypoints by less than a spacing)
    assert all(min(math.dist(q, r) for r in first.points) < 0.25 for q in same.points[1:])
    # a box seen across the path, two thirds along it
    k = 2 * len(first.points) // 3
    bx, by = first.points[k]
    for dx in np.arange(-0.15, 0.16, 0.05):
        for dy in np.arange(-0.15, 0.16, 0.05):
            cm.mark(bx + dx, by + dy)
    assert not path_is_free(cm, first.points)
    fixed = p.plan(cm, moved, goal, 2.0)
    assert isinstance(fixed, Path) and fixed.info["path_reused"] == 1.0
    assert path_is_free(cm, fixed.points)
    assert fixed.points[0] == moved and fixed.points[-1] == goal
    assert min(math.dist(q, (bx, by)) for q in fixed.points) > 0.35


def test_incremental_inflation_equals_the_distance_transform_scan_after_scan() -> None:
    """The costmap keeps its inflation by counting, per cell, the marks that cover it; after
    every scan of a robot driving among moving obstacles it must equal a full recompute."""
    from scipy import ndimage

    from hybridnav.sim.episode import EpisodeEngine
    from hybridnav.sim.go_to_goal import go_to_goal
    from hybridnav.world.robot import LIDAR_OFFSET_X

    world = load_world("worlds/dynamic_8x8.yaml")
    engine = EpisodeEngine(world)
    # every hit marks (static_margin 0): the walls' faces as well as the movers
    cfg = CostmapConfig(inflation_radius=0.35, static_margin=0.0)
    cm = Costmap(rasterize(world, engine.scene.fixed, 0.05), cfg)
    r = engine.reset(episode_seed(3, 0))
    angle = 2 * math.pi / len(r.ranges)
    marked = 0  # steps with marks: the comparison is not of an empty layer
    for step in range(120):  # noqa: B007 - the count is asserted below
        cm.update_from_scan(
            r.pose.x, r.pose.y, r.pose.yaw, r.ranges, 0.0, angle, (LIDAR_OFFSET_X, 0.0)
        )
        marked += bool(cm.marks.any())
        radius = 0.35 / 0.05
        lethal = (cm.static.data == OCCUPIED) | cm.marks
        assert np.array_equal(cm.blocked(), ndimage.distance_transform_edt(~lethal) <= radius)
        grown = ndimage.distance_transform_edt(~cm.marks) <= radius
        assert np.array_equal(cm.obstructed(), lethal | (grown & cm.marks.any()))
        if r.done:
            break
        r = engine.step(*go_to_goal(r.pose.x, r.pose.y, r.pose.yaw, *engine.scenario.goal))
    assert step > 20 and marked > 10
    cm.clear_marks()
    assert np.array_equal(
        cm.blocked(), ndimage.distance_transform_edt(~(cm.static.data == OCCUPIED)) <= radius
    )
    engine.close()
