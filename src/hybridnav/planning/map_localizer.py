"""Where the robot is in the map when its odometry drifts: each scan fitted to the map.

Every node places the robot in the map as `map -> odom` composed with the odometry. The
simulator's odometry is exact and its `map -> odom` an identity; a real robot's wheels slip
and its heading drifts (a bias of 0.04 rad a metre puts it 0.3 m off after 8 m), and then
the plan, the costmap and the map's walls are drawn where the robot is not. Nav2 runs
AMCL for this. Here a scan matcher owns `map -> odom` instead, AMCL's likelihood field in
spirit but without particles (the start is known, the drift slow):

- the scan's LiDAR pose in the map is predicted from the last `map -> odom` and the
  scan's odometry;
- its points are fitted to the map's walls by Gauss-Newton on a signed distance field
  (bilinear, so it has a gradient; negative inside walls, so a point pushed into a thick
  wall is pushed back out, not left at a distance of 0), each point weighed by Huber's rule
  and those farther than `clip` from every wall left out (movers, unmapped boxes), as are
  those where the field does not rise towards the LiDAR (past the middle of a thin wall);
- a prior on the predicted pose (`stiffness`, a point's worth each) keeps the fit where
  the walls tell nothing (along a corridor);
- `map -> odom` moves `gain` of the way to the fit, so one bad scan moves it little.

A fit is refused (`map -> odom` kept) with too few points on the walls (`min_inliers`),
one that jumps (`max_jump`), and while the robot turns faster than `max_turn_rate`: a scan
stamped late (`hybridnav.planning.scan_age`) is then seen from a pose turned by the rate
times its lag, and fitting it would turn `map -> odom` by as much.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy import ndimage

from hybridnav.planning.obstacle_tracker import scan_points
from hybridnav.task.transform_tree import Transform2D
from hybridnav.world.occupancy import OCCUPIED, Grid

Pose = tuple[float, float, float]  # x, y, yaw


class SignedWallDistance:
    """The signed distance [m] to the map's walls, positive in the free space, negative in
    the walls (zero on their faces), with its gradient, by bilinear interpolation between
    cell centres. Off the map: NaN."""

    def __init__(self, grid: Grid) -> None:
        self.grid = grid
        occupied = grid.data == OCCUPIED
        outside = ndimage.distance_transform_edt(~occupied)
        inside = ndimage.distance_transform_edt(occupied)
        # a cell centre lies half a cell from the face between a free cell and a wall's
        self.field = np.where(occupied, 0.5 - inside, outside - 0.5) * grid.resolution

    def values_and_gradients(self, points: NDArray) -> tuple[NDArray, NDArray]:
        """The distance at each of `points` (N, 2) and its gradient (N, 2)."""
        g = self.grid
        u = (points[:, 0] - g.origin[0]) / g.resolution - 0.5
        v = (points[:, 1] - g.origin[1]) / g.resolution - 0.5
        c0, r0 = np.floor(u).astype(int), np.floor(v).astype(int)
        fu, fv = u - c0, v - r0
        inside = (c0 >= 0) & (c0 < g.width - 1) & (r0 >= 0) & (r0 < g.height - 1)
        values = np.full(len(points), np.nan)
        grads = np.zeros((len(points), 2))
        c, r, fu, fv = c0[inside], r0[inside], fu[inside], fv[inside]
        f00, f01 = self.field[r, c], self.field[r, c + 1]
        f10, f11 = self.field[r + 1, c], self.field[r + 1, c + 1]
        bottom, top = f00 + fu * (f01 - f00), f10 + fu * (f11 - f10)
        values[inside] = bottom + fv * (top - bottom)
        grads[inside, 0] = ((f01 - f00) * (1 - fv) + (f11 - f10) * fv) / g.resolution
        grads[inside, 1] = (top - bottom) / g.resolution
        return values, grads


@dataclass
class LocalizerConfig:
    clip: float = 0.2  # [m] points farther than this from every wall are left out
    huber: float = 0.03  # [m] residuals beyond this weigh as Huber's rule says
    iterations: int = 6  # Gauss-Newton steps per scan
    stiffness: float = 2.0  # the predicted pose's prior, in points' worth
    gain: float = 0.3  # share of the way `map -> odom` moves to each scan's fit
    min_inliers: int = 30  # points within `clip` of a wall a fit needs
    max_jump: float = 0.3  # [m] (and the same in rad) a fit may move the pose at most
    max_turn_rate: float = 1.0  # [rad/s] turning faster, scans are not fitted (inf: always)
    max_odom_step: float = 0.5  # [m] odometry jumping farther: a new start, `initial` again


@dataclass
class Fit:
    accepted: bool
    inliers: int
    pose: Pose  # the LiDAR's fitted pose in the map (the predicted one when refused)
    rms: float  # [m] of the inliers' distances after the fit
    reason: str = ""


class MapLocalizer:
    """`map -> odom` (`correction`) kept fitted to each scan; see the module docstring."""

    def __init__(
        self,
        grid: Grid,
        cfg: LocalizerConfig | None = None,
        initial: Pose = (0.0, 0.0, 0.0),
        lidar: Pose = (0.0, 0.0, 0.0),
    ) -> None:
        self.cfg = cfg or LocalizerConfig()
        self.field = SignedWallDistance(grid)
        self.initial = Transform2D(*initial)
        self.correction = self.initial  # map -> odom
        self.lidar = Transform2D(*lidar)  # the LiDAR on the robot (base -> scan frame)
        self.last_odom: Pose | None = None
        self.fits = self.refused = self.restarts = 0

    def set_pose(self, robot_in_map: Pose, odom: Pose) -> None:
        """An initial pose (RViz's 2D Pose Estimate): the robot is at `robot_in_map` where
        its odometry says `odom`."""
        self.correction = Transform2D(*robot_in_map).compose(Transform2D(*odom).inverse())
        self.last_odom = odom

    def robot_in_map(self, odom: Pose) -> Pose:
        p = self.correction.compose(Transform2D(*odom))
        return (p.x, p.y, p.yaw)

    def update(
        self, odom: Pose, ranges: NDArray, angle_increment: float, turn_rate: float = 0.0
    ) -> Fit:
        """Fit the scan taken at odometry pose `odom` and move `map -> odom` towards it."""
        cfg = self.cfg
        if (
            self.last_odom is not None
            and math.dist(odom[:2], self.last_odom[:2]) > cfg.max_odom_step
        ):
            self.correction = self.initial  # the odometry restarted (a new episode)
            self.restarts += 1
        self.last_odom = odom
        sensor = self.correction.compose(Transform2D(*odom)).compose(self.lidar)
        predicted = (sensor.x, sensor.y, sensor.yaw)
        if abs(turn_rate) > cfg.max_turn_rate:
            self.refused += 1
            return Fit(False, 0, predicted, math.nan, "turning")
        local, _ = scan_points((0.0, 0.0, 0.0), ranges, angle_increment)
        fit = self.fit(local, predicted)
        if not fit.accepted:
            self.refused += 1
            return fit
        self.fits += 1
        seen = (
            Transform2D(*fit.pose)
            .compose(self.lidar.inverse())
            .compose(Transform2D(*odom).inverse())
        )  # map -> odom that puts the scan where it fits
        old, k = self.correction, cfg.gain
        yaw = old.yaw + k * math.remainder(seen.yaw - old.yaw, math.tau)
        self.correction = Transform2D(
            old.x + k * (seen.x - old.x), old.y + k * (seen.y - old.y), yaw
        )
        return fit

    def usable(self, r: NDArray, grad: NDArray, pts: NDArray, sensor: NDArray) -> NDArray:
        """The points that count: on the map, within `clip` of a wall, and where the field
        rises towards the LiDAR. A point pushed past the middle of a thin wall (or seen
        beyond one) would be drawn out of its far side, away from the robot."""
        towards = np.einsum("ij,ij->i", grad, sensor[:2] - pts) > 0.0
        return np.isfinite(r) & (np.abs(r) < self.cfg.clip) & towards

    def fit(self, local: NDArray, predicted: Pose) -> Fit:
        """Gauss-Newton from `predicted` (the LiDAR in the map) for the scan's points
        `local` (N, 2, in the LiDAR's frame)."""
        cfg = self.cfg
        local = local[np.isfinite(local).all(axis=1)]
        x = np.asarray(predicted, float)
        prior = cfg.stiffness * np.eye(3)
        n = 0
        for _ in range(cfg.iterations):
            pts = Transform2D(*x).apply_all(local)
            r, grad = self.field.values_and_gradients(pts)
            use = self.usable(r, grad, pts, x)
            n = int(use.sum())
            if n < cfg.min_inliers:
                return Fit(False, n, predicted, math.nan, f"{n} points on the walls")
            r, grad, rel = r[use], grad[use], pts[use] - x[:2]
            w = np.where(np.abs(r) <= cfg.huber, 1.0, cfg.huber / np.maximum(np.abs(r), 1e-12))
            jac = np.column_stack((grad, grad[:, 1] * rel[:, 0] - grad[:, 0] * rel[:, 1]))
            h = (jac * w[:, None]).T @ jac + prior
            b = (jac * w[:, None]).T @ r + prior @ (x - predicted)
            step = -np.linalg.solve(h, b)
            x = x + step
            if np.abs(step).max() < 1e-4:
                break
        jump = max(
            math.dist(x[:2], predicted[:2]), abs(math.remainder(x[2] - predicted[2], math.tau))
        )
        pts = Transform2D(*x).apply_all(local)
        r, grad = self.field.values_and_gradients(pts)
        use = self.usable(r, grad, pts, x)
        rms = float(np.sqrt(np.mean(r[use] ** 2))) if use.any() else math.nan
        if jump > cfg.max_jump:
            return Fit(False, n, predicted, rms, f"a jump of {jump:.2f}")
        return Fit(True, int(use.sum()), (float(x[0]), float(x[1]), float(x[2])), rms)
