"""Wilson intervals against scipy's binomial test, and at the ends of the range."""

from __future__ import annotations

import pytest

from hybridnav.evaluation.outcome_rates import outcome_rates, wilson_interval


@pytest.mark.parametrize(("k", "n"), [(61, 100), (3, 40), (95, 100), (1, 7)])
def test_wilson_interval_matches_scipy(k: int, n: int) -> None:
    from scipy.stats import binomtest

    ci = binomtest(k, n).proportion_ci(method="wilson")
    assert wilson_interval(k, n) == pytest.approx((ci.low, ci.high), abs=1e-12)


def test_wilson_interval_at_the_ends() -> None:
    # all successes: the upper end is 1, the lower end n / (n + z^2)
    low, high = wilson_interval(20, 20)
    assert high == 1.0 and low == pytest.approx(20 / (20 + 1.959963984540054**2))
    assert wilson_interval(0, 10)[0] == 0.0 and wilson_interval(0, 0) == (0.0, 1.0)


def test_outcome_rates_count_every_episode() -> None:
    rates = outcome_rates(["SUCCESS"] * 7 + ["COLLISION"] * 2 + ["ABORTED"])
    assert rates["success"]["rate"] == 0.7 and rates["success"]["count"] == 7
    assert rates["collision"]["rate"] == 0.2 and rates["timeout"]["count"] == 0
    assert rates["success"]["low"] < 0.7 < rates["success"]["high"]
