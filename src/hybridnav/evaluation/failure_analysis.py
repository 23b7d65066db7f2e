"""Why an episode failed, from the scene the core can rebuild at any sim time and the robot's
trace: what was hit, from where, how long it had been in the scan, who was moving; or what
kind of timeout it was.

Nothing here needs extra topics: the scene of episode k of scenario seed S is a pure
function of (world, S, k) and sim time, and the trace (pose, twist, sub-goal per step) is
what the simulator stepped.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

import numpy as np

from hybridnav.sim.lidar import LidarSpec
from hybridnav.world.robot import FOOTPRINT_RADIUS, LIDAR_HEIGHT, lidar_origin
from hybridnav.world.scene import Scene, arena_walls, moving_position, shape_row, shape_set
from hybridnav.world.shapes import ShapeSet, ray_distances, segment_box, signed_distance

ARENA_WALL, INTERIOR_WALL, STATIC, MOVING, BOX = (
    "arena wall", "interior wall", "static obstacle", "moving obstacle", "appeared box",
)  # fmt: skip
TIMEOUT_CLASSES = ("stuck", "oscillating", "blocked", "wandering")
FRONT_DEG, REAR_DEG = 45.0, 135.0  # |bearing| up to 45 deg: front; from 135 deg: rear
TIMEOUT_WINDOW = 10.0  # [s] of the trace a timeout is judged on
SUBGOAL_LOOKBACK = 1.0  # [s] before an impact, where the sub-goal segment is judged


@dataclass
class Trace:
    """What the robot did, one row per observation: sim time since the episode's start, pose,
    twist, and the sub-goal in force (NaN when none)."""

    t: list[float] = field(default_factory=list)
    x: list[float] = field(default_factory=list)
    y: list[float] = field(default_factory=list)
    yaw: list[float] = field(default_factory=list)
    v: list[float] = field(default_factory=list)
    w: list[float] = field(default_factory=list)
    subgoal: list[tuple[float, float]] = field(default_factory=list)

    def add(self, t, x, y, yaw, v, w, subgoal: tuple[float, float] | None) -> None:
        for name, value in (("t", t), ("x", x), ("y", y), ("yaw", yaw), ("v", v), ("w", w)):
            getattr(self, name).append(float(value))
        self.subgoal.append(subgoal if subgoal is not None else (math.nan, math.nan))

    def __len__(self) -> int:
        return len(self.t)


@dataclass
class Obstacle:
    kind: str
    ident: str
    shapes: ShapeSet
    velocity: tuple[float, float] = (0.0, 0.0)


@dataclass
class FailureReport:
    outcome: str
    hit_kind: str = ""  # one of the kinds above; "" when nothing was hit
    hit_id: str = ""
    bearing_deg: float = math.nan  # of the hit, counter-clockwise from the robot's heading
    sector: str = ""  # front, side or rear
    visible_s: float = math.nan  # how long the hit obstacle had been in the scan, unbroken
    robot_speed: float = math.nan
    obstacle_speed: float = math.nan
    robot_closing_speed: float = math.nan  # the robot's speed towards the obstacle
    obstacle_closing_speed: float = math.nan  # the obstacle's speed towards the robot
    subgoal_through_inflation: bool | None = None  # robot -> sub-goal passed within inflation
    timeout_class: str = ""  # stuck, oscillating, blocked or wandering

    def as_dict(self) -> dict:
        return {
            k: (None if isinstance(v, float) and not math.isfinite(v) else v)
            for k, v in asdict(self).items()
        }


def obstacles_at(scene: Scene, t: float, appeared_at: dict[int, float]) -> list[Obstacle]:
    """Every obstacle present at sim time t, one by one with its kind, id and velocity."""
    world = scene.world
    h = world.arena.wall_height
    out = [
        Obstacle(ARENA_WALL, name, shape_set([(False, row, h)]))
        for name, row in arena_walls(world).items()
    ]
    out += [
        Obstacle(
            INTERIOR_WALL,
            f"wall{i}",
            shape_set([(False, segment_box(w.from_, w.to, w.thickness), w.height)]),
        )
        for i, w in enumerate(world.walls)
    ]
    out += [
        Obstacle(STATIC, o.id, shape_set([(*shape_row(o, *o.center), o.height)]))
        for o in world.static_obstacles
    ]
    for ob in world.moving_obstacles:
        (x0, y0), (x1, y1) = moving_position(ob, t - 0.05), moving_position(ob, t + 0.05)
        here = moving_position(ob, t)
        out.append(
            Obstacle(
                MOVING,
                ob.id,
                shape_set([(*shape_row(ob.shape, *here), ob.shape.height)]),
                ((x1 - x0) / 0.1, (y1 - y0) / 0.1),
            )
        )
    for i, rb in enumerate(scene.random):
        if i in appeared_at and appeared_at[i] <= t:
            out.append(Obstacle(BOX, rb.obstacle_id, rb.shapes()))
    return out


def _rays(spec: LidarSpec, x: float, y: float, yaw: float) -> tuple[float, float, np.ndarray]:
    ox, oy = lidar_origin(x, y, yaw)
    a = spec.beam_angles() + yaw
    return ox, oy, np.stack([np.cos(a), np.sin(a)], axis=1)


def _in_scan(spec: LidarSpec, target: ShapeSet, everything: ShapeSet, trace: Trace, j: int) -> bool:
    """Whether the scan of row j of the trace hits `target` first on some beam."""
    ox, oy, dirs = _rays(spec, trace.x[j], trace.y[j], trace.yaw[j])
    mine = ray_distances(target.above(LIDAR_HEIGHT), ox, oy, dirs, spec.range_max)
    first = ray_distances(everything.above(LIDAR_HEIGHT), ox, oy, dirs, spec.range_max)
    return bool(np.any(np.isfinite(mine) & (mine <= first + 1e-9)))


def analyse(
    scene: Scene,
    appeared_at: dict[int, float],
    trace: Trace,
    outcome: str,
    spec: LidarSpec | None = None,
    inflation: float = 0.35,
    footprint: float = FOOTPRINT_RADIUS,
) -> FailureReport:
    """The report of one finished episode (an empty one for a success)."""
    report = FailureReport(outcome)
    if outcome == "COLLISION" and len(trace):
        _collision(report, scene, appeared_at, trace, spec or LidarSpec(), inflation, footprint)
    elif outcome == "TIMEOUT" and len(trace):
        report.timeout_class = classify_timeout(scene, appeared_at, trace)
    return report


def _collision(report, scene, appeared_at, trace, spec, inflation, footprint) -> None:
    k = len(trace) - 1
    t, x, y, yaw = trace.t[k], trace.x[k], trace.y[k], trace.yaw[k]
    obstacles = obstacles_at(scene, t, appeared_at)
    ox, oy = lidar_origin(x, y, yaw)
    # what is nearest the LiDAR (the 0.2 m rule) or the footprint (a fast approach)
    d_lidar = [float(signed_distance(o.shapes, np.array([ox]), np.array([oy]))[0])
               for o in obstacles]  # fmt: skip
    d_body = [float(signed_distance(o.shapes, np.array([x]), np.array([y]))[0]) - footprint
              for o in obstacles]  # fmt: skip
    i = int(np.argmin(np.minimum(d_lidar, d_body)))
    hit = obstacles[i]
    report.hit_kind, report.hit_id = hit.kind, hit.ident
    # bearing: the beam that sees the hit obstacle nearest, else the closest point's direction
    ox_, oy_, dirs = _rays(spec, x, y, yaw)
    r = ray_distances(hit.shapes.above(LIDAR_HEIGHT), ox_, oy_, dirs, spec.range_max)
    if np.isfinite(r).any():
        bearing = float(spec.beam_angles()[int(np.argmin(r))])
    else:
        px, py = _closest_point(hit.shapes, x, y)
        bearing = math.atan2(py - y, px - x) - yaw
    b = math.degrees(math.remainder(bearing, 2 * math.pi))
    report.bearing_deg = b
    report.sector = "front" if abs(b) <= FRONT_DEG else "rear" if abs(b) >= REAR_DEG else "side"
    # speeds at impact, and towards each other along the line between them
    v = trace.v[k]
    report.robot_speed = abs(v)
    report.obstacle_speed = math.hypot(*hit.velocity)
    px, py = _closest_point(hit.shapes, x, y)
    ux, uy = px - x, py - y
    norm = math.hypot(ux, uy) or 1.0
    ux, uy = ux / norm, uy / norm
    report.robot_closing_speed = v * (math.cos(yaw) * ux + math.sin(yaw) * uy)
    report.obstacle_closing_speed = -(hit.velocity[0] * ux + hit.velocity[1] * uy)
    # how long it had been in the scan, unbroken, up to the impact: a step sees it when some
    # beam reaches it no later than it reaches anything else
    first = None
    for j in range(k, -1, -1):
        tj = trace.t[j]
        present = {i for i, at in appeared_at.items() if at <= tj}
        now = {(o.kind, o.ident): o for o in obstacles_at(scene, tj, appeared_at)}
        ob = now.get((hit.kind, hit.ident))
        if ob is None or not _in_scan(spec, ob.shapes, scene.at(tj, present), trace, j):
            break
        first = j
    report.visible_s = trace.t[k] - trace.t[first] if first is not None else 0.0
    # did the robot -> sub-goal segment lead through the obstacle's inflation? Judged
    # SUBGOAL_LOOKBACK before the impact: at the impact the robot is inside it anyway
    j = max(0, k - round(SUBGOAL_LOOKBACK / max(trace.t[k] - trace.t[k - 1], 1e-9))) if k else 0
    sx, sy = trace.subgoal[j]
    then = {(o.kind, o.ident): o for o in obstacles_at(scene, trace.t[j], appeared_at)}
    ob = then.get((hit.kind, hit.ident))
    if math.isfinite(sx) and ob is not None:
        s = np.linspace(0.0, 1.0, 25)
        rx, ry = trace.x[j], trace.y[j]
        d = signed_distance(ob.shapes, rx + s * (sx - rx), ry + s * (sy - ry))
        report.subgoal_through_inflation = bool(d.min() <= inflation)


def _closest_point(shapes: ShapeSet, x: float, y: float) -> tuple[float, float]:
    """The point of the shape nearest (x, y), found on a fine ring of directions."""
    a = np.linspace(-math.pi, math.pi, 721)
    d0 = float(signed_distance(shapes, np.array([x]), np.array([y]))[0])
    best = (x, y)
    for radius in np.linspace(max(d0, 0.0), max(d0, 0.0) + 0.02, 3):
        px, py = x + radius * np.cos(a), y + radius * np.sin(a)
        sd = np.abs(signed_distance(shapes, px, py))
        j = int(np.argmin(sd))
        if sd[j] < 0.01:
            return float(px[j]), float(py[j])
        best = (float(px[j]), float(py[j]))
    return best


def classify_timeout(scene: Scene, appeared_at: dict[int, float], trace: Trace) -> str:
    """stuck (barely moves, barely turns), oscillating (turns back and forth in place),
    blocked (an appeared box within 0.6 m most of the time) or wandering (moves about), judged
    on the last TIMEOUT_WINDOW seconds."""
    t = np.asarray(trace.t)
    keep = t >= t[-1] - TIMEOUT_WINDOW
    x, y = np.asarray(trace.x)[keep], np.asarray(trace.y)[keep]
    w = np.asarray(trace.w)[keep]
    moved = float(np.hypot(np.diff(x), np.diff(y)).sum())
    boxes = [rb for i, rb in enumerate(scene.random) if i in appeared_at]
    if boxes:
        near = np.zeros(len(x), bool)
        for rb in boxes:
            near |= signed_distance(rb.shapes(), x, y) < 0.6
        if near.mean() > 0.5:
            return "blocked"
    turning = np.abs(w) > 0.5
    flips = int(np.sum(np.diff(np.sign(w[turning])) != 0)) if turning.sum() > 1 else 0
    if moved < 0.5 and flips >= 6:
        return "oscillating"
    if moved < 0.3:
        return "stuck"
    return "wandering"


def failure_table(reports: list[dict]) -> dict:
    """Counts over failed episodes: collisions by what was hit and from which sector, and
    timeouts by class."""
    collisions: dict[str, dict[str, int]] = {}
    timeouts: dict[str, int] = {}
    for r in reports:
        if r is None:
            continue
        if r["outcome"] == "COLLISION":
            row = collisions.setdefault(r["hit_kind"] or "unknown", {})
            row[r["sector"] or "unknown"] = row.get(r["sector"] or "unknown", 0) + 1
        elif r["outcome"] == "TIMEOUT":
            key = r["timeout_class"] or "unknown"
            timeouts[key] = timeouts.get(key, 0) + 1
    return {"collisions": collisions, "timeouts": timeouts}
