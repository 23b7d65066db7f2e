"""What moves, from the scans alone: small clusters of scan points followed from scan to scan.

A real robot knows no obstacle velocities; it sees them move. Each scan is split into
clusters (consecutive beams whose points lie close together); a cluster no wider than
`max_extent` may be an obstacle that moves (a wider one is structure: a wall, a room
corner) and is matched to the nearest track predicted from the last scans. A track's
velocity is the least-squares slope of its centroid over the last `window` scans, in
the odometry frame, so the robot's own motion drops out. A cluster whose extent the
scan cuts short cannot be followed: one that ends next to a nearer beam (it is partly
hidden) or lies near the end of the range (the far part of a wall). Centroids of partly
visible shapes still wander a little as the view changes; tracks slower than
`min_speed` count as static. A track's position is the shape's estimated centre, not the
centroid of its visible points (`shape_centre`).

Given the static map's `walls`, a cluster whose points lie on the map's walls (median
within `map_margin`) is the map seen again and never tracked: in a corridor, the piece of
wall seen between two occlusions slides along the wall as the robot drives by, and a late
or noisy scan makes such pieces seem to move more (scripts/measure_tracker.py: on the
validation worlds with movers, nearly all phantom movers were pieces of wall).
`walls_pose` is the tracker's frame in the map's where they differ (the collision monitor
tracks in the odometry frame). With `cut_map`, each point within `map_margin` of the walls
is cut out before the scan is clustered: a walker who brushes a table or a shelf on the map
would otherwise join its points into one cluster too wide to follow, or be partly hidden
by it and dropped, and be lost just where it comes closest. With the map's shapes gone,
what still seems to move is mostly a mover, so `min_speed_with_map` may be lower than
`min_speed` and slow walkers are followed too. `max_extent_with_map` may be wider than
`max_extent` for the same reason: a pushed cart seen along its side (0.7 m and more), or two
walkers side by side (one cluster), is no wall once the walls are gone. At 0.6, as without
the map, the validation ward's linen cart is never tracked and runs into a robot that did
not see it move (4 of its 6 collisions); at 0.9 it is, and waited for, but the ward came out
no better (86% against 88%; results/validation/README.md), so the default stays 0.6.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field

import numpy as np

from hybridnav.planning.wall_distance import WallDistance
from hybridnav.task.transform_tree import Transform2D


@dataclass
class TrackerConfig:
    gap: float = 0.12  # [m] consecutive points farther apart than this (or 3 beam spacings) split
    max_extent: float = 0.6  # [m] clusters wider than this are structure, never tracked
    gate: float = 0.3  # [m] the farthest a cluster may be from where its track was predicted
    window: int = 8  # scans the velocity is fitted over
    min_hits: int = 3  # scans before a track's velocity counts
    max_age: float = 0.35  # [s] a track unseen this long is dropped
    min_speed: float = 0.15  # [m/s] slower tracks count as static (still shapes seen from a
    # moving robot seem to move up to about 0.2 m/s, 2% of the time above this)
    max_speed: float = 1.0  # [m/s] faster fits are mismatches and count as static
    range_margin: float = 0.3  # [m] clusters with a point this near the range's end: untracked
    map_margin: float = 0.1  # [m] clusters this near the map's walls (median) are structure
    # True: each point this near the map's walls is cut out before clustering, so a mover
    # beside a wall or a shelf is a cluster of its own, and one partly behind a table is
    # still followed (False: whole clusters, as measured first: a walker who brushes a table
    # joins it and is judged by the median, one it hides in part is not followed)
    cut_map: bool = True
    # [m/s] the least speed of a moving track where the map is known: the still shapes that
    # seem to move are then mostly off the map's walls already
    min_speed_with_map: float = 0.10
    # [m] the widest cluster that may move where the map's walls are cut out (`cut_map`)
    max_extent_with_map: float = 0.6


@dataclass
class Track:
    ident: int
    x: float  # centroid, odometry frame [m]
    y: float
    radius: float  # half the cluster's extent [m]
    history: deque  # (t, x, y) of the last `window` scans (a deque with that maxlen)
    vx: float = 0.0
    vy: float = 0.0
    hits: int = 1
    seen: float = 0.0  # sim time of the last scan that had it [s]

    @property
    def speed(self) -> float:
        return math.hypot(self.vx, self.vy)


@dataclass
class Clusters:
    """One scan's clusters: the world-frame points of each, whether the scan sees all of it
    (neither end hidden behind a nearer beam), its farthest range, and each beam's cluster
    (-1: none)."""

    points: list[np.ndarray]
    beam_cluster: np.ndarray
    whole: list[bool] = field(default_factory=list)
    far: list[float] = field(default_factory=list)


def scan_points(
    origin: tuple[float, float, float], ranges: np.ndarray, angle_increment: float
) -> tuple[np.ndarray, np.ndarray]:
    """Odometry-frame points of the finite beams of a scan taken at `origin` (x, y, yaw of
    the LiDAR), and the indices of those beams."""
    ranges = np.asarray(ranges, float)
    beams = np.flatnonzero(np.isfinite(ranges))
    a = origin[2] + beams * angle_increment
    r = ranges[beams]
    pts = np.column_stack((origin[0] + r * np.cos(a), origin[1] + r * np.sin(a)))
    return pts, beams


def cluster_scan(
    origin: tuple[float, float, float],
    ranges: np.ndarray,
    angle_increment: float,
    gap: float,
    skip: np.ndarray | None = None,
) -> Clusters:
    """Split a scan into clusters of consecutive beams (the scan wraps around). Beams where
    `skip` (per beam) is True count as no return: they belong to no cluster, split the run
    they are in, and hide nothing (a cluster beside them is whole)."""
    if skip is not None:
        ranges = np.where(skip, np.inf, np.asarray(ranges, float))
    n = len(ranges)
    beam_cluster = np.full(n, -1, int)
    pts, beams = scan_points(origin, ranges, angle_increment)
    if len(beams) == 0:
        return Clusters([], beam_cluster)
    r = np.asarray(ranges, float)[beams]
    step = np.linalg.norm(np.diff(pts, axis=0, append=pts[:1]), axis=1)  # i -> i+1 (wraps)
    beam_gap = (np.roll(beams, -1) - beams) % n  # beams skipped between them, wrapping
    limit = np.maximum(gap, 3.0 * np.maximum(r, np.roll(r, -1)) * angle_increment * beam_gap)
    joined = (step <= limit) & (beam_gap <= 3)
    if joined.all():  # one ring of points: one cluster
        beam_cluster[beams] = 0
        return Clusters([pts], beam_cluster, [True], [float(r.max())])
    first = int(np.flatnonzero(~joined)[0]) + 1  # start after a split, so none wraps
    order = np.roll(np.arange(len(beams)), -first)
    groups: list[list[int]] = [[]]
    for i in order:
        groups[-1].append(int(i))
        if not joined[i]:
            groups.append([])
    out = Clusters([], beam_cluster)
    full = np.asarray(ranges, float)
    for g in (g for g in groups if g):
        beam_cluster[beams[g]] = len(out.points)
        out.points.append(pts[g])
        ends = ((beams[g[0]], beams[g[0]] - 1), (beams[g[-1]], (beams[g[-1]] + 1) % n))
        out.whole.append(all(not full[nb] < full[end] for end, nb in ends))  # inf: farther
        out.far.append(float(r[g].max()))
    return out


def extent(points: np.ndarray) -> float:
    """The largest distance between two points of a cluster (its ends, for a scan arc)."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    return float(np.hypot(*(hi - lo)))


def shape_centre(
    points: np.ndarray, origin: tuple[float, float, float], radius: float
) -> tuple[float, float]:
    """Where the centre of a small shape lies whose visible side is `points`: the centroid
    of a half circle of `radius` lies 2 radius / pi in front of the centre, towards the
    viewer. The plain centroid would slide round a still shape as the robot drives round it."""
    cx, cy = points.mean(axis=0)
    dx, dy = cx - origin[0], cy - origin[1]
    d = math.hypot(dx, dy)
    if d < 1e-9:
        return float(cx), float(cy)
    k = 2.0 * radius / math.pi / d
    return float(cx + k * dx), float(cy + k * dy)


class ObstacleTracker:
    """Tracks of small scan clusters with their velocities (see the module docstring)."""

    def __init__(
        self,
        cfg: TrackerConfig | None = None,
        range_max: float = 3.5,
        walls: WallDistance | None = None,
    ) -> None:
        self.cfg = cfg or TrackerConfig()
        self.range_max = range_max
        self.walls = walls  # the static map's; None: every small cluster may be a mover
        self.walls_pose: tuple[float, float, float] | None = None  # None: the map's frame
        self.tracks: list[Track] = []
        self._next = 0
        self.clusters = Clusters([], np.zeros(0, int))
        self.cluster_track: list[int] = []  # per cluster of the last scan: its track id, or -1

    def reset(self) -> None:
        self.tracks, self.cluster_track = [], []
        self.clusters = Clusters([], np.zeros(0, int))

    def update(
        self, t: float, origin: tuple[float, float, float], ranges, angle_increment: float
    ) -> None:
        """Take the scan of sim time `t` from the LiDAR pose `origin`."""
        cfg = self.cfg
        skip = self.map_beams(origin, ranges, angle_increment) if cfg.cut_map else None
        self.clusters = cluster_scan(origin, ranges, angle_increment, cfg.gap, skip)
        self.tracks = [tr for tr in self.tracks if t - tr.seen <= cfg.max_age]
        free = {tr.ident: tr for tr in self.tracks}
        self.cluster_track = []
        range_end = self.range_max - cfg.range_margin
        widest = (
            cfg.max_extent_with_map if cfg.cut_map and self.walls is not None else cfg.max_extent
        )
        for k, pts in enumerate(self.clusters.points):
            size = extent(pts)
            cut = not self.clusters.whole[k] or self.clusters.far[k] > range_end
            # cut out, the map's points are gone: what is left is never on its walls
            on_map = not cfg.cut_map and self.on_map(pts)
            if size > widest or cut or on_map:
                self.cluster_track.append(-1)
                continue
            cx, cy = shape_centre(pts, origin, size / 2)
            best, best_d = None, cfg.gate
            for tr in free.values():
                dt = t - tr.seen
                d = math.hypot(cx - (tr.x + tr.vx * dt), cy - (tr.y + tr.vy * dt))
                if d < best_d:
                    best, best_d = tr, d
            if best is None:
                history = deque(maxlen=cfg.window)
                best = Track(self._next, float(cx), float(cy), size / 2, history, seen=t)
                self._next += 1
                self.tracks.append(best)
            else:
                del free[best.ident]
                best.hits += 1
            best.x, best.y, best.radius, best.seen = float(cx), float(cy), size / 2, t
            best.history.append((t, best.x, best.y))
            self._fit(best)
            self.cluster_track.append(best.ident)

    def map_beams(
        self, origin: tuple[float, float, float], ranges, angle_increment: float
    ) -> np.ndarray | None:
        """Per beam: its point lies within `map_margin` of the map's walls (None: no map)."""
        if self.walls is None or self.cfg.map_margin <= 0:
            return None
        pts, beams = scan_points(origin, ranges, angle_increment)
        out = np.zeros(len(ranges), bool)
        out[beams] = self.wall_distance(pts) <= self.cfg.map_margin
        return out

    def wall_distance(self, points: np.ndarray) -> np.ndarray:
        """Distance [m] from each of `points` (the tracker's frame) to the map's walls."""
        if self.walls_pose is not None:
            points = Transform2D(*self.walls_pose).apply_all(points)
        return self.walls.at(points)

    def on_map(self, points: np.ndarray) -> bool:
        """The cluster lies on the static map's walls (the map seen again, not a mover)."""
        if self.walls is None or self.cfg.map_margin <= 0:
            return False
        return float(np.median(self.wall_distance(points))) <= self.cfg.map_margin

    def _fit(self, tr: Track) -> None:
        if len(tr.history) < 3:
            tr.vx = tr.vy = 0.0
            return
        h = np.asarray(tr.history)
        ts = h[:, 0] - h[:, 0].mean()
        den = float(ts @ ts)
        if den <= 0:
            return
        tr.vx, tr.vy = float(ts @ h[:, 1] / den), float(ts @ h[:, 2] / den)

    def is_moving(self, tr: Track) -> bool:
        cfg = self.cfg
        least = cfg.min_speed if self.walls is None else cfg.min_speed_with_map
        return tr.hits >= cfg.min_hits and least <= tr.speed <= cfg.max_speed

    def moving(self) -> list[Track]:
        return [tr for tr in self.tracks if self.is_moving(tr)]

    def moving_beams(self) -> list[tuple[Track, np.ndarray]]:
        """Each moving track seen in the last scan, with the indices of its beams."""
        movers = {tr.ident: tr for tr in self.moving()}
        return [
            (movers[ident], np.flatnonzero(self.clusters.beam_cluster == k))
            for k, ident in enumerate(self.cluster_track)
            if ident in movers
        ]
