"""`MarkAge`: a cell's age counts from the first of an unbroken run of updates marking it."""

from __future__ import annotations

import numpy as np

from hybridnav.planning.mark_age import MarkAge


def test_a_mark_that_stays_ages_and_one_that_moves_on_does_not() -> None:
    ages = MarkAge()
    box, walker = np.zeros((1, 4), bool), [np.zeros((1, 4), bool) for _ in range(3)]
    box[0, 0] = True
    for t, w in enumerate(walker):
        w[0, 1 + t] = True  # the walker's mark moves one cell an update
        ages.update(box | w, float(t))
    assert ages.older_than(2.0).tolist() == [[True, False, False, False]]
    assert ages.older_than(0.0).tolist() == [[True, False, False, True]]
    assert ages.older_than(3.0, now=3.0).tolist() == [[True, False, False, False]]
    ages.update(np.zeros((1, 4), bool), 3.0)  # gone for one update: its age starts again
    ages.update(box, 4.0)
    assert not ages.older_than(0.5).any()


def test_a_new_episodes_clock_or_grid_forgets_every_age() -> None:
    ages = MarkAge()
    assert ages.older_than(1.0).size == 0  # nothing seen yet
    marked = np.ones((2, 2), bool)
    ages.update(marked, 10.0)
    ages.update(marked, 20.0)
    assert ages.older_than(10.0).all()
    ages.update(marked, 1.0)  # the clock went back
    assert not ages.older_than(0.5).any()
    ages.update(np.ones((3, 3), bool), 30.0)
    assert ages.older_than(0.0).shape == (3, 3)
