"""Which code produced a result: the git commit, recorded in model cards and run summaries."""

from __future__ import annotations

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
