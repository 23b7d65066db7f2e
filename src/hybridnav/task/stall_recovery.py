"""A stalled policy: the go-to-goal law on the sub-goal for a moment, then the policy again.

Why (validation worlds' "oscillating" timeouts, far from the goal): after a wait, or in a
room corner, the trained policy can stand for the rest of the episode, v about 0 and its
turn rate flipping between +2 and -2 rad/s every step (the limit cycle through its own
previous action that `hybridnav.task.goal_approach` ends at the goal), or crawling at a
centimetre a second towards a sub-goal in plain view. Nothing stops it: the collision
monitor passes a robot that does not move. So: after `window` commands in a row slower
than `still_speed` (not counting the sub-goal manager's waits), `steps` commands of the
goal approach's law on the sub-goal (turn in place while it is more than `turn_above` off
the heading, then drive at it), whatever the policy says; then the policy has the robot
back, its previous-action input no longer in the cycle. The collision monitor still checks
every command sent; Nav2's rotation shim turns a robot to its path the same way.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from hybridnav.task.goal_approach import GoalApproach


@dataclass
class StallRecovery:
    window: int = 10  # commands in a row below still_speed that are a stall (0: off)
    still_speed: float = 0.05  # [m/s]
    steps: int = 20  # commands the law then drives
    law: GoalApproach = field(default_factory=lambda: GoalApproach(radius=float("inf")))
    slow: int = 0  # commands in a row below still_speed
    left: int = 0  # commands the law still drives

    def reset(self) -> None:
        self.slow = self.left = 0
        self.law.reset()

    def command(
        self, distance: float, bearing: float, v: float, w: float, waiting: bool = False
    ) -> tuple[float, float]:
        """The twist to send for the policy's (v, w), given the sub-goal's distance [m] and
        bearing [rad, robot frame]; `waiting`: the sub-goal manager holds the robot."""
        if self.window <= 0 or waiting:
            self.slow = self.left = 0
            return v, w
        if self.left > 0:
            self.left -= 1
            return self.law.command(distance, bearing, v, w)
        self.slow = self.slow + 1 if abs(v) < self.still_speed else 0
        if self.slow >= self.window:
            self.slow, self.left = 0, self.steps - 1
            self.law.reset()
            return self.law.command(distance, bearing, v, w)
        return v, w
