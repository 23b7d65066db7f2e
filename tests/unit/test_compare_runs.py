"""scripts/compare_runs.py on two small suite folders: a row per world both hold, in the
suite's order, the pooled row, the worlds only one holds named, and a clear error for a
folder with no summary."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.script_module import load_script

compare_runs = load_script("compare_runs")


def write_suite(root: Path, worlds: dict[str, str]) -> Path:
    names = {"S": "SUCCESS", "C": "COLLISION", "T": "TIMEOUT"}
    for world, outcomes in worlds.items():
        (root / world).mkdir(parents=True)
        records = [{"seed": k, "outcome": names[o]} for k, o in enumerate(outcomes)]
        summary = {"world": f"worlds/{world}.yaml", "episodes": records}
        (root / world / "summary.json").write_text(json.dumps(summary))
    return root


def test_two_suites_compared_world_by_world_and_pooled(tmp_path: Path) -> None:
    a = write_suite(tmp_path / "a", {"ward": "SSCCS", "cafe": "SSSS", "only_a": "S"})
    b = write_suite(tmp_path / "b", {"ward": "SSSSC", "cafe": "SSSC"})
    text = compare_runs.compare(compare_runs.load_run(a), compare_runs.load_run(b), ("a", "b"))
    rows = {r.split("|")[1].strip(): r for r in text.splitlines() if r.startswith("| ")}
    # ward: B won seeds 2 and 3, lost seed 4; avoided the collisions of 2 and 3, added 4's
    assert rows["ward"] == "| ward | 5 | 3 | 4 | 2 | 1 | 1.00 | 2 | 1 | 2 | 1 | 1.00 |"
    assert rows["cafe"] == "| cafe | 4 | 4 | 3 | 0 | 1 | 1.00 | 0 | 1 | 0 | 1 | 1.00 |"
    # pooled: the seeds of different worlds are different episodes
    assert rows["pooled"] == "| pooled | 9 | 7 | 7 | 2 | 2 | 1.00 | 2 | 2 | 2 | 2 | 1.00 |"
    assert "Only in `a`, not compared: only_a." in text


def test_one_world_folder_and_a_clear_error(tmp_path: Path) -> None:
    a = write_suite(tmp_path / "a", {"ward": "C" * 12})
    b = write_suite(tmp_path / "b", {"ward": "S" * 12})
    text = compare_runs.compare(
        compare_runs.load_run(a / "ward"), compare_runs.load_run(b / "ward" / "summary.json"),
        ("a", "b"))  # fmt: skip
    assert "| ward | 12 | 0 | 12 | 12 | 0 | **< 0.001** | 12 | 0 | 12 | 0 | **< 0.001** |" in text
    assert "pooled" not in text
    (tmp_path / "empty").mkdir()
    with pytest.raises(ValueError, match=r"empty: no summary\.json"):
        compare_runs.load_run(tmp_path / "empty")
    (tmp_path / "bad.json").write_text("{")
    with pytest.raises(ValueError, match=r"bad\.json: not an evaluate summary"):
        compare_runs.load_run(tmp_path / "bad.json")


def test_worlds_in_the_suites_order_when_it_has_one(tmp_path: Path) -> None:
    a = write_suite(tmp_path / "a", {"ward": "S", "cafe": "S", "aisles": "S"})
    assert list(compare_runs.load_run(a)) == ["aisles", "cafe", "ward"]  # no suite summary: by name
    worlds = [{"world": w} for w in ("ward", "cafe")]  # as `evaluate --suite` lists them
    (a / "suite_summary.json").write_text(json.dumps({"worlds": worlds}))
    assert list(compare_runs.load_run(a)) == ["ward", "cafe", "aisles"]
