"""Sensor faults drawn per episode, so that a policy trains on the sensors a real robot has
(design section 12): a noisy LiDAR that drops returns and a scan that arrives late. Each
episode draws its own levels from its episode seed alone, so a resumed run and any replay
of an episode seed see the same faults.

Odometry drift and wheel slip are left out of the draw on purpose: without a localiser both
move the odometry's pose, which the observation measures the sub-goal from, away from the
true one the outcome is judged by, so the policy would be rewarded for what it cannot see.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from hybridnav.sim.episode import SimConfig


@dataclass(frozen=True)
class SensorFaults:
    """One episode's fault levels (all zero: a perfect sensor, the experiments' default)."""

    noise_std: float = 0.0  # [m] LiDAR range noise
    dropout: float = 0.0  # share of beams with no return
    scan_latency_periods: int = 0
    wheel_slip: float = 0.0

    def applied_to(self, cfg: SimConfig) -> SimConfig:
        """`cfg` with these faults in place of its own."""
        lidar = dataclasses.replace(cfg.lidar, noise_std=self.noise_std, dropout=self.dropout)
        return dataclasses.replace(
            cfg,
            lidar=lidar,
            scan_latency_periods=self.scan_latency_periods,
            wheel_slip=self.wheel_slip,
        )


@dataclass(frozen=True)
class FaultDistribution:
    """Each fault is on in an episode with probability `p_on`, at a level drawn uniformly up
    to its maximum (the latency: 1 .. its maximum periods). The maxima are a little beyond
    what a TurtleBot3 shows (LDS-01: about 0.01 m noise) so that the real sensor is inside."""

    p_on: float = 0.5
    noise_std: float = 0.02
    dropout: float = 0.05
    scan_latency_periods: int = 1

    def draw(self, episode_seed: int) -> SensorFaults:
        rng = np.random.default_rng([episode_seed, 13])
        on = rng.random(3) < self.p_on
        noise, dropout = rng.random(2)
        latency = int(rng.integers(1, max(self.scan_latency_periods, 1) + 1))
        return SensorFaults(
            noise_std=float(noise * self.noise_std) if on[0] else 0.0,
            dropout=float(dropout * self.dropout) if on[1] else 0.0,
            scan_latency_periods=latency if on[2] and self.scan_latency_periods > 0 else 0,
        )
