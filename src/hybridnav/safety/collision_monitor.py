"""A collision monitor that steers: the closest twist to the command that stays clear.

Every twist (v, w) of a grid over the action box, plus the command itself, is rolled out
as an arc over `horizon` seconds; at each `step` its LiDAR is checked against the scan's
static points and against the tracked moving obstacles' points moved on at their
velocities. A twist's time to collision is the first time its LiDAR comes within
`stop_distance` of a still point, or within `stop_distance + moving_margin +
moving_margin_rate * t` of a moving one (its velocity is an estimate). The command
passes when that time is at least `min_ttc` for still points and `min_ttc_moving` for
moving ones; otherwise the admissible twist closest to the command is sent. When there is
none (a walker coming down a corridor too narrow to pass it with the margins), the margins
are no guide: the twist that keeps off contact itself (`contact_distance`, the collision
rule) longest is sent, then the one that keeps the margins longest. A bare stop is no
refuge here: a stopped robot gets hit by what moves, so stopping is just one candidate;
but neither is driving into a wall to keep a margin from a mover.

Two cases a plain approach check gets wrong (Nav2 collision_monitor issues 3171, 4355):
- pure rotation moves the LiDAR, which sits behind the centre; the roll-out moves it too;
- a robot already inside that distance may not be frozen: a twist is then admissible
  while it gets no closer than it already is, so it can turn and drive away;
- a robot just outside it can be: turning swings the LiDAR a few centimetres closer, so
  every twist but a stop is refused while the policy keeps asking for one. After
  `stuck_steps` stops in a row still points may come within `recovery_distance` (just
  outside the 0.2 m rule) until it moves again.
And one a plain stop gets wrong: a robot stopped in a door it entered askew, its LiDAR a
centimetre outside the stop distance from the jamb, while the policy asks again and again
for the twist that would graze it. A stop (or a crawl at a centimetre a second) is always
admissible and the closest to that command, so the robot would stand there for good (a
validation corridors world's timeouts); commands sent below `stuck_speed` count as stops.
Stuck, for the next `recovery_steps` commands the admissible twist that moves the robot
and leaves it the most room from still points after `min_ttc` is sent (backing up or
turning away: Nav2's backup recovery in spirit), where there is one; then the policy has
another angle at the door.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

import numpy as np

from hybridnav.world.robot import LIDAR_OFFSET_X, MAX_ANGULAR, MAX_LINEAR


class Decision(IntEnum):
    PASS = 0  # the command as it came
    SLOWED = 1  # the command's turn rate, less speed
    STEERED = 2  # another turn rate
    STOPPED = 3  # v = w = 0


@dataclass
class SafetyConfig:
    horizon: float = 2.5  # [s] how far each twist is rolled out
    step: float = 0.1  # [s] between checks along the roll-out
    min_ttc: float = 1.0  # [s] the least time to collision with a still point a twist may have
    min_ttc_moving: float = 2.0  # [s] the same with a moving obstacle: the robot cannot back
    # away, so it must leave a mover's path while it still has room to turn
    stop_distance: float = 0.22  # [m] from the LiDAR to a still point: the 0.2 m rule + 2 cm
    # [m] the collision rule itself (design section 6: any surface within 0.2 m of the LiDAR),
    # what the twists are judged by when none keeps the margins; a mover's points get
    # `moving_margin_rate` more along the roll-out (its velocity is an estimate)
    contact_distance: float = 0.2
    moving_margin: float = 0.05  # [m] more for a moving obstacle's points ...
    moving_margin_rate: float = 0.05  # [m/s] ... growing along the roll-out (velocity error)
    # commands in a row it stopped or slowed below `stuck_speed` after which the robot counts
    # as stuck ...
    stuck_steps: int = 10
    stuck_speed: float = 0.05  # [m/s]
    recovery_distance: float = 0.205  # [m] ... and still points may come this close instead
    recovery_steps: int = 10  # ... and for this many commands a stop is a last resort (0: never)
    # [s] > 0: a mover may also turn back (carts at the end of an aisle): its points moved at
    # minus its velocity must stay clear this long too; 0: off (not measured yet)
    turn_back_ttc: float = 0.0
    # [m/s] only a mover that moves away from the robot at least this fast may turn back: the
    # one it follows (a cart ahead in an aisle), not one crossing or coming at it; -1: every
    # mover (as first measured)
    turn_back_min_recede: float = -1.0
    linear_samples: int = 11  # grid over [min_linear, max_linear]
    angular_samples: int = 17  # grid over [-max_angular, max_angular]
    min_linear: float = 0.0  # [m/s] below 0 allows reversing
    max_linear: float = MAX_LINEAR
    max_angular: float = MAX_ANGULAR


@dataclass
class Verdict:
    v: float
    w: float
    decision: Decision
    ttc: float  # [s] of the command (inf: clear over the whole horizon)
    ttc_out: float  # [s] of what is sent
    clearance: float  # [m] from the LiDAR to the nearest point now


@dataclass
class MovingPoints:
    """Scan points of one moving obstacle and its velocity, both in the robot frame."""

    points: np.ndarray  # (M, 2)
    velocity: tuple[float, float]


def receding(m: MovingPoints) -> float:
    """How fast [m/s] a mover drives away from the robot, as a cart it follows does: its
    velocity along the line from the robot to its points' centre, counted when it heads
    within 45 deg of straight away (0 otherwise: it crosses or comes closer)."""
    c = m.points.mean(axis=0) if len(m.points) else np.zeros(2)
    d, speed = float(np.hypot(*c)), float(np.hypot(*m.velocity))
    along = float(np.dot(m.velocity, c) / d) if d > 1e-9 else 0.0
    return along if along >= np.cos(np.pi / 4) * speed and along > 0 else 0.0


def lidar_paths(
    v: np.ndarray,
    w: np.ndarray,
    times: np.ndarray,
    lidar: tuple[float, float] = (LIDAR_OFFSET_X, 0.0),
) -> np.ndarray:
    """LiDAR positions (C, H, 2) in the robot frame of now, for twists (v[c], w[c]) held
    constant, at each of `times`; the LiDAR at `lidar` (x, y) on the robot."""
    v, w = v[:, None], w[:, None]
    th = w * times[None, :]
    straight = np.abs(w) < 1e-6
    safe_w = np.where(straight, 1.0, w)
    x = np.where(straight, v * times, v / safe_w * np.sin(th))
    y = np.where(straight, 0.0, v / safe_w * (1.0 - np.cos(th)))
    lx, ly = lidar
    c, s = np.cos(th), np.sin(th)
    return np.stack((x + lx * c - ly * s, y + lx * s + ly * c), axis=-1)


class CollisionMonitor:
    def __init__(self, cfg: SafetyConfig | None = None) -> None:
        self.cfg = cfg = cfg or SafetyConfig()
        n = round(cfg.horizon / cfg.step)
        self.times = np.arange(n + 1) * cfg.step
        # a stop stays a candidate when the grid reaches below 0
        self.grid_v = np.union1d(
            np.linspace(cfg.min_linear, cfg.max_linear, cfg.linear_samples), [0.0]
        )
        self.grid_w = np.linspace(-cfg.max_angular, cfg.max_angular, cfg.angular_samples)
        self.held = 0  # commands in a row it stopped (or all but: below stuck_speed)
        self.recovering = 0  # commands left for which a stop is a last resort (stuck)
        self.lidar = (LIDAR_OFFSET_X, 0.0)  # where the LiDAR is on the robot (TF says)

    def reset(self) -> None:
        """A new episode: not stuck."""
        self.held = self.recovering = 0

    def time_to_collision(
        self, v: np.ndarray, w: np.ndarray, static: np.ndarray, moving: list[MovingPoints]
    ) -> tuple[np.ndarray, np.ndarray, float]:
        """Per twist: the first time along its roll-out that breaks the clearance rule for
        still points, and for moving ones (inf when none); and the clearance now."""
        clear = self.clearances(v, w, static, moving)
        ttc_still, ttc_moved = self.breaches(*clear)
        return ttc_still, ttc_moved, float(min(clear[0][0, 0], clear[1][0, 0]))

    def clearances(
        self, v: np.ndarray, w: np.ndarray, static: np.ndarray, moving: list[MovingPoints]
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(C, H) distances along each twist's roll-out from its LiDAR to the still points,
        to the moving ones moved on, and to those turned back (`turn_back_ttc`)."""
        cfg = self.cfg
        paths = lidar_paths(v, w, self.times, self.lidar)  # (C, H, 2)
        reach = cfg.max_linear * cfg.horizon + cfg.stop_distance + 0.1
        # squared distances as |p|^2 + |q|^2 - 2 p.q: one matrix product instead of a
        # (C, H, points, 2) array of differences, 5-10x faster for the full grid
        p2 = np.einsum("chk,chk->ch", paths, paths)
        still = np.full(paths.shape[:2], np.inf)
        if len(static):
            near = static[np.hypot(static[:, 0], static[:, 1]) < reach]
            if len(near):
                d2 = (
                    p2.reshape(-1, 1)
                    + np.einsum("pk,pk->p", near, near)
                    - 2.0 * (paths.reshape(-1, 2) @ near.T)
                )
                still = np.sqrt(np.maximum(d2.min(axis=1), 0.0)).reshape(paths.shape[:2])
        moved = np.full(paths.shape[:2], np.inf)
        back = np.full(paths.shape[:2], np.inf)  # each mover turned back (turn_back_ttc)
        for m in moving:
            vel = np.asarray(m.velocity, float)
            moved = np.minimum(moved, self._clearance(paths, p2, m.points, vel))
            if cfg.turn_back_ttc > 0 and receding(m) >= cfg.turn_back_min_recede:
                back = np.minimum(back, self._clearance(paths, p2, m.points, -vel))
        return still, moved, back

    def breaches(
        self, still: np.ndarray, moved: np.ndarray, back: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Per roll-out: the first time it breaks the margins for still points and for
        moving ones (inf: never)."""
        cfg = self.cfg
        stuck = self.held >= cfg.stuck_steps
        need_still = np.full(len(self.times), cfg.recovery_distance if stuck else cfg.stop_distance)
        need_moved = cfg.stop_distance + cfg.moving_margin + cfg.moving_margin_rate * self.times
        ttc_still, ttc_moved, ttc_back = (
            self._first_breach(clear, need)
            for clear, need in ((still, need_still), (moved, need_moved), (back, need_moved))
        )
        if cfg.turn_back_ttc > 0:  # in units of min_ttc_moving, so margin() takes it as it is
            ttc_moved = np.minimum(ttc_moved, ttc_back * cfg.min_ttc_moving / cfg.turn_back_ttc)
        return ttc_still, ttc_moved

    def time_to_contact(self, still: np.ndarray, moved: np.ndarray) -> np.ndarray:
        """Per roll-out: the first time its LiDAR comes within `contact_distance` of a still
        point or (plus `moving_margin_rate` a second) of a moving one: the collision rule,
        without the margins (inf: never)."""
        cfg = self.cfg
        touch = np.full(len(self.times), cfg.contact_distance)
        moving_touch = touch + cfg.moving_margin_rate * self.times
        return np.minimum(self._first_breach(still, touch), self._first_breach(moved, moving_touch))

    def _clearance(
        self, paths: np.ndarray, p2: np.ndarray, points: np.ndarray, vel: np.ndarray
    ) -> np.ndarray:
        """(C, H) distance from each roll-out's LiDAR to `points` moved on at `vel`."""
        ahead = points[None] + self.times[:, None, None] * vel  # (H, M, 2)
        d2 = (
            p2[:, :, None]
            + np.einsum("hmk,hmk->hm", ahead, ahead)[None]
            - 2.0 * np.einsum("chk,hmk->chm", paths, ahead)
        )
        return np.sqrt(np.maximum(d2.min(axis=2), 0.0))

    def _first_breach(self, clear: np.ndarray, need: np.ndarray) -> np.ndarray:
        """Per roll-out: the first time its clearance falls below `need` (inf: never); one
        already too close is held only to getting no closer."""
        now = clear[0, 0]
        if now < need[0]:
            need = np.full_like(need, now - 1e-3)
        bad = clear[:, 1:] < need[1:]
        first = np.where(bad.any(axis=1), bad.argmax(axis=1) + 1, -1)
        return np.where(first < 0, np.inf, self.times[np.maximum(first, 0)])

    def margin(self, ttc_still: np.ndarray, ttc_moved: np.ndarray) -> np.ndarray:
        """How far each twist is from breaking its least times to collision: >= 1 admissible."""
        cfg = self.cfg
        return np.minimum(ttc_still / cfg.min_ttc, ttc_moved / cfg.min_ttc_moving)

    def filter(
        self, v_cmd: float, w_cmd: float, static: np.ndarray, moving: list[MovingPoints]
    ) -> Verdict:
        """The twist to send instead of (v_cmd, w_cmd); `static` (N, 2) scan points in the
        robot frame, `moving` the tracked obstacles."""
        cfg = self.cfg
        ts, tm, now = self.time_to_collision(np.array([v_cmd]), np.array([w_cmd]), static, moving)
        ttc = float(min(ts[0], tm[0]))
        if self.margin(ts, tm)[0] >= 1.0:
            self.held = self.recovering = 0
            return Verdict(v_cmd, w_cmd, Decision.PASS, ttc, ttc, now)
        vs = np.union1d(self.grid_v, [min(max(v_cmd, cfg.min_linear), cfg.max_linear)])
        ws = np.union1d(self.grid_w, [w_cmd])
        gv, gw = (a.ravel() for a in np.meshgrid(vs, ws, indexing="ij"))
        clear = self.clearances(gv, gw, static, moving)
        ts, tm = self.breaches(*clear)
        margin = self.margin(ts, tm)
        cost = ((gv - v_cmd) / cfg.max_linear) ** 2 + ((gw - w_cmd) / cfg.max_angular) ** 2
        ok = margin >= 1.0
        going = ok & ((gv != 0.0) | (gw != 0.0)) if self.recovering > 0 else None
        if going is not None and going.any():  # stuck: the twist that gains most room
            at = min(round(cfg.min_ttc / cfg.step), len(self.times) - 1)
            room = np.where(going, clear[0][:, at], -np.inf)
            k = int(np.lexsort((cost, -np.round(room, 3)))[0])
        elif ok.any():
            k = int(np.argmin(np.where(ok, cost, np.inf)))
        else:  # nothing keeps the margins: the longest off contact, the longest clear, the closest
            touch = self.time_to_contact(clear[0], clear[1])
            k = int(np.lexsort((cost, -margin, -touch))[0])
        v, w = float(gv[k]), float(gw[k])
        if v == 0.0 and w == 0.0:
            decision = Decision.STOPPED
        elif abs(w - w_cmd) < 1e-9:
            decision = Decision.SLOWED
        else:
            decision = Decision.STEERED
        held = decision == Decision.STOPPED or abs(v) < cfg.stuck_speed  # a crawl, too
        self.held = self.held + 1 if held else 0
        if self.held >= cfg.stuck_steps > 0:
            self.recovering = cfg.recovery_steps
        elif self.recovering > 0:
            self.recovering -= 1
        return Verdict(v, w, decision, ttc, float(min(ts[k], tm[k])), now)


def split_scan(
    ranges: np.ndarray,
    angle_increment: float,
    moving_beams: dict[int, np.ndarray],
    lidar: tuple[float, float, float] = (LIDAR_OFFSET_X, 0.0, 0.0),
) -> tuple[np.ndarray, dict[int, np.ndarray]]:
    """Robot-frame points of a scan taken by a LiDAR at `lidar` (x, y, yaw) on the robot:
    the static ones, and those of each moving track."""
    ranges = np.asarray(ranges, float)
    finite = np.isfinite(ranges)
    lx, ly, lyaw = lidar
    a = lyaw + np.arange(len(ranges)) * angle_increment
    r = np.where(finite, ranges, 0.0)
    pts = np.column_stack((lx + r * np.cos(a), ly + r * np.sin(a)))
    static = finite.copy()
    moving = {}
    for ident, beams in moving_beams.items():
        static[beams] = False
        moving[ident] = pts[beams]
    return pts[static], moving
