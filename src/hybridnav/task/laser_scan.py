"""Any LiDAR's scan in the one layout the core reads: REP 117 values on a full circle.

The policy, the costmap, the obstacle tracker and the collision monitor all read a scan
as `beams` ranges, beam i looking at i * 2 pi / beams from straight ahead (the
simulator's LDS-01: 360 beams from 0 rad). A real driver sends another layout (an
LDS-02's 230-odd beams, a 270-degree LiDAR from -135 degrees, 720 beams) and its own
conventions, so each scan is brought to that layout first:

- REP 117 values: a reading that is NaN, or finite and below `range_min` (the LDS
  drivers' 0.0 "no return") is no return, NaN; +inf or above `range_max` is free as far
  as the sensor sees, +inf; -inf is "too close" (REP 117) and stays -inf.
- Layout: each reading goes to the canonical beam nearest its angle (angle_min + k *
  angle_increment), several readings to one beam keep the nearest (an obstacle is never
  thinned away), and a canonical beam no reading fell on (a sparser LiDAR) takes the
  reading nearest in angle; a beam outside the scan's field of view is no return.

The consumers then read NaN as no information (the policy: as far as the sensor sees;
the costmap: neither marked nor cleared; the tracker and the collision monitor: no
point), +inf as free and -inf as an obstacle at the LiDAR's minimum range.
"""

from __future__ import annotations

import math

import numpy as np

from hybridnav.world.shapes import F

CANONICAL_BEAMS = 360


def rep117_ranges(ranges, range_min: float, range_max: float) -> F:
    """No return (NaN, or finite below `range_min`, 0.0 among them) to NaN; free (+inf,
    or above `range_max`) to +inf; -inf (too close) kept. A `range_max` not above
    `range_min` (a message that left both 0) limits nothing."""
    r = np.array(ranges, dtype=float)
    if not range_max > range_min:
        range_max = math.inf
    with np.errstate(invalid="ignore"):
        r[np.isfinite(r) & (r < range_min)] = np.nan
        r[r > range_max] = np.inf
    return r


def canonical_scan(
    ranges,
    angle_min: float,
    angle_increment: float,
    range_min: float,
    range_max: float,
    beams: int = CANONICAL_BEAMS,
) -> tuple[F, float]:
    """The scan as `beams` REP 117 ranges from 0 rad over the full circle, and the increment
    to read them with: the scan's own when it already has that layout (bit for bit the same
    angles), else 2 pi / beams."""
    r = rep117_ranges(ranges, range_min, range_max)
    step = 2 * math.pi / beams
    n = len(r)
    if n == beams and abs(angle_min) < 1e-9 and abs(angle_increment - step) < 1e-6:
        return r, float(angle_increment)
    out = np.full(beams, np.nan)
    if n == 0 or not math.isfinite(angle_increment) or angle_increment == 0.0:
        return out, step
    if angle_increment < 0:  # clockwise: the same readings counter-clockwise
        angle_min, angle_increment, r = (
            angle_min + (n - 1) * angle_increment,
            -angle_increment,
            r[::-1],
        )
    k = np.rint((angle_min + angle_increment * np.arange(n)) / step).astype(int) % beams
    np.fmin.at(out, k, r)  # several readings on one beam: the nearest (fmin skips NaN)
    empty = np.flatnonzero(np.isnan(out))
    if len(empty):  # beams no reading fell on (a sparser LiDAR): the nearest reading's
        rel = ((empty * step - angle_min) % (2 * math.pi)) / angle_increment
        j = np.rint(rel).astype(int)
        if n * angle_increment >= 2 * math.pi - angle_increment / 2:
            j %= n  # a full circle: past the last reading is the first
        inside = (j >= 0) & (j < n)
        out[empty[inside]] = r[j[inside]]
    return out, step
