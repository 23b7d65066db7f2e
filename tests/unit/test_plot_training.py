"""`scripts/plot_training.py` draws any run's learning curves, and says what is missing."""

from __future__ import annotations

import csv
from pathlib import Path

from tests.script_module import load_script

REPO = Path(__file__).resolve().parents[2]


def write(path: Path, rows: list[dict]) -> None:
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def test_a_run_directory_is_drawn(tmp_path: Path) -> None:
    run = tmp_path / "run"
    run.mkdir()
    outcomes = ["COLLISION", "TIMEOUT", "SUCCESS"]
    write(run / "episodes.csv", [
        {"global_step": 100 * (k + 1), "episode": k, "seed": k, "return": float(k),
         "outcome": outcomes[k % 3], "length": 100, "path_length": 1.0, "q_start": 0.0,
         "discounted_return": 0.0}
        for k in range(30)
    ])  # fmt: skip
    write(run / "eval.csv", [
        {"global_step": s, "episodes": 20, "success": 0.25, "collision": 0.5, "timeout": 0.25,
         "mean_return": 10.0}
        for s in (1000, 2000, 3000)
    ])  # fmt: skip
    assert load_script("plot_training").main([str(run), "--window", "10"]) == 0
    png = run / "learning_curves.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 20_000


def test_the_shipped_curves_are_drawn_and_a_missing_run_is_named(tmp_path: Path) -> None:
    script = load_script("plot_training")
    out = tmp_path / "shipped.png"
    assert script.main([str(REPO / "results/learning_curves/td3_rrt_default"), "-o", str(out)]) == 0
    assert out.stat().st_size > 20_000
    assert script.main([str(tmp_path / "nothing")]) == 2
