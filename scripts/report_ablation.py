#!/usr/bin/env python3
"""Write results/ablation/README.md: one row per lever of `results/ablation/levers.yaml`,
each read from its committed evaluate summary (rates with Wilson 95% intervals, failure
counts, the commit it ran at)."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[1]
HERE = REPO / "results" / "ablation"


def cell(iv: dict) -> str:
    return f"{iv['rate']:.0%} [{iv['low']:.0%}, {iv['high']:.0%}]"


def main() -> int:
    levers = yaml.safe_load((HERE / "levers.yaml").read_text())
    lines = [
        "# Issue 12 ablation: what each lever did",
        "",
        "Every row: the same 100 fixed scenarios of `dynamic_8x8` (scenario seed 1000; a row",
        "that names another world ran on that world's), a",
        "deterministic policy (`models/td3_rrt_default.pt`, 50k static + 120k dynamic steps and",
        "81 min of training, unless the row says otherwise), through ROS in lockstep with the",
        "RRT chain; rates with Wilson 95% intervals. Evaluation wall times had a training run",
        "beside them on this 2-core machine (except the first row's). Written by",
        "`scripts/report_ablation.py` from `levers.yaml`.",
        "",
        "| lever | success | collision | timeout | collisions (moving / other) | "
        "commands changed | re-plans / episode | eval wall | file (commit) |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    missing = []
    for row in levers:
        path = (HERE / row["file"]).resolve()
        if not path.exists():
            missing.append(row["file"])
            continue
        ev = json.loads(path.read_text())
        s = ev["summary"]
        iv = s["intervals"]
        hits = s["failures"]["collisions"]
        moving = sum(hits.get("moving obstacle", {}).values())
        other = sum(sum(v.values()) for k, v in hits.items() if k != "moving obstacle")
        safety = s.get("safety")
        changed = f"{safety['changed_share']:.1%}" if safety else "off"
        commit = ev["versions"].get("hybridnav_commit", "")[:10]
        world = Path(ev["world"]).stem
        lever = row["lever"] if world == "dynamic_8x8" else f"**{world}**: {row['lever']}"
        lines.append(
            f"| {lever} | {cell(iv['success'])} | {cell(iv['collision'])} | "
            f"{cell(iv['timeout'])} | {moving} / {other} | {changed} | "
            f"{s['replans']['mean']:.1f} | {ev['wall_s']:.0f} s ({ev['jobs']} jobs) | "
            f"`{row['file']}` ({commit}) |"
        )
    (HERE / "README.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    if missing:
        sys.stderr.write(f"report_ablation.py: no summary yet for {', '.join(missing)}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
