"""Grid A*: 8-connected, octile heuristic, on the inflated costmap's free cells."""

from __future__ import annotations

import heapq
import math
import time

from hybridnav.planning.costmap import Costmap
from hybridnav.planning.planner import NoPath, Path, Point, check_request

SQRT2 = math.sqrt(2.0)
MOVES = [
    (-1, 0, 1.0),
    (1, 0, 1.0),
    (0, -1, 1.0),
    (0, 1, 1.0),
    (-1, -1, SQRT2),
    (-1, 1, SQRT2),
    (1, -1, SQRT2),
    (1, 1, SQRT2),
]


def octile(dr: int, dc: int) -> float:
    a, b = abs(dr), abs(dc)
    return max(a, b) + (SQRT2 - 1.0) * min(a, b)


def grid_astar(
    blocked, start: tuple[int, int], goal: tuple[int, int], deadline: float
) -> list[tuple[int, int]] | None:
    """Shortest 8-connected cell path (no corner cutting past blocked cells), or None."""
    h, w = blocked.shape
    free = (~blocked).tolist()
    g = {start: 0.0}
    parent: dict[tuple[int, int], tuple[int, int]] = {}
    heap = [(octile(goal[0] - start[0], goal[1] - start[1]), 0.0, start)]
    closed = set()
    n = 0
    while heap:
        _, gc, cur = heapq.heappop(heap)
        if cur in closed:
            continue
        if cur == goal:
            path = [cur]
            while path[-1] in parent:
                path.append(parent[path[-1]])
            return path[::-1]
        closed.add(cur)
        n += 1
        if n % 4096 == 0 and time.perf_counter() > deadline:
            return None
        r, c = cur
        for dr, dc, cost in MOVES:
            nr, nc = r + dr, c + dc
            if not (0 <= nr < h and 0 <= nc < w) or not free[nr][nc]:
                continue
            if dr and dc and not (free[r + dr][c] and free[r][c + dc]):
                continue
            ng = gc + cost
            if ng < g.get((nr, nc), math.inf):
                g[(nr, nc)] = ng
                parent[(nr, nc)] = cur
                heapq.heappush(heap, (ng + octile(goal[0] - nr, goal[1] - nc), ng, (nr, nc)))
    return None


class AStarPlanner:
    name = "astar"

    def plan(self, costmap: Costmap, start: Point, goal: Point, timeout: float) -> Path | NoPath:
        t0 = time.perf_counter()
        bad = check_request(costmap, start, goal)
        if bad is not None:
            return bad
        grid = costmap.static
        cells = grid_astar(
            costmap.blocked(), grid.cell_of(*start), grid.cell_of(*goal), t0 + timeout
        )
        dt = time.perf_counter() - t0
        if cells is None:
            reason = "timeout" if dt >= timeout else "no path"
            return NoPath(f"A*: {reason} from {start} to {goal} after {dt * 1e3:.1f} ms", dt)
        pts = [start] + [grid.center_of(r, c) for r, c in cells[1:-1]] + [goal]
        return Path(pts, dt, self.name, {"expanded_cells": float(len(cells))})
