"""Wilson intervals against scipy's binomial test, and at the ends of the range; McNemar's
exact test against the same binomial test, and episodes paired by their seed."""

from __future__ import annotations

import pytest

from hybridnav.evaluation.outcome_rates import (
    mcnemar_p,
    outcome_rates,
    paired_event,
    wilson_interval,
)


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


@pytest.mark.parametrize(("only_a", "only_b"), [(1, 10), (2, 8), (15, 0), (18, 27), (3, 3)])
def test_mcnemar_p_is_the_two_sided_binomial_test_of_the_discordant_episodes(
    only_a: int, only_b: int
) -> None:
    from scipy.stats import binomtest

    expected = binomtest(only_a, only_a + only_b, 0.5).pvalue
    assert mcnemar_p(only_a, only_b) == pytest.approx(expected, rel=1e-12)
    assert mcnemar_p(only_b, only_a) == mcnemar_p(only_a, only_b)


def test_mcnemar_p_without_discordant_episodes_is_one() -> None:
    assert mcnemar_p(0, 0) == 1.0 and mcnemar_p(1, 1) == 1.0


def episodes(outcomes: str) -> list[dict]:
    names = {"S": "SUCCESS", "C": "COLLISION", "T": "TIMEOUT"}
    return [{"seed": 100 + k, "outcome": names[o]} for k, o in enumerate(outcomes)]


def test_paired_event_matches_episodes_by_seed_not_by_order() -> None:
    a = episodes("SSCTS")
    b = list(reversed(episodes("SCSSC")))  # another order: the seeds pair them
    arrived = paired_event(a, b, "SUCCESS")
    assert (arrived.episodes, arrived.in_a, arrived.in_b) == (5, 3, 3)
    assert (arrived.only_a, arrived.only_b) == (2, 2)  # seeds 101, 104 | 102, 103
    collided = paired_event(a, b, "COLLISION")
    assert (collided.in_a, collided.in_b, collided.only_a, collided.only_b) == (1, 2, 1, 2)
    assert collided.p_value == 1.0


def test_paired_event_refuses_runs_of_other_episodes() -> None:
    with pytest.raises(ValueError, match=r"run B has 1 episode.*seed 105"):
        paired_event(episodes("SS"), [*episodes("SS"), {"seed": 105, "outcome": "SUCCESS"}],
                     "SUCCESS")  # fmt: skip
    with pytest.raises(ValueError, match="run A holds an episode seed twice"):
        paired_event([*episodes("S"), *episodes("C")], episodes("S"), "SUCCESS")
