"""How late a scan is, read off the map: which odometry pose makes it fit the walls best.

A driver that stamps a scan when it arrives, not when it was measured, makes the scan look
newer than it is; paired with the odometry of its stamp it is seen from where the robot is
now, not from where it was, and every obstacle in it is displaced by what the robot drove
and turned since. Moving obstacles tracked from such scans jump when the robot turns
(a track 2 m away moves 0.2 m for 1 rad/s of turn and 0.1 s of lag), so the yield rule
and the collision monitor misjudge them (on the validation corridors, one control
period of lag took success from 80% and 100% to 40% and 76%).

Each scan is placed from the odometry of its stamp and from each of the `max_lag`
odometry messages before it; the candidate whose points lie nearest the map's walls
(their distance clipped at `clip`, so movers and unmapped boxes weigh little), averaged
over the last scans (`decay`), is the scan's lag. A robot standing still tells nothing
(every candidate is the same pose), and a lag is changed only for a clearly better fit
(`margin`), so a still robot keeps the lag it had.

Only a scan the robot turned for (by `min_turn` or more since the odometry before its
stamp's) counts. Driving straight, the candidates are a few centimetres apart along the
way, within the map's cells, and the fit is biased: a point pushed into a shelf or a thick
wall lies on an occupied cell (distance 0), nearer than one on its face. In the warehouse
such scans tipped the lag to 1 with none there; the next turn then placed every scan 0.2
rad off, marked walls that are not there in the re-planning monitor's costmap, and the
route, blocked by them, was planned round the other aisles (a validation world's
"wandering" timeouts). A scan taken while turning is where a wrong lag costs most, and
where the fit tells the candidates apart clearly.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from hybridnav.planning.obstacle_tracker import scan_points
from hybridnav.planning.wall_distance import WallDistance
from hybridnav.task.transform_tree import Transform2D

Pose = tuple[float, float, float]  # x, y, yaw


@dataclass
class ScanAge:
    max_lag: int = 3  # odometry messages the scan may be older than its stamp
    decay: float = 0.9  # weight of the past scans' fit
    clip: float = 0.3  # [m] a point's wall distance counts up to this
    margin: float = 0.003  # [m] a lag is changed only for a fit this much better
    max_step: float = 0.5  # [m] odometry messages farther apart: a jump, nothing older counts
    min_turn: float = 0.05  # [rad] between the scan's odometry and the one before, or it counts
    # for nothing (0: every scan counts, as first measured)
    lag: int = 0  # the lag in use
    fits: np.ndarray = field(default_factory=lambda: np.zeros(0))
    counts: np.ndarray = field(default_factory=lambda: np.zeros(0, int))  # fits averaged
    told: int = 0  # the lag `news` last told of

    def update(
        self,
        origins: list[tuple[float, float, float]],
        ranges: np.ndarray,
        angle_increment: float,
        walls: WallDistance,
    ) -> int:
        """The scan's lag, given the LiDAR pose (x, y, yaw in the map) at its stamp's
        odometry and at each older one (`origins`, newest first)."""
        if len(self.fits) != self.max_lag + 1:
            self.fits = np.zeros(self.max_lag + 1)
            self.counts = np.zeros(self.max_lag + 1, int)
        n = min(len(origins), self.max_lag + 1)
        if n > 1 and abs(math.remainder(origins[0][2] - origins[1][2], math.tau)) < self.min_turn:
            return min(self.lag, n - 1)  # not turning: the candidates are too alike to tell
        for k in range(n):
            pts, _ = scan_points(origins[k], ranges, angle_increment)
            fit = float(np.minimum(walls.at(pts), self.clip).mean()) if len(pts) else 0.0
            # a candidate's first fit starts its average (from zero it would look better)
            w = self.decay if self.counts[k] else 0.0
            self.fits[k] = w * self.fits[k] + (1.0 - w) * fit
            self.counts[k] += 1
        best = int(np.argmin(self.fits[:n]))
        if self.lag >= n or self.fits[best] < self.fits[self.lag] - self.margin:
            self.lag = best
        return min(self.lag, n - 1)

    def news(self) -> str | None:
        """A line for the log when the lag in use has changed since the last one."""
        if self.lag == self.told:
            return None
        self.told = self.lag
        return f"scans fit the map best {self.lag} odometry message(s) before their stamps"

    def pick(
        self,
        poses: list[tuple[int, Pose]],
        lidar: Pose,
        ranges: np.ndarray,
        angle_increment: float,
        walls: WallDistance,
        map_from: Pose | None = None,
    ) -> tuple[int, Pose]:
        """Of the robot's (stamp, pose) at the scan's stamp and before (newest first), the
        one the scan was measured from; `lidar` is the LiDAR on the robot, `map_from` the
        poses' frame in the map's (None: the map's)."""
        for k in range(1, len(poses)):  # a jump (a new episode's start): older poses are not
            if np.hypot(*np.subtract(poses[k][1][:2], poses[k - 1][1][:2])) > self.max_step:
                poses = poses[:k]
                break
        frame = Transform2D(*(map_from or (0.0, 0.0, 0.0)))
        seen = [frame.compose(Transform2D(*p)).compose(Transform2D(*lidar)) for _, p in poses]
        lag = self.update([(o.x, o.y, o.yaw) for o in seen], ranges, angle_increment, walls)
        return poses[lag]
