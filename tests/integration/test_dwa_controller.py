"""`launch.py navigate --controller dwa`: the classical baseline's node
(nodes/dwa_controller_node.py) drives the robot to a goal round a wall on RRT's sub-goals,
behind the collision monitor, as the TD3 controller would. Real node processes over DDS,
lockstep.

The world is tests/integration/worlds/wall_between.yaml, in which nothing moves. On
dynamic_8x8 the episode took 36 of its 60 s, 10% of them yielding to the movers, and
under a loaded CI host it once ran out of time: the planner's answers arrive at sim times
that depend on the host's load, and the movers then meet the robot elsewhere."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
WORLD = REPO / "tests/integration/worlds/wall_between.yaml"
pytestmark = pytest.mark.integration


def test_dwa_drives_round_a_wall_to_the_goal(tmp_path: Path) -> None:
    cmd = [sys.executable, str(REPO / "scripts/launch.py"), "navigate", "--world",
           str(WORLD), "--controller", "dwa", "--planner", "rrt",
           "--episodes", "1", "--seed", "0", "--summary", str(tmp_path / "summary.json"),
           "--log-dir", str(tmp_path / "logs")]  # fmt: skip
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    (episode,) = json.loads((tmp_path / "summary.json").read_text())["episodes"]
    assert episode["outcome"] == "SUCCESS" and episode["navigator"] == "SUCCEEDED"
    straight = math.dist(episode["start"][:2], episode["goal"])
    assert episode["path_length"] > 1.3 * straight  # round the wall, not through it
    log = (tmp_path / "logs/dwa_controller.log").read_text()
    assert "the dynamic window approach" in log
    assert not (tmp_path / "logs/td3_controller.log").exists()
