"""Ctrl-C inside an executor's dispatch is held until the dispatch is over."""

from __future__ import annotations

import os
import signal

import pytest

from hybridnav_ros.interrupts import held, install_interrupt_handlers


@pytest.fixture
def handlers():
    old = signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)
    install_interrupt_handlers()
    yield
    signal.signal(signal.SIGINT, old[0])
    signal.signal(signal.SIGTERM, old[1])


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_a_signal_inside_held_is_raised_when_the_block_ends(handlers, sig) -> None:
    ran_on = []
    with pytest.raises(KeyboardInterrupt), held():
        with held():  # nested: raised at the outermost end only
            os.kill(os.getpid(), sig)
            ran_on.append("inner")
        ran_on.append("outer")
    assert ran_on == ["inner", "outer"]
    with held():  # nothing left pending
        pass


def test_a_signal_outside_held_is_raised_at_once(handlers) -> None:
    with pytest.raises(KeyboardInterrupt):
        os.kill(os.getpid(), signal.SIGTERM)
        for _ in range(1000):
            pass
