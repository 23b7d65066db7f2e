"""Sub-goal selection along a plan, and the triggers that call for a new plan.

The sub-goal is the farthest waypoint within `lookahead` of the robot that is in
line of sight on the costmap; waypoints behind the robot's progress are never
chosen again; the final goal comes last. With a `mover_horizon`, a waypoint is also
passed over when the segment to it comes within `mover_clearance` of where a tracked
moving obstacle will be within that horizon (its swept path at constant velocity), so
the robot is not sent across a mover's way; when no waypoint is clear of every mover,
the choice by line of sight alone stands. Re-plan triggers (paper section 3.5):
the robot strays more than `max_deviation` from the path, the remaining path is
blocked on the costmap, a new goal, or a new episode.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass, field

from hybridnav.planning.costmap import Costmap
from hybridnav.planning.obstacle_tracker import Track
from hybridnav.planning.planner import Point


@dataclass
class SubGoal:
    target: Point
    index: int
    count: int
    is_final: bool
    held_back: bool = False  # a nearer waypoint than line of sight allows: a mover's way


def nearest_on_segment(p: Point, a: Point, b: Point) -> Point:
    """The point of segment a-b nearest p."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    len2 = dx * dx + dy * dy
    t = 0.0 if len2 == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2))
    return a[0] + t * dx, a[1] + t * dy


def distance_to_polyline(p: Point, points: list[Point]) -> float:
    if len(points) == 1:
        return math.dist(p, points[0])
    return min(math.dist(p, nearest_on_segment(p, a, b)) for a, b in itertools.pairwise(points))


def segment_distance(a: Point, b: Point, c: Point, d: Point) -> float:
    """The least distance between segments ab and cd."""

    def cross(o: Point, p: Point, q: Point) -> float:
        return (p[0] - o[0]) * (q[1] - o[1]) - (p[1] - o[1]) * (q[0] - o[0])

    d1, d2, d3, d4 = cross(c, d, a), cross(c, d, b), cross(a, b, c), cross(a, b, d)
    if d1 * d2 < 0 and d3 * d4 < 0:
        return 0.0  # they cross
    return min(distance_to_polyline(a, [c, d]), distance_to_polyline(b, [c, d]),
               distance_to_polyline(c, [a, b]), distance_to_polyline(d, [a, b]))  # fmt: skip


@dataclass
class SubGoalSelector:
    lookahead: float = 1.5
    reached: float = 0.3  # a waypoint this close counts as passed
    mover_horizon: float = 0.0  # [s] how far ahead movers' paths are kept clear (0: off)
    mover_clearance: float = 0.3  # [m] from a mover's edge along its swept path
    path: list[Point] = field(default_factory=list)
    progress: int = 0  # index of the first waypoint not yet passed

    def set_path(self, points: list[Point]) -> None:
        self.path, self.progress = list(points), 0

    def select(
        self, robot: Point, costmap: Costmap | None = None, movers: Sequence[Track] = ()
    ) -> SubGoal | None:
        if not self.path:
            return None
        n = len(self.path)
        # advance past waypoints the robot has reached
        while self.progress < n - 1 and math.dist(robot, self.path[self.progress]) < self.reached:
            self.progress += 1
        # the nearest waypoint at or after progress also counts as passed
        near = min(range(self.progress, n), key=lambda i: math.dist(robot, self.path[i]))
        self.progress = max(self.progress, near)
        best, clear = self.progress, None  # clear: the farthest clear of movers' paths too
        for i in range(self.progress, n):
            if math.dist(robot, self.path[i]) > self.lookahead:
                break
            if costmap is None or costmap.segment_free(*robot, *self.path[i]):
                best = i
                if self.clear_of_movers(robot, self.path[i], movers):
                    clear = i
        held_back = clear is not None and clear < best
        if clear is not None:
            best = clear
        return SubGoal(self.path[best], best, n, best == n - 1, held_back)

    def clear_of_movers(self, robot: Point, target: Point, movers: Sequence[Track]) -> bool:
        """The segment robot -> target keeps `mover_clearance` from each mover's swept path
        over `mover_horizon`."""
        h = self.mover_horizon
        if h <= 0:
            return True
        return all(
            segment_distance(robot, target, (m.x, m.y), (m.x + m.vx * h, m.y + m.vy * h))
            >= m.radius + self.mover_clearance
            for m in movers
        )


@dataclass
class ReplanTriggers:
    max_deviation: float = 0.5
    # only segments starting this close to the robot are checked for blocking: what the scan
    # marks is within its range, so farther segments were checked when they were in reach
    # (None: the whole remaining path)
    check_radius: float | None = None
    interval: float = 0.0  # least time [s] between two re-plans (`due` waits that long)

    def due(
        self,
        robot: Point,
        path: list[Point],
        progress: int,
        costmap: Costmap | None,
        since_last: float,
    ) -> tuple[str | None, int]:
        """The reason to re-plan now (None: not yet `interval` after the last request, or
        no trigger fires) and the progress along `path`, advanced to the nearest waypoint."""
        if since_last < self.interval:
            return None, progress
        if path:
            near = min(range(progress, len(path)), key=lambda i: math.dist(robot, path[i]))
            progress = max(progress, near)
        return self.check(robot, path, progress, costmap), progress

    def check(
        self, robot: Point, path: list[Point], progress: int, costmap: Costmap | None
    ) -> str | None:
        """The reason to re-plan now, or None."""
        if not path:
            return "no plan"
        remaining = path[max(progress - 1, 0) :]
        if distance_to_polyline(robot, remaining) > self.max_deviation:
            return f"deviation above {self.max_deviation:.2f} m"
        if costmap is not None:
            mask = costmap.obstructed()
            for a, b in itertools.pairwise(remaining):
                if self.check_radius is not None and math.dist(robot, a) > self.check_radius:
                    break
                if not costmap.segment_free(*a, *b, mask=mask):
                    return "remaining path blocked"
        return None
