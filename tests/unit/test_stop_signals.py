"""Ctrl-C and SIGTERM inside `stop_signals_deferred` wait for the block's end."""

from __future__ import annotations

import os
import signal

import pytest

from hybridnav.records.stop_signals import stop_signals_deferred


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_a_signal_in_the_block_is_raised_once_it_has_ended(sig) -> None:
    before = signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)
    done = []
    with pytest.raises(KeyboardInterrupt), stop_signals_deferred():
        os.kill(os.getpid(), sig)
        os.kill(os.getpid(), sig)  # a second one too
        done.append("the whole block")
    assert done == ["the whole block"]
    assert (signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)) == before
    with stop_signals_deferred():  # nothing left pending
        pass
