"""The stall recovery: the goal approach's law on the sub-goal after a policy stands still."""

from __future__ import annotations

import math

from hybridnav.task.stall_recovery import StallRecovery
from hybridnav.world.robot import MAX_ANGULAR, MAX_LINEAR


def test_a_rocking_policy_gets_the_law_after_window_commands_for_steps_commands():
    stall = StallRecovery(window=3, steps=4)
    rocking = [(0.0, 2.0), (0.01, -2.0), (0.0, 2.0)]
    out = [stall.command(1.0, math.radians(120), v, w) for v, w in rocking]
    assert out[:2] == rocking[:2]  # still the policy's
    assert out[2] == (0.0, MAX_ANGULAR)  # the sub-goal 120 deg to the left: turn in place
    # the law drives on whatever the policy says, then hands back
    law = [stall.command(1.0, 0.0, 0.0, -2.0) for _ in range(3)]
    assert law == [(MAX_LINEAR, 0.0)] * 3
    assert stall.command(1.0, 0.0, 0.0, -2.0) == (0.0, -2.0)


def test_a_moving_policy_a_wait_and_window_0_are_left_alone():
    stall = StallRecovery(window=3, steps=4)
    for k in range(10):  # slow, but moving every other step
        v = 0.2 if k % 2 else 0.0
        assert stall.command(1.0, 1.0, v, 1.0) == (v, 1.0)
    for _ in range(10):  # the sub-goal manager holds the robot: a stop that is meant
        assert stall.command(1.0, 1.0, 0.0, 0.0, waiting=True) == (0.0, 0.0)
    off = StallRecovery(window=0)
    assert all(off.command(1.0, 1.0, 0.0, 2.0) == (0.0, 2.0) for _ in range(30))


def test_reset_forgets_a_stall_in_progress():
    stall = StallRecovery(window=2, steps=5)
    stall.command(1.0, 0.0, 0.0, 0.0)
    stall.reset()
    assert stall.command(1.0, 0.0, 0.0, 1.0) == (0.0, 1.0)  # one slow command since reset
