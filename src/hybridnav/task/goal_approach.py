"""The last half metre: a plain go-to-goal law takes over from the policy near the goal.

Why the trained policies time out at the goal (issue 12; the "oscillating" timeouts of
the failure table): within about 0.4 m of the goal they stop driving (v = 0) and flip
their turn rate between +2 and -2 rad/s every step, a limit cycle through their own
previous action (an input of the `default` preset): the command of one step is the input
that produces the opposite command in the next. The goal is there, 40-60 degrees off the
heading, and never reached; at this distance one step's progress reward is smaller than
its noise, so training does not punish it. Nav2 hands the same last stretch to simple
laws (its rotation shim, the "approach" of its docking server); so does this: within
`radius` of the final goal, rotate in place while the goal is more than `turn_above` off
the heading (until it is within `turn_below`), then drive at it, slowing on the bearing.
The policy's command is used everywhere else, and the collision monitor still checks
whatever is sent.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from hybridnav.world.robot import MAX_ANGULAR, MAX_LINEAR


@dataclass
class GoalApproach:
    radius: float = 0.5  # [m] from the final goal, where the law takes over
    turn_above: float = math.radians(30)  # [rad] bearing that starts a turn in place
    turn_below: float = math.radians(10)  # [rad] bearing that ends it
    gain: float = 3.0  # turn rate per radian of bearing, capped at MAX_ANGULAR
    turning: bool = False

    def reset(self) -> None:
        self.turning = False

    def active(self, distance: float) -> bool:
        return distance <= self.radius

    def command(self, distance: float, bearing: float, v: float, w: float) -> tuple[float, float]:
        """The twist to send for the policy's (v, w), given the final goal's distance [m]
        and bearing [rad, robot frame]."""
        if not self.active(distance):
            self.turning = False
            return v, w
        if abs(bearing) > self.turn_above:
            self.turning = True
        elif abs(bearing) < self.turn_below:
            self.turning = False
        w = max(-MAX_ANGULAR, min(MAX_ANGULAR, self.gain * bearing))
        if self.turning:
            return 0.0, w
        return MAX_LINEAR * math.cos(bearing) ** 2, w
