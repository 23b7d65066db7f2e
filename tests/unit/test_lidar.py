"""LiDAR distances against geometry worked out by hand; both backends agree."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hybridnav.sim.episode import EpisodeEngine, SimConfig
from hybridnav.sim.lidar import AnalyticLidar, LidarSpec, measured_ranges
from hybridnav.world.robot import LIDAR_OFFSET_X
from hybridnav.world.scenario import episode_seed
from hybridnav.world.scene import Scene
from hybridnav.world.world_file import load_world
from tests.unit.synthetic_worlds import box_world


def test_distance_to_wall_and_cylinder() -> None:
    world = box_world(
        static=[{"id": "c", "type": "cylinder", "center": [1.0, 0.0], "radius": 0.25}]
    )
    shapes = Scene.of(world).fixed
    lidar = AnalyticLidar(LidarSpec())
    ox = LIDAR_OFFSET_X  # robot at the origin facing +x; the LiDAR sits 0.032 m behind
    r = lidar.true_ranges(shapes, 0.0, 0.0, 0.0)
    assert r[0] == pytest.approx(1.0 - 0.25 - ox)  # straight ahead: the cylinder
    assert r[180] == pytest.approx(2.0 + ox)  # behind: the wall's inner face at x = -2
    assert r[90] == pytest.approx(2.0)  # left wall at y = 2
    # beam 10 deg off the axis hits the cylinder where |o + t d - c| = r
    a = math.radians(10)
    b = math.cos(a) * (ox - 1.0)
    t = -b - math.sqrt(b * b - ((ox - 1.0) ** 2 - 0.25**2))
    assert r[10] == pytest.approx(t)
    # facing +y, the LiDAR sits at y = -0.032; beam 45 deg meets the left wall x = -2
    r2 = lidar.true_ranges(shapes, 0.0, 0.0, math.pi / 2)
    assert r2[0] == pytest.approx(2.0 - ox)
    assert r2[45] == pytest.approx(2.0 * math.sqrt(2.0))


def test_range_conventions() -> None:
    spec = LidarSpec(noise_std=0.0)
    out = measured_ranges(spec, np.array([0.05, 1.0, np.inf, 3.6]), None)
    assert out[0] == -np.inf and out[1] == 1.0 and out[2] == np.inf and out[3] == np.inf


def test_noise_has_the_configured_sigma() -> None:
    spec = LidarSpec(noise_std=0.01)
    true = np.full(20000, 2.0)
    out = measured_ranges(spec, true, np.random.default_rng(0))
    assert np.std(out - 2.0) == pytest.approx(0.01, rel=0.05)


def test_pybullet_raytest_agrees_with_analytic() -> None:
    world = load_world("worlds/dynamic_8x8.yaml")
    a = EpisodeEngine(world, SimConfig(lidar_backend="analytic"))
    b = EpisodeEngine(world, SimConfig(lidar_backend="pybullet"))
    errors = []
    for k in range(3):
        ra, rb = a.reset(episode_seed(9, k)), b.reset(episode_seed(9, k))
        for _ in range(40):
            both = np.isfinite(ra.ranges) & np.isfinite(rb.ranges)
            both &= (ra.ranges < 3.4) & (rb.ranges < 3.4)  # away from the range limit
            errors.append(np.abs(ra.ranges[both] - rb.ranges[both]))
            if ra.done or rb.done:
                break
            ra, rb = a.step(0.25, 0.4), b.step(0.25, 0.4)
    err = np.concatenate(errors)
    assert len(err) > 5000
    # Bullet's convex ray cast carries a collision margin: millimetres, a few cm at worst
    assert np.median(err) < 0.002 and err.max() < 0.04
    a.close()
    b.close()
