"""Seeded episodes: start, goal and random obstacles drawn from one seed.

An episode is fully determined by `(world, seed)`; episode k of a scenario set
with seed s uses `episode_seed(s, k)`. Sampling is rejection sampling with
clearances measured from the robot centre to obstacle surfaces at t = 0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from hybridnav.world.scene import RandomBox, Scene, shape_row
from hybridnav.world.shapes import ShapeSet, signed_distance
from hybridnav.world.world_file import RectRegion, World

MAX_TRIES = 5000


class SpawnError(ValueError):
    """A start or goal that cannot be used, or a world whose spawn regions admit none."""


def episode_seed(scenario_seed: int, index: int) -> int:
    """The seed of episode `index` of the scenario set `scenario_seed` (a stable 63-bit int)."""
    ss = np.random.SeedSequence([int(scenario_seed), int(index)])
    return int(ss.generate_state(1, np.uint64)[0] >> np.uint64(1))


@dataclass
class Scenario:
    seed: int
    start: tuple[float, float, float]  # x, y, yaw
    goal: tuple[float, float]
    random: list[RandomBox] = field(default_factory=list)


def _sample_point(rng: np.random.Generator, regions: list[RectRegion]) -> tuple[float, float]:
    areas = np.array([r.area for r in regions])
    r = regions[int(rng.choice(len(regions), p=areas / areas.sum()))]
    return float(rng.uniform(*r.x)), float(rng.uniform(*r.y))


def _inside_arena(world: World, x: float, y: float) -> bool:
    x0, x1, y0, y1 = world.bounds
    return x0 < x < x1 and y0 < y < y1


def check_pose(
    world: World, shapes: ShapeSet, x: float, y: float, clearance: float, what: str
) -> None:
    """Raise SpawnError unless (x, y) is in the arena and `clearance` from every surface."""
    if not (math.isfinite(x) and math.isfinite(y)):
        raise SpawnError(f"{what} ({x}, {y}) is not finite")
    if not _inside_arena(world, x, y):
        x0, x1, y0, y1 = world.bounds
        raise SpawnError(
            f"{what} ({x:.3f}, {y:.3f}) is outside the arena "
            f"[{x0:g}, {x1:g}] x [{y0:g}, {y1:g}] of world '{world.name}'"
        )
    d = float(signed_distance(shapes, np.array([x]), np.array([y]))[0])
    if d < clearance:
        where = "inside an obstacle" if d <= 0 else f"{d:.3f} m from an obstacle"
        raise SpawnError(f"{what} ({x:.3f}, {y:.3f}) is {where}; needs {clearance:.2f} m clearance")


def _draw(
    rng: np.random.Generator,
    world: World,
    shapes: ShapeSet,
    regions: list[RectRegion],
    clearance: float,
    what: str,
    ok=lambda x, y: True,
) -> tuple[float, float]:
    for _ in range(MAX_TRIES):
        x, y = _sample_point(rng, regions)
        try:
            check_pose(world, shapes, x, y, clearance, what)
        except SpawnError:
            continue
        if ok(x, y):
            return x, y
    raise SpawnError(
        f"world '{world.name}': no valid {what} found in {MAX_TRIES} draws; "
        "check spawn regions and clearances"
    )


def sample_scenario(
    world: World,
    scene: Scene,
    seed: int,
    start: tuple[float, float, float] | None = None,
    goal: tuple[float, float] | None = None,
) -> Scenario:
    """Draw the episode of `seed`; a given start or goal replaces the drawn one (and is checked)."""
    rng = np.random.default_rng(seed)
    at0 = ShapeSet.concat(scene.fixed, scene.moving_at(0.0))
    sp = world.spawn
    # draw everything in a fixed order so an override never shifts the other draws
    sx, sy = _draw(rng, world, at0, sp.robot.regions, sp.robot.clearance, "start")
    syaw = float(rng.uniform(*sp.robot.yaw))  # (-pi, pi) by default: the draw as ever
    if start is not None:
        check_pose(world, at0, start[0], start[1], sp.robot.clearance, "start")
        sx, sy, syaw = float(start[0]), float(start[1]), float(start[2])

    def far_enough(x: float, y: float) -> bool:
        return math.hypot(x - sx, y - sy) >= sp.goal.min_start_distance

    gx, gy = _draw(rng, world, at0, sp.goal.regions, sp.goal.clearance, "goal", far_enough)
    if goal is not None:
        check_pose(world, at0, goal[0], goal[1], sp.goal.clearance, "goal")
        gx, gy = float(goal[0]), float(goal[1])

    boxes: list[RandomBox] = []
    placed = at0
    for ro in world.random_obstacles:
        count = int(rng.integers(ro.count[0], ro.count[1] + 1))
        half = (
            ro.shape.radius
            if ro.shape.type == "cylinder"
            else math.hypot(ro.shape.size[0], ro.shape.size[1]) / 2
        )
        for k in range(count):

            def clear_of_ends(x: float, y: float, margin: float = ro.clearance + half) -> bool:
                return math.hypot(x - sx, y - sy) >= margin and math.hypot(x - gx, y - gy) >= margin

            x, y = _draw(
                rng,
                world,
                placed,
                ro.regions,
                ro.clearance + half,
                f"random obstacle {ro.id}#{k}",
                clear_of_ends,
            )
            is_circle, row = shape_row(ro.shape, x, y)
            if ro.appear.mode == "during_episode":
                t = float(rng.uniform(*ro.appear.window))
            else:
                t = 0.0
            boxes.append(RandomBox(f"{ro.id}_{k}", is_circle, row, ro.shape.height, t))
            placed = ShapeSet.concat(placed, boxes[-1].shapes())
    return Scenario(int(seed), (sx, sy, syaw), (gx, gy), boxes)


@dataclass
class Unplaceable:
    episode: int
    seed: int
    error: str


def unplaceable_episodes(
    world: World, scene: Scene, scenario_seed: int, episodes: int, first_only: bool = False
) -> list[Unplaceable]:
    """The episodes 0..episodes-1 of a scenario seed whose scenario cannot be drawn, with the
    reason (only the first with `first_only`: a failed draw costs 0.5 s): what
    `check_world.py` reports and the simulator checks before its first episode."""
    out: list[Unplaceable] = []
    for k in range(episodes):
        seed = episode_seed(scenario_seed, k)
        try:
            sample_scenario(world, scene, seed)
        except SpawnError as exc:
            out.append(Unplaceable(k, seed, str(exc)))
            if first_only:
                break
    return out
