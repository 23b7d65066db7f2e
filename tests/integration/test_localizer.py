"""Odometry that drifts, with and without the localiser (nodes/localizer_node.py), as
processes: the drift fools the goal checker alone; the localiser holds the map pose."""

from __future__ import annotations

import json
import math
import subprocess
from pathlib import Path

import pytest

from tests.integration.test_navigate import navigate

pytestmark = pytest.mark.integration

DRIFT = "--sim-set=odom_drift=0.3"  # rad a metre (std): seed 5's episode 0 draws a large one


def map_to_odom(bag: Path) -> list[tuple[float, float, float]]:
    from rosbags.highlevel import AnyReader

    from hybridnav_ros.bag import typestore

    out = []
    with AnyReader([bag], default_typestore=typestore()) as reader:
        tf = [c for c in reader.connections if c.topic == "/tf"]
        for con, _, raw in reader.messages(connections=tf):
            for t in reader.deserialize(raw, con.msgtype).transforms:
                if (t.header.frame_id, t.child_frame_id) == ("map", "odom"):
                    q, p = t.transform.rotation, t.transform.translation
                    out.append((p.x, p.y, 2 * math.atan2(q.z, q.w)))
    return out


def test_the_localiser_holds_a_drifting_odometry_to_the_map(tmp_path: Path) -> None:
    run = subprocess.run(navigate(tmp_path, 2, DRIFT, "--localizer"),
                         capture_output=True, text=True, timeout=600)  # fmt: skip
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-3000:]
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["localizer"] is True
    assert [r["outcome"] for r in summary["episodes"]] == ["SUCCESS", "SUCCESS"]
    corrections = map_to_odom(tmp_path / "bag")
    assert corrections, "no map -> odom on /tf"
    assert max(math.hypot(x, y) for x, y, _ in corrections) > 0.05  # it corrected the drift
    log = (tmp_path / "logs" / "localizer.log").read_text()
    assert "owning map -> odom" in log and "odometry jumped" in log  # the 2nd episode reset it


def test_without_it_the_goal_checker_is_fooled_and_the_episode_still_ends(
    tmp_path: Path,
) -> None:
    """The navigator's goal checker sees the robot arrive where it is not and ends the goal;
    the launcher lets the robot stand until the simulator's episode times out (before the
    fix a lockstep run waited for a step nobody sent)."""
    run = subprocess.run(navigate(tmp_path, 1, DRIFT), capture_output=True, text=True,
                         timeout=600)  # fmt: skip
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-3000:]
    (ep,) = json.loads((tmp_path / "summary.json").read_text())["episodes"]
    assert (ep["outcome"], ep["navigator"]) == ("TIMEOUT", "SUCCEEDED")
