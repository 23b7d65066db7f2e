"""Shared pytest fixtures: a private ROS domain per test, node processes ended by PID."""

from __future__ import annotations

import os
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

from hybridnav_ros.process_group import ProcessGroup, lease_domain_id

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests"))


@pytest.fixture
def ros_domain(monkeypatch: pytest.MonkeyPatch) -> Iterator[int]:
    """A `ROS_DOMAIN_ID` no other test or run uses, with discovery kept on loopback."""
    lease = lease_domain_id()
    monkeypatch.setenv("ROS_DOMAIN_ID", str(lease.domain_id))
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    monkeypatch.delenv("ROS_STATIC_PEERS", raising=False)
    try:
        yield lease.domain_id
    finally:
        lease.release()


@pytest.fixture
def node_procs(
    ros_domain: int, tmp_path: Path, request: pytest.FixtureRequest
) -> Iterator[ProcessGroup]:
    """Start node processes with `node_procs.start(name, script, args)`; all stopped by PID."""
    group = ProcessGroup(ros_domain, tmp_path / "logs")
    try:
        yield group
    finally:
        group.stop_all()
        failed = getattr(request.node, "rep_call", None)
        if failed is not None and failed.failed:
            for child in group.children:
                sys.stderr.write(f"\n--- log of {child.name} (pid {child.pid}) ---\n")
                sys.stderr.write(child.log_tail(60) + "\n")


@pytest.fixture
def ros_node(ros_domain: int, request: pytest.FixtureRequest):
    """An rclpy node of the test itself, in its own context on the test's domain."""
    import rclpy
    from rclpy.context import Context

    ctx = Context()
    rclpy.init(context=ctx, domain_id=ros_domain)
    node = rclpy.create_node(f"test_client_{os.getpid()}", context=ctx)
    try:
        yield node
    finally:
        node.destroy_node()
        ctx.try_shutdown()


@pytest.hookimpl(hookwrapper=True, tryfirst=True)
def pytest_runtest_makereport(item: pytest.Item, call: pytest.CallInfo[None]):
    outcome = yield
    report = outcome.get_result()
    setattr(item, f"rep_{report.when}", report)
