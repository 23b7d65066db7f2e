"""Scans of other LiDARs brought to the core's layout (REP 117, 360 beams from 0 rad)."""

from __future__ import annotations

import math

import numpy as np

from hybridnav.task.laser_scan import canonical_scan, rep117_ranges
from hybridnav.task.observation import ObservationSpec, pool_scan

STEP = 2 * math.pi / 360


def test_rep117_values() -> None:
    r = rep117_ranges([0.0, np.nan, 0.05, 0.12, 1.0, 3.5, 3.6, np.inf, -np.inf], 0.12, 3.5)
    assert np.isnan(r[:3]).all()
    assert list(r[3:6]) == [0.12, 1.0, 3.5]
    assert r[6] == r[7] == np.inf
    assert r[8] == -np.inf
    unset = rep117_ranges([0.5, 9.0], 0.0, 0.0)  # a message that left both limits 0
    assert list(unset) == [0.5, 9.0]


def test_the_simulators_layout_is_kept_bit_for_bit() -> None:
    rng = np.random.default_rng(0)
    ranges = rng.uniform(0.12, 3.5, 360).astype(np.float32)
    ranges[[3, 7]] = np.inf, -np.inf
    inc = float(np.float32(STEP))
    out, step = canonical_scan(ranges, 0.0, inc, 0.12, 3.5)
    assert step == inc
    assert np.array_equal(out, ranges.astype(float))


def test_a_no_return_reads_free_to_the_policy_not_as_an_obstacle() -> None:
    ranges = np.full(360, 2.0)
    ranges[0] = 0.0  # the LDS driver's "no return", straight ahead
    out, inc = canonical_scan(ranges, 0.0, STEP, 0.12, 3.5)
    pooled = pool_scan(ObservationSpec(), out, inc)
    assert pooled[180] == 1.0  # straight ahead: sector 180 of [-180, 180)
    assert pooled.min() == 2.0 / 3.5


def test_a_270_degree_scan_from_minus_135() -> None:
    n = 270
    ranges = 1.0 + np.arange(n) / 1000.0  # reading i at -135 + i degrees
    out, inc = canonical_scan(ranges, math.radians(-135), math.radians(1), 0.12, 3.5)
    assert inc == STEP and len(out) == 360
    assert out[0] == ranges[135]  # straight ahead
    assert out[90] == ranges[225]  # left
    assert out[360 - 135] == ranges[0]
    assert np.isnan(out[135:225]).all()  # behind: outside the field of view
    assert np.isfinite(out[225:]).all() and np.isfinite(out[:135]).all()


def test_a_denser_scan_keeps_the_nearest_and_a_sparser_one_fills_every_beam() -> None:
    dense = np.full(720, 3.0)
    dense[201] = 0.5  # one reading of the pair nearest beam 100
    out, _ = canonical_scan(dense, 0.0, math.pi / 360, 0.12, 3.5)
    assert out[100] == 0.5 and out[99] == out[101] == 3.0
    sparse = np.linspace(1.0, 2.0, 230)
    out, _ = canonical_scan(sparse, -math.pi, 2 * math.pi / 230, 0.12, 3.5)
    assert np.isfinite(out).all()
    assert out[180] == sparse[0]  # -pi is beam 180


def test_a_clockwise_scan() -> None:
    ranges = 1.0 + np.arange(360) / 1000.0  # reading i at -i degrees
    out, _ = canonical_scan(ranges, 0.0, -STEP, 0.12, 3.5)
    assert out[0] == ranges[0] and out[1] == ranges[359] and out[359] == ranges[1]
