"""What is where at sim time t: fixed shapes, moving obstacles, random boxes.

Moving-obstacle poses are closed-form functions of sim time, so a scan at time
t is the same whoever asks and however the episode got there. Random obstacles
are drawn per episode (see `scenario.py`) and handed to the scene as rows with
an appearance time.
"""

from __future__ import annotations

import bisect
from dataclasses import dataclass, field

import numpy as np

from hybridnav.world.shapes import F, ShapeSet, segment_box
from hybridnav.world.world_file import (
    BoxShape,
    CylinderShape,
    KeyframeMotion,
    MovingObstacle,
    OrbitMotion,
    WaypointMotion,
    World,
)


def orbit_position(m: OrbitMotion, t: float) -> tuple[float, float]:
    a = m.phase + m.angular_velocity * t
    return m.center[0] + m.radius * np.cos(a), m.center[1] + m.radius * np.sin(a)


def waypoint_position(m: WaypointMotion, t: float) -> tuple[float, float]:
    """Constant speed along the polyline; `loop` closes it, otherwise it goes back and forth."""
    pts = np.asarray(m.points, float)
    if m.loop:
        pts = np.vstack([pts, pts[:1]])
    seg = np.hypot(*np.diff(pts, axis=0).T)
    total = float(seg.sum())
    if total == 0.0:
        return float(pts[0, 0]), float(pts[0, 1])
    s = m.speed * t
    if m.loop:
        s %= total
    else:
        s %= 2 * total
        if s > total:
            s = 2 * total - s
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    i = int(np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(seg) - 1))
    f = 0.0 if seg[i] == 0 else (s - cum[i]) / seg[i]
    p = pts[i] + f * (pts[i + 1] - pts[i])
    return float(p[0]), float(p[1])


def keyframe_position(m: KeyframeMotion, t: float) -> tuple[float, float]:
    """Linear between timed keyframes; past the last, restarted or played backwards."""
    times = [k[0] for k in m.points]
    first, span = times[0], times[-1] - times[0]
    tau = t - first
    if tau > span:
        if m.loop == "restart":
            tau %= span
        else:
            tau %= 2 * span
            if tau > span:
                tau = 2 * span - tau
    tau = first + max(tau, 0.0)
    i = min(bisect.bisect_right(times, tau) - 1, len(times) - 2)
    (t0, x0, y0), (t1, x1, y1) = m.points[i], m.points[i + 1]
    f = min(max((tau - t0) / (t1 - t0), 0.0), 1.0)
    return x0 + f * (x1 - x0), y0 + f * (y1 - y0)


def moving_position(ob: MovingObstacle, t: float) -> tuple[float, float]:
    if isinstance(ob.motion, OrbitMotion):
        return orbit_position(ob.motion, t)
    if isinstance(ob.motion, KeyframeMotion):
        return keyframe_position(ob.motion, t)
    return waypoint_position(ob.motion, t)


def shape_row(shape: CylinderShape | BoxShape, x: float, y: float) -> tuple[bool, F]:
    """(is_circle, row) for a shape placed at (x, y)."""
    if isinstance(shape, CylinderShape):
        return True, np.array([x, y, shape.radius])
    return False, np.array([x, y, shape.size[0] / 2, shape.size[1] / 2, shape.yaw])


def shape_set(rows: list[tuple[bool, F, float]]) -> ShapeSet:
    """A ShapeSet from (is_circle, row, height) triples."""
    circles = [r for c, r, _ in rows if c]
    boxes = [r for c, r, _ in rows if not c]
    return ShapeSet(
        np.array(circles, float).reshape(-1, 3),
        np.array([h for c, _, h in rows if c], float),
        np.array(boxes, float).reshape(-1, 5),
        np.array([h for c, _, h in rows if not c], float),
    )


def arena_walls(world: World) -> dict[str, F]:
    """The four arena walls as box rows by side, inner faces exactly on the arena boundary."""
    (cx, cy), (hx, hy) = world.arena.center, world.half_extent
    t = world.arena.wall_thickness
    return {
        "east": np.array([cx + hx + t / 2, cy, t / 2, hy + t, 0.0]),
        "west": np.array([cx - hx - t / 2, cy, t / 2, hy + t, 0.0]),
        "north": np.array([cx, cy + hy + t / 2, hx + t, t / 2, 0.0]),
        "south": np.array([cx, cy - hy - t / 2, hx + t, t / 2, 0.0]),
    }


def static_shapes(world: World) -> ShapeSet:
    """Arena walls (inner faces exactly on the arena boundary), interior walls, fixed obstacles."""
    h = world.arena.wall_height
    rows = [(False, b, h) for b in arena_walls(world).values()]
    rows += [(False, segment_box(w.from_, w.to, w.thickness), w.height) for w in world.walls]
    rows += [(*shape_row(o, *o.center), o.height) for o in world.static_obstacles]
    return shape_set(rows)


@dataclass
class RandomBox:
    """A random obstacle of one episode: its row, height and when it appears."""

    obstacle_id: str
    is_circle: bool
    row: F
    height: float
    appear_time: float

    def shapes(self) -> ShapeSet:
        return shape_set([(self.is_circle, self.row, self.height)])


@dataclass
class Scene:
    """All shapes of one episode; `at(t)` gives those present at sim time t."""

    world: World
    fixed: ShapeSet
    random: list[RandomBox] = field(default_factory=list)

    @staticmethod
    def of(world: World) -> Scene:
        return Scene(world, static_shapes(world))

    def moving_at(self, t: float) -> ShapeSet:
        return shape_set(
            [
                (*shape_row(ob.shape, *moving_position(ob, t)), ob.shape.height)
                for ob in self.world.moving_obstacles
            ]
        )

    def random_at(self, t: float, appeared: set[int] | None = None) -> ShapeSet:
        """Random obstacles present at t (or exactly those indexed by `appeared`)."""
        return shape_set(
            [
                (rb.is_circle, rb.row, rb.height)
                for i, rb in enumerate(self.random)
                if ((i in appeared) if appeared is not None else rb.appear_time <= t)
            ]
        )

    def at(self, t: float, appeared: set[int] | None = None) -> ShapeSet:
        return ShapeSet.concat(self.fixed, self.moving_at(t), self.random_at(t, appeared))
