"""Ctrl-C and SIGTERM as KeyboardInterrupt, held while an executor dispatches callbacks.

A KeyboardInterrupt raised inside rclpy's EventsExecutor dispatch comes out of its C++
as pybind11's RuntimeError "Unable to convert call argument '0' to Python object" (seen
in CI: a Ctrl-C'd `navigate` exited 1 instead of 130; a trainer would have ended
without its checkpoint). With these handlers a signal that arrives inside `held()` is
raised as KeyboardInterrupt when the block ends, and anywhere else at once.
"""

from __future__ import annotations

import signal
from collections.abc import Iterator
from contextlib import contextmanager

_depth = 0  # nested `held()` blocks in progress
_pending: list[int] = []  # signals that arrived inside one


def _on_signal(signum: int, _frame: object) -> None:
    if _depth:
        _pending.append(signum)
        return
    raise KeyboardInterrupt


def install_interrupt_handlers() -> None:
    """SIGINT and SIGTERM raise KeyboardInterrupt (outside `held()` blocks)."""
    signal.signal(signal.SIGINT, _on_signal)
    signal.signal(signal.SIGTERM, _on_signal)


@contextmanager
def held() -> Iterator[None]:
    """Hold interrupts for the block; raise a held one when the outermost block ends."""
    global _depth
    _depth += 1
    try:
        yield
    finally:
        _depth -= 1
    if _pending and not _depth:
        _pending.clear()
        raise KeyboardInterrupt
