"""The dynamic window approach (the classical baseline): it heads for the target, never
picks an arc that comes within its clearance of a scan point, turns in place when boxed
in, and reads REP 117 values as the rest of the stack does."""

from __future__ import annotations

import math

import numpy as np

from hybridnav.planning.dwa import DwaConfig, DwaController

INC = 2 * math.pi / 360


def scan(**walls: float) -> np.ndarray:
    """360 free beams, with beams at the given bearings (deg, as 'b<deg>') at a range."""
    r = np.full(360, np.inf)
    for name, rng in walls.items():
        r[int(name[1:]) % 360] = rng
    return r


def test_it_heads_for_a_free_target() -> None:
    dwa = DwaController()
    v, w = dwa.command(scan(), INC, 2.0, 0.0)
    assert v > 0.3 and abs(w) < 0.3
    _, w_left = DwaController().command(scan(), INC, 1.5, math.pi / 2)
    _, w_right = DwaController().command(scan(), INC, 1.5, -math.pi / 2)
    assert w_left > 0.5 and w_right < -0.5


def test_the_chosen_arc_keeps_its_clearance_from_every_point() -> None:
    rng = np.random.default_rng(3)
    cfg = DwaConfig()
    for _ in range(30):
        ranges = rng.uniform(0.3, 3.0, 360)
        ranges[rng.random(360) < 0.7] = np.inf
        dwa = DwaController(cfg)
        v, w = dwa.command(ranges, INC, rng.uniform(0.5, 3.0), rng.uniform(-math.pi, math.pi))
        pts = dwa.obstacle_points(ranges, INC)
        arc = int(np.flatnonzero((dwa.v == v) & (dwa.w == w))[0]) if v or w else None
        if arc is None:
            continue
        gaps = np.hypot(dwa.x[arc][:, None] - pts[:, 0], dwa.y[arc][:, None] - pts[:, 1])
        assert gaps.min() > cfg.clearance


def test_boxed_in_it_turns_towards_the_target_and_reads_rep117() -> None:
    ring = np.full(360, 0.25)  # everything within reach of every arc
    v, w = DwaController().command(ring, INC, 2.0, 1.0)
    assert v == 0.0 and w > 0
    ranges = scan()
    ranges[:20] = np.nan  # no return: no point, the way stays open
    assert DwaController().command(ranges, INC, 2.0, 0.0)[0] > 0.3
    close = scan()
    close[0] = -np.inf  # too close (REP 117): a point at the LiDAR
    assert len(DwaController().obstacle_points(close, INC)) == 1
