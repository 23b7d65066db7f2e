"""`launch.py evaluate`: episode k of a scenario seed is the same episode whichever of the
parallel chains plays it, so two jobs give exactly what one gives (TD3 alone in lockstep is
deterministic); and the same as before goals went through the navigator's
`navigate_to_pose` (`recorded/`, from 37419f8, before the stall recovery: compared with
`--stall-window 0`), whose goal checker agrees with the simulator on every episode."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.integration
SAME = ("episode", "seed", "start", "goal", "outcome", "steps", "path_length",
        "cumulative_reward", "smoothness", "min_clearance")  # fmt: skip


def evaluate(out: Path, jobs: int, stall_window: int = 0) -> dict:
    """Scenarios 0-3 of seed 77; without the stall recovery by default, as recorded."""
    cmd = [
        sys.executable, str(REPO / "scripts/launch.py"), "evaluate",
        "--world", str(REPO / "worlds/static_4x4.yaml"), "--policy",
        str(REPO / "models/td3_default.pt"), "--planner", "none", "--scenarios", "4",
        "--scenario-seed", "77", "--jobs", str(jobs), "--out", str(out),
        "--stall-window", str(stall_window),
    ]  # fmt: skip
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-3000:]
    return json.loads((out / "summary.json").read_text())


def test_two_jobs_give_what_one_gives(tmp_path: Path) -> None:
    one, two = evaluate(tmp_path / "one", 1), evaluate(tmp_path / "two", 2)
    assert [e["episode"] for e in two["episodes"]] == [0, 1, 2, 3]
    recorded = json.loads((Path(__file__).parent / "recorded/td3_static_4x4_seed77.json")
                          .read_text())["episodes"][:4]  # fmt: skip
    for a, b, before in zip(one["episodes"], two["episodes"], recorded, strict=True):
        assert {k: a[k] for k in SAME} == {k: b[k] for k in SAME} == before
        assert a["navigator"] == ("SUCCEEDED" if a["outcome"] == "SUCCESS" else "ABORTED")
    assert one["summary"]["goal_checker"] == {"episodes": 4, "disagree": []}
    assert one["summary"]["intervals"] == two["summary"]["intervals"]
    assert len(list((tmp_path / "two" / "shards").glob("*.json"))) == 2
    # with the stall recovery (the default): the recording's timeout (the policy stood 0.2 m
    # from its start for 60 s) arrives, and its 46 s episode 2 (it stalled on the way) in
    # under 10 s; episodes 0 and 3 never stalled and are as recorded
    stall = evaluate(tmp_path / "stall", 2, stall_window=10)["episodes"]
    assert [e["outcome"] for e in recorded] == ["SUCCESS", "TIMEOUT", "SUCCESS", "SUCCESS"]
    assert [e["outcome"] for e in stall] == ["SUCCESS"] * 4
    assert stall[2]["steps"] < 100 < recorded[2]["steps"]
    assert [{k: stall[i][k] for k in SAME} for i in (0, 3)] == [recorded[0], recorded[3]]


def test_a_bad_policy_fails_once_with_its_name(tmp_path: Path) -> None:
    cmd = [sys.executable, str(REPO / "scripts/launch.py"), "evaluate", "--policy",
           str(tmp_path / "missing.pt"), "--out", str(tmp_path / "ev")]  # fmt: skip
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    assert run.returncode == 2 and "missing.pt: no such policy file" in run.stderr


def test_a_suite_writes_every_table_and_runs_a_world_once(tmp_path: Path) -> None:
    """`evaluate --suite` on a tiny suite: per-world and pooled rates, the failure table and
    the time score, in JSON and Markdown; the same command again runs nothing. A bad suite
    file is refused naming the entry."""
    import yaml

    suite = tmp_path / "tiny.yaml"
    suite.write_text(yaml.safe_dump({
        "format": "hybridnav-suite/1", "name": "tiny", "episodes": 2, "scenario_seed": 77,
        "worlds": [{"world": "worlds/static_4x4.yaml"},
                   {"world": str(REPO / "worlds/dynamic_8x8.yaml"), "episodes": 1}],
    }))  # fmt: skip
    cmd = [sys.executable, str(REPO / "scripts/launch.py"), "evaluate", "--suite", str(suite),
           "--policy", str(REPO / "models/td3_default.pt"), "--planner", "none",
           "--safety", "off", "--goal-approach", "0", "--stall-window", "0", "--yield", "0",
           "--out", str(tmp_path / "ev")]  # fmt: skip
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-3000:]
    assert "suite: static_4x4" in run.stdout and "suite: dynamic_8x8" in run.stdout
    out = json.loads((tmp_path / "ev/suite_summary.json").read_text())
    rows = {r["world"]: r for r in out["worlds"]}
    assert [rows[w]["episodes"] for w in ("static_4x4", "dynamic_8x8", "pooled")] == [2, 1, 3]
    recorded = json.loads((Path(__file__).parent / "recorded/td3_static_4x4_seed77.json")
                          .read_text())["episodes"][:2]  # fmt: skip
    wins = sum(e["outcome"] == "SUCCESS" for e in recorded)
    assert rows["static_4x4"]["rates"]["success"]["count"] == wins
    for row in rows.values():
        assert sum(v["count"] for v in row["rates"].values()) == row["episodes"]
        assert 0.0 <= row["time_score"] <= 0.5
        assert row["rates"]["success"]["low"] <= row["rates"]["success"]["rate"]
    assert (rows["static_4x4"]["time_score"] > 0) == (wins > 0)
    for world in ("static_4x4", "dynamic_8x8"):  # repository paths: a clone resumes from them
        summary = json.loads((tmp_path / "ev" / world / "summary.json").read_text())
        assert summary["world"] == f"worlds/{world}.yaml"
        assert summary["policy"] == "models/td3_default.pt"
    table = (tmp_path / "ev/suite.md").read_text()
    assert table.startswith("| world | episodes | success |") and "| pooled | 3 |" in table
    again = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert again.returncode == 0 and "suite: " not in again.stdout, again.stdout[-2000:]
    assert json.loads((tmp_path / "ev/suite_summary.json").read_text())["worlds"] == out["worlds"]
    suite.write_text("format: hybridnav-suite/1\nworlds: [{world: worlds/nowhere.yaml}]\n")
    bad = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and "worlds[0].world: no file" in bad.stderr
