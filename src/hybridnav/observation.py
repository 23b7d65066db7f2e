"""The policy's observation, built by the one function training and the controller share.

Scan (a field of view min-pooled into sectors), clipped to [range_min, range_max]
and divided by range_max; then the distance to the sub-goal (divided by a
normalising distance, capped at 1) and its angle in the robot frame divided by pi.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hybridnav.shapes import F


@dataclass(frozen=True)
class ObservationSpec:
    fov_deg: float = 360.0  # centred on straight ahead
    sectors: int = 360
    range_min: float = 0.12
    range_max: float = 3.5
    distance_scale: float = 10.0

    @property
    def size(self) -> int:
        return self.sectors + 2


def pool_scan(spec: ObservationSpec, ranges: F, angle_increment: float) -> F:
    """Min-pool the beams inside the field of view into `sectors` values, clipped and scaled."""
    r = np.nan_to_num(
        np.asarray(ranges, float), nan=spec.range_max, posinf=spec.range_max, neginf=spec.range_min
    )
    r = np.clip(r, spec.range_min, spec.range_max)
    n = len(r)
    beams = round(spec.fov_deg / math.degrees(angle_increment))
    beams = min(max(beams, 1), n)
    # beam i looks at angle i * increment; the view is [-fov/2, fov/2) around 0
    idx = (np.arange(beams) - beams // 2) % n
    view = r[idx]
    edges = np.linspace(0, beams, spec.sectors + 1).astype(int)[:-1]
    pooled = np.minimum.reduceat(view, edges)
    return pooled / spec.range_max


def build_observation(
    spec: ObservationSpec,
    ranges: F,
    angle_increment: float,
    subgoal_distance: float,
    subgoal_angle: float,
) -> np.ndarray:
    obs = np.empty(spec.size, np.float32)
    obs[: spec.sectors] = pool_scan(spec, ranges, angle_increment)
    obs[spec.sectors] = min(subgoal_distance / spec.distance_scale, 1.0)
    obs[spec.sectors + 1] = subgoal_angle / math.pi
    return obs


def relative_target(x: float, y: float, yaw: float, tx: float, ty: float) -> tuple[float, float]:
    """Distance and bearing (robot frame, [-pi, pi]) from pose (x, y, yaw) to (tx, ty)."""
    dx, dy = tx - x, ty - y
    a = math.atan2(dy, dx) - yaw
    return math.hypot(dx, dy), (a + math.pi) % (2 * math.pi) - math.pi
