"""The safety layer as the collision monitor node runs it: scans and odometry in, twists out.

Each scan updates the obstacle tracker (in the odometry frame); each command is checked
against that scan, its static points held still and each moving track's points moved on
at the track's velocity (turned into the robot frame). It also keeps the per-episode
account of what it did.
"""

from __future__ import annotations

import math
from collections import Counter

import numpy as np

from hybridnav.planning.obstacle_tracker import ObstacleTracker, TrackerConfig
from hybridnav.safety.collision_monitor import (
    CollisionMonitor,
    Decision,
    MovingPoints,
    SafetyConfig,
    Verdict,
    split_scan,
)
from hybridnav.task.transform_tree import Transform2D
from hybridnav.world.robot import LIDAR_OFFSET_X


def moved_into(
    points: np.ndarray, old: tuple[float, float, float], new: tuple[float, float, float]
) -> np.ndarray:
    """Robot-frame points (N, 2) of the robot at `old` (x, y, yaw) in its frame at `new`."""
    return Transform2D(*new).inverse().compose(Transform2D(*old)).apply_all(points)


class SafetyLayer:
    def __init__(
        self, cfg: SafetyConfig | None = None, tracking: TrackerConfig | None = None
    ) -> None:
        self.monitor = CollisionMonitor(cfg)
        self.tracker = ObstacleTracker(tracking)
        self.static = np.zeros((0, 2))
        self.moving: list[MovingPoints] = []
        self.counts: Counter[Decision] = Counter()
        self.lidar = (LIDAR_OFFSET_X, 0.0, 0.0)  # the LiDAR on the robot: x, y, yaw

    def set_lidar(self, x: float, y: float, yaw: float) -> None:
        """Where the LiDAR is on the robot (base_footprint -> the scan's frame, from TF)."""
        self.lidar = (x, y, yaw)
        self.monitor.lidar = (x, y)

    def reset(self) -> None:
        """A new episode: no tracks, no scan, a fresh account."""
        self.tracker.reset()
        self.static, self.moving = np.zeros((0, 2)), []
        self.counts = Counter()
        self.monitor.reset()

    def observe(
        self,
        t: float,
        pose: tuple[float, float, float],
        ranges,
        angle_increment: float,
        seen_from: tuple[float, float, float] | None = None,
    ) -> None:
        """A scan of sim time `t` [s] with the robot at `pose` (x, y, yaw; odometry), measured
        from `seen_from` where the scan is older than that (`hybridnav.planning.scan_age`):
        its points are then brought into the robot's frame at `pose`."""
        yaw = pose[2]
        sx, sy, syaw = pose if seen_from is None else seen_from
        c, s = math.cos(syaw), math.sin(syaw)
        lx, ly, lyaw = self.lidar
        at = (sx + c * lx - s * ly, sy + s * lx + c * ly, syaw + lyaw)  # the LiDAR, odom frame
        self.tracker.update(t, at, ranges, angle_increment)
        movers = self.tracker.moving_beams()
        self.static, points = split_scan(
            ranges, angle_increment, {tr.ident: beams for tr, beams in movers}, self.lidar
        )
        if seen_from is not None and seen_from != pose:
            self.static = moved_into(self.static, seen_from, pose)
            points = {k: moved_into(v, seen_from, pose) for k, v in points.items()}
        c, s = math.cos(yaw), math.sin(yaw)
        self.moving = []
        for tr, _ in movers:  # odometry-frame velocity into the robot frame
            vel = (c * tr.vx + s * tr.vy, -s * tr.vx + c * tr.vy)
            self.moving.append(MovingPoints(points[tr.ident], vel))

    def check(self, v: float, w: float) -> Verdict:
        verdict = self.monitor.filter(v, w, self.static, self.moving)
        self.counts[verdict.decision] += 1
        return verdict
