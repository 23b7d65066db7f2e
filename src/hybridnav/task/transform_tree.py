"""The robot's frames (REP 105: map -> odom -> base_footprint -> base_scan), looked up by time.

tf2's job, for a robot on the floor: each frame has one parent, each edge a short history
of stamped transforms (or one static transform), and a lookup chains the edges from one
frame to another at a time. A time between two samples of an edge is interpolated, as
tf2 does; a time outside an edge's samples takes the nearest one if it is within the
tolerance (Nav2's `transform_tolerance`), else the lookup fails with the reason. Stamp 0
means the newest each edge has (tf2's "latest"). Transforms are planar (x, y, yaw): roll,
pitch and height do not matter to a robot that drives on the floor, and the lookup fails
loudly rather than guess when a frame is missing.

There is no tf2_ros wheel; `hybridnav_ros.tf_buffer` fills this from `tf` and `tf_static`.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field

import numpy as np

NS = 1_000_000_000


@dataclass(frozen=True)
class Transform2D:
    """Pose of a child frame in its parent: a point p in the child is `apply(p)` in the parent."""

    x: float = 0.0
    y: float = 0.0
    yaw: float = 0.0

    def compose(self, other: Transform2D) -> Transform2D:
        """self * other: `other` expressed in self's child frame, brought to self's parent."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return Transform2D(
            self.x + c * other.x - s * other.y,
            self.y + s * other.x + c * other.y,
            into_pi(self.yaw + other.yaw),
        )

    def inverse(self) -> Transform2D:
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return Transform2D(-c * self.x - s * self.y, s * self.x - c * self.y, wrap(-self.yaw))

    def apply(self, x: float, y: float) -> tuple[float, float]:
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return self.x + c * x - s * y, self.y + s * x + c * y

    def apply_all(self, points: np.ndarray) -> np.ndarray:
        """`apply` to each row of `points` (N, 2) at once."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return points @ np.array([[c, s], [-s, c]]) + (self.x, self.y)


def wrap(a: float) -> float:
    return math.atan2(math.sin(a), math.cos(a))


def into_pi(a: float) -> float:
    """`a` (a sum of two angles in [-pi, pi]) brought into [-pi, pi]; unchanged, bit for bit,
    when it is in already (an identity transform changes nothing)."""
    if a > math.pi:
        return a - math.tau
    if a < -math.pi:
        return a + math.tau
    return a


def interpolate(a: Transform2D, b: Transform2D, f: float) -> Transform2D:
    return Transform2D(
        a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), wrap(a.yaw + f * wrap(b.yaw - a.yaw))
    )


class TransformLookupError(LookupError):
    """A lookup the tree cannot answer; the message names the frames and why."""


@dataclass
class Edge:
    parent: str
    static: Transform2D | None = None
    stamps: list[int] = field(default_factory=list)
    values: list[Transform2D] = field(default_factory=list)


class TransformTree:
    """Frames by name, each with its parent edge; dynamic edges keep `cache_s` of history."""

    def __init__(self, cache_s: float = 10.0) -> None:
        self.cache_ns = int(cache_s * NS)
        self.edges: dict[str, Edge] = {}
        # what depends only on which frame is whose child, kept until that changes: the
        # frames, and per (target, source) the edges up to their common frame, or why not
        self._frames: set[str] | None = None
        self._paths: dict[tuple[str, str], tuple[list[str], list[str]] | str] = {}

    def frames(self) -> set[str]:
        if self._frames is None:
            self._frames = set(self.edges) | {e.parent for e in self.edges.values()}
        return self._frames

    def set(self, parent: str, child: str, stamp: int, tf: Transform2D, static: bool) -> None:
        """Add one transform; a child that gets a new parent forgets the old one (as tf2)."""
        edge = self.edges.get(child)
        if edge is None or edge.parent != parent or (edge.static is not None) != static:
            edge = self.edges[child] = Edge(parent)
            self._frames, self._paths = None, {}
        if static:
            edge.static = tf
            return
        i = bisect.bisect_right(edge.stamps, stamp)
        if i and edge.stamps[i - 1] == stamp:
            edge.values[i - 1] = tf
        else:
            edge.stamps.insert(i, stamp)
            edge.values.insert(i, tf)
        cut = bisect.bisect_left(edge.stamps, edge.stamps[-1] - self.cache_ns)
        if cut:
            del edge.stamps[:cut], edge.values[:cut]

    def edge_at(self, child: str, stamp: int, tolerance: int) -> Transform2D:
        edge = self.edges[child]
        if edge.static is not None:
            return edge.static
        st, vals = edge.stamps, edge.values
        if stamp == 0:
            return vals[-1]
        i = bisect.bisect_left(st, stamp)
        if i < len(st) and st[i] == stamp:
            return vals[i]
        if 0 < i < len(st):
            f = (stamp - st[i - 1]) / (st[i] - st[i - 1])
            return interpolate(vals[i - 1], vals[i], f)
        near = 0 if i == 0 else len(st) - 1
        if abs(st[near] - stamp) <= tolerance:
            return vals[near]
        side = "before the oldest" if i == 0 else "after the newest"
        raise TransformLookupError(
            f"{edge.parent} -> {child} at {stamp / NS:.3f} s: {side} transform "
            f"({st[near] / NS:.3f} s), more than the tolerance {tolerance / NS:g} s away"
        )

    def chain(self, frame: str) -> list[str]:
        """`frame` and its ancestors, up to the root."""
        out = [frame]
        while out[-1] in self.edges:
            out.append(self.edges[out[-1]].parent)
            if len(out) > len(self.edges) + 1:
                raise TransformLookupError(f"the frames above '{frame}' form a loop: {out}")
        return out

    def path(self, target: str, source: str) -> tuple[list[str], list[str]]:
        """The child frames of the edges from `target` and from `source` up to their common
        frame (remembered until a frame gets a new parent)."""
        key = (target, source)
        found = self._paths.get(key)
        if found is None:
            found = self._paths[key] = self._find_path(target, source)
        if isinstance(found, str):
            raise TransformLookupError(found)
        return found

    def _find_path(self, target: str, source: str) -> tuple[list[str], list[str]] | str:
        known = self.frames()
        for name in (target, source):
            if name not in known:
                return (
                    f"frame '{name}' does not exist (known: {', '.join(sorted(known)) or 'none'})"
                )
        up_t, up_s = self.chain(target), self.chain(source)
        common = next((f for f in up_s if f in up_t), None)
        if common is None:
            return (
                f"'{target}' and '{source}' are not connected (roots '{up_t[-1]}' and '{up_s[-1]}')"
            )
        return up_t[: up_t.index(common)], up_s[: up_s.index(common)]

    def is_static(self, target: str, source: str) -> bool:
        """Both frames are known, connected, and every edge between them is static."""
        try:
            up_t, up_s = self.path(target, source)
        except TransformLookupError:
            return False
        return all(self.edges[f].static is not None for f in up_t + up_s)

    def newest_dynamic(self, target: str, source: str) -> int | None:
        """The oldest of the newest stamps [ns] of the dynamic edges between the frames: up
        to when a lookup can be answered (None: not connected, or every edge static)."""
        try:
            up_t, up_s = self.path(target, source)
        except TransformLookupError:
            return None
        stamps = [self.edges[f].stamps for f in up_t + up_s if self.edges[f].static is None]
        return min((st[-1] if st else -1) for st in stamps) if stamps else None

    def lookup(
        self, target: str, source: str, stamp: int = 0, tolerance: float = 0.0
    ) -> Transform2D:
        """The pose of `source` in `target` at `stamp` [ns] (0: the newest), each dynamic
        edge within `tolerance` [s] of it when outside its samples."""
        tol = int(tolerance * NS)
        up_t, up_s = self.path(target, source)
        root_source = self._up(up_s, stamp, tol)  # source in the common frame
        root_target = self._up(up_t, stamp, tol)
        return root_target.inverse().compose(root_source)

    def _up(self, children: list[str], stamp: int, tol: int) -> Transform2D:
        tf = Transform2D()
        for child in children:
            tf = self.edge_at(child, stamp, tol).compose(tf)
        return tf
