"""The paper's Tables 1-3 from a campaign's runs: statistics across seeds and the tables as
Markdown, each of our rows beside the paper's numbers.

Across seeds a metric is given as mean, standard deviation and the 95% interval of the mean
(Student's t, n - 1 degrees of freedom); Table 2's p-values are Welch's t-test against TD3
alone (design section 7). Table 1 reads each run's `episodes.csv`: the final reward is the
mean return of the episodes that ended in the last `window` steps, the reward variance their
standard deviation, and the value-estimate error the mean of (Q(s0, pi(s0)) - discounted
return)^2 over them, next to the two means (which side of the return the critic errs on).
The paper gives no unit or normalisation for its MSE (0.002 .. 0.033), so ours, in the
reward's own units, is not comparable in size, only in order.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy import stats

from hybridnav.evaluation.failure_analysis import (
    ARENA_WALL,
    BOX,
    INTERIOR_WALL,
    MOVING,
    STATIC,
    TIMEOUT_CLASSES,
)

# The paper's numbers (paper section 5): Table 1 reward "variance" is final reward +- std.
PAPER_TABLE1 = {
    "td3_rrt": ("1800 ± 45", "0.002"),
    "td3": ("1600 ± 70", "0.008"),
    "ddpg": ("980 ± 65", "0.021"),
    "sac": ("570 ± 80", "0.033"),
}
PAPER_TABLE2 = {  # success %, path length m, computation time s/episode
    "td3_rrt": ("92 ± 3", "5.3", "1.8 ± 0.2"),
    "td3": ("81 ± 5", "5.9", "1.3 ± 0.1"),
    "ddpg": ("68 ± 4", "6.8", "1.1 ± 0.1"),
    "sac": ("49 ± 6", "7.4", "1.0 ± 0.1"),
}
PAPER_TABLE2_P = ("0.008", "0.012", "0.016")
PAPER_TABLE3 = {  # path length m, planning time s, success %, smoothness
    "astar": ("4.8", "0.3", "76", "0.42"),
    "rrt": ("5.1", "0.5", "92", "0.18"),
    "prm": ("4.6", "0.8", "68", "0.35"),
}
NAMES = {
    "td3_rrt": "TD3+RRT", "td3": "TD3", "ddpg": "DDPG", "sac": "SAC",
    "td3_rrt_scratch": "TD3+RRT, no transfer", "astar": "A*", "rrt": "RRT", "prm": "PRM",
    "dwa_rrt": "DWA+RRT", "dwa": "DWA",
}  # fmt: skip


@dataclass
class SeedStats:
    mean: float
    std: float
    low: float
    high: float
    n: int

    def text(self, fmt: str = ".2f", scale: float = 1.0) -> str:
        if self.n == 0:
            return "n/a"
        m, s = self.mean * scale, self.std * scale
        if self.n == 1:
            return f"{m:{fmt}} (1 seed)"
        return f"{m:{fmt}} ± {s:{fmt}} [{self.low * scale:{fmt}}, {self.high * scale:{fmt}}]"


def seed_stats(values: list[float]) -> SeedStats:
    """Mean, sample std and the t-interval of the mean of one value per seed."""
    v = np.asarray([x for x in values if x is not None and math.isfinite(x)], float)
    n = len(v)
    if n == 0:
        return SeedStats(math.nan, math.nan, math.nan, math.nan, 0)
    mean = float(v.mean())
    if n == 1:
        return SeedStats(mean, math.nan, math.nan, math.nan, 1)
    std = float(v.std(ddof=1))
    half = float(stats.t.ppf(0.975, n - 1)) * std / math.sqrt(n)
    return SeedStats(mean, std, mean - half, mean + half, n)


def welch_p(a: list[float], b: list[float]) -> float:
    """Welch's two-sided t-test p-value (nan with fewer than 2 finite values a side)."""
    a, b = ([x for x in v if x is not None and math.isfinite(x)] for v in (a, b))
    if len(a) < 2 or len(b) < 2:
        return math.nan
    if np.std(a) == 0 and np.std(b) == 0:
        return 0.0 if np.mean(a) != np.mean(b) else 1.0
    return float(stats.ttest_ind(a, b, equal_var=False).pvalue)


def p_text(p: float) -> str:
    return "n/a" if not math.isfinite(p) else f"{p:.3f}"


@dataclass
class Convergence:
    final_reward: float
    reward_std: float
    value_mse: float
    q_start: float  # mean Q(s0, pi(s0)): what the critic expected
    discounted_return: float  # mean discounted return from s0: what the episodes got
    episodes: int


def convergence(episodes_csv: Path, window: int = 50_000) -> Convergence:
    """Table 1's numbers of one run: its episodes ending in the last `window` steps."""
    with open(episodes_csv, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return Convergence(math.nan, math.nan, math.nan, math.nan, math.nan, 0)
    last = int(rows[-1]["global_step"])
    tail = [r for r in rows if int(r["global_step"]) > last - window]
    ret = np.array([float(r["return"]) for r in tail])
    q = np.array([float(r["q_start"]) for r in tail])
    g = np.array([float(r["discounted_return"]) for r in tail])
    return Convergence(float(ret.mean()), float(ret.std()), float(np.mean((q - g) ** 2)),
                       float(q.mean()), float(g.mean()), len(tail))  # fmt: skip


def steps_text(n: int) -> str:
    return f"{n // 1000}k" if n >= 1000 and n % 1000 == 0 else str(n)


def table1(runs: dict[str, list[Path]], window: int) -> str:
    """`runs`: config name -> its seeds' run directories."""
    lines = [
        f"| algorithm | final reward (last {steps_text(window)} steps, mean ± std across seeds) | "
        "reward std within a run | value-estimate MSE | Q at the start | discounted return "
        "from the start | paper: reward | paper: MSE |",
        "| --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for name in ("td3_rrt", "td3", "ddpg", "sac"):
        conv = [convergence(d / "episodes.csv", window) for d in runs.get(name, [])]
        fr = seed_stats([c.final_reward for c in conv])
        sd = seed_stats([c.reward_std for c in conv])
        mse = seed_stats([c.value_mse for c in conv])
        q = seed_stats([c.q_start for c in conv])
        g = seed_stats([c.discounted_return for c in conv])
        paper = PAPER_TABLE1[name]
        lines.append(f"| {NAMES[name]} | {fr.text('.0f')} | {sd.text('.0f')} | "
                     f"{mse.text('.1f')} | {q.text('.0f')} | {g.text('.0f')} | {paper[0]} | "
                     f"{paper[1]} |")  # fmt: skip
    return "\n".join(lines)


def per_seed(summaries: list[dict], key: str) -> list[float]:
    """One value per seed from evaluate summaries: a rate, or an episode metric's mean."""
    out = []
    for s in summaries:
        summ = s["summary"]
        if key == "path_length_success":  # a failed episode's path says little about the route
            ok = [e["path_length"] for e in s["episodes"] if e["outcome"] == "SUCCESS"]
            out.append(float(np.mean(ok)) if ok else math.nan)
        elif key in ("success", "collision", "timeout"):
            out.append(summ["intervals"][key]["rate"])
        else:
            out.append(summ[key]["mean"])
    return out


TABLE2_METRICS = [  # key, label, format, scale
    ("success", "success rate (%)", ".0f", 100.0),
    ("collision", "collision rate (%)", ".0f", 100.0),
    ("path_length", "path length (m)", ".2f", 1.0),
    ("path_length_success", "path length, successful episodes (m)", ".2f", 1.0),
    ("computation_time", "computation time (s/episode)", ".2f", 1.0),
    ("cumulative_reward", "cumulative reward", ".0f", 1.0),
]


def table2(evals: dict[str, list[dict]]) -> str:
    """`evals`: config name -> its seeds' final evaluate summaries."""
    names = [n for n in ("td3_rrt", "td3", "ddpg", "sac") if n in evals]
    head = " | ".join(NAMES[n] for n in names)
    lines = [f"| metric | {head} | p (TD3+RRT vs TD3, Welch) |",
             "| --- |" + " --- |" * (len(names) + 1)]  # fmt: skip
    paper_rows = {  # the paper's row after ours: its index in PAPER_TABLE2, the paper's label
        "success": (0, "success rate (%)"),
        "path_length_success": (1, "avg. path length (m), which episodes not said"),
        "computation_time": (2, "computation time (s/episode)"),
    }
    for key, label, fmt, scale in TABLE2_METRICS:
        cells = [seed_stats(per_seed(evals[n], key)).text(fmt, scale) for n in names]
        p = welch_p(per_seed(evals.get("td3_rrt", []), key), per_seed(evals.get("td3", []), key))
        lines.append(f"| {label} | " + " | ".join(cells) + f" | {p_text(p)} |")
        if key in paper_rows:
            i, paper_label = paper_rows[key]
            paper = " | ".join(PAPER_TABLE2[n][i] for n in names)
            lines.append(f"| paper: {paper_label} | {paper} | {PAPER_TABLE2_P[i]} |")
    return "\n".join(lines)


def table3(evals: dict[str, list[dict]]) -> str:
    """`evals`: planner -> the TD3+RRT controller's evaluate summaries (one per seed)."""
    lines = [
        "| planner | path length (m) | planning time (s/episode) | success (%) | smoothness "
        "(rad/s per step) | paper: path, time, success, smoothness |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for planner in ("astar", "rrt", "prm"):
        runs = evals.get(planner, [])
        cells = [
            seed_stats(per_seed(runs, "path_length")).text(".2f"),
            seed_stats(per_seed(runs, "planning_time_total")).text(".2f"),
            seed_stats(per_seed(runs, "success")).text(".0f", 100.0),
            seed_stats(per_seed(runs, "smoothness")).text(".2f"),
        ]
        lines.append(f"| {NAMES[planner]} | " + " | ".join(cells) + " | "
                     + ", ".join(PAPER_TABLE3[planner]) + " |")  # fmt: skip
    return "\n".join(lines)


DEFAULT_ROWS = {  # extra rows: the project's recommendation beside the paper's method
    "td3_rrt": "TD3+RRT, `paper` preset (this campaign's runs)",
    "default_alone": "TD3+RRT, `default` preset: the learned controller alone",
    "default_navigate": "TD3+RRT, `default` preset + collision monitor, reverse, goal approach, "
    "yielding (what `navigate` runs)",
}


ROW_METRICS = [*TABLE2_METRICS[:2], ("timeout", "timeout rate (%)", ".0f", 100.0),
               *TABLE2_METRICS[2:]]  # fmt: skip


def table_rows(evals: dict[str, list[dict]], rows: dict[str, str]) -> list[str]:
    """One row per configuration (`rows`: name -> label) of Table 2's metrics and the timeout
    rate across its seeds' evaluate summaries (`evals`: name -> summaries), with a header."""
    lines = ["| configuration | seeds | " + " | ".join(m[1] for m in ROW_METRICS) + " |",
             "| --- | --- |" + " --- |" * len(ROW_METRICS)]  # fmt: skip
    for name, label in rows.items():
        runs = evals.get(name, [])
        cells = [seed_stats(per_seed(runs, k)).text(fmt, scale) for k, _, fmt, scale in ROW_METRICS]
        lines.append(f"| {label} | {len(runs)} | " + " | ".join(cells) + " |")
    return lines


def table_default(evals: dict[str, list[dict]]) -> str:
    """`evals`: row name (DEFAULT_ROWS) -> its seeds' evaluate summaries."""
    lines = table_rows(evals, DEFAULT_ROWS)
    success, path, time = PAPER_TABLE2["td3_rrt"]
    # the paper: 5 seeds, collisions "near 8%" (section 5.2), reward "about 1850 ± 50" (5.1);
    # its path length under ours of the successful episodes, as in Table 2
    paper = ["paper: TD3+RRT", "5", success, "8", "n/a", "n/a", path, time, "1850 ± 50"]
    lines.append("| " + " | ".join(paper) + " |")
    return "\n".join(lines)


DWA_ROWS = {  # a classical baseline the paper did not run, beside the campaign's TD3 runs
    "td3_rrt": "TD3+RRT, `paper` preset (this campaign's runs)",
    "dwa_rrt": "DWA+RRT: the dynamic window approach on the same RRT sub-goals",
    "td3": "TD3 alone (this campaign's runs)",
    "dwa": "DWA alone: straight to the goal, no planner",
}


def table_dwa(evals: dict[str, list[dict]]) -> str:
    """`evals`: DWA_ROWS name -> evaluate summaries (DWA is deterministic: one each)."""
    return "\n".join(table_rows(evals, DWA_ROWS))


HITS = (ARENA_WALL, INTERIOR_WALL, STATIC, MOVING, BOX)


def table_outcomes(evals: dict[str, list[dict]]) -> str:
    """How the episodes ended, per configuration: collisions by what was hit, timeouts by
    class, each in % of the scenarios, mean over seeds. `evals`: name -> seeds' summaries."""
    head = ["success", *(f"hit {h}" for h in HITS), *(f"timeout {t}" for t in TIMEOUT_CLASSES),
            "not classified"]  # fmt: skip
    lines = ["| configuration | seeds | " + " | ".join(head) + " |",
             "| --- | --- |" + " --- |" * len(head)]  # fmt: skip
    for name, runs in evals.items():
        shares = []
        for s in runs:
            n = max(len(s["episodes"]), 1)
            fail = s["summary"]["failures"]
            hits = [sum(fail["collisions"].get(h, {}).values()) for h in HITS]
            outs = [fail["timeouts"].get(t, 0) for t in TIMEOUT_CLASSES]
            ok = sum(e["outcome"] == "SUCCESS" for e in s["episodes"])
            other = len(s["episodes"]) - ok - sum(hits) - sum(outs)  # "unknown" in its table
            shares.append([100.0 * v / n for v in (ok, *hits, *outs, other)])
        cells = [f"{v:.0f}" for v in np.mean(shares, axis=0)] if shares else ["n/a"] * len(head)
        lines.append(f"| {NAMES[name]} | {len(runs)} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


WORLDS_ROWS = ("td3_rrt", "td3", "ddpg", "sac", "dwa_rrt", "dwa")
WORLDS_METRICS = [  # key, label, format, scale, the paper's number per configuration
    ("success", "success (%)", ".0f", 100.0, {n: v[0] for n, v in PAPER_TABLE2.items()}),
    ("collision", "collisions (%)", ".0f", 100.0, {"td3_rrt": "8"}),  # "near 8%" (5.2)
    ("timeout", "timeouts (%)", ".0f", 100.0, {}),
    ("path_length_success", "path length, successful episodes (m)", ".2f", 1.0,
     {n: v[1] for n, v in PAPER_TABLE2.items()}),
]  # fmt: skip


def table2_worlds(
    a: dict[str, list[dict]], b: dict[str, list[dict]], world_a: str, world_b: str
) -> str:
    """Table 2's rates and route lengths of one configuration in two worlds (`a`, `b`: name ->
    its seeds' evaluate summaries) beside the paper's, with Welch's p-value between the two
    worlds: whether a world, not the method, made a number (issue 27)."""
    lines = [f"| configuration | metric | {world_a} (ours) | {world_b} (ours) | paper | "
             f"p ({world_a} vs {world_b}, Welch) |",
             "| --- | --- | --- | --- | --- | --- |"]  # fmt: skip
    for name in WORLDS_ROWS:
        if not a.get(name) and not b.get(name):
            continue
        for key, label, fmt, scale, paper in WORLDS_METRICS:
            va, vb = per_seed(a.get(name, []), key), per_seed(b.get(name, []), key)
            cells = [seed_stats(v).text(fmt, scale) for v in (va, vb)]
            lines.append(f"| {NAMES[name]} | {label} | {cells[0]} | {cells[1]} | "
                         f"{paper.get(name, 'n/a')} | {p_text(welch_p(va, vb))} |")  # fmt: skip
    return "\n".join(lines)
