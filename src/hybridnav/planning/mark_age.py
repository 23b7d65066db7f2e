"""How long each cell of a costmap has been an obstacle without a break.

A box dropped in a corridor stays marked; a walker's marks move on with it. Planning
through a gap only beside marks that stayed (`PlannerNode`'s `narrow_seen_min_age`) keeps
the narrow fallback for the box and leaves a walker to the yield rule: on the school floor
every mark's narrow plan went through the gap beside a walker too (NOTES.md, 2026-12-24).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray


class MarkAge:
    """Per cell, the time since which it has been marked in every update (inf: not marked)."""

    def __init__(self) -> None:
        self.since: NDArray[np.float64] | None = None
        self.stamp = -np.inf  # the newest update's time

    def update(self, marked: NDArray[np.bool_], stamp: float) -> None:
        """A new costmap's obstacle cells at time `stamp`; time going back (a new episode's
        clock) or a new grid forgets every age."""
        if self.since is None or self.since.shape != marked.shape or stamp < self.stamp:
            self.since = np.full(marked.shape, np.inf)
        self.since = np.where(marked, np.minimum(self.since, stamp), np.inf)
        self.stamp = stamp

    def older_than(self, age: float, now: float | None = None) -> NDArray[np.bool_]:
        """Cells marked for at least `age` seconds by `now` (default: the newest update)."""
        if self.since is None:
            return np.zeros((0, 0), bool)
        t = self.stamp if now is None else max(now, self.stamp)
        return t - self.since >= age
