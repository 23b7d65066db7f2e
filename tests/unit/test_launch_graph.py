"""The launcher's node graph as data (issue 25): `--print-graph` prints what `navigate`
and `bringup` would start, and it is what they start (`start_stack` starts exactly
`stack_graph`, which this prints)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[2]


def printed(*argv: str) -> dict:
    out = subprocess.run([sys.executable, str(REPO / "scripts/launch.py"), *argv, "--print-graph"],
                         capture_output=True, text=True, timeout=120, check=True)  # fmt: skip
    return yaml.safe_load(out.stdout)


def test_navigate_graph_one_robot_under_a_namespace() -> None:
    doc = printed("navigate", "--namespace", "fleet", "--params-file", "my.yaml",
                  "--log-level", "debug")  # fmt: skip
    assert doc["params_files"] == [
        str(REPO / "config/hybridnav.yaml"),
        str(Path("my.yaml").resolve()),
    ]
    assert doc["log_level"] == "debug"
    nodes = {n["name"]: n for n in doc["nodes"]}
    assert list(nodes) == ["simulator", "planner", "subgoal_manager", "replanning_monitor",
                           "td3_controller", "collision_monitor", "navigator"]  # fmt: skip
    for n in nodes.values():
        assert n["remaps"][:3] == ["__ns:=/fleet", "/tf:=tf", "/tf_static:=tf_static"]
        assert "/clock:=clock" in n["remaps"]  # its own simulator's clock
        assert Path(n["executable"]).is_file()
    assert nodes["simulator"]["parameters"]["odom_frame"] == "fleet/odom"
    assert nodes["simulator"]["parameters"]["mode"] == "lockstep"
    for name in ("subgoal_manager", "collision_monitor"):
        assert nodes[name]["parameters"]["robot_base_frame"] == "fleet/base_footprint"
    assert all(n["parameters"]["autostart"] is False for k, n in nodes.items() if k != "simulator")
    assert nodes["td3_controller"]["parameters"]["cmd_topic"] == "cmd_vel_nav"


def test_bringup_graph_two_robots_one_clock() -> None:
    doc = printed("bringup", "--robots", "2", "--pair", "head_on", "--safety", "off")
    sim, *rest = doc["nodes"]
    assert sim["parameters"]["robots"] == 2 and sim["parameters"]["pair_mode"] == "head_on"
    assert sim["parameters"]["mode"] == "realtime" and sim["remaps"] == []
    names = [n["name"] for n in rest]
    assert names == [f"robot{k}/{n}" for k in (1, 2) for n in
                     ("planner", "subgoal_manager", "replanning_monitor", "td3_controller",
                      "navigator")]  # fmt: skip
    for n in rest:
        robot = n["name"].split("/")[0]
        assert n["remaps"] == [f"__ns:=/{robot}", "/tf:=tf", "/tf_static:=tf_static"]  # /clock
        assert n["parameters"]["use_sim_time"] is True
    manager = next(n for n in rest if n["name"] == "robot2/subgoal_manager")
    assert manager["parameters"]["robot_base_frame"] == "robot2/base_footprint"


def test_bringup_graph_for_a_robot_that_is_not_ours() -> None:
    """`bringup --no-simulator`: only the navigation nodes, on the wall clock (a physical
    robot) or, with `--use-sim-time`, on a simulator's /clock; options that need our
    simulator are refused, naming themselves."""
    for flags, on_clock in (((), False), (("--use-sim-time",), True)):
        doc = printed("bringup", "--no-simulator", *flags)
        names = [n["name"] for n in doc["nodes"]]
        assert names == ["planner", "subgoal_manager", "replanning_monitor", "td3_controller",
                         "collision_monitor", "navigator"]  # fmt: skip
        assert {n["parameters"]["use_sim_time"] for n in doc["nodes"]} == {on_clock}
    refusals = ((("--no-simulator", "--start", "0", "0", "0"), "--start needs"),
                (("--no-simulator", "--robots", "2"), "--robots needs"),
                (("--use-sim-time",), "--use-sim-time goes with --no-simulator"))  # fmt: skip
    for flags, refused in refusals:
        run = subprocess.run([sys.executable, str(REPO / "scripts/launch.py"), "bringup",
                              *flags, "--print-graph"], capture_output=True, text=True,
                             timeout=120)  # fmt: skip
        assert run.returncode == 2 and refused in run.stderr, run.stderr
        assert run.stdout == ""


def test_the_training_graph() -> None:
    """ROS training's graph is data too: the trainer's progress bar goes to the terminal."""
    import argparse
    import importlib.util

    spec = importlib.util.spec_from_file_location("launch", REPO / "scripts/launch.py")
    launch = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(launch)
    args = argparse.Namespace(preset="default", planner="rrt", seed=3, safety="monitor",
                              algorithm="td3")  # fmt: skip
    graph = launch.training_graph(args, "worlds/static_4x4.yaml", 5000, Path("/tmp/x"), None)
    names = ["simulator", "planner", "subgoal_manager", "replanning_monitor",
             "collision_monitor", "trainer"]  # fmt: skip
    assert [s.name for s in graph] == names
    trainer = graph[-1]
    assert trainer.to_terminal and trainer.params["steps"] == 5000
    assert trainer.params["safety"] is True and "init_from" not in trainer.params
