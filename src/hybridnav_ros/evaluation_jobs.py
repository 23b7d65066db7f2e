"""A fixed-scenario evaluation spread over parallel `launch.py navigate` runs.

Episode k of scenario seed S is the same episode whichever run plays it, so the
episodes 0..N-1 are cut into J contiguous shards, each played by its own navigate
run (its own node chain on its own ROS domain), and the shards' summaries are merged
back in scenario order. A progress bar counts finished episodes across the shards; a
shard that fails stops the others and is reported with the tail of its log.
"""

from __future__ import annotations

import itertools
import json
import subprocess
import sys
import threading
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from tqdm import tqdm


def shard_bounds(n: int, jobs: int) -> list[tuple[int, int]]:
    """[(first, count)] of `jobs` contiguous shards of episodes 0..n-1 (none empty)."""
    jobs = max(1, min(jobs, n))
    cuts = [round(i * n / jobs) for i in range(jobs + 1)]
    return [(a, b - a) for a, b in itertools.pairwise(cuts) if b > a]


@dataclass
class Shard:
    first: int
    count: int
    summary: Path
    log: Path
    proc: subprocess.Popen | None = None
    done: int = 0


class ShardFailedError(RuntimeError):
    pass


def run_shards(
    navigate_cmd: Sequence[str], shards: list[Shard], desc: str = "evaluate"
) -> list[dict]:
    """Run one `navigate_cmd + --first-episode/--episodes/--summary` per shard at once; return
    every episode record in scenario order. Ctrl-C stops every shard (each closes cleanly)."""
    bar = tqdm(total=sum(s.count for s in shards), desc=desc, unit="episode", file=sys.stderr)
    lock = threading.Lock()

    def pump(shard: Shard) -> None:
        with open(shard.log, "w") as log:
            for line in shard.proc.stdout:
                log.write(line)
                if line.startswith("episode "):
                    with lock:
                        shard.done += 1
                        bar.update(1)

    threads = []
    try:
        for s in shards:
            s.log.parent.mkdir(parents=True, exist_ok=True)
            cmd = [
                *navigate_cmd,
                "--first-episode",
                str(s.first),
                "--episodes",
                str(s.count),
                "--summary",
                str(s.summary),
                "--log-dir",
                str(s.summary.with_suffix(".logs")),
            ]  # fmt: skip (its own)
            s.proc = subprocess.Popen(
                cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, bufsize=1
            )
            t = threading.Thread(target=pump, args=(s,), daemon=True)
            t.start()
            threads.append(t)
        failed = None
        while failed is None and any(s.proc.poll() is None for s in shards):
            for s in shards:
                if s.proc.poll() not in (None, 0):
                    failed = s
            threads[0].join(0.2)
        for t in threads:
            t.join(5)
        failed = failed or next((s for s in shards if s.proc.returncode != 0), None)
        if failed is not None:
            tail = "".join(failed.log.read_text().splitlines(keepends=True)[-15:])
            raise ShardFailedError(
                f"the run of episodes {failed.first}..{failed.first + failed.count - 1} exited "
                f"with code {failed.proc.returncode}; its log ({failed.log}):\n{tail}"
            )
    finally:
        bar.close()
        stop(shards)
    records: list[dict] = []
    for s in shards:
        records += json.loads(s.summary.read_text())["episodes"]
    return sorted(records, key=lambda r: r["episode"])


def stop(shards: list[Shard], grace: float = 30.0) -> None:
    """Ctrl-C to every shard still running (it stops its nodes), then wait for it."""
    for s in shards:
        if s.proc is not None and s.proc.poll() is None:
            s.proc.send_signal(2)
    for s in shards:
        if s.proc is not None and s.proc.poll() is None:
            try:
                s.proc.wait(grace)
            except subprocess.TimeoutExpired:
                s.proc.kill()
