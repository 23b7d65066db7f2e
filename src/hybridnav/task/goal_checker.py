"""When a goal is reached, decided by the navigation stack itself (not the simulator).

A robot has no simulator to tell it that it arrived: Nav2's controller server asks a goal
checker plugin each cycle, and its `StoppedGoalChecker` says "reached" once the robot is
within `xy_goal_tolerance` of the goal and slower than the stopped velocities. This is that
rule without the heading (the task's goals are points, design section 6). The controller
uses both, as Nav2's controller server does: `within` to command a stop inside the
tolerance, `reached` to tell the navigator, which then finishes the goal with SUCCEEDED.
Defaults are Nav2's; the experiments set 0.2 m (the paper's) and no speed condition, so
that they judge exactly the step the simulator's ground truth ends an episode on.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class GoalChecker:
    xy_goal_tolerance: float = 0.25  # [m] Nav2's default
    trans_stopped_velocity: float = 0.25  # [m/s] at or below: stopped (inf: any speed)
    rot_stopped_velocity: float = 0.25  # [rad/s]

    def __post_init__(self) -> None:
        for name in ("xy_goal_tolerance", "trans_stopped_velocity", "rot_stopped_velocity"):
            value = getattr(self, name)
            if not value > 0:  # NaN too
                raise ValueError(f"goal checker: {name} must be > 0, got {value}")

    def within(self, x: float, y: float, goal: tuple[float, float]) -> bool:
        return math.hypot(goal[0] - x, goal[1] - y) < self.xy_goal_tolerance

    def stopped(self, v: float, w: float) -> bool:
        return abs(v) <= self.trans_stopped_velocity and abs(w) <= self.rot_stopped_velocity

    def reached(self, x: float, y: float, goal: tuple[float, float], v: float, w: float) -> bool:
        return self.within(x, y, goal) and self.stopped(v, w)
