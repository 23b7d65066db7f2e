"""The shipped Foxglove layout is what scripts/make_foxglove_layout.py makes, and every topic it
shows is one the live view and the bags carry."""

from __future__ import annotations

import json
import re
from pathlib import Path

from tests.script_module import load_script

REPO = Path(__file__).resolve().parents[2]


def test_the_committed_layout_is_the_generated_one() -> None:
    text = (REPO / "config/foxglove_layout.json").read_text()
    assert text == load_script("make_foxglove_layout").layout_text(), (
        "rerun scripts/make_foxglove_layout.py"
    )


def test_every_topic_in_the_layout_is_recorded_and_bridged() -> None:
    bag = (REPO / "src/hybridnav_ros/bag.py").read_text()  # TOPICS, without importing rclpy
    # relative names (resolved at the root namespace), and /clock, /tf, /tf_static
    carried = {"/" + t.lstrip("/") for t in re.findall(r'\("(/?[^"]+)", "[a-z_]+/msg/', bag)}
    data = json.loads((REPO / "config/foxglove_layout.json").read_text())
    shown = set(re.findall(r'"(/[a-z_/]+)', json.dumps(data)))
    shown = {t.split(".")[0] for t in shown}
    assert {"/map", "/scan", "/global_plan", "/sim/obstacles", "/cmd_vel"} <= shown
    assert shown <= carried, sorted(shown - carried)
