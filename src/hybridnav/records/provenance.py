"""Which code produced a result: the git commit, recorded in model cards and run summaries,
and the conditions a benchmark ran in."""

from __future__ import annotations

import datetime
import os
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parents[3]


def git_commit() -> str:
    """HEAD of the repository, or "" outside a git checkout."""
    try:
        out = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=REPO, capture_output=True, text=True, timeout=5
        )
    except OSError:
        return ""
    return out.stdout.strip()


def repo_relative(path: str | Path) -> str:
    """A file inside this checkout by its path in the repository, so that a committed summary
    names the same world, policy or runs in every clone; any other file as given."""
    try:
        return str(Path(path).resolve().relative_to(REPO))
    except ValueError:
        return str(path)


def measurement_context(load_before: tuple[float, float, float] | None = None) -> dict:
    """What every benchmark JSON records beside its numbers: when, at which commit, on how
    many CPUs, and whether other jobs ran beside it (judged by the load average before the
    benchmark started its own work: above 0.5 on this machine means something else ran)."""
    load = os.getloadavg() if load_before is None else load_before
    return {
        "date": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
        "commit": git_commit(),
        "cpus": os.cpu_count(),
        "load_average_before": [round(x, 2) for x in load],
        "other_jobs": (
            f"likely: load average {load[0]:.2f} before the run"
            if load[0] > 0.5
            else f"none seen: load average {load[0]:.2f} before the run"
        ),
    }
