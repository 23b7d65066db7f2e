"""One job of a campaign (`scripts/reproduce.py`): a command run to its end with its output in a
log. A module of its own so that Ray workers can import it by name."""

from __future__ import annotations

import subprocess
import time
from pathlib import Path


def run_command(cmd: list[str], log: str, cwd: str | None = None) -> tuple[int, float]:
    """Run `cmd`, appending its output to `log`; (exit code, wall seconds)."""
    Path(log).parent.mkdir(parents=True, exist_ok=True)
    t0 = time.monotonic()
    with open(log, "a") as f:
        f.write(f"\n$ {' '.join(cmd)}\n")
        f.flush()
        rc = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT, cwd=cwd).returncode
    return rc, time.monotonic() - t0
