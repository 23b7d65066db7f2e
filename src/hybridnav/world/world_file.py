"""World files (`format: hybridnav-world/1`): schema, validation, loading.

A world is an arena with walls around it, interior wall segments, fixed
obstacles, obstacles that move as closed-form functions of sim time, obstacles
drawn at random per episode, and the regions where the robot and goal spawn.
Every obstacle is a vertical prism. A malformed file raises `WorldError` naming
the file and the key, so a typo never silently becomes a different world.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

FORMAT = "hybridnav-world/1"

Positive = Annotated[float, Field(gt=0)]
NonNegative = Annotated[float, Field(ge=0)]
Vec2 = tuple[float, float]


class WorldError(ValueError):
    """A world file that cannot be used; the message names the file and the key."""

    def __init__(self, path: str | Path, key: str, message: str) -> None:
        self.path, self.key = str(path), key
        super().__init__(f"{path}: {key}: {message}")


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Arena(_Strict):
    size: tuple[Positive, Positive]
    # where the arena's centre lies in the map frame: (0, 0) for the worlds written by hand;
    # a world made from a map_server map (scripts/map_to_world.py) keeps the map's frame
    center: Vec2 = (0.0, 0.0)
    wall_thickness: Positive = 0.15
    wall_height: Positive = 0.5


class Wall(_Strict):
    from_: Vec2 = Field(alias="from")
    to: Vec2
    thickness: Positive = 0.15
    height: Positive = 0.5

    @model_validator(mode="after")
    def _nonzero_length(self) -> Wall:
        if self.from_ == self.to:
            raise ValueError("a wall needs distinct 'from' and 'to' points")
        return self


class CylinderShape(_Strict):
    type: Literal["cylinder"]
    radius: Positive
    height: Positive = 0.5


class BoxShape(_Strict):
    type: Literal["box"]
    size: tuple[Positive, Positive]
    yaw: float = 0.0
    height: Positive = 0.5


Shape = Annotated[CylinderShape | BoxShape, Field(discriminator="type")]


class StaticCylinder(CylinderShape):
    id: str
    center: Vec2


class StaticBox(BoxShape):
    id: str
    center: Vec2


StaticObstacle = Annotated[StaticCylinder | StaticBox, Field(discriminator="type")]


class OrbitMotion(_Strict):
    type: Literal["orbit"]
    center: Vec2
    radius: NonNegative
    angular_velocity: float
    phase: float = 0.0


class WaypointMotion(_Strict):
    type: Literal["waypoints"]
    points: list[Vec2] = Field(min_length=2)
    speed: Positive
    loop: bool = True


class KeyframeMotion(_Strict):
    """Timed keyframes [t, x, y], straight and at constant speed between two: a walker that
    stops (two keyframes at one place), waits and goes on, or changes speed along its way.
    Before the first time it stands at the first point; after the last, `restart` starts
    over from the first keyframe (the obstacle jumps back there) and `reverse` plays the
    keyframes backwards, then forwards again."""

    type: Literal["keyframes"]
    points: list[tuple[NonNegative, float, float]] = Field(min_length=2)
    loop: Literal["restart", "reverse"] = "reverse"

    @field_validator("points")
    @classmethod
    def _increasing(cls, v: list[tuple[float, float, float]]) -> list[tuple[float, float, float]]:
        for i in range(1, len(v)):
            if v[i][0] <= v[i - 1][0]:
                raise ValueError(
                    f"keyframe times must increase: [{i}] at {v[i][0]} s after {v[i - 1][0]} s"
                )
        return v


Motion = Annotated[OrbitMotion | WaypointMotion | KeyframeMotion, Field(discriminator="type")]


class MovingObstacle(_Strict):
    id: str
    shape: Shape
    motion: Motion


class RectRegion(_Strict):
    type: Literal["rect"]
    x: tuple[float, float]
    y: tuple[float, float]

    @model_validator(mode="after")
    def _ordered(self) -> RectRegion:
        if self.x[0] >= self.x[1] or self.y[0] >= self.y[1]:
            raise ValueError("a rect region needs x[0] < x[1] and y[0] < y[1]")
        return self

    @property
    def area(self) -> float:
        return (self.x[1] - self.x[0]) * (self.y[1] - self.y[0])


class Appear(_Strict):
    mode: Literal["episode_start", "during_episode"]
    window: tuple[NonNegative, NonNegative] = (0.0, 0.0)

    @model_validator(mode="after")
    def _window(self) -> Appear:
        if self.window[0] > self.window[1]:
            raise ValueError("appear.window needs window[0] <= window[1]")
        return self


class RandomObstacle(_Strict):
    id: str
    shape: Shape
    count: tuple[int, int]
    regions: list[RectRegion] = Field(min_length=1)
    clearance: NonNegative = 0.5
    appear: Appear = Appear(mode="episode_start")

    @field_validator("count")
    @classmethod
    def _count(cls, v: tuple[int, int]) -> tuple[int, int]:
        if v[0] < 0 or v[0] > v[1]:
            raise ValueError("count needs 0 <= count[0] <= count[1]")
        return v


class RobotSpawn(_Strict):
    regions: list[RectRegion] = Field(min_length=1)
    clearance: NonNegative = 0.3
    # the start heading [rad] is drawn from [yaw[0], yaw[1]] (any, by default)
    yaw: tuple[float, float] = (-math.pi, math.pi)

    @field_validator("yaw")
    @classmethod
    def _yaw(cls, v: tuple[float, float]) -> tuple[float, float]:
        if v[0] > v[1]:
            raise ValueError("yaw needs yaw[0] <= yaw[1]")
        return v


class GoalSpawn(_Strict):
    regions: list[RectRegion] = Field(min_length=1)
    clearance: NonNegative = 0.3
    min_start_distance: NonNegative = 0.0


class Spawn(_Strict):
    robot: RobotSpawn
    goal: GoalSpawn


class World(_Strict):
    format: Literal["hybridnav-world/1"]
    name: str
    arena: Arena
    walls: list[Wall] = []
    static_obstacles: list[StaticObstacle] = []
    moving_obstacles: list[MovingObstacle] = []
    random_obstacles: list[RandomObstacle] = []
    spawn: Spawn
    max_episode_time: Positive = 60.0  # [s] of sim time, then the episode is a timeout

    @property
    def half_extent(self) -> tuple[float, float]:
        return self.arena.size[0] / 2.0, self.arena.size[1] / 2.0

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """The arena's inside in the map frame: (x_min, x_max, y_min, y_max)."""
        (cx, cy), (hx, hy) = self.arena.center, self.half_extent
        return cx - hx, cx + hx, cy - hy, cy + hy


def _key(loc: tuple[int | str, ...]) -> str:
    parts: list[str] = []
    for item in loc:
        if isinstance(item, int):
            parts.append(f"[{item}]")
        elif item in ("cylinder", "box", "orbit", "waypoints", "keyframes", "rect"):
            continue  # discriminator tags pydantic inserts; not keys of the file
        else:
            name = "from" if item == "from_" else str(item)
            parts.append(("." if parts else "") + name)
    return "".join(parts) or "<top level>"


def _check_inside(world: World, path: str | Path) -> None:
    x0, x1, y0, y1 = world.bounds
    spawns = (("robot", world.spawn.robot.regions), ("goal", world.spawn.goal.regions))
    for who, regions in spawns:
        for i, r in enumerate(regions):
            if r.x[0] < x0 or r.x[1] > x1 or r.y[0] < y0 or r.y[1] > y1:
                raise WorldError(
                    path,
                    f"spawn.{who}.regions[{i}]",
                    f"region x={list(r.x)} y={list(r.y)} lies outside the arena "
                    f"[{x0:g}, {x1:g}] x [{y0:g}, {y1:g}]",
                )
    ids = [o.id for o in world.static_obstacles] + [o.id for o in world.moving_obstacles]
    ids += [o.id for o in world.random_obstacles]
    seen: set[str] = set()
    for i, oid in enumerate(ids):
        if oid in seen:
            raise WorldError(path, f"obstacle id '{oid}'", f"duplicate id (#{i})")
        seen.add(oid)


def parse_world(data: object, path: str | Path = "<world>") -> World:
    """Validate an already-parsed YAML document."""
    if not isinstance(data, dict):
        raise WorldError(path, "<top level>", "expected a mapping of world keys")
    if data.get("format") != FORMAT:
        raise WorldError(path, "format", f"expected '{FORMAT}', got {data.get('format')!r}")
    try:
        world = World.model_validate(data)
    except ValidationError as exc:
        err = exc.errors()[0]
        raise WorldError(path, _key(err["loc"]), err["msg"]) from None
    _check_inside(world, path)
    return world


def load_world(path: str | Path) -> World:
    """Load and validate a world file; raise `WorldError` naming the file and key."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise WorldError(path, "<file>", f"cannot read: {exc.strerror or exc}") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise WorldError(path, "<yaml>", f"not valid YAML: {exc}") from None
    return parse_world(data, path)
