"""A "drive at the target" controller: the baseline a global route must beat.

Turns toward the target and drives when roughly facing it. With no map and no
scan it is what a purely greedy local policy does in the limit, so its success
rate shows how much a world's dead ends demand a planner.
"""

from __future__ import annotations

import math

from hybridnav.world.robot import MAX_ANGULAR, MAX_LINEAR


def go_to_goal(
    x: float, y: float, yaw: float, tx: float, ty: float, gain: float = 2.0
) -> tuple[float, float]:
    bearing = math.atan2(ty - y, tx - x) - yaw
    bearing = (bearing + math.pi) % (2 * math.pi) - math.pi
    w = max(-MAX_ANGULAR, min(MAX_ANGULAR, gain * bearing))
    v = MAX_LINEAR * max(0.0, math.cos(bearing)) ** 2
    return v, w
