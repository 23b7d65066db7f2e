"""The paper's tables' statistics: the t-interval across seeds, Welch's test, and Table 2 in two
worlds (issue 27) from evaluate summaries."""

from __future__ import annotations

import math

import pytest

from hybridnav.evaluation.paper_tables import seed_stats, table2_worlds, welch_p


def summary(success: int, collision: int, paths: list[float]) -> dict:
    """An evaluate summary of `success + collision` episodes (the rest time out: none here)."""
    n = success + collision
    episodes = [{"outcome": "SUCCESS", "path_length": p} for p in paths[:success]]
    episodes += [{"outcome": "COLLISION", "path_length": 1.0} for _ in range(collision)]
    rates = {"success": success / n, "collision": collision / n, "timeout": 0.0}
    return {"summary": {"intervals": {k: {"rate": v} for k, v in rates.items()}},
            "episodes": episodes}  # fmt: skip


def test_seed_stats_gives_the_t_interval_of_the_mean() -> None:
    s = seed_stats([1.0, 2.0, 3.0])
    assert (s.mean, s.std, s.n) == (2.0, 1.0, 3)
    assert s.high - s.mean == pytest.approx(4.302653 / math.sqrt(3), rel=1e-5)
    assert seed_stats([5.0, math.nan]).text(".1f") == "5.0 (1 seed)"


def test_welch_p_leaves_out_seeds_without_a_value() -> None:
    assert welch_p([1.0, 2.0, 3.0], [4.0, 5.0, math.nan, 6.0]) == pytest.approx(0.0213, abs=1e-3)
    assert math.isnan(welch_p([1.0, math.nan], [2.0, 3.0]))


def test_table2_in_two_worlds_sets_each_configuration_beside_the_paper() -> None:
    a = {"td3": [summary(1, 9, [8.0]), summary(2, 8, [7.0, 11.0]), summary(0, 10, [])]}
    b = {"td3": [summary(8, 2, [5.0] * 8), summary(7, 3, [6.0] * 7)],
         "dwa": [summary(5, 5, [4.0] * 5)]}  # fmt: skip
    rows = [r.split(" | ") for r in table2_worlds(a, b, "here", "there").splitlines()[2:]]
    assert [r[0].lstrip("| ") for r in rows] == ["TD3"] * 4 + ["DWA"] * 4
    success = rows[0]
    assert success[1:5] == ["success (%)", "10 ± 10 [-15, 35]", "75 ± 7 [11, 139]", "81 ± 5"]
    assert float(success[5].rstrip(" |")) == pytest.approx(
        welch_p([0.1, 0.2, 0.0], [0.8, 0.7]), abs=5e-4
    )
    path = rows[3]  # the successful episodes' mean path: seed 3 of `a` had none
    assert path[2:4] == ["8.50 ± 0.71 [2.15, 14.85]", "5.50 ± 0.71 [-0.85, 11.85]"]
    assert rows[4][2:6] == ["n/a", "50 (1 seed)", "n/a", "n/a |"]  # DWA: one evaluation, here none
