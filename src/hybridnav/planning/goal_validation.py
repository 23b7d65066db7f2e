"""Is a navigation goal one the stack can take? And how far is it along the plan?

A navigator refuses a goal it cannot reach before the robot moves (Nav2's planner answers
GOAL_OUTSIDE_MAP, GOAL_OCCUPIED): not finite, outside the map, or in an occupied cell or
closer to one than the robot's radius. `path_remaining` is the feedback's
`distance_remaining`: the length of the plan from the robot's nearest point on it.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence

import numpy as np

from hybridnav.planning.subgoals import nearest_on_segment
from hybridnav.world.occupancy import Grid

Point = tuple[float, float]
OCCUPIED = 50  # map_server's occupied_thresh 0.65 reads as 65; ours marks 100


def goal_problem(grid: Grid, x: float, y: float, clearance: float) -> str | None:
    """Why (x, y) cannot be a goal on `grid`, or None when it can."""
    if not (math.isfinite(x) and math.isfinite(y)):
        return f"goal ({x}, {y}) is not finite"
    row, col = grid.cell_of(x, y)
    if not (0 <= row < grid.height and 0 <= col < grid.width):
        x0, y0 = grid.origin
        x1, y1 = x0 + grid.width * grid.resolution, y0 + grid.height * grid.resolution
        return (
            f"goal ({x:.2f}, {y:.2f}) is outside the map "
            f"[{x0:.2f}, {x1:.2f}] x [{y0:.2f}, {y1:.2f}]"
        )
    r = math.ceil(clearance / grid.resolution)
    r0, c0 = max(row - r, 0), max(col - r, 0)
    window = grid.data[r0 : row + r + 1, c0 : col + r + 1]
    occupied = np.argwhere(window >= OCCUPIED)
    if len(occupied):
        offsets = (occupied + np.array([r0 - row, c0 - col])) * grid.resolution
        d = float(np.hypot(offsets[:, 0], offsets[:, 1]).min())
        if d <= clearance:
            what = "in an obstacle" if d == 0 else f"{d:.2f} m from an obstacle"
            return (
                f"goal ({x:.2f}, {y:.2f}) is {what} of the map (the robot needs "
                f"{clearance:.2f} m around it)"
            )
    return None


def path_remaining(points: Sequence[Point], p: Point) -> float:
    """Length of the polyline `points` from the point on it nearest `p` to its end."""
    if not points:
        return math.nan
    if len(points) == 1:
        return math.dist(p, points[0])
    best, best_rest = math.inf, 0.0
    seg = list(itertools.pairwise(points))
    tail = [0.0] * (len(seg) + 1)  # tail[i]: length from points[i] to the end
    for i in range(len(seg) - 1, -1, -1):
        tail[i] = tail[i + 1] + math.dist(*seg[i])
    for i, (a, b) in enumerate(seg):
        q = nearest_on_segment(p, a, b)
        d = math.dist(p, q)
        if d < best:
            best, best_rest = d, math.dist(q, b) + tail[i + 1]
    return best + best_rest
