"""How far a point is from the map's walls: one distance transform of the static map.

The yield rule asks it whether a meeting with a mover is in a narrow passage and where a
refuge is; the mover tracker asks it whether a scan cluster is the map's structure seen
again (a piece of wall between two occlusions seems to slide as the robot drives by).
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from hybridnav.world.occupancy import OCCUPIED, Grid


class WallDistance:
    """Distance [m] from a point to the nearest occupied cell of a map (0 off the map)."""

    def __init__(self, grid: Grid) -> None:
        self.grid = grid
        self.field = ndimage.distance_transform_edt(grid.data != OCCUPIED) * grid.resolution

    def __call__(self, x: float, y: float) -> float:
        row, col = self.grid.cell_of(x, y)
        return float(self.field[row, col]) if self.grid.contains(row, col) else 0.0

    def at(self, points: np.ndarray) -> np.ndarray:
        """The distance at each of `points` (N, 2), as `__call__` gives it, in one lookup."""
        g = self.grid
        rows = np.floor((points[:, 1] - g.origin[1]) / g.resolution).astype(int)
        cols = np.floor((points[:, 0] - g.origin[0]) / g.resolution).astype(int)
        inside = (rows >= 0) & (rows < g.height) & (cols >= 0) & (cols < g.width)
        out = np.zeros(len(points))
        out[inside] = self.field[rows[inside], cols[inside]]
        return out
