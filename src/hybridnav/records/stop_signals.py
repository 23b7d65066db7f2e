"""Ctrl-C and SIGTERM held off while a checkpoint is written.

Why: a terminal's Ctrl-C reaches a campaign and its runs alike, and the campaign passes it
on, so a run gets a second signal while it saves the checkpoint the first one asked for.
Raised inside the save, it broke the save off (the atomic write kept the older files) and
the run lost every step since its last periodic checkpoint (seen in the paper-world
campaign). `hybridnav_ros.interrupts.held` does the same for an executor's callbacks.
"""

from __future__ import annotations

import signal
import threading
from collections.abc import Iterator
from contextlib import contextmanager

STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM)


@contextmanager
def stop_signals_deferred() -> Iterator[None]:
    """SIGINT and SIGTERM arriving in the block raise KeyboardInterrupt once it has ended
    (off the main thread, where no handler can be set, the block runs as it is)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    pending: list[int] = []
    before = {s: signal.signal(s, lambda signum, _frame: pending.append(signum))
              for s in STOP_SIGNALS}  # fmt: skip
    try:
        yield
    finally:
        for s, handler in before.items():
            signal.signal(s, signal.SIG_DFL if handler is None else handler)
    if pending:
        raise KeyboardInterrupt
