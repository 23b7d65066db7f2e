"""The global costmap: the static map, obstacles marked from scans, inflation.

Scan endpoints mark cells in an obstacle layer and the cells along each beam
are cleared, so a moving obstacle leaves no permanent mark and a box that
appears on the route enters the map (design section 10). Inflation grows every
occupied cell by `inflation_radius`, which must exceed the 0.2 m collision
distance with a margin: a robot that tracks the plan exactly never collides
with a static obstacle.

A scan hit within `static_margin` of the static map's obstacles is the map seen again and
marks nothing: the face of a shelf is hit a hair outside its cells on the map, and its
mark, inflated, reached one cell past the map's own inflation, where a plan along an
aisle runs (the planners keep exactly outside it). Each such mark "blocked" the plan, and
the re-plans, one a second up an aisle, sent the robot round other aisles (a validation
warehouse's "wandering" timeouts).

The work per scan is incremental: the static map's inflation is computed once, and
the marks' inflation is a count per cell of the marks whose disc covers it, changed
only around the cells whose mark a scan set or cleared.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy import ndimage

from hybridnav.planning.wall_distance import WallDistance
from hybridnav.world.occupancy import OCCUPIED, Grid

INFLATED = 99  # within inflation_radius of an obstacle: not plannable


@dataclass(frozen=True)
class CostmapConfig:
    inflation_radius: float = 0.35
    mark_max_range: float = 3.0  # only scan hits closer than this mark obstacles
    clear_max_range: float = 3.5
    static_margin: float = 0.1  # [m] hits this near a static obstacle mark nothing (0: they do)


class Costmap:
    """Static grid + scan obstacle layer; `blocked` is the inflated union the planners use."""

    def __init__(self, static: Grid, cfg: CostmapConfig | None = None) -> None:
        self.cfg = cfg or CostmapConfig()
        if self.cfg.inflation_radius < 0:
            raise ValueError(f"inflation_radius must be >= 0, got {self.cfg.inflation_radius}")
        self.static = static
        self.marks = np.zeros(static.data.shape, bool)
        self._static: tuple[NDArray[np.bool_], NDArray[np.bool_]] | None = None
        self._near_static: NDArray[np.bool_] | None = None  # within static_margin
        self._disc = self._disc_offsets()
        self._cover = np.zeros(static.data.shape, np.int32)  # marks whose disc covers a cell
        self._inflated: NDArray[np.bool_] | None = None
        self._lethal: NDArray[np.bool_] | None = None
        self._obstructed: NDArray[np.bool_] | None = None
        self._regions: NDArray[np.int32] | None = None

    @property
    def resolution(self) -> float:
        return self.static.resolution

    @property
    def origin(self) -> tuple[float, float]:
        return self.static.origin

    def clear_marks(self) -> None:
        """Forget every mark (an episode ends); the static grid is read afresh on next use."""
        self.marks[:] = False
        self._cover[:] = 0
        self._static = self._near_static = None
        self._invalidate()

    def near_static(self) -> NDArray[np.bool_]:
        """Cells within `static_margin` of a static obstacle (centre to centre)."""
        if self._near_static is None:
            lethal = self._static_layers()[0]
            near = WallDistance(self.static).field <= self.cfg.static_margin
            self._near_static = near if lethal.any() else lethal.copy()
        return self._near_static

    def mark(self, x: float, y: float) -> None:
        """Mark the cell under (x, y) as an obstacle seen by a sensor."""
        row, col = self.static.cell_of(x, y)
        if self.static.contains(row, col):
            new = self.marks.copy()
            new[row, col] = True
            self.set_marks(new)

    def set_marks(self, new: NDArray[np.bool_]) -> None:
        """Replace the obstacle layer, updating the inflation only where a mark changed."""
        changed = np.flatnonzero(new != self.marks)
        if len(changed) == 0:
            return
        self._cover_add(changed, np.where(new.reshape(-1)[changed], 1, -1).astype(np.int32))
        self.marks = new
        self._invalidate()

    def _static_layers(self) -> tuple[NDArray[np.bool_], NDArray[np.bool_]]:
        """The static obstacles and their inflation, computed once per map (on first use)."""
        if self._static is None:
            lethal = self.static.data == OCCUPIED
            self._static = (lethal, self._grow(lethal))
        return self._static

    def _disc_offsets(self) -> NDArray[np.int64]:
        """(row, col) offsets of the cells within inflation_radius of a cell (centre to centre),
        the same cells `distance_transform_edt(...) <= r` finds."""
        r = self.cfg.inflation_radius / self.resolution
        k = math.floor(r)
        dr, dc = np.mgrid[-k : k + 1, -k : k + 1]
        inside = dr**2 + dc**2 <= r * r
        return np.stack([dr[inside], dc[inside]], axis=1)

    def _cover_add(self, cells: NDArray[np.int64], delta: NDArray[np.int32]) -> None:
        """Add `delta[i]` to the count of every cell in the disc of flat cell `cells[i]`."""
        h, w = self._cover.shape
        rows, cols = np.divmod(cells, w)
        rr = (rows[:, None] + self._disc[None, :, 0]).ravel()
        cc = (cols[:, None] + self._disc[None, :, 1]).ravel()
        ok = (rr >= 0) & (rr < h) & (cc >= 0) & (cc < w)
        per = np.repeat(delta, len(self._disc))
        np.add.at(self._cover.reshape(-1), rr[ok] * w + cc[ok], per[ok])

    def _invalidate(self) -> None:
        self._lethal = self._inflated = self._obstructed = self._regions = None

    def lethal(self) -> NDArray[np.bool_]:
        if self._lethal is None:
            self._lethal = self._static_layers()[0] | self.marks
        return self._lethal

    def _grow(self, cells: NDArray[np.bool_]) -> NDArray[np.bool_]:
        """`cells` and every cell within inflation_radius of them."""
        r = self.cfg.inflation_radius / self.resolution
        if r <= 0 or not cells.any():
            return cells.copy()
        return ndimage.distance_transform_edt(~cells) <= r

    def blocked(self) -> NDArray[np.bool_]:
        """Cells within inflation_radius of an obstacle (static or marked)."""
        if self._inflated is None:
            self._inflated = self._static_layers()[1] | (self._cover > 0)
        return self._inflated

    def obstructed(self) -> NDArray[np.bool_]:
        """Obstacle cells, plus the inflation of the obstacles seen by the scan only: what makes
        a plan stale (a plan may start or end inside a static obstacle's inflation).

        Computed apart from `blocked`: the monitor asks for this one every scan and for
        `blocked` only when it publishes or plans."""
        if self._obstructed is None:
            self._obstructed = self.lethal() | (self._cover > 0)
        return self._obstructed

    def joined(self, a: tuple[float, float], b: tuple[float, float]) -> bool:
        """Whether free cells join the cells of `a` and `b` (through cells sharing an edge, as
        a segment passes from cell to cell): a search between them can succeed at all.
        The free regions are labelled once per change of the costmap (~1 ms on 11 x 7 m)."""
        if self._regions is None:
            self._regions = ndimage.label(~self.blocked())[0]
        ra, rb = self.static.cell_of(*a), self.static.cell_of(*b)
        if not (self.static.contains(*ra) and self.static.contains(*rb)):
            return False
        la, lb = self._regions[ra], self._regions[rb]
        return bool(la != 0 and la == lb)

    def is_free(self, x: float, y: float) -> bool:
        row, col = self.static.cell_of(x, y)
        return self.static.contains(row, col) and not self.blocked()[row, col]

    def segment_cells(self, x0: float, y0: float, x1: float, y1: float) -> list[tuple[int, int]]:
        """Every (row, col) the segment passes through, exactly (Amanatides-Woo traversal),
        so a piece of a segment never touches a cell the whole segment does not."""
        res, (ox, oy) = self.resolution, self.origin
        fx0, fy0 = (x0 - ox) / res, (y0 - oy) / res
        fx1, fy1 = (x1 - ox) / res, (y1 - oy) / res
        c, r = math.floor(fx0), math.floor(fy0)
        c1, r1 = math.floor(fx1), math.floor(fy1)
        dx, dy = fx1 - fx0, fy1 - fy0
        sc, sr = (1 if dx > 0 else -1), (1 if dy > 0 else -1)
        tdx = abs(1 / dx) if dx else math.inf
        tdy = abs(1 / dy) if dy else math.inf
        tx = ((c + 1 - fx0) if dx > 0 else (fx0 - c)) * tdx if dx else math.inf
        ty = ((r + 1 - fy0) if dy > 0 else (fy0 - r)) * tdy if dy else math.inf
        cells = [(r, c)]
        for _ in range(abs(c1 - c) + abs(r1 - r) + 2):
            if (r, c) == (r1, c1):
                break
            if tx < ty:
                c, tx = c + sc, tx + tdx
            else:
                r, ty = r + sr, ty + tdy
            cells.append((r, c))
        return cells

    def segment_free(
        self, x0: float, y0: float, x1: float, y1: float, mask: NDArray[np.bool_] | None = None
    ) -> bool:
        """No cell the segment passes through is blocked (or in `mask`, or off the map)."""
        blocked = self.blocked() if mask is None else mask
        h, w = blocked.shape
        for r, c in self.segment_cells(x0, y0, x1, y1):
            if not (0 <= r < h and 0 <= c < w) or blocked[r, c]:
                return False
        return True

    def update_from_scan(
        self,
        x: float,
        y: float,
        yaw: float,
        ranges: NDArray[np.float64],
        angle_min: float,
        angle_increment: float,
        sensor_offset: tuple[float, float] = (0.0, 0.0),
        unmarked: NDArray[np.bool_] | None = None,
    ) -> None:
        """Clear along each beam, then mark each hit (static cells are never cleared) but
        those within `static_margin` of them; beams flagged in `unmarked` (a moving
        obstacle's) clear but mark nothing. REP 117:
        +inf clears as far as `clear_max_range`; -inf (too close) and NaN (no return) clear
        nothing and mark nothing."""
        c, s = math.cos(yaw), math.sin(yaw)
        ox = x + c * sensor_offset[0] - s * sensor_offset[1]
        oy = y + s * sensor_offset[0] + c * sensor_offset[1]
        r = np.asarray(ranges, float)
        angles = yaw + angle_min + angle_increment * np.arange(len(r))
        hit = np.isfinite(r) & (r > 0)
        length = np.where(hit, r, self.cfg.clear_max_range)
        length = np.where(
            (r == -np.inf) | np.isnan(r), 0.0, np.minimum(length, self.cfg.clear_max_range)
        )
        res = self.resolution
        h, w = self.marks.shape
        marks = self.marks.copy()
        if marks.any():
            self._clear_along_beams(marks, ox, oy, angles, length)
        # mark
        m = hit & (r <= self.cfg.mark_max_range)
        if unmarked is not None:
            m &= ~unmarked
        hx = ox + np.cos(angles[m]) * r[m]
        hy = oy + np.sin(angles[m]) * r[m]
        cols = np.floor((hx - self.origin[0]) / res).astype(int)
        rows = np.floor((hy - self.origin[1]) / res).astype(int)
        ok = (rows >= 0) & (rows < h) & (cols >= 0) & (cols < w)
        rows, cols = rows[ok], cols[ok]
        if self.cfg.static_margin > 0:  # the map seen again
            seen_again = self.near_static()[rows, cols]
            rows, cols = rows[~seen_again], cols[~seen_again]
        marks[rows, cols] = True
        self.set_marks(marks)

    def _clear_along_beams(
        self,
        marks: NDArray[np.bool_],
        ox: float,
        oy: float,
        angles: NDArray[np.float64],
        length: NDArray[np.float64],
    ) -> None:
        """Unmark every cell that a beam passes through: each beam is sampled every half
        cell from the sensor (`ox`, `oy`) up to half a cell short of its `length`.

        Only marked cells can change, so the samples are computed only where they may fall
        in one: for each marked cell, the beams whose direction passes within its half
        diagonal and the samples at its distance (with margins for rounding). Each is put in
        its cell with the same arithmetic as when every sample of every beam was computed,
        so the result is that of the full sampling (tested), at a fraction of its cost: a
        scan's marks are a few hundred cells, the full sampling some 50 000 points."""
        res = self.resolution
        step = res / 2
        steps = np.arange(0.0, self.cfg.clear_max_range, step)
        count = np.searchsorted(steps, length - res, side="left")  # samples per beam
        if not count.any():
            return
        rows, cols = np.nonzero(marks)
        vx = self.origin[0] + (cols + 0.5) * res - ox
        vy = self.origin[1] + (rows + 0.5) * res - oy
        rho = np.hypot(vx, vy)
        half_diagonal = res * math.sqrt(0.5) * (1 + 1e-9)  # with a rounding margin
        near = rho - half_diagonal <= steps[count.max() - 1] + step
        rows, cols, vx, vy, rho = rows[near], cols[near], vx[near], vy[near], rho[near]
        if len(rows) == 0:
            return
        beams = len(angles)
        inc = float(angles[1] - angles[0]) if beams > 1 else 2 * math.pi
        sign, width = (1.0 if inc >= 0 else -1.0), abs(inc) or 2 * math.pi
        # the beams (fractional index) that look at each cell's centre, every turn
        rel = np.mod(sign * (np.arctan2(vy, vx) - angles[0]), 2 * math.pi) / width
        spread = np.where(
            rho > half_diagonal,
            np.arcsin(np.minimum(1.0, half_diagonal / np.maximum(rho, 1e-12))),
            math.pi,
        )
        spread = spread / width + 1e-6  # and a rounding margin
        turn = 2 * math.pi / width
        cell_parts, beam_parts = [], []
        for m in range(-1, math.ceil(beams / turn) + 1):
            centre = rel + m * turn
            lo = np.maximum(np.ceil(centre - spread), 0).astype(np.int64)
            hi = np.minimum(np.floor(centre + spread), beams - 1).astype(np.int64)
            cell, beam = _expand(lo, hi)
            cell_parts.append(cell)
            beam_parts.append(beam)
        cell, beam = np.concatenate(cell_parts), np.concatenate(beam_parts)
        # the samples of each (cell, beam) pair at the cell's distance
        klo = np.maximum(np.ceil((rho[cell] - half_diagonal) / step - 1e-6), 0).astype(np.int64)
        khi = np.minimum(np.floor((rho[cell] + half_diagonal) / step + 1e-6), count[beam] - 1)
        pair, k = _expand(klo, khi.astype(np.int64))
        cell, beam = cell[pair], beam[pair]
        d = steps[k]
        px = ox + np.cos(angles)[beam] * d
        py = oy + np.sin(angles)[beam] * d
        inside = (np.floor((px - self.origin[0]) / res).astype(int) == cols[cell]) & (
            np.floor((py - self.origin[1]) / res).astype(int) == rows[cell]
        )
        hit = cell[inside]
        marks[rows[hit], cols[hit]] = False

    def as_grid(self) -> Grid:
        """For /global_costmap: 100 obstacle, 99 inflated, 0 free."""
        data = np.zeros(self.static.data.shape, np.int8)
        data[self.blocked()] = INFLATED
        data[self.lethal()] = OCCUPIED
        return Grid(data, self.resolution, self.origin)


def _expand(lo: NDArray[np.int64], hi: NDArray[np.int64]) -> tuple[NDArray, NDArray]:
    """For ranges [lo[i], hi[i]] (empty where hi < lo): each element's range index i and
    its value, all ranges one after the other."""
    n = np.maximum(hi - lo + 1, 0)
    index = np.repeat(np.arange(len(n)), n)
    offset = np.arange(len(index)) - np.repeat(np.cumsum(n) - n, n)
    return index, lo[index] + offset
