"""RRT, RRT-Connect, RRT* and PRM on the real OMPL bindings (2.x), in R^2 over the costmap.

OMPL's split is kept: a state space (R^2 bounded by the map), a validity checker
(a free cell of the inflated costmap), a problem (start, goal) and a planner.
Solutions are shortcut on the costmap and resampled to a waypoint spacing.

Partial reuse (RRT, `reuse_tree=True`), for re-plans to the same goal:
1. the last solution (a branch of the tree) is kept. Its part ahead of the robot
   that is still free is reused as it is; only where an obstacle now blocks it is a
   detour planned, between the last free waypoint before the block and the first
   after it: a small query instead of the whole route;
2. if that fails, the tree itself, grown from the goal, is extended: a robot that
   moved only has to connect to it. Tree edges are not re-checked; the returned
   path is, and an invalid one drops the tree and plans from scratch.
"""

from __future__ import annotations

import atexit
import math
import os
import time

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou
from scipy import ndimage

from hybridnav.planning.costmap import Costmap
from hybridnav.planning.planner import (
    NoPath,
    Path,
    Point,
    check_request,
    path_is_free,
    resample,
    shortcut,
)

ou.setLogLevel(ou.LogLevel.LOG_WARN)  # OMPL's Info: lines are not for users


def _silence_nanobind_leak_report() -> None:
    # nanobind lists OMPL objects still alive at interpreter exit on stderr; they are not
    # leaks of ours (the process is ending) and only confuse users. atexit runs after any
    # traceback has been printed, so real errors still show.
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, 2)
    except OSError:
        pass


atexit.register(_silence_nanobind_leak_report)

ALGORITHMS = {"rrt": og.RRT, "rrtconnect": og.RRTConnect, "rrtstar": og.RRTstar, "prm": og.PRM}


class OmplPlanner:
    DETOUR_MARGIN = 1.0  # [m] around a detour's ends: where its first search samples
    DETOUR_LOCAL_TIMEOUT = 0.05  # [s] for that search before the whole map is searched
    ANYTIME_SHARE = 0.8  # of the timeout for an anytime planner's first solve

    def __init__(
        self,
        algorithm: str = "rrt",
        step_range: float = 0.5,
        waypoint_spacing: float = 0.25,
        reuse_tree: bool = False,
        simplify: bool = True,
        repair_path: bool = True,
    ) -> None:
        if algorithm not in ALGORITHMS:
            raise ValueError(f"unknown OMPL algorithm {algorithm!r}; one of {sorted(ALGORITHMS)}")
        self.name = algorithm
        self.step_range, self.spacing = step_range, waypoint_spacing
        self.reuse_tree = reuse_tree and algorithm == "rrt"
        self.simplify = simplify
        self.repair_path = repair_path and self.reuse_tree
        self._free: list[list[bool]] = []
        self._geom: tuple[float, float, float, int, int] = (0.0, 0.0, 1.0, 0, 0)
        self._ss: og.SimpleSetup | None = None
        self._key: tuple[object, ...] | None = None
        self._tree_goal: Point | None = None
        self._last: tuple[Point, list[Point]] | None = None  # (goal, path) of the last plan

    def reseed(self, seed: int) -> None:
        """Start afresh with OMPL's random numbers seeded by `seed`: the same queries then give
        the same paths. OMPL seeds each planner's generator when the planner is made, from
        one process-wide seed, so the kept problem, tree and path are dropped too."""
        level = ou.getLogLevel()
        ou.setLogLevel(ou.LogLevel.LOG_NONE)  # "changing seed now ..." is what we mean
        try:
            ou.RNG.setSeed(int(seed) % (2**32 - 1) + 1)  # OMPL takes a non-zero 32-bit seed
        finally:
            ou.setLogLevel(level)
        self._ss, self._key, self._tree_goal, self._last = None, None, None, None

    # -- the validity checker reads the costmap through plain lists: ~0.5 us a call ---------
    def _load(self, costmap: Costmap, ends: tuple[Point, ...]) -> None:
        # OMPL checks motions at a quarter cell against the blocked cells grown by one
        # cell, so no segment it accepts can cross a blocked cell of the costmap itself;
        # the start and goal keep their own neighbourhoods as the costmap has them.
        blocked = costmap.blocked()
        grown = ndimage.binary_dilation(blocked, np.ones((3, 3), bool))
        for x, y in ends:
            r, c = costmap.static.cell_of(x, y)
            sl = (slice(max(r - 2, 0), r + 3), slice(max(c - 2, 0), c + 3))
            grown[sl] = blocked[sl]
        self._free = (~grown).tolist()
        ox, oy = costmap.origin
        h, w = costmap.static.data.shape
        self._geom = (ox, oy, costmap.resolution, h, w)

    def _valid(self, state) -> bool:
        ox, oy, res, h, w = self._geom
        r, c = int((state[1] - oy) / res), int((state[0] - ox) / res)
        return 0 <= r < h and 0 <= c < w and self._free[r][c]

    def _setup(
        self, costmap: Costmap, box: tuple[float, float, float, float] | None = None
    ) -> og.SimpleSetup:
        """A problem over the whole map, or over `box` = (x0, x1, y0, y1) clipped to it."""
        space = ob.RealVectorStateSpace(2)
        ox, oy = costmap.origin
        h, w = costmap.static.data.shape
        x0, x1 = ox, ox + w * costmap.resolution
        y0, y1 = oy, oy + h * costmap.resolution
        if box is not None:
            x0, x1 = max(x0, box[0]), min(x1, box[1])
            y0, y1 = max(y0, box[2]), min(y1, box[3])
        bounds = ob.RealVectorBounds(2)
        bounds.setLow(0, x0)
        bounds.setHigh(0, x1)
        bounds.setLow(1, y0)
        bounds.setHigh(1, y1)
        space.setBounds(bounds)
        ss = og.SimpleSetup(space)
        ss.setStateValidityChecker(self._valid)
        si = ss.getSpaceInformation()
        si.setStateValidityCheckingResolution(costmap.resolution / 4 / space.getMaximumExtent())
        planner = ALGORITHMS[self.name](si)
        if hasattr(planner, "setRange"):
            planner.setRange(self.step_range)
        ss.setPlanner(planner)
        self._space = space
        return ss

    def _state(self, p: Point):
        s = self._space.allocState()
        s[0], s[1] = float(p[0]), float(p[1])
        return s

    def _solve(
        self, ss: og.SimpleSetup, root: Point, target: Point, timeout: float, keep_tree: bool
    ) -> list[Point] | None:
        if keep_tree:
            ss.getProblemDefinition().clearSolutionPaths()
            ss.setGoalState(self._state(target))
        else:
            ss.clear()
            ss.setStartAndGoalStates(self._state(root), self._state(target))
        status = ss.solve(timeout)
        if status.getStatus() != ob.PlannerStatus.EXACT_SOLUTION:
            return None
        path = ss.getSolutionPath()
        return [(path.getState(i)[0], path.getState(i)[1]) for i in range(path.getStateCount())]

    def plan(self, costmap: Costmap, start: Point, goal: Point, timeout: float) -> Path | NoPath:
        t0 = time.perf_counter()
        bad = check_request(costmap, start, goal)
        if bad is not None:
            return bad
        if self.repair_path and self._last is not None and self._last[0] == goal:
            repaired = self._repair(costmap, start, self._last[1], timeout)
            if repaired is not None:
                return self._finish(costmap, repaired, start, goal, t0, "path_reused")
        self._load(costmap, (start, goal))
        key = (costmap.origin, costmap.static.data.shape, costmap.resolution)
        if self._ss is None or self._key != key:
            self._ss, self._key, self._tree_goal = self._setup(costmap), key, None
        # with reuse the tree is rooted at the goal and the robot's position is the target,
        # so a robot that moved only has to connect to the existing tree
        root, target = (goal, start) if self.reuse_tree else (start, goal)
        keep = self.reuse_tree and self._tree_goal == goal
        self._tree_goal = goal if self.reuse_tree else None
        # an anytime planner (RRT*) spends its whole budget improving: keep a fifth of it for
        # the exact check's rare re-plan, so a solvable query never ends without a path
        # `timeout` is the whole query's budget: what a failed repair spent is gone
        left = timeout - (time.perf_counter() - t0)
        if left <= 0:
            dt = time.perf_counter() - t0
            return NoPath(f"{self.name}: no path within the timeout ({dt * 1e3:.1f} ms)", dt)
        budget = left * (self.ANYTIME_SHARE if self.name == "rrtstar" else 1.0)
        pts = self._solve(self._ss, root, target, budget, keep_tree=keep)
        reused = keep and pts is not None
        # a stale tree (an obstacle appeared on it) or a corner clipped near the ends: the
        # exact costmap check rejects the path and the planner starts afresh while time is left
        while pts is not None and not path_is_free(costmap, pts):
            left = timeout - (time.perf_counter() - t0)
            if left <= 0:
                pts = None
                break
            pts = self._solve(self._ss, root, target, left, keep_tree=False)
            reused = False
        if pts is not None and self.reuse_tree:
            pts = pts[::-1]
        dt = time.perf_counter() - t0
        if pts is None:
            reason = "no path within the timeout" if dt >= timeout * 0.99 else "no path"
            return NoPath(f"{self.name}: {reason} from {start} to {goal} ({dt * 1e3:.1f} ms)", dt)
        return self._finish(costmap, pts, start, goal, t0, "tree_reused" if reused else "scratch")

    def _finish(
        self, costmap: Costmap, pts: list[Point], start: Point, goal: Point, t0: float, how: str
    ) -> Path:
        pts[0], pts[-1] = tuple(start), tuple(goal)
        # a repaired path is already short-cut except for its detour, which _repair did
        simplify = self.simplify and how != "path_reused"
        final = resample(shortcut(costmap, pts) if simplify else pts, self.spacing)
        if path_is_free(costmap, final):  # else keep the checked raw path: never a collision
            pts = final
        self._last = (goal, pts) if self.reuse_tree else None
        dt = time.perf_counter() - t0
        info = {k: float(k == how) for k in ("path_reused", "tree_reused", "scratch")}
        return Path(pts, dt, self.name, info)

    def _repair(
        self, costmap: Costmap, robot: Point, old: list[Point], timeout: float
    ) -> list[Point] | None:
        """The old path from the robot on, with a detour around what now blocks it (None: no
        repair possible; plan afresh)."""
        near = min(range(len(old)), key=lambda i: math.dist(robot, old[i]))
        pts = [robot, *old[near + 1 :]] if near + 1 < len(old) else [robot, old[-1]]
        blocked = [j for j in range(len(pts) - 1) if not costmap.segment_free(*pts[j], *pts[j + 1])]
        if not blocked:
            return pts
        a, b = blocked[0], blocked[-1] + 1
        while a > 0 and not costmap.is_free(*pts[a]):
            a -= 1
        while b < len(pts) - 1 and not costmap.is_free(*pts[b]):
            b += 1
        if not (costmap.is_free(*pts[a]) and costmap.is_free(*pts[b])):
            return None
        self._load(costmap, (pts[a], pts[b]))
        # a detour is a small problem: sample near it first (an RRT over the whole map would
        # mostly grow where the detour is not), then over the whole map
        t0 = time.perf_counter()
        (ax, ay), (bx, by) = pts[a], pts[b]
        for margin in (self.DETOUR_MARGIN, None):
            left = timeout - (time.perf_counter() - t0)
            if left <= 0:
                return None
            box = None
            if margin is not None:
                box = (min(ax, bx) - margin, max(ax, bx) + margin,
                       min(ay, by) - margin, max(ay, by) + margin)  # fmt: skip
            ss = self._setup(costmap, box)
            budget = min(left, self.DETOUR_LOCAL_TIMEOUT) if margin is not None else left
            detour = self._solve(ss, pts[a], pts[b], budget, keep_tree=False)
            if detour is not None and path_is_free(costmap, detour):
                detour = shortcut(costmap, detour) if self.simplify else detour
                return [*pts[:a], *detour, *pts[b + 1 :]]
        return None
