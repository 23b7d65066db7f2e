"""The agents' normalised action [-1, 1]^2 and the robot's (v, w) box (design section 6)."""

from __future__ import annotations

import numpy as np

from hybridnav.world.robot import MAX_ANGULAR, MAX_LINEAR


def to_command(action: np.ndarray) -> tuple[float, float]:
    """[-1, 1]^2 -> (v in [0, MAX_LINEAR], w in [-MAX_ANGULAR, MAX_ANGULAR])."""
    a = np.clip(np.asarray(action, float).reshape(2), -1.0, 1.0)
    return float((a[0] + 1.0) * 0.5 * MAX_LINEAR), float(a[1] * MAX_ANGULAR)


def from_command(v: float, w: float) -> np.ndarray:
    return np.array([2.0 * v / MAX_LINEAR - 1.0, w / MAX_ANGULAR], np.float32)
