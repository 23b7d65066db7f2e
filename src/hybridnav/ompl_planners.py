"""RRT, RRT-Connect, RRT* and PRM on the real OMPL bindings (2.x), in R^2 over the costmap.

OMPL's split is kept: a state space (R^2 bounded by the map), a validity checker
(a free cell of the inflated costmap), a problem (start, goal) and a planner.
Solutions are shortcut on the costmap and resampled to a waypoint spacing.

Partial tree reuse (RRT, `reuse_tree=True`): the tree is grown from the goal, so
a re-plan after the robot moved only has to connect the robot's new position to
the existing tree. When an obstacle appeared, tree edges are not re-checked;
the returned path is, and an invalid one drops the tree and plans from scratch.
"""

from __future__ import annotations

import atexit
import os
import time

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou
from scipy import ndimage

from hybridnav.costmap import Costmap
from hybridnav.planning import NoPath, Path, Point, check_request, path_is_free, resample, shortcut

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
    def __init__(
        self,
        algorithm: str = "rrt",
        step_range: float = 0.5,
        waypoint_spacing: float = 0.25,
        reuse_tree: bool = False,
        simplify: bool = True,
    ) -> None:
        if algorithm not in ALGORITHMS:
            raise ValueError(f"unknown OMPL algorithm {algorithm!r}; one of {sorted(ALGORITHMS)}")
        self.name = algorithm
        self.step_range, self.spacing = step_range, waypoint_spacing
        self.reuse_tree = reuse_tree and algorithm == "rrt"
        self.simplify = simplify
        self._free: list[list[bool]] = []
        self._geom: tuple[float, float, float, int, int] = (0.0, 0.0, 1.0, 0, 0)
        self._ss: og.SimpleSetup | None = None
        self._key: tuple[object, ...] | None = None
        self._tree_goal: Point | None = None

    # -- the validity checker reads the costmap through plain lists: ~0.5 us a call ---------
    def _load(self, costmap: Costmap, ends: tuple[Point, Point]) -> None:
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

    def _setup(self, costmap: Costmap) -> og.SimpleSetup:
        space = ob.RealVectorStateSpace(2)
        ox, oy = costmap.origin
        h, w = costmap.static.data.shape
        bounds = ob.RealVectorBounds(2)
        bounds.setLow(0, ox)
        bounds.setHigh(0, ox + w * costmap.resolution)
        bounds.setLow(1, oy)
        bounds.setHigh(1, oy + h * costmap.resolution)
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
        self._load(costmap, (start, goal))
        key = (costmap.origin, costmap.static.data.shape, costmap.resolution)
        if self._ss is None or self._key != key:
            self._ss, self._key, self._tree_goal = self._setup(costmap), key, None
        # with reuse the tree is rooted at the goal and the robot's position is the target,
        # so a robot that moved only has to connect to the existing tree
        root, target = (goal, start) if self.reuse_tree else (start, goal)
        keep = self.reuse_tree and self._tree_goal == goal
        self._tree_goal = goal if self.reuse_tree else None
        pts = self._solve(self._ss, root, target, timeout, keep_tree=keep)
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
        pts[0], pts[-1] = tuple(start), tuple(goal)
        final = resample(shortcut(costmap, pts) if self.simplify else pts, self.spacing)
        if path_is_free(costmap, final):  # else keep the checked raw path: never a collision
            pts = final
        dt = time.perf_counter() - t0
        return Path(pts, dt, self.name, {"tree_reused": float(reused)})
