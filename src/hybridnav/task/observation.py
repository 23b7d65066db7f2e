"""The policy's observation, built by the one function training and the controller share.

Scan (a field of view min-pooled into sectors), clipped to [range_min, range_max]
and divided by range_max; then the distance to the sub-goal (divided by a
normalising distance, capped at 1) and its angle in the robot frame divided by pi.
The `paper` preset stops there. Other presets may add (design section 10) the
previous `frames - 1` pooled scans (motion cues), `frame_stride` control periods apart
(one 0.1 s period moves an obstacle at 0.3 m/s by 3 cm, under one 4-degree sector at 0.5 m;
a stride of 3 makes it 9 cm), the final goal's distance and angle, and the previous
normalised action; `ObservationBuilder` keeps that state.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hybridnav.world.shapes import F


@dataclass(frozen=True)
class ObservationSpec:
    fov_deg: float = 360.0  # centred on straight ahead
    sectors: int = 360
    range_min: float = 0.12
    range_max: float = 3.5
    distance_scale: float = 10.0
    frames: int = 1  # pooled scans: the current one first, then older ones
    frame_stride: int = 1  # control periods between two of those scans
    goal_input: bool = False  # also the final goal's distance and angle
    previous_action: bool = False  # also the previous normalised action (2 values)

    def __post_init__(self) -> None:
        if self.sectors < 1 or self.frames < 1 or self.frame_stride < 1:
            raise ValueError(f"observation: bad spec {self}")
        if not 0 < self.fov_deg <= 360:
            raise ValueError(f"observation: bad spec {self}")

    @property
    def size(self) -> int:
        return self.sectors * self.frames + 2 + 2 * self.goal_input + 2 * self.previous_action


def pool_scan(spec: ObservationSpec, ranges: F, angle_increment: float) -> F:
    """Min-pool the beams inside the field of view into `sectors` values, clipped and scaled."""
    r = np.nan_to_num(
        np.asarray(ranges, float), nan=spec.range_max, posinf=spec.range_max, neginf=spec.range_min
    )
    r = np.clip(r, spec.range_min, spec.range_max)
    n = len(r)
    beams = round(spec.fov_deg / math.degrees(angle_increment))
    beams = min(max(beams, 1), n)
    # beam i looks at angle i * increment; the view is [-fov/2, fov/2) around 0
    idx = (np.arange(beams) - beams // 2) % n
    view = r[idx]
    edges = np.linspace(0, beams, spec.sectors + 1).astype(int)[:-1]
    pooled = np.minimum.reduceat(view, edges)
    return pooled / spec.range_max


def build_observation(
    spec: ObservationSpec,
    ranges: F,
    angle_increment: float,
    subgoal_distance: float,
    subgoal_angle: float,
) -> np.ndarray:
    """The observation of a one-frame spec without extras (stateless)."""
    return ObservationBuilder(spec).build(ranges, angle_increment, subgoal_distance, subgoal_angle)


class ObservationBuilder:
    """Builds observations of one episode; `reset` at each episode start (scan history)."""

    def __init__(self, spec: ObservationSpec) -> None:
        self.spec = spec
        self.history: list[F] = []

    def reset(self) -> None:
        self.history = []

    def build(
        self,
        ranges: F,
        angle_increment: float,
        subgoal_distance: float,
        subgoal_angle: float,
        goal: tuple[float, float] | None = None,
        previous_action: F | None = None,
    ) -> np.ndarray:
        """`goal` is the final goal's (distance, angle); `previous_action` in [-1, 1]^2."""
        spec = self.spec
        pooled = pool_scan(spec, ranges, angle_increment)
        keep = (spec.frames - 1) * spec.frame_stride + 1
        self.history = [pooled, *self.history][:keep]
        while len(self.history) < keep:  # an episode's first steps repeat its first scan
            self.history.append(self.history[-1])
        n = spec.sectors * spec.frames
        obs = np.empty(spec.size, np.float32)
        obs[:n] = np.concatenate(self.history[:: spec.frame_stride])
        obs[n] = min(subgoal_distance / spec.distance_scale, 1.0)
        obs[n + 1] = subgoal_angle / math.pi
        i = n + 2
        if spec.goal_input:
            if goal is None:
                raise ValueError("observation: this spec needs the final goal's distance and angle")
            obs[i] = min(goal[0] / spec.distance_scale, 1.0)
            obs[i + 1] = goal[1] / math.pi
            i += 2
        if spec.previous_action:
            obs[i : i + 2] = 0.0 if previous_action is None else previous_action
        return obs


def relative_target(x: float, y: float, yaw: float, tx: float, ty: float) -> tuple[float, float]:
    """Distance and bearing (robot frame, [-pi, pi]) from pose (x, y, yaw) to (tx, ty)."""
    dx, dy = tx - x, ty - y
    a = math.atan2(dy, dx) - yaw
    return math.hypot(dx, dy), (a + math.pi) % (2 * math.pi) - math.pi
