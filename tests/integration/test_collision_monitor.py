"""`navigate --safety monitor`: the collision monitor node between a scripted controller that
drives straight at the goal and a ring of orbiting cylinders it must cross.

The scripted policy is a real policy file through the real controller: `td3_default.pt`'s
actor rewired by hand into a proportional go-to-goal law (full speed, turn rate
2 tanh(6 angle / pi)). Without the monitor it drives into a cylinder; with it, it must
not, and the summary must say how many commands the monitor changed.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
import torch

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.integration

RING = (
    """\
format: hybridnav-world/1
name: crossing_ring
arena: {size: [6.0, 6.0], wall_thickness: 0.15, wall_height: 0.5}
moving_obstacles:
"""
    + "".join(
        f"""  - id: r{k}
    shape: {{type: cylinder, radius: 0.15, height: 0.5}}
    motion: {{type: orbit, center: [0.0, 0.0], radius: 0.8, angular_velocity: 0.375,
              phase: {k * 1.5708}}}
"""
        for k in range(4)
    )
    + """\
spawn:
  robot:
    regions: [{type: rect, x: [-2.4, -2.2], y: [-0.1, 0.1]}]
    clearance: 0.3
  goal:
    regions: [{type: rect, x: [2.2, 2.4], y: [-0.1, 0.1]}]
    clearance: 0.3
    min_start_distance: 4.0
"""
)


def straight_policy(tmp: Path) -> Path:
    """td3_default.pt with its actor replaced by the go-to-goal law of the module docstring."""
    from hybridnav.learning.policy import load_policy

    src = REPO / "models" / "td3_default.pt"
    policy = load_policy(src)
    spec = policy.spec
    angle = spec.sectors * spec.frames + 1  # the (sub-)goal angle / pi
    net = policy.agent.actor.net
    with torch.no_grad():
        for layer in (net[0], net[2], net[4]):
            layer.weight.zero_()
            layer.bias.zero_()
        net[0].weight[0, angle], net[0].weight[1, angle] = 6.0, -6.0  # relu(+-6 a)
        net[2].weight[0, 0], net[2].weight[1, 1] = 1.0, 1.0
        net[4].bias[0] = 5.0  # v = 0.5 m/s
        net[4].weight[1, 0], net[4].weight[1, 1] = 1.0, -1.0  # w = 2 tanh(6 a)
    meta = torch.load(src, weights_only=True)["extra"]
    return policy.agent.save(tmp / "straight.pt", extra=meta)


def navigate(tmp: Path, safety: str, policy: Path, world: Path) -> dict:
    out = tmp / safety
    cmd = [sys.executable, str(REPO / "scripts/launch.py"), "navigate", "--world", str(world),
           "--episodes", "3", "--seed", "3", "--policy", str(policy), "--planner", "none",
           "--safety", safety, "--summary", str(out / "summary.json")]  # fmt: skip
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-3000:]
    return json.loads((out / "summary.json").read_text())


def test_the_monitor_keeps_a_robot_driving_at_orbiting_cylinders_from_being_hit(tmp_path):
    world = tmp_path / "ring.yaml"
    world.write_text(RING)
    policy = straight_policy(tmp_path)
    alone = navigate(tmp_path, "off", policy, world)
    hits = [r for r in alone["episodes"] if r["outcome"] == "COLLISION"]
    assert hits, "the scripted robot should run into the ring without the monitor"
    assert all(r["failure"]["hit_kind"] == "moving obstacle" for r in hits)
    assert all(r["safety_commands"] == 0 for r in alone["episodes"])

    guarded = navigate(tmp_path, "monitor", policy, world)
    assert guarded["safety"] == "monitor"
    outcomes = [r["outcome"] for r in guarded["episodes"]]
    assert "COLLISION" not in outcomes, outcomes
    for r in guarded["episodes"]:
        assert r["safety_commands"] == r["steps"]  # one check per command
    assert sum(r["safety_changed"] for r in guarded["episodes"]) > 0
