"""Yielding to movers: wait where the robot is while a mover would meet it on the way ahead.

Why: in a passage too narrow to share (a corridor with a walker in it, an aisle with a
cart), the collision monitor can only squeeze the robot against the wall once the mover
is there, and the learned controller does not wait on its own. So the sub-goal manager
asks the robot to wait while both hold:
- driven along the plan at `speed`, the robot would come within `clearance` of a tracked
  mover's edge within `horizon` seconds, the mover at its tracked (constant) velocity: a
  meeting in space and time, not merely paths that cross; and, with a `room`, only where
  the meeting point is within `room` of a wall or still obstacle of the map (a passage
  too narrow to pass the mover in; in the open the collision monitor steers around it);
- where the robot stands is clear of every mover's path over twice that horizon by
  `wait_clearance` (the collision rule's 0.2 m and a little: a walker going by at that
  distance does not touch a robot that stands still), so that waiting there is safe (a
  mover coming at the robot is not waited for: the collision monitor deals with it).
A wait lasts at most `max_wait` seconds; then the robot goes on for as long before it may
wait again, so that a mover circling nearby cannot hold it for the whole episode.

Where the robot stands is in the mover's path (a walker coming down the corridor's middle,
which no mover here steps aside for), waiting there only gets it hit. With a
`refuge_radius` the robot then steps aside first (`refuge`): to the nearest spot, within
that length of way, that is `wall_margin` off the map's walls and safe to wait at, reached
along a way through cells `pass_margin` off the walls where no mover comes within
`wait_clearance` of the robot as it goes at `speed` (a wavefront over the map, each cell at
the time the robot would get there). The way may bend: back down the corridor and through
a side door, where the straight line to the spot would cross a wall; the sub-goal is the
farthest point of it the robot can drive to in a straight line. Once there it waits as
above. Found in the validation suite's corridors (suites/validation.yaml).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy import ndimage

from hybridnav.planning.obstacle_tracker import Track
from hybridnav.planning.planner import Point
from hybridnav.planning.wall_distance import WallDistance


def path_ahead(robot: Point, path: Sequence[Point], start: int, length: float) -> list[Point]:
    """The robot's position, then `path` from waypoint `start` on, cut at `length` metres."""
    out, left = [robot], length
    for p in path[start:]:
        step = math.dist(out[-1], p)
        if step >= left:
            f = left / step if step > 0 else 0.0
            out.append((out[-1][0] + f * (p[0] - out[-1][0]), out[-1][1] + f * (p[1] - out[-1][1])))
            break
        out.append(p)
        left -= step
    return out


def swept(m: Track, horizon: float) -> tuple[Point, Point]:
    """The segment a mover covers over `horizon` seconds at its tracked velocity."""
    return (m.x, m.y), (m.x + m.vx * horizon, m.y + m.vy * horizon)


def along(way: list[Point], distances: np.ndarray) -> np.ndarray:
    """Points (N, 2) at those distances along the polyline `way` (held at its end)."""
    pts = np.asarray(way, float)
    seg = np.hypot(*np.diff(pts, axis=0).T) if len(pts) > 1 else np.zeros(0)
    cum = np.concatenate(([0.0], np.cumsum(seg)))
    d = np.clip(distances, 0.0, cum[-1])
    return np.column_stack((np.interp(d, cum, pts[:, 0]), np.interp(d, cum, pts[:, 1])))


def distance_to_segment(xs: NDArray, ys: NDArray, a: Point, b: Point) -> NDArray:
    """The distance from each point (xs, ys) to the segment a-b."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    len2 = dx * dx + dy * dy
    t = np.zeros_like(xs) if len2 == 0 else ((xs - a[0]) * dx + (ys - a[1]) * dy) / len2
    t = np.clip(t, 0.0, 1.0)
    return np.hypot(xs - (a[0] + t * dx), ys - (a[1] + t * dy))


EIGHT = np.ones((3, 3), bool)  # a wavefront step: to any of the 8 neighbouring cells


@dataclass
class YieldRule:
    horizon: float = 0.0  # [s] how far ahead meetings with movers are foreseen (0: never wait)
    speed: float = 0.4  # [m/s] the robot's assumed progress along the plan
    clearance: float = 0.3  # [m] from a mover's edge (the 0.2 m collision rule plus margin)
    wait_clearance: float = 0.25  # [m] from a mover's edge to where the robot waits
    max_wait: float = 10.0  # [s] the longest wait; then as long without one
    room: float = 0.0  # [m] wait only for a meeting this near a wall (0: anywhere)
    refuge_radius: float = 0.0  # [m] step aside to a safe spot this near (0: never)
    wall_margin: float = 0.3  # [m] a refuge's least distance to a wall of the map
    pass_margin: float = 0.25  # [m] the least distance to a wall on the way to a refuge
    step: float = 0.1  # [s] time resolution of the check
    waiting_since: float | None = None
    free_until: float = -math.inf  # no wait before this sim time [s]
    refuge: Point | None = None  # where the robot heads for now, while it steps aside
    route: list[Point] | None = None  # the way to the refuge's spot (its last point)

    def reset(self) -> None:
        self.waiting_since, self.free_until = None, -math.inf
        self.refuge = self.route = None

    def would_meet(
        self, way: list[Point], movers: Sequence[Track], walls: WallDistance | None = None
    ) -> bool:
        """Driven along `way` at `speed`, the robot comes within `clearance` of a mover's
        edge within the horizon (with `walls` and a `room`: at a point that near a wall)."""
        t = np.arange(0.0, self.horizon + 1e-9, self.step)
        robot = along(way, self.speed * t)
        for m in movers:
            mover = np.column_stack((m.x + m.vx * t, m.y + m.vy * t))
            gap = np.hypot(*(robot - mover).T)
            k = int(np.argmin(gap))
            if gap[k] >= m.radius + self.clearance:
                continue
            if walls is None or self.room <= 0 or walls(*robot[k]) < self.room:
                return True
        return False

    def safe_to_wait(self, robot: Point, movers: Sequence[Track]) -> bool:
        """No mover's path over twice the horizon comes within `wait_clearance` of the robot."""
        return bool(self.off_paths(np.array([robot[0]]), np.array([robot[1]]), movers)[0])

    def off_paths(self, xs: NDArray, ys: NDArray, movers: Sequence[Track]) -> NDArray:
        """Per point (xs, ys): safe to wait at, as `safe_to_wait` says of one."""
        ok = np.ones(np.shape(xs), bool)
        for m in movers:
            a, b = swept(m, 2 * self.horizon)
            ok &= distance_to_segment(xs, ys, a, b) >= m.radius + self.wait_clearance
        return ok

    def clear_at(self, xs: NDArray, ys: NDArray, t: NDArray | float, movers: Sequence[Track]):
        """Per point (xs, ys), reached at time(s) `t` [s]: every mover at its tracked velocity
        is then at least `wait_clearance` from it."""
        ok = np.ones(np.shape(xs), bool)
        for m in movers:
            gap = np.hypot(xs - (m.x + m.vx * t), ys - (m.y + m.vy * t))
            ok &= gap >= m.radius + self.wait_clearance
        return ok

    def way_is_safe(self, way: list[Point], movers: Sequence[Track]) -> bool:
        """Driven along `way` at `speed`, the robot keeps `wait_clearance` from every
        mover's edge."""
        pts = np.asarray(way, float)
        length = float(np.hypot(*np.diff(pts, axis=0).T).sum()) if len(pts) > 1 else 0.0
        t = np.arange(0.0, length / self.speed + self.step, self.step)
        at = along(way, self.speed * t)
        return bool(self.clear_at(at[:, 0], at[:, 1], t, movers).all())

    def find_route(
        self, robot: Point, movers: Sequence[Track], walls: WallDistance
    ) -> list[Point] | None:
        """The way (robot first) to the nearest spot to step aside to (see the module's
        docstring), or None: a wavefront from the robot's cell over the cells `pass_margin`
        off the walls, within `refuge_radius`, each reached at the time the robot would be
        there and dropped where a mover would then be within `wait_clearance` of it."""
        g, res = walls.grid, walls.grid.resolution
        row, col = g.cell_of(*robot)
        if not g.contains(row, col):
            return None
        k = math.ceil(self.refuge_radius / res)
        r0, c0 = max(row - k, 0), max(col - k, 0)
        field = walls.field[r0 : row + k + 1, c0 : col + k + 1]
        rows, cols = np.mgrid[r0 : r0 + field.shape[0], c0 : c0 + field.shape[1]]
        xs, ys = g.origin[0] + (cols + 0.5) * res, g.origin[1] + (rows + 0.5) * res
        passable = field >= self.pass_margin
        settle = (field >= self.wall_margin) & self.off_paths(xs, ys, movers)
        reached = np.full(field.shape, -1, np.int32)
        front = np.zeros(field.shape, bool)
        front[row - r0, col - c0] = True
        reached[front] = 0
        for i in range(1, k + 1):
            front = ndimage.binary_dilation(front, EIGHT) & passable & (reached < 0)
            front &= self.clear_at(xs, ys, i * res / self.speed, movers)
            if not front.any():
                return None
            reached[front] = i
            spots = np.argwhere(front & settle)
            if len(spots):
                return self._way_back(reached, spots[0], xs, ys, robot)
        return None

    @staticmethod
    def _way_back(reached: NDArray, cell: NDArray, xs: NDArray, ys: NDArray, robot: Point):
        """From `cell` back to the wavefront's start, one step down in arrival at a time."""
        way = []
        r, c = int(cell[0]), int(cell[1])
        while reached[r, c] > 0:
            way.append((float(xs[r, c]), float(ys[r, c])))
            i = reached[r, c]
            r, c = next(
                (r + dr, c + dc)
                for dr in (-1, 0, 1)
                for dc in (-1, 0, 1)
                if 0 <= r + dr < reached.shape[0]
                and 0 <= c + dc < reached.shape[1]
                and reached[r + dr, c + dc] == i - 1
            )
        return [robot, *reversed(way)]

    def heading_for(self, robot: Point, walls: WallDistance) -> Point | None:
        """The farthest point of the route the robot reaches in a straight line, keeping
        `pass_margin` off the walls (or what it has where it stands)."""
        if not self.route:
            return None
        way = self.route
        near = min(range(len(way)), key=lambda i: math.dist(robot, way[i]))
        self.route = way = [robot, *way[near + 1 :]] if near < len(way) - 1 else [robot, way[-1]]
        margin = min(self.pass_margin, walls(*robot))
        best = way[1]
        for p in way[1:]:
            d = math.dist(robot, p)
            line = along([robot, p], np.arange(0.05, d + 1e-9, 0.05))
            if len(line) and walls.at(line).min() < margin:
                break
            best = p
        return best

    def should_wait(
        self,
        now: float,
        robot: Point,
        path: Sequence[Point],
        start: int,
        movers: Sequence[Track],
        walls: WallDistance | None = None,
    ) -> bool:
        """Whether the robot should yield at sim time `now` [s] (and keep the wait's clock):
        wait where it stands, or, while `refuge` is set, go there first."""
        if self.horizon <= 0 or not movers or now < self.free_until:
            self.waiting_since, self.refuge, self.route = None, None, None
            return False
        way = path_ahead(robot, path, start, self.speed * self.horizon)
        if not self.would_meet(way, movers, walls):
            self.waiting_since, self.refuge, self.route = None, None, None
            return False
        if self.safe_to_wait(robot, movers):
            self.refuge = self.route = None  # safe here (on the way to a refuge, too): wait
        elif self.refuge_radius > 0 and walls is not None:
            if self.route is not None:
                self.refuge = self.heading_for(robot, walls)
            if not (
                self.route
                and self.safe_to_wait(self.route[-1], movers)
                and self.way_is_safe(self.route, movers)
            ):
                self.route = self.find_route(robot, movers, walls)
                self.refuge = self.heading_for(robot, walls)
            if self.refuge is None:
                self.waiting_since = None
                return False
        else:
            self.waiting_since, self.refuge, self.route = None, None, None
            return False
        if self.waiting_since is None:
            self.waiting_since = now
        if now - self.waiting_since >= self.max_wait:
            self.waiting_since, self.free_until = None, now + self.max_wait
            self.refuge = self.route = None
            return False
        return True
