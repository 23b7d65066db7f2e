"""Yielding to movers: wait where the robot is while a mover is about to cross the way ahead.

Why: in a passage too narrow to share (a corridor with a walker in it, an aisle with a
cart), the collision monitor can only squeeze the robot against the wall once the mover
is there, and the learned controller does not wait on its own. So the sub-goal manager
asks the robot to wait while both hold:
- the plan's next `ahead` metres come within `clearance` of a tracked mover's edge along
  its path over `horizon` seconds (its constant-velocity prediction), and
- where the robot stands is clear of every mover's path over twice that horizon, so that
  waiting there is safe (a mover coming at the robot is not waited for: the collision
  monitor deals with it).
A wait lasts at most `max_wait` seconds; then the robot goes on for as long before it may
wait again, so that a mover circling nearby cannot hold it for the whole episode.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass

from hybridnav.planning.obstacle_tracker import Track
from hybridnav.planning.planner import Point
from hybridnav.planning.subgoals import distance_to_polyline, segment_distance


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


@dataclass
class YieldRule:
    horizon: float = 0.0  # [s] how far ahead movers' paths are predicted (0: never wait)
    ahead: float = 2.0  # [m] of the plan ahead kept clear of them
    clearance: float = 0.35  # [m] from a mover's edge (the 0.2 m collision rule plus margin)
    max_wait: float = 8.0  # [s] the longest wait; then as long without one
    waiting_since: float | None = None
    free_until: float = -math.inf  # no wait before this sim time [s]

    def reset(self) -> None:
        self.waiting_since, self.free_until = None, -math.inf

    def way_crossed(self, way: list[Point], movers: Sequence[Track]) -> bool:
        """Some mover's path over the horizon comes within `clearance` of `way`."""
        for m in movers:
            a, b = swept(m, self.horizon)
            near = m.radius + self.clearance
            if len(way) == 1:
                if distance_to_polyline(way[0], [a, b]) < near:
                    return True
            elif any(segment_distance(p, q, a, b) < near for p, q in itertools.pairwise(way)):
                return True
        return False

    def safe_to_wait(self, robot: Point, movers: Sequence[Track]) -> bool:
        """No mover's path over twice the horizon comes within `clearance` of the robot."""
        return all(
            distance_to_polyline(robot, list(swept(m, 2 * self.horizon)))
            >= m.radius + self.clearance
            for m in movers
        )

    def should_wait(
        self, now: float, robot: Point, path: Sequence[Point], start: int, movers: Sequence[Track]
    ) -> bool:
        """Whether the robot should wait at sim time `now` [s] (and keep the wait's clock)."""
        if self.horizon <= 0 or not movers or now < self.free_until:
            self.waiting_since = None
            return False
        way = path_ahead(robot, path, start, self.ahead)
        wait = self.way_crossed(way, movers) and self.safe_to_wait(robot, movers)
        if not wait:
            self.waiting_since = None
            return False
        if self.waiting_since is None:
            self.waiting_since = now
        if now - self.waiting_since >= self.max_wait:
            self.waiting_since, self.free_until = None, now + self.max_wait
            return False
        return True
