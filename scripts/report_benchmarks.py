#!/usr/bin/env python3
"""Rewrite the README's "Measured here" table from the benchmark JSON under results/.

Every number in that table is read from a committed JSON, with the date and commit it
was measured at, so a number cannot outlive its measurement unnoticed: `make bench`
reruns the benchmarks and then this script.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
BEGIN, END = "<!-- bench-table: begin -->", "<!-- bench-table: end -->"


# the worlds the policies never trained on; warehouse_10x10 was held out until two monitor
# levers were designed from its failures (2026-12-16), plaza_9x9 since, until it decided
# which policy is the default (2026-12-16, session 8; the default's row was measured before),
# office_10x8 until its first evaluation's failures were looked into (session 9); clinic_10x9
# since (session 9), evaluated once with the default of that day
HELD_OUT = {
    "clinic_10x9": "85% success (held out)",
    "office_10x8": "85% success (held out for its first row)",
    "plaza_9x9": "85% success (held out until session 8)",
    "warehouse_10x10": "85% success (no longer held out)",
}


def load(name: str) -> dict:
    path = REPO / "results" / name
    return json.loads(path.read_text()) if path.exists() else {}


def when(d: dict) -> str:
    if not d.get("commit"):
        return "no date/commit recorded"
    return f"{d['date'][:10]}, {d['commit'][:10]}"


def rows() -> list[tuple[str, str, str, str]]:
    out = []
    sim = load("bench_sim.json")
    if sim:
        out.append(("simulator core, 360-beam LiDAR",
                    f"{sim['core']['analytic_360']['median_steps_per_s']:.0f} steps/s", "1500",
                    f"bench_sim ({when(sim)})"))  # fmt: skip
    chain = load("bench_chain.json")
    if chain:
        cur = chain["results"]["current"]
        nav, nav_nr = cur["navigate_median"], cur["navigate_no_record_median"]
        base = chain["results"].get("baseline")
        vs = ""
        if base:
            b = base["navigate_median"]
            vs = f" (baseline {chain['baseline_commit'][:10]}: {b['steps_per_s']:.0f})"
        src = f"bench_chain ({when(chain)})"
        out += [
            (
                "navigate, all nodes + recorder, lockstep",
                f"{nav['steps_per_s']:.0f} steps/s{vs}",
                "200 (stretch 300)",
                src,
            ),
            ("navigate without the recorder", f"{nav_nr['steps_per_s']:.0f} steps/s", "", src),
        ]
        mon = cur.get("navigate_monitor_median")
        if mon:
            out.append((
                "navigate as by default: + the collision monitor, yielding, recorder",
                f"{mon['steps_per_s']:.0f} steps/s, "
                f"{mon['cpu_ms_per_step_total']:.1f} CPU ms a step",
                "", src,
            ))  # fmt: skip
        out += [
            ("CPU of all processes per control step",
             f"{nav['cpu_ms_per_step_total']:.1f} ms"
             + (f" (baseline {base['navigate_median']['cpu_ms_per_step_total']:.1f})"
                if base else ""), "8 ms", src),
            ("wall time in failed plan calls (3 episodes)",
             f"{nav['failed_plan_wall_s']:.2f} s over {nav['plan_calls_failed']:.0f} calls",
             "50 ms each", src),
            ("controller /scan -> /cmd_vel, median", f"{nav['control_latency_median_ms']:.2f} ms",
             "2 ms", src),
            ("bag size per control step", f"{nav['bag_bytes_per_step'] / 1e3:.2f} kB"
             + (f" (baseline {base['navigate_median']['bag_bytes_per_step'] / 1e3:.2f})"
                if base else ""), "half of 10.2 kB", src),
            ("simulator alone, default-executor outside client",
             f"{cur['sim_outside_client_steps_per_s']:.0f} steps/s", "450", src),
        ]  # fmt: skip
        if "train_hybrid" in cur:
            out.append(("hybrid training, one update per step",
                        f"{cur['train_hybrid']['steps_per_s_with_updates_median']:.0f} steps/s",
                        "160", src))  # fmt: skip
    plan = load("bench_planning.json")
    if plan:
        rrt = plan["dynamic_8x8"]["rrt"]
        reuse = plan["rrt_reuse_dynamic_8x8"]
        src = f"bench_planning ({when(plan)})"
        out += [
            ("RRT median planning time, dynamic_8x8", f"{rrt['time_ms_median']:.1f} ms", "10 ms",
             src),
            ("RRT re-plan with path repair vs scratch",
             f"{reuse['reuse_over_scratch']:.2f}x ({reuse['reuse_ms_median']:.1f} vs "
             f"{reuse['scratch_ms_median']:.1f} ms)", "0.5x", src),
        ]  # fmt: skip
    train = load("bench_train.json")
    if train:
        u = train["updates"]
        src = f"bench_train ({when(train)})"
        out.append(("our TD3 update vs Stable-Baselines3",
                    f"{u['ratio_median']:.2f}x ({u['ours_updates_per_s_median']:.0f} vs "
                    f"{u['sb3_updates_per_s_median']:.0f} updates/s)", "1.3x", src))  # fmt: skip
        for r in train["ros_training"]:
            what = "TD3 alone" if r["planner"] == "none" else "TD3+RRT"
            rate = f"{r['steps_per_s_with_updates_median']:.0f} steps/s"
            if "cpu_ms_per_step_incl_startup" in r:  # since the in-process rows
                rate += f", {r['cpu_ms_per_step_incl_startup']:.1f} CPU ms a step"
            how = "in-process" if r.get("backend") == "in-process" else "ROS"
            out.append((f"{how} training with one update per step, {what}", rate, "160", src))
    for path in sorted((REPO / "results").glob("eval_*.json")):
        ev = json.loads(path.read_text())
        iv = ev["summary"]["intervals"]
        s, c = iv["success"], iv["collision"]
        commit = ev["versions"].get("hybridnav_commit", "")[:10]
        safety = ev.get("safety", "off")  # summaries before the collision monitor: off
        approach = ev.get("goal_approach", 0.0)
        reverse = ev.get("reverse", 0.0)  # summaries before --reverse: none
        waits = ev.get("yield_horizon", 0.0)  # summaries before --yield: none
        world = Path(ev["world"]).stem
        target = "92% / 5% (the controller alone)" if safety == "off" else "95% / 3%"
        out.append((
            f"{Path(ev.get('shipped_as', ev['policy']).split()[0]).stem} + {ev['planner']}, "
            f"safety {safety}"
            f"{f', reverse {reverse:g} m/s' if reverse else ''}, goal approach "
            f"{f'{approach:g} m' if approach else 'off'}"
            f"{f', yield {waits:g} s' if waits else ''}; {ev['scenarios']} fixed scenarios "
            f"(seed {ev['scenario_seed']}) of {world}",
            f"{s['rate']:.0%} success [{s['low']:.0%}, {s['high']:.0%}], "
            f"{c['rate']:.0%} collision [{c['low']:.0%}, {c['high']:.0%}]",
            target if world == "dynamic_8x8" else HELD_OUT.get(world, "85% success"),
            f"{path.name} ({commit})",
        ))  # fmt: skip
    return out


def table() -> str:
    lines = ["| what | measured | target | from |", "| --- | --- | --- | --- |"]
    lines += [f"| {a} | {b} | {c} | {d} |" for a, b, c, d in rows()]
    return "\n".join(lines)


def main() -> int:
    readme = REPO / "README.md"
    text = readme.read_text()
    if BEGIN not in text or END not in text:
        sys.stderr.write(f"README.md has no {BEGIN} ... {END} block\n")
        return 1
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    readme.write_text(f"{head}{BEGIN}\n{table()}\n{END}{tail}")
    print(table())
    return 0


if __name__ == "__main__":
    sys.exit(main())
