"""A classical local controller to compare the learned one with: the dynamic window approach.

Nav2's DWB in spirit: every (v, w) of a grid over the robot's speed limits is rolled out as
an arc for `horizon` seconds against the scan's points, arcs that come within `clearance`
of a point are not admissible, and the rest are scored by critics: how far the arc's end
is from the target (the sub-goal), how far its heading at the end is from facing the
target, how near it passes obstacles, how slow it is, and whether it turns the other way
from the last command (oscillation). The lowest score wins; when no arc is admissible the
robot turns in place towards the target. It takes what the TD3 controller takes (the scan
and the target relative to the robot) and gives a command in the same box, so the same
node serves either (`controller: dwa`), with the collision monitor, yielding and the goal
checker behind it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from hybridnav.world.robot import LIDAR_OFFSET_X, MAX_ANGULAR, MAX_LINEAR
from hybridnav.world.shapes import F


@dataclass(frozen=True)
class DwaConfig:
    horizon: float = 1.5  # [s] each arc is rolled out this long
    samples: int = 15  # points per arc
    linear_steps: int = 11  # v from 0 to MAX_LINEAR
    angular_steps: int = 21  # w from -MAX_ANGULAR to MAX_ANGULAR
    clearance: float = 0.22  # [m] the robot centre's least distance to a scan point
    reach: float = 2.5  # [m] scan points farther than this are left out
    goal_weight: float = 1.0  # the arc's end's distance to the target [m]
    align_weight: float = 0.4  # its heading's error to the target [rad]
    obstacle_weight: float = 0.02  # 1 / (its least clearance - `clearance`) [1/m]
    speed_weight: float = 0.3  # -v [m/s]
    oscillation_weight: float = 0.2  # turning against the last command


class DwaController:
    """`command(ranges, increment, d, a)` -> (v, w): the best admissible arc to the target at
    distance d, bearing a (robot frame), given the scan's REP 117 ranges."""

    def __init__(self, cfg: DwaConfig | None = None) -> None:
        self.cfg = c = cfg or DwaConfig()
        v, w = np.meshgrid(
            np.linspace(0.0, MAX_LINEAR, c.linear_steps),
            np.linspace(-MAX_ANGULAR, MAX_ANGULAR, c.angular_steps),
            indexing="ij",
        )
        moving = (v.ravel() > 0) | (w.ravel() != 0)  # standing still is no way to the target
        self.v, self.w = v.ravel()[moving], w.ravel()[moving]
        t = np.linspace(c.horizon / c.samples, c.horizon, c.samples)
        vt, wt = self.v[:, None], self.w[:, None] * t[None, :]
        straight = np.abs(self.w) < 1e-6
        safe_w = np.where(straight, 1.0, self.w)[:, None]
        self.x = np.where(straight[:, None], vt * t, vt / safe_w * np.sin(wt))  # (arcs, samples)
        self.y = np.where(straight[:, None], 0.0, vt / safe_w * (1.0 - np.cos(wt)))
        self.yaw = wt
        self.last_w = 0.0

    def reset(self) -> None:
        self.last_w = 0.0

    def obstacle_points(self, ranges: F, increment: float) -> F:
        """The scan's returns as points in the robot frame (base_footprint); a too-close
        reading (-inf) is a point at the LiDAR; no return (NaN) and free (+inf) are none."""
        r = np.asarray(ranges, float)
        angles = increment * np.arange(len(r))
        r = np.where(r == -np.inf, 0.0, r)
        keep = np.isfinite(r) & (r <= self.cfg.reach)
        return np.stack(
            [LIDAR_OFFSET_X + r[keep] * np.cos(angles[keep]), r[keep] * np.sin(angles[keep])],
            axis=1,
        )

    def command(self, ranges: F, increment: float, d: float, a: float) -> tuple[float, float]:
        c = self.cfg
        tx, ty = d * math.cos(a), d * math.sin(a)
        pts = self.obstacle_points(ranges, increment)
        if len(pts):  # each arc's least distance to a point, the points in a k-d tree
            dist, _ = cKDTree(pts).query(np.stack([self.x.ravel(), self.y.ravel()], axis=1))
            near = dist.reshape(self.x.shape).min(axis=1)
        else:
            near = np.full(len(self.v), np.inf)
        ok = near > c.clearance
        if not ok.any():  # boxed in: turn towards the target where it stands
            w = math.copysign(MAX_ANGULAR / 2, a) if abs(a) > 1e-3 else 0.0
            self.last_w = w
            return 0.0, w
        xe, ye, yawe = self.x[:, -1], self.y[:, -1], self.yaw[:, -1]
        dist = np.hypot(tx - xe, ty - ye)
        heading = np.arctan2(ty - ye, tx - xe) - yawe
        align = np.abs(np.arctan2(np.sin(heading), np.cos(heading)))
        obstacle = 1.0 / np.maximum(near - c.clearance, 0.02)
        against = (np.sign(self.w) * np.sign(self.last_w) < 0) & (np.abs(self.w) > 0.1)
        score = (
            c.goal_weight * dist
            + c.align_weight * align
            + c.obstacle_weight * np.minimum(obstacle, 50.0)
            - c.speed_weight * self.v
            + c.oscillation_weight * against
        )
        score[~ok] = np.inf
        best = int(np.argmin(score))
        self.last_w = float(self.w[best])
        return float(self.v[best]), float(self.w[best])
