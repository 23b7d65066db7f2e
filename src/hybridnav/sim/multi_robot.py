"""Several robots in one world (issue 25): each robot is its own `EpisodeEngine` (its drive,
LiDAR, scenario, outcome), and each sees the others' bodies as obstacles of the same world,
in its scan, in its collision check and in where a random box may appear.

Why one engine per robot: a robot's episode is then exactly the single-robot episode, with
the others as moving obstacles; nothing of the single-robot code path changes when there
is one robot. Within a step the robots move one after another against where the others
were at the start of the step, so a robot's scan shows the others one control period
late (0.1 s: about 2 cm at the 0.22 m/s of a TurtleBot3); a contact is judged after both
moved, on their centres, and is a collision for both. A robot whose episode has ended
stays where it stopped, an obstacle to the others.

Scenarios for two robots (`pair_scenario`) come from one scenario seed: robot 0's is the
single-robot scenario of that seed; robot 1's is, by `mode`,
- `head_on`: robot 0's route reversed (it starts at robot 0's goal, facing robot 0);
- `crossing`: a route across robot 0's, on the perpendicular through its middle, as long
  as robot 0's (shortened until both ends are valid);
- `independent`: its own draw, from the seed's next scenario that keeps clear of robot 0.
The random boxes are robot 0's scenario's, shared by every robot.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Literal

import numpy as np

from hybridnav.sim.episode import EpisodeEngine, SimConfig, StepResult
from hybridnav.task.reward import Outcome
from hybridnav.world.robot import FOOTPRINT_RADIUS
from hybridnav.world.scenario import Scenario, SpawnError, sample_scenario
from hybridnav.world.scene import Scene
from hybridnav.world.shapes import ShapeSet
from hybridnav.world.world_file import World

BODY_HEIGHT = 0.2  # [m] a TurtleBot3 Burger's top, above its LiDAR's plane (0.182 m)
Mode = Literal["head_on", "crossing", "independent"]
MODES: tuple[str, ...] = ("head_on", "crossing", "independent")


def bodies(poses: list[tuple[float, float]]) -> ShapeSet:
    """Robots at `poses` as circles of the footprint radius, tall enough to be scanned."""
    circles = np.array([[x, y, FOOTPRINT_RADIUS] for x, y in poses], float).reshape(-1, 3)
    return ShapeSet(circles, np.full(len(circles), BODY_HEIGHT), np.zeros((0, 5)), np.zeros(0))


def _facing(x: float, y: float, tx: float, ty: float) -> tuple[float, float, float]:
    return (x, y, math.atan2(ty - y, tx - x))


def pair_scenario(world: World, scene: Scene, seed: int, mode: Mode) -> list[Scenario]:
    """Robot 0's and robot 1's scenarios of scenario seed `seed` (module docstring). When
    robot 1's route cannot be placed against robot 0's (a crossing into a wall), robot 0's
    start and goal are drawn again, from `[seed, k]`, k = 1, 2, ...: every seed gives a
    pair, the same each time. Raises SpawnError naming the mode if 20 draws give none."""
    if mode not in MODES:
        raise ValueError(f"unknown two-robot mode {mode!r}: use one of {', '.join(MODES)}")
    for k in range(20):
        draw = seed if k == 0 else int(np.random.default_rng([seed, 1000 + k]).integers(2**62))
        first = sample_scenario(world, scene, draw)
        if k:  # the episode's random boxes stay the seed's
            first = sample_scenario(world, scene, seed, first.start, first.goal)
        try:
            return [first, _second(world, scene, seed, first, mode)]
        except SpawnError:
            continue
    raise SpawnError(f"two robots, {mode}, seed {seed}: no pair of routes in 20 draws")


def _second(world: World, scene: Scene, seed: int, first: Scenario, mode: Mode) -> Scenario:
    """Robot 1's scenario against robot 0's `first` (SpawnError: none)."""
    (sx, sy, _), (gx, gy) = first.start, first.goal
    clear = 2 * FOOTPRINT_RADIUS + world.spawn.robot.clearance
    if mode == "head_on":
        return sample_scenario(world, scene, seed, _facing(gx, gy, sx, sy), (sx, sy))
    if mode == "crossing":
        mx, my = (sx + gx) / 2, (sy + gy) / 2
        half = math.hypot(gx - sx, gy - sy) / 2
        nx, ny = -(gy - sy) / (2 * half), (gx - sx) / (2 * half)
        for _ in range(8):
            a, b = (mx + nx * half, my + ny * half), (mx - nx * half, my - ny * half)
            try:
                second = sample_scenario(world, scene, seed, _facing(*a, *b), b)
            except SpawnError:
                half *= 0.8
                continue
            if min(math.dist(a, (sx, sy)), math.dist(a, (gx, gy))) >= clear:
                return second
            half *= 0.8
        raise SpawnError(f"two robots, crossing, seed {seed}: no valid route across robot 0's")
    for k in range(1, 100):
        draw = int(np.random.default_rng([seed, k]).integers(2**62))
        second = sample_scenario(world, scene, draw)
        (x, y, _), goal = second.start, second.goal
        if math.dist((x, y), (sx, sy)) >= clear and math.dist(goal, (gx, gy)) >= clear:
            return second
    raise SpawnError(f"two robots, independent, seed {seed}: robot 1 never clear of robot 0")


class MultiRobotEngine:
    def __init__(self, world: World, robots: int = 2, cfg: SimConfig | None = None) -> None:
        if robots < 1:
            raise ValueError(f"robots must be at least 1, got {robots}")
        self.world = world
        self.engines = [EpisodeEngine(world, cfg) for _ in range(robots)]

    def _others(self, i: int) -> ShapeSet:
        return bodies([(e.drive.pose.x, e.drive.pose.y)
                       for j, e in enumerate(self.engines) if j != i])  # fmt: skip

    def reset(self, seed: int, mode: Mode = "head_on") -> list[StepResult]:
        """Start every robot's episode of scenario seed `seed` (two robots: `pair_scenario`;
        one: the single-robot scenario)."""
        lead = self.engines[0]
        if len(self.engines) == 1:
            scenarios = [sample_scenario(self.world, lead.scene, seed)]
        elif len(self.engines) == 2:
            scenarios = pair_scenario(self.world, lead.scene, seed, mode)
        else:
            raise ValueError("MultiRobotEngine: scenarios for more than two robots: not yet")
        starts = [sc.start for sc in scenarios]
        results = []
        for i, (e, sc) in enumerate(zip(self.engines, scenarios, strict=True)):
            e.others = bodies([s[:2] for j, s in enumerate(starts) if j != i])
            results.append(e.reset(seed, sc.start, sc.goal))
        for e in self.engines[1:]:  # one world: robot 0's random boxes, appearing once for all
            e.scene, e.appeared, e.appeared_at = lead.scene, lead.appeared, lead.appeared_at
        return results

    def step(
        self,
        commands: list[tuple[float, float]],
        subgoals: list[tuple[float, float] | None] | None = None,
    ) -> list[StepResult]:
        """One control period for every robot still in its episode (the others stand)."""
        if len(commands) != len(self.engines):
            raise ValueError(f"{len(commands)} commands for {len(self.engines)} robots")
        others = [self._others(i) for i in range(len(self.engines))]  # at the step's start
        targets = subgoals or [None] * len(commands)
        results: list[StepResult] = []
        moved: set[int] = set()
        for i, e in enumerate(self.engines):
            if e.last is None:
                raise RuntimeError("step() before reset()")
            if e.last.done:
                results.append(e.last)
                continue
            e.others = others[i]
            moved.add(i)
            results.append(e.step(*commands[i], subgoal=targets[i]))
        for i in range(len(results)):  # robot-robot contact: a collision for both
            for j in range(i + 1, len(results)):
                a, b = results[i].pose, results[j].pose
                if math.hypot(a.x - b.x, a.y - b.y) < 2 * FOOTPRINT_RADIUS:
                    for k in (i, j):  # a robot that had already ended keeps its outcome
                        if k in moved and results[k].outcome != Outcome.COLLISION:
                            results[k] = replace(results[k], outcome=Outcome.COLLISION)
                            self.engines[k].last = results[k]
        return results

    def close(self) -> None:
        for e in self.engines:
            e.close()
