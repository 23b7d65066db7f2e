"""Every node spins in the shared `spin_once` loop on rclpy's EventsExecutor (which, spun any
other way in this rclpy, ignores signals): SIGINT and SIGTERM must still stop a node at once,
cleanly."""

from __future__ import annotations

import signal
import time
from pathlib import Path

import pytest

from hybridnav_ros.process_group import ProcessGroup, ros_args

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.integration


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_a_node_stops_within_a_second_of_a_signal(
    node_procs: ProcessGroup, ros_node, sig: signal.Signals
) -> None:
    from hybridnav_ros.waiting import spin_until

    child = node_procs.start(
        "subgoal_manager", REPO / "nodes" / "subgoal_manager_node.py", ros_args({})
    )
    spin_until(
        ros_node,
        lambda: ros_node.count_publishers("/subgoal") > 0,
        30,
        what="the sub-goal manager's /subgoal publisher",
    )
    time.sleep(0.3)  # well inside its spin loop
    t0 = time.monotonic()
    child.popen.send_signal(sig)
    while child.poll() is None and time.monotonic() - t0 < 5.0:
        time.sleep(0.01)
    took = time.monotonic() - t0
    assert child.poll() == 0, f"exit code {child.poll()} after {sig.name}:\n{child.log_tail()}"
    assert took < 1.0, f"{took:.2f} s to stop after {sig.name}"
