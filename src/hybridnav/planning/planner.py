"""The planner interface: `plan(costmap, start, goal, timeout) -> Path | NoPath`.

Planners are swappable plugins behind this one call (as in Nav2); the planner
node picks one by name. A failure is a value with a reason, never an exception
for a bad request, so a service never dies of one.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from hybridnav.planning.costmap import Costmap, CostmapConfig
from hybridnav.world.occupancy import Grid

Point = tuple[float, float]


@dataclass
class Path:
    points: list[Point]
    planning_time: float
    planner: str
    info: dict[str, float] = field(default_factory=dict)

    @property
    def length(self) -> float:
        return sum(math.dist(a, b) for a, b in zip(self.points, self.points[1:], strict=False))

    @property
    def smoothness(self) -> float:
        """Sum of absolute heading changes between segments [rad]."""
        total, prev = 0.0, None
        for a, b in zip(self.points, self.points[1:], strict=False):
            if a == b:
                continue
            h = math.atan2(b[1] - a[1], b[0] - a[0])
            if prev is not None:
                total += abs(math.remainder(h - prev, 2 * math.pi))
            prev = h
        return total


@dataclass
class NoPath:
    reason: str
    planning_time: float = 0.0


class Planner(Protocol):
    name: str

    def plan(
        self, costmap: Costmap, start: Point, goal: Point, timeout: float
    ) -> Path | NoPath: ...


def check_request(costmap: Costmap, start: Point, goal: Point) -> NoPath | None:
    """The reasons a request cannot be planned at all, before any search."""
    for what, (x, y) in (("start", start), ("goal", goal)):
        if not (math.isfinite(x) and math.isfinite(y)):
            return NoPath(f"{what} ({x}, {y}) is not finite")
        row, col = costmap.static.cell_of(x, y)
        if not costmap.static.contains(row, col):
            return NoPath(f"{what} ({x:.2f}, {y:.2f}) is outside the map")
        if costmap.blocked()[row, col]:
            return NoPath(
                f"{what} ({x:.2f}, {y:.2f}) is inside an inflated obstacle "
                f"(inflation {costmap.cfg.inflation_radius:.2f} m)"
            )
    return None


def path_is_free(costmap: Costmap, points: list[Point]) -> bool:
    return all(costmap.segment_free(*a, *b) for a, b in itertools.pairwise(points))


def shortcut(costmap: Costmap, points: list[Point]) -> list[Point]:
    """Greedy line-of-sight shortcutting: from each kept point jump to the farthest visible one.
    Only segments checked free on the costmap are made, so it never creates a collision."""
    if len(points) <= 2:
        return list(points)
    out, i = [points[0]], 0
    while i < len(points) - 1:
        j = len(points) - 1
        while j > i + 1 and not costmap.segment_free(*points[i], *points[j]):
            j -= 1
        out.append(points[j])
        i = j
    return out


def resample(points: list[Point], spacing: float) -> list[Point]:
    """Waypoints every `spacing` metres along the polyline, ends kept exactly."""
    if len(points) < 2 or spacing <= 0:
        return list(points)
    out = [points[0]]
    carry = 0.0
    for a, b in itertools.pairwise(points):
        seg = math.dist(a, b)
        if seg == 0:
            continue
        s = spacing - carry
        while s < seg:
            f = s / seg
            out.append((a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])))
            s += spacing
        carry = seg - (s - spacing)
    if math.dist(out[-1], points[-1]) > 1e-9:
        if len(out) > 1 and math.dist(out[-1], points[-1]) < spacing * 0.25:
            out[-1] = points[-1]
        else:
            out.append(points[-1])
    return out


def nearest_free(
    costmap: Costmap, p: Point, max_distance: float, hard: NDArray[np.bool_] | None = None
) -> Point | None:
    """The centre of the nearest plannable cell within `max_distance` of `p`, or None.

    A robot inside the inflation (but not in an obstacle: `hard`, default the lethal
    cells) can still drive out; this is where to."""
    g = costmap.static
    row, col = g.cell_of(*p)
    if not g.contains(row, col):
        return None
    hard = costmap.lethal() if hard is None else hard
    if hard[row, col]:
        return None
    blocked = costmap.blocked()
    if not blocked[row, col]:
        return p
    k = math.ceil(max_distance / g.resolution)
    r0, r1 = max(row - k, 0), min(row + k + 1, blocked.shape[0])
    c0, c1 = max(col - k, 0), min(col + k + 1, blocked.shape[1])
    rows, cols = np.nonzero(~blocked[r0:r1, c0:c1])
    if len(rows) == 0:
        return None
    xs = g.origin[0] + (cols + c0 + 0.5) * g.resolution
    ys = g.origin[1] + (rows + r0 + 0.5) * g.resolution
    d = np.hypot(xs - p[0], ys - p[1])
    i = int(np.argmin(d))
    return (float(xs[i]), float(ys[i])) if d[i] <= max_distance else None


def plan_with_escape(
    planner: Planner,
    costmap: Costmap,
    start: Point,
    goal: Point,
    timeout: float,
    escape: float,
    hard: NDArray[np.bool_] | None = None,
) -> Path | NoPath:
    """Plan; a start or goal inside the inflation (within `escape` of free space) is planned
    from / to the nearest free cell and joined to it by a straight segment."""
    if escape <= 0 or not all(math.isfinite(v) for v in (*start, *goal)):
        return planner.plan(costmap, start, goal, timeout)  # it names a non-finite pose
    s = nearest_free(costmap, start, escape, hard)
    g = nearest_free(costmap, goal, escape, hard)
    if s is None or g is None:  # let the planner name the reason
        return planner.plan(costmap, start, goal, timeout)
    out = planner.plan(costmap, s, g, timeout)
    if isinstance(out, NoPath):
        return out
    pts = list(out.points)
    if s != start:
        pts.insert(0, start)
    if g != goal:
        pts.append(goal)
    out.points = pts
    return out


NARROW_INFLATION = 0.25  # [m] plan_route's last try: above the 0.2 m collision distance


def narrow_map_costmap(static: Grid, inflation: float, narrow: float) -> Costmap | None:
    """The map inflated by `narrow` for `plan_route`'s last try, or None where `narrow` is
    not in (0, inflation): off."""
    if not 0 < narrow < inflation:
        return None
    return Costmap(static, CostmapConfig(inflation_radius=narrow))


def plan_route(
    planner: Planner,
    costmap: Costmap,
    start: Point,
    goal: Point,
    timeout: float,
    escape: float,
    hard: NDArray[np.bool_] | None = None,
    static: Costmap | None = None,
    fallback: Planner | None = None,
    fallback_timeout: float = 1.0,
    narrow: Costmap | None = None,
    narrow_seen: Callable[[], Costmap | None] | None = None,
) -> Path | NoPath:
    """The planner server's query: `plan_with_escape` on `costmap`, where its free cells
    join start and goal; a `fallback` (a complete planner: grid A*) then answers a query the
    sampling planner gave up on within its timeout (an aisle a box has closed leaves a long
    detour round the shelves, which RRT does not find in a re-plan's 40 ms and A* finds in
    about as long; the path's `info["fallback"]` is 1).

    Where the costmap's free cells do not join them, no search is run for the timeout: if
    `static` (the map alone, inflated alike) joins them, what the scan sees cuts the route
    (a walker filling a corridor) and the route is planned on the map alone, as Nav2's
    clear-costmap recovery would (at once): the robot keeps a way past the walls, and the
    yield rule and the collision monitor deal with what stands in it (`info["static_map"]`
    is 1). Where the inflated map does not join them either, `narrow` (the map inflated
    less: by more than the collision distance, less than the full inflation) may: a door
    narrower than twice the inflation that the robot still fits through, which the full
    inflation would leave the robot no way to (`info["narrow"]` is 1). Else the walls cut
    it off and the answer says so.

    With `narrow_seen` (what the scan sees on the map, inflated by the narrow radius; built
    only when asked for), a route the costmap's inflation cuts is first looked for on it: a
    gap beside a box in a corridor the robot fits through (a bag dropped in a school's
    corridor), which the map alone would plan straight through (`info["narrow_seen"]`)."""
    ends = (start, goal)
    if not all(math.isfinite(v) for v in (*start, *goal)):
        return plan_with_escape(planner, costmap, start, goal, timeout, escape, hard)

    def cut_off(cm: Costmap, hard_cells: NDArray[np.bool_] | None) -> bool | None:
        """True: both ends free (after escaping the inflation) but apart; None: an end is not."""
        s, g = (nearest_free(cm, p, escape, hard_cells) if escape > 0 else p for p in ends)
        if s is None or g is None or not (cm.is_free(*s) and cm.is_free(*g)):
            return None
        return not cm.joined(s, g)

    def joined_plan(cm: Costmap, hard_cells: NDArray[np.bool_] | None) -> Path | NoPath:
        out = plan_with_escape(planner, cm, start, goal, timeout, escape, hard_cells)
        if isinstance(out, NoPath) and fallback is not None:
            alt = plan_with_escape(fallback, cm, start, goal, fallback_timeout, escape, hard_cells)
            if isinstance(alt, Path):
                alt.info["fallback"] = 1.0
                return alt
        return out

    cut = cut_off(costmap, hard)
    if cut is False:
        return joined_plan(costmap, hard)
    if cut and narrow_seen is not None:
        seen = narrow_seen()
        if seen is not None and cut_off(seen, hard) is False:
            out = joined_plan(seen, hard)
            if isinstance(out, Path):
                out.info["narrow_seen"] = 1.0
                return out
    on_map = cut if static is None or static is costmap else cut_off(static, None)
    if cut and on_map is False:
        out = joined_plan(static, None)
        if isinstance(out, Path):
            out.info["static_map"] = 1.0
        return out
    # the map's own walls cut the ends off (or leave an end, in an alcove, no free cell)
    if on_map is not False and narrow is not None and cut_off(narrow, None) is False:
        out = joined_plan(narrow, None)
        if isinstance(out, Path):
            out.info["narrow"] = 1.0
        return out
    if cut is None:  # an end the planner names the reason for
        return plan_with_escape(planner, costmap, start, goal, timeout, escape, hard)
    r = costmap.cfg.inflation_radius
    return NoPath(
        f"no free cells join start ({start[0]:.2f}, {start[1]:.2f}) and goal "
        f"({goal[0]:.2f}, {goal[1]:.2f})" + (f" at inflation {r:.2f} m" if r > 0 else "")
    )
