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
`refuge_radius` the robot then steps aside first (`refuge`): to the nearest spot within
that radius that is `wall_margin` off the map's walls, reached by a straight line along
which no mover comes within `wait_clearance` of it, and safe to wait at; once there it
waits as above. Found in the validation suite's corridors (suites/validation.yaml).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from hybridnav.planning.obstacle_tracker import Track
from hybridnav.planning.planner import Point
from hybridnav.planning.subgoals import distance_to_polyline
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
    step: float = 0.1  # [s] time resolution of the check
    waiting_since: float | None = None
    free_until: float = -math.inf  # no wait before this sim time [s]
    refuge: Point | None = None  # where the robot steps aside to, while it does

    def reset(self) -> None:
        self.waiting_since, self.free_until, self.refuge = None, -math.inf, None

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
        return all(
            distance_to_polyline(robot, list(swept(m, 2 * self.horizon)))
            >= m.radius + self.wait_clearance
            for m in movers
        )

    def reachable_safely(self, robot: Point, spot: Point, movers: Sequence[Track]) -> bool:
        """Driven straight to `spot` at `speed`, the robot keeps `wait_clearance` from every
        mover's edge on the way."""
        d = math.dist(robot, spot)
        t = np.arange(0.0, d / self.speed + self.step, self.step)
        way = along([robot, spot], self.speed * t)
        return all(
            np.hypot(way[:, 0] - (m.x + m.vx * t), way[:, 1] - (m.y + m.vy * t)).min()
            >= m.radius + self.wait_clearance
            for m in movers
        )

    def find_refuge(
        self, robot: Point, movers: Sequence[Track], walls: WallDistance
    ) -> Point | None:
        """The nearest spot within `refuge_radius` to step aside to (see the module's docstring),
        or None. Candidates: rings 0.1 m apart, 24 bearings each."""
        for r in np.arange(0.2, self.refuge_radius + 1e-9, 0.1):
            for a in np.linspace(-math.pi, math.pi, 24, endpoint=False):
                spot = (robot[0] + r * math.cos(a), robot[1] + r * math.sin(a))
                line = along([robot, spot], np.arange(0.0, r + 1e-9, 0.05))
                if (
                    walls.at(line[1:]).min() >= self.wall_margin
                    and self.safe_to_wait(spot, movers)
                    and self.reachable_safely(robot, spot, movers)
                ):
                    return spot
        return None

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
            self.waiting_since, self.refuge = None, None
            return False
        way = path_ahead(robot, path, start, self.speed * self.horizon)
        if not self.would_meet(way, movers, walls):
            self.waiting_since, self.refuge = None, None
            return False
        if self.safe_to_wait(robot, movers):
            self.refuge = None  # safe here (on the way to a refuge, too): wait here
        elif self.refuge_radius > 0 and walls is not None:
            if self.refuge is None or not (
                self.safe_to_wait(self.refuge, movers)
                and self.reachable_safely(robot, self.refuge, movers)
            ):
                self.refuge = self.find_refuge(robot, movers, walls)
            if self.refuge is None:
                self.waiting_since = None
                return False
        else:
            self.waiting_since, self.refuge = None, None
            return False
        if self.waiting_since is None:
            self.waiting_since = now
        if now - self.waiting_since >= self.max_wait:
            self.waiting_since, self.free_until, self.refuge = None, now + self.max_wait, None
            return False
        return True
