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
from hybridnav.world.robot import LIDAR_OFFSET_X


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
        self, t: float, pose: tuple[float, float, float], ranges, angle_increment: float
    ) -> None:
        """A scan of sim time `t` [s] taken with the robot at `pose` (x, y, yaw; odometry)."""
        x, y, yaw = pose
        c, s = math.cos(yaw), math.sin(yaw)
        lx, ly, lyaw = self.lidar
        at = (x + c * lx - s * ly, y + s * lx + c * ly, yaw + lyaw)  # the LiDAR, odom frame
        self.tracker.update(t, at, ranges, angle_increment)
        movers = self.tracker.moving_beams()
        self.static, points = split_scan(
            ranges, angle_increment, {tr.ident: beams for tr, beams in movers}, self.lidar
        )
        self.moving = []
        for tr, _ in movers:  # odometry-frame velocity into the robot frame
            vel = (c * tr.vx + s * tr.vy, -s * tr.vx + c * tr.vy)
            self.moving.append(MovingPoints(points[tr.ident], vel))

    def check(self, v: float, w: float) -> Verdict:
        verdict = self.monitor.filter(v, w, self.static, self.moving)
        self.counts[verdict.decision] += 1
        return verdict
