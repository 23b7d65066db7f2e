"""The last few stamped messages of a topic, looked up by time within a tolerance.

A simulator stamps a step's scan and odometry with one time; real drivers do not (an
LDS scan at 5 Hz, odometry at 30 Hz, each stamped by its own driver). So a node pairs a
scan with the odometry nearest its stamp, if that is within `transform_tolerance`
(Nav2's name for the same allowance), never by equal stamps.
"""

from __future__ import annotations

import bisect
from typing import Generic, TypeVar

T = TypeVar("T")


class StampHistory(Generic[T]):
    """Values by stamp [ns], the newest `size` kept (out-of-order arrivals are sorted in)."""

    def __init__(self, size: int = 32) -> None:
        self.size = size
        self.stamps: list[int] = []
        self.values: list[T] = []

    def __len__(self) -> int:
        return len(self.stamps)

    def add(self, stamp: int, value: T) -> None:
        i = bisect.bisect_right(self.stamps, stamp)
        if i and self.stamps[i - 1] == stamp:  # the same stamp again: the newer value
            self.values[i - 1] = value
            return
        self.stamps.insert(i, stamp)
        self.values.insert(i, value)
        if len(self.stamps) > self.size:
            del self.stamps[0], self.values[0]

    def nearest(self, stamp: int, tolerance: int) -> tuple[int, T] | None:
        """The (stamp, value) nearest `stamp` if within `tolerance` ns (a tie: the older)."""
        i = bisect.bisect_left(self.stamps, stamp)
        best = None
        for j in (i - 1, i):
            if 0 <= j < len(self.stamps):
                d = abs(self.stamps[j] - stamp)
                if d <= tolerance and (best is None or d < abs(self.stamps[best] - stamp)):
                    best = j
        return None if best is None else (self.stamps[best], self.values[best])

    def back_from(self, stamp: int, count: int) -> list[tuple[int, T]]:
        """The entry at `stamp` (one that `nearest` gave) and up to `count` older ones,
        newest first."""
        i = bisect.bisect_right(self.stamps, stamp) - 1  # the entry at (or before) `stamp`
        return [(self.stamps[j], self.values[j]) for j in range(i, max(i - count, 0) - 1, -1)]

    def newest(self) -> tuple[int, T] | None:
        return (self.stamps[-1], self.values[-1]) if self.stamps else None

    def clear(self) -> None:
        self.stamps, self.values = [], []
