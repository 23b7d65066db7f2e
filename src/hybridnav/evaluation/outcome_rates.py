"""Success, collision and timeout rates of an episode set, each with its Wilson 95% interval:
100 episodes give a rate to about +-10 points, and the interval says so."""

from __future__ import annotations

import math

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
