"""Pairing by time within a tolerance (scans and odometry of real drivers)."""

from __future__ import annotations

from hybridnav.task.stamp_history import StampHistory


def test_nearest_within_tolerance() -> None:
    h: StampHistory[str] = StampHistory(size=3)
    for stamp, v in ((100, "a"), (300, "c"), (200, "b")):  # out of order
        h.add(stamp, v)
    assert h.nearest(200, 0) == (200, "b")
    assert h.nearest(207, 10) == (200, "b")
    assert h.nearest(293, 10) == (300, "c")
    assert h.nearest(250, 10) is None
    assert h.nearest(150, 50) == (100, "a")  # a tie: the older
    h.add(400, "d")  # the oldest goes
    assert len(h) == 3 and h.nearest(100, 0) is None
    assert h.newest() == (400, "d")
    h.add(400, "e")
    assert h.newest() == (400, "e") and len(h) == 3
    h.clear()
    assert h.newest() is None and h.nearest(400, 10**9) is None


def test_back_from_gives_an_entry_and_the_older_ones_newest_first() -> None:
    h: StampHistory[str] = StampHistory()
    for k in range(5):
        h.add(k * 100, f"v{k}")
    assert h.back_from(300, 2) == [(300, "v3"), (200, "v2"), (100, "v1")]
    assert h.back_from(100, 3) == [(100, "v1"), (0, "v0")]  # no more before it
    assert h.back_from(-5, 2) == []
