"""The LDS-01 LiDAR: 360 samples over 360 deg, 0.12-3.5 m, optional Gaussian noise.

Two backends give the same true distances from the scan plane to the prisms:
`analytic` (numpy ray-prism intersection, the default: about 10x faster) and
`pybullet` (`rayTestBatch` against PyBullet bodies, the reference the analytic
one is tested against). `scripts/bench_sim.py` measures both.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hybridnav.world.robot import LIDAR_HEIGHT, lidar_origin
from hybridnav.world.shapes import F, ShapeSet, ray_distances


@dataclass(frozen=True)
class LidarSpec:
    beams: int = 360
    range_min: float = 0.12
    range_max: float = 3.5
    noise_std: float = 0.0
    dropout: float = 0.0  # share of beams that return nothing (REP 117 NaN), drawn per scan

    @property
    def angle_increment(self) -> float:
        return 2 * math.pi / self.beams

    def beam_angles(self) -> F:
        """Beam angles in base_scan, counter-clockwise from straight ahead, 0 .. 2pi."""
        return np.arange(self.beams) * self.angle_increment


class AnalyticLidar:
    def __init__(self, spec: LidarSpec) -> None:
        self.spec = spec
        self._angles = spec.beam_angles()

    def true_ranges(self, shapes: ShapeSet, x: float, y: float, yaw: float) -> F:
        """Exact distance per beam from the LiDAR to the first surface (inf beyond range_max)."""
        ox, oy = lidar_origin(x, y, yaw)
        a = self._angles + yaw
        dirs = np.stack([np.cos(a), np.sin(a)], axis=1)
        return ray_distances(shapes.above(LIDAR_HEIGHT), ox, oy, dirs, self.spec.range_max)


class BulletLidar:
    """`rayTestBatch` from the scan plane; the bodies come from `BulletScene`."""

    def __init__(self, spec: LidarSpec, client: int) -> None:
        import pybullet as pb

        self.pb, self.client, self.spec = pb, client, spec
        self._angles = spec.beam_angles()

    def true_ranges(self, x: float, y: float, yaw: float) -> F:
        ox, oy = lidar_origin(x, y, yaw)
        a = self._angles + yaw
        n, r = self.spec.beams, self.spec.range_max
        start = np.empty((n, 3))
        start[:, 0], start[:, 1], start[:, 2] = ox, oy, LIDAR_HEIGHT
        end = start.copy()
        end[:, 0] += r * np.cos(a)
        end[:, 1] += r * np.sin(a)
        hits = self.pb.rayTestBatch(start, end, numThreads=1, physicsClientId=self.client)
        frac = np.fromiter((h[2] if h[0] >= 0 else np.inf for h in hits), float, n)
        return frac * r


def measured_ranges(
    spec: LidarSpec,
    true: F,
    rng: np.random.Generator | None,
    dropout_rng: np.random.Generator | None = None,
) -> F:
    """What the sensor reports (REP-117): noisy distance, +inf beyond range, -inf too close,
    NaN for a dropped return (drawn from `dropout_rng`, so the noise draws do not shift)."""
    out = true.copy()
    if spec.noise_std > 0 and rng is not None:
        finite = np.isfinite(out)
        out[finite] += rng.normal(0.0, spec.noise_std, int(finite.sum()))
    out[out > spec.range_max] = np.inf
    out[out < spec.range_min] = -np.inf
    if spec.dropout > 0 and dropout_rng is not None:
        out[dropout_rng.random(len(out)) < spec.dropout] = np.nan
    return out
