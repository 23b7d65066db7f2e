"""An unknown or impossible parameter value: the node exits 2 at start-up with one line that
names the parameter and the value, before it does anything."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from hybridnav_ros.process_group import ros_args, ros_env

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.integration

CASES = [
    (
        "simulator_node.py",
        {"mode": "fast"},
        "parameter mode: expected lockstep or realtime, got 'fast'",
    ),
    (
        "simulator_node.py",
        {"min_linear": 0.3},
        "min_linear: expected a value in [-0.5, 0], got 0.3",
    ),
    ("planner_node.py", {"algorithm": "dijkstra"}, "planner algorithm: unknown 'dijkstra'"),
    ("planner_node.py", {"fallback_algorithm": "bfs"}, "fallback_algorithm 'bfs'"),
    ("foxglove_bridge_node.py", {"port": 70000}, "parameter port: expected 0..65535, got 70000"),
    (
        "td3_controller_node.py",
        {"input_timeout": -1.0},
        "parameter input_timeout: not in [0.0, inf]",
    ),
]


@pytest.mark.parametrize(("node", "params", "text"), CASES, ids=[c[2].split(":")[0] for c in CASES])
def test_a_bad_parameter_value_exits_2_naming_it(
    ros_domain: int, node: str, params: dict, text: str
) -> None:
    run = subprocess.run(
        [sys.executable, str(REPO / "nodes" / node), *ros_args(params)],
        env=ros_env(ros_domain), capture_output=True, text=True, timeout=60,
    )  # fmt: skip
    assert run.returncode == 2, run.stderr[-2000:]
    assert text in run.stderr
    assert "Traceback" not in run.stderr


def test_a_second_recorder_on_an_existing_bag_exits_2_and_leaves_it_alone(
    ros_domain: int, tmp_path: Path
) -> None:
    bag = tmp_path / "bag"
    bag.mkdir()
    (bag / "bag_0.mcap").write_bytes(b"an earlier run's bytes")
    run = subprocess.run(
        [sys.executable, str(REPO / "nodes/recorder_node.py"), *ros_args({"output": str(bag)})],
        env=ros_env(ros_domain), capture_output=True, text=True, timeout=60,
    )  # fmt: skip
    assert run.returncode == 2, run.stderr[-2000:]
    assert f"{bag}: a bag is already there" in run.stderr
    assert [p.name for p in bag.iterdir()] == ["bag_0.mcap"]
    assert (bag / "bag_0.mcap").read_bytes() == b"an earlier run's bytes"
    assert not (tmp_path / "bag.partial").exists()
