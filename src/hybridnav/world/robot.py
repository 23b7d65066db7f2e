"""The TurtleBot3 Burger's dimensions and limits, as used everywhere."""

from __future__ import annotations

import math
from pathlib import Path

URDF = Path(__file__).resolve().parents[3] / "worlds" / "turtlebot3_burger.urdf"

WHEEL_RADIUS = 0.033
WHEEL_SEPARATION = 0.160
FOOTPRINT_RADIUS = 0.105
# base_scan relative to base_footprint (the LiDAR sits over the body's centre)
LIDAR_OFFSET_X = -0.032
LIDAR_HEIGHT = 0.182
MAX_LINEAR = 0.5  # m/s (design section 4)
MAX_ANGULAR = 2.0  # rad/s
WHEEL_ACCEL_LIMIT = 1.0  # m/s^2 at the wheel rim, when enabled


def lidar_origin(x: float, y: float, yaw: float) -> tuple[float, float]:
    """Where base_scan is in the world for the robot (base_footprint) at (x, y, yaw)."""
    return x + LIDAR_OFFSET_X * math.cos(yaw), y + LIDAR_OFFSET_X * math.sin(yaw)
