#!/usr/bin/env python3
"""Compare two evaluations of the same episodes, world by world and episode by episode.

Two runs of `launch.py evaluate` on the same worlds and scenario seed meet the same walkers
at the same moments, so each episode is a pair: this counts the arrivals B won and lost
against A, the collisions B avoided and added, and gives McNemar's exact p-value for each
(`hybridnav.evaluation.outcome_rates.paired_event`). Why: with 50 episodes a world, two
success rates' Wilson intervals overlap for any difference of a few episodes; the pairs say
whether those few are more than chance.

    python scripts/compare_runs.py A B [-o OUT.md]

A and B are `evaluate --suite` folders (one `summary.json` per world beneath them; the
worlds both hold are compared, pooled as well), `evaluate` folders, or `summary.json` files.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "src"))

from hybridnav.evaluation.outcome_rates import PairedEvent, paired_event  # noqa: E402
from hybridnav.records.atomic_write import write_text_atomic  # noqa: E402


def load_run(path: Path) -> dict[str, list[dict]]:
    """{world name: episode records} of an evaluate summary, folder or suite folder; a suite
    folder's worlds in its suite's order (`suite_summary.json`), then any others by name."""
    if path.is_dir() and not (path / "summary.json").exists():
        files = sorted(path.glob("*/summary.json"), key=suite_order(path))
        if not files:
            raise ValueError(f"{path}: no summary.json in it or in a folder beneath it")
    else:
        files = [path / "summary.json" if path.is_dir() else path]
    runs = {}
    for f in files:
        try:
            summary = json.loads(f.read_text())
            episodes = summary["episodes"]
        except (OSError, json.JSONDecodeError, KeyError, TypeError) as e:
            raise ValueError(f"{f}: not an evaluate summary ({type(e).__name__}: {e})") from e
        name = f.parent.name if len(files) > 1 else Path(summary.get("world", f.parent.name)).stem
        runs[name] = episodes
    return runs


def suite_order(folder: Path) -> Callable[[Path], tuple[int, str]]:
    """A sort key for `folder/WORLD/summary.json`: the suite's order, as its summary lists
    the worlds, when there is one (a suite still running has none yet)."""
    try:
        names = [
            w["world"] for w in json.loads((folder / "suite_summary.json").read_text())["worlds"]
        ]
    except (OSError, json.JSONDecodeError, KeyError, TypeError):
        names = []
    rank = {name: i for i, name in enumerate(names)}
    return lambda f: (rank.get(f.parent.name, len(rank)), f.parent.name)


def p_cell(p: float) -> str:
    """A p-value's table cell, bold below 0.05 (paper_tables.p_text has no emphasis)."""
    if p < 0.001:
        return "**< 0.001**"
    return f"**{p:.3f}**" if p < 0.05 else f"{p:.2f}"


def row(name: str, arrived: PairedEvent, collided: PairedEvent) -> str:
    return (
        f"| {name} | {arrived.episodes} | {arrived.in_a} | {arrived.in_b} | {arrived.only_b} | "
        f"{arrived.only_a} | {p_cell(arrived.p_value)} | {collided.in_a} | {collided.in_b} | "
        f"{collided.only_a} | {collided.only_b} | {p_cell(collided.p_value)} |"
    )


def compare(a: dict[str, list[dict]], b: dict[str, list[dict]], labels: tuple[str, str]) -> str:
    """The comparison as markdown: one row per world both runs hold, and the pooled row."""
    common = [w for w in a if w in b]
    if not common:
        raise ValueError(f"{labels[0]} and {labels[1]} have no world in common")
    lines = [
        f"A: `{labels[0]}`, B: `{labels[1]}`; episodes matched by their seed. B won / lost: "
        "episodes only B / only A arrived in; avoided / added: only A / only B collided in; "
        "p: McNemar's exact test (bold below 0.05).",
        "",
        "| world | episodes | A arrived | B arrived | B won | B lost | p | A collided | "
        "B collided | B avoided | B added | p |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    pooled_a, pooled_b = [], []
    for w in common:
        lines.append(row(w, paired_event(a[w], b[w], "SUCCESS"),
                         paired_event(a[w], b[w], "COLLISION")))  # fmt: skip
        pooled_a += [{**r, "seed": (w, r["seed"])} for r in a[w]]
        pooled_b += [{**r, "seed": (w, r["seed"])} for r in b[w]]
    if len(common) > 1:
        lines.append(row("pooled", paired_event(pooled_a, pooled_b, "SUCCESS"),
                         paired_event(pooled_a, pooled_b, "COLLISION")))  # fmt: skip
    for label, only in ((labels[0], a.keys() - b.keys()), (labels[1], b.keys() - a.keys())):
        if only:
            lines += ["", f"Only in `{label}`, not compared: {', '.join(sorted(only))}."]
    return "\n".join(lines) + "\n"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("a", type=Path, help="the run compared against")
    ap.add_argument("b", type=Path, help="the run whose wins and losses are counted")
    ap.add_argument("-o", "--out", type=Path, help="also write the table here (markdown)")
    args = ap.parse_args()
    try:
        text = compare(load_run(args.a), load_run(args.b), (str(args.a), str(args.b)))
    except ValueError as e:
        sys.stderr.write(f"compare_runs.py: {e}\n")
        return 2
    sys.stdout.write(text)
    if args.out:
        write_text_atomic(args.out, text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
