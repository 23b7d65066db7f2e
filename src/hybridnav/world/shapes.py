"""Obstacles as 2-D prisms: circles and oriented boxes, batched in numpy arrays.

Every obstacle of a world is a vertical prism, so what the LiDAR, the footprint
check and the occupancy grid need is planar: signed distance from points and
ray intersection. Shapes are kept as arrays (one row per shape) so that a whole
scan or a whole grid is a handful of vectorised operations.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

F = NDArray[np.float64]


@dataclass
class ShapeSet:
    """Circles `(cx, cy, r)` and boxes `(cx, cy, half_x, half_y, yaw)`, with heights."""

    circles: F
    circle_height: F
    boxes: F
    box_height: F

    @staticmethod
    def empty() -> ShapeSet:
        return ShapeSet(np.zeros((0, 3)), np.zeros(0), np.zeros((0, 5)), np.zeros(0))

    @staticmethod
    def concat(*sets: ShapeSet) -> ShapeSet:
        return ShapeSet(
            np.concatenate([s.circles for s in sets]),
            np.concatenate([s.circle_height for s in sets]),
            np.concatenate([s.boxes for s in sets]),
            np.concatenate([s.box_height for s in sets]),
        )

    def above(self, z: float) -> ShapeSet:
        """Only the shapes taller than `z` (what a scan plane at height z can hit)."""
        c, b = self.circle_height > z, self.box_height > z
        return ShapeSet(self.circles[c], self.circle_height[c], self.boxes[b], self.box_height[b])

    def __len__(self) -> int:
        return len(self.circles) + len(self.boxes)


def segment_box(p0: tuple[float, float], p1: tuple[float, float], thickness: float) -> F:
    """A wall segment as a box row `(cx, cy, half_len, half_thickness, yaw)`."""
    (x0, y0), (x1, y1) = p0, p1
    length = float(np.hypot(x1 - x0, y1 - y0))
    # extend by half the thickness so joined segments meet without a gap
    return np.array(
        [
            (x0 + x1) / 2,
            (y0 + y1) / 2,
            length / 2 + thickness / 2,
            thickness / 2,
            np.arctan2(y1 - y0, x1 - x0),
        ]
    )


def signed_distance(shapes: ShapeSet, px: F, py: F) -> F:
    """Signed distance from each point to the nearest shape surface (negative inside)."""
    px, py = np.asarray(px, float), np.asarray(py, float)
    best = np.full(px.shape, np.inf)
    if len(shapes.circles):
        c = shapes.circles
        d = np.hypot(px[..., None] - c[:, 0], py[..., None] - c[:, 1]) - c[:, 2]
        best = np.minimum(best, d.min(axis=-1))
    if len(shapes.boxes):
        b = shapes.boxes
        cos, sin = np.cos(b[:, 4]), np.sin(b[:, 4])
        dx, dy = px[..., None] - b[:, 0], py[..., None] - b[:, 1]
        lx = np.abs(cos * dx + sin * dy) - b[:, 2]
        ly = np.abs(-sin * dx + cos * dy) - b[:, 3]
        outside = np.hypot(np.maximum(lx, 0), np.maximum(ly, 0))
        inside = np.minimum(np.maximum(lx, ly), 0)
        best = np.minimum(best, (outside + inside).min(axis=-1))
    return best


def ray_distances(shapes: ShapeSet, ox: float, oy: float, dirs: F, max_range: float) -> F:
    """Distance along each unit direction `dirs` (n, 2) from (ox, oy) to the first surface.

    A ray that starts inside a shape hits at 0; one that hits nothing within
    `max_range` returns `inf`.
    """
    dx, dy = dirs[:, 0], dirs[:, 1]
    best = np.full(len(dirs), np.inf)
    with np.errstate(divide="ignore", invalid="ignore"):
        if len(shapes.circles):
            c = shapes.circles
            fx, fy = ox - c[:, 0], oy - c[:, 1]
            b = dx[:, None] * fx + dy[:, None] * fy
            cc = fx * fx + fy * fy - c[:, 2] ** 2
            disc = b * b - cc
            t = -b - np.sqrt(disc)
            t = np.where(cc <= 0, 0.0, t)
            t = np.where((disc >= 0) & (t >= 0), t, np.inf)
            best = np.minimum(best, t.min(axis=1))
        if len(shapes.boxes):
            bx = shapes.boxes
            cos, sin = np.cos(bx[:, 4]), np.sin(bx[:, 4])
            rx, ry = ox - bx[:, 0], oy - bx[:, 1]
            lox, loy = cos * rx + sin * ry, -sin * rx + cos * ry
            ldx = dx[:, None] * cos + dy[:, None] * sin
            ldy = -dx[:, None] * sin + dy[:, None] * cos
            t1x, t2x = (-bx[:, 2] - lox) / ldx, (bx[:, 2] - lox) / ldx
            t1y, t2y = (-bx[:, 3] - loy) / ldy, (bx[:, 3] - loy) / ldy
            # a direction parallel to a slab: inside it for all t, or never
            in_x = np.abs(lox) <= bx[:, 2]
            in_y = np.abs(loy) <= bx[:, 3]
            px = ldx == 0
            py = ldy == 0
            tminx = np.where(px, np.where(in_x, -np.inf, np.inf), np.minimum(t1x, t2x))
            tmaxx = np.where(px, np.where(in_x, np.inf, -np.inf), np.maximum(t1x, t2x))
            tminy = np.where(py, np.where(in_y, -np.inf, np.inf), np.minimum(t1y, t2y))
            tmaxy = np.where(py, np.where(in_y, np.inf, -np.inf), np.maximum(t1y, t2y))
            tmin = np.maximum(tminx, tminy)
            tmax = np.minimum(tmaxx, tmaxy)
            t = np.maximum(tmin, 0.0)
            t = np.where(tmax >= t, t, np.inf)
            best = np.minimum(best, t.min(axis=1))
    best[best > max_range] = np.inf
    return best
