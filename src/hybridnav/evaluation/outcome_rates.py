"""Success, collision and timeout rates of an episode set, each with its Wilson 95% interval:
100 episodes give a rate to about +-10 points, and the interval says so. Two runs of the same
episodes are compared episode by episode (McNemar's exact test), which tells a real
difference from noise long before their intervals part."""

from __future__ import annotations

import math
from dataclasses import dataclass

OUTCOMES = ("SUCCESS", "COLLISION", "TIMEOUT")
Z95 = 1.959963984540054


def wilson_interval(k: int, n: int, z: float = Z95) -> tuple[float, float]:
    """Wilson score interval of a proportion k/n (exact at k = 0 and k = n, unlike k/n +- ...)."""
    if n <= 0:
        return (0.0, 1.0)
    p = k / n
    denom = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    return (max(0.0, centre - half), min(1.0, centre + half))


def outcome_rates(outcomes: list[str]) -> dict[str, dict[str, float]]:
    """{"success": {"rate", "low", "high", "count"}, ...} over `outcomes` (ABORTED counts in n)."""
    n = len(outcomes)
    out = {}
    for name in OUTCOMES:
        k = outcomes.count(name)
        low, high = wilson_interval(k, n)
        out[name.lower()] = {"rate": k / n if n else 0.0, "low": low, "high": high, "count": k}
    return out


def mcnemar_p(only_a: int, only_b: int) -> float:
    """McNemar's exact two-sided p-value for two runs of the same episodes.

    `only_a`: episodes where the event (an arrival, a collision) happened in run A and not in
    run B; `only_b`: the other way round. The episodes where both runs agree say nothing
    about which run is better; under "no difference" each discordant episode is a fair coin,
    and p is the chance of a split at least this uneven. Two runs on the same scenarios meet
    the same walkers at the same moments, so this is sharper than comparing two Wilson
    intervals: 10 arrivals won against 1 lost in 50 episodes is p = 0.012, though the two
    rates' intervals overlap."""
    n = only_a + only_b
    if n == 0:
        return 1.0
    tail = sum(math.comb(n, i) for i in range(min(only_a, only_b) + 1)) / 2**n
    return min(1.0, 2 * tail)


@dataclass(frozen=True)
class PairedEvent:
    """How often one event happened in two runs of the same episodes, episode by episode."""

    episodes: int
    in_a: int
    in_b: int
    only_a: int
    only_b: int

    @property
    def p_value(self) -> float:
        return mcnemar_p(self.only_a, self.only_b)


def paired_event(a: list[dict], b: list[dict], outcome: str) -> PairedEvent:
    """Episode records of two runs (evaluate's `episodes`), matched by their episode seed:
    how often each ended in `outcome`, and in how many only one of them did. Both runs must
    hold the same episodes (a ValueError names a seed that one lacks)."""
    by_seed = {}
    for name, records in (("A", a), ("B", b)):
        seeds = {r["seed"]: r["outcome"] == outcome for r in records}
        if len(seeds) != len(records):
            raise ValueError(f"run {name} holds an episode seed twice")
        by_seed[name] = seeds
    for name, other in (("A", "B"), ("B", "A")):
        missing = by_seed[name].keys() - by_seed[other].keys()
        if missing:
            raise ValueError(
                f"run {name} has {len(missing)} episode(s) run {other} lacks "
                f"(seed {min(missing)}): not runs of the same episodes"
            )
    ea, eb = by_seed["A"], by_seed["B"]
    return PairedEvent(
        episodes=len(ea),
        in_a=sum(ea.values()),
        in_b=sum(eb.values()),
        only_a=sum(ea[s] and not eb[s] for s in ea),
        only_b=sum(eb[s] and not ea[s] for s in ea),
    )
