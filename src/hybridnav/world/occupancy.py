"""Occupancy grids in ROS map conventions (nav_msgs/OccupancyGrid).

Row-major, row 0 at the bottom (lowest y), x fastest; `origin` is the map-frame
position of cell (0, 0)'s lower-left corner; 100 occupied, 0 free, -1 unknown.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hybridnav.world.shapes import ShapeSet, signed_distance
from hybridnav.world.world_file import World

OCCUPIED, FREE, UNKNOWN = 100, 0, -1


@dataclass
class Grid:
    data: NDArray[np.int8]  # (height, width)
    resolution: float
    origin: tuple[float, float]

    @property
    def width(self) -> int:
        return int(self.data.shape[1])

    @property
    def height(self) -> int:
        return int(self.data.shape[0])

    def cell_of(self, x: float, y: float) -> tuple[int, int]:
        """(row, col) of the cell that contains map point (x, y)."""
        return (
            int(np.floor((y - self.origin[1]) / self.resolution)),
            int(np.floor((x - self.origin[0]) / self.resolution)),
        )

    def center_of(self, row: int, col: int) -> tuple[float, float]:
        return (
            self.origin[0] + (col + 0.5) * self.resolution,
            self.origin[1] + (row + 0.5) * self.resolution,
        )

    def contains(self, row: int, col: int) -> bool:
        return 0 <= row < self.height and 0 <= col < self.width

    def cell_centers(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        xs = self.origin[0] + (np.arange(self.width) + 0.5) * self.resolution
        ys = self.origin[1] + (np.arange(self.height) + 0.5) * self.resolution
        return np.meshgrid(xs, ys)


def rasterize(world: World, shapes: ShapeSet, resolution: float = 0.05) -> Grid:
    """The arena (with its outer walls) as a grid; a cell is occupied when a shape covers
    its centre or comes within half a cell of it."""
    if resolution <= 0:
        raise ValueError(f"map resolution must be positive, got {resolution}")
    x0, x1, y0, y1 = world.bounds
    t = world.arena.wall_thickness
    width = int(np.ceil((x1 - x0 + 2 * t) / resolution))
    height = int(np.ceil((y1 - y0 + 2 * t) / resolution))
    grid = Grid(np.zeros((height, width), np.int8), resolution, (x0 - t, y0 - t))
    cx, cy = grid.cell_centers()
    sd = signed_distance(shapes, cx, cy)
    grid.data[sd <= resolution / 2] = OCCUPIED
    return grid
