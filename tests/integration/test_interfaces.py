"""Two separate processes exchange our interface types over Fast DDS."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from hybridnav_ros.process_group import ProcessGroup

PEERS = Path(__file__).parent / "peers"
pytestmark = pytest.mark.integration


def test_subgoal_tf_and_reset_between_processes(node_procs: ProcessGroup, ros_node) -> None:
    from hybridnav_ros.waiting import wait_for_nodes

    server = node_procs.start("interface_server", PEERS / "interface_server.py")
    wait_for_nodes(ros_node, ["interface_server"], timeout=30)
    client = node_procs.start("interface_client", PEERS / "interface_client.py")
    assert client.popen.wait(timeout=60) == 0, client.log_tail()
    assert server.poll() is None, "the server must still be running"
    lines = [ln for ln in client.log_path.read_text().splitlines() if ln.startswith("{")]
    got = json.loads(lines[-1])

    assert got["subgoal"] == {
        "frame_id": "map",
        "x": 1.5,
        "y": -0.25,
        "distance": 1.25,
        "angle": -0.5,
        "index": 3,
        "count": 7,
        "is_final": True,
    }
    assert got["tf"] == {
        "parent": "base_footprint",
        "child": "base_scan",
        "z": pytest.approx(0.182),
        "n": 1,
    }
    assert got["reset"]["success"] is True
    assert got["reset"]["message"] == "seed 42"
    assert got["reset"]["start"] == pytest.approx([0.5, -1.0, 0.3])
    assert got["reset"]["goal"] == pytest.approx([3.0, 1.0])
