"""One job of a campaign (`scripts/reproduce.py`): a command run to its end with its output in a
log. A module of its own so that Ray workers can import it by name."""

from __future__ import annotations

import signal
import subprocess
import threading
import time
from pathlib import Path

_running: set[subprocess.Popen] = set()  # this process's jobs now running, for interrupt_running
_lock = threading.Lock()
_stopping = False  # set by interrupt_running: no job starts any more


def allow_starts() -> None:
    """Let jobs start again (a new campaign call in the same process)."""
    global _stopping
    with _lock:
        _stopping = False


def run_command(cmd: list[str], log: str, cwd: str | None = None) -> tuple[int, float]:
    """Run `cmd`, appending its output to `log`; (exit code, wall seconds)."""
    Path(log).parent.mkdir(parents=True, exist_ok=True)
    t0 = time.monotonic()
    with open(log, "a") as f:
        f.write(f"\n$ {' '.join(cmd)}\n")
        f.flush()
        with _lock:  # a stop between jobs must not let the pool's next one start
            if _stopping:
                f.write("(not started: the campaign is stopping)\n")
                return 130, 0.0
            proc = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT, cwd=cwd)
            _running.add(proc)
        try:
            rc = proc.wait()
        finally:
            with _lock:
                _running.discard(proc)
    return rc, time.monotonic() - t0


def interrupt_running() -> int:
    """Send SIGINT (a launcher's Ctrl-C: a training saves its checkpoint and stops) to every job
    this process runs now, and start none after; how many. For a campaign stopped by SIGTERM,
    which no job sees."""
    global _stopping
    with _lock:
        _stopping = True
        procs = [p for p in _running if p.poll() is None]
    for p in procs:
        p.send_signal(signal.SIGINT)
    return len(procs)
