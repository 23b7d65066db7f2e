"""TF in the chain (`hybridnav_ros.tf_buffer`): the robot's pose in the map is its odometry
brought over by `map -> odom`. With the odom frame elsewhere in the map (the simulator's
`odom_origin_*`: /odom and /tf from there, map -> odom on /tf_static saying where) the
episodes are those of an odom frame at the map's origin; without any map -> odom (a
localiser that is not up) the robot does not move and the nodes say which transform is
missing; with a localiser's map -> odom on /tf instead (`peers/localiser.py`, as AMCL
future-dates it) a bring-up reaches a goal. Real node processes, lockstep and real time."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from hybridnav_ros.process_group import lease_domain_id

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.integration
ORIGIN = ("odom_origin_x=1.5", "odom_origin_y=-0.5", "odom_origin_yaw=2.0")


def navigate(tmp: Path, planner: str, policy: str, episodes: int, *sim_set: str):
    lease = lease_domain_id()
    lease.release()
    cmd = [sys.executable, str(REPO / "scripts/launch.py"), "navigate",
           "--world", str(REPO / "worlds/static_4x4.yaml"), "--policy", str(REPO / policy),
           "--planner", planner, "--episodes", str(episodes), "--seed", "77",
           "--stall-window", "0",  # the recording's controller
           "--domain-id", str(lease.domain_id), "--summary", str(tmp / "summary.json"),
           *(f"--sim-set={kv}" for kv in sim_set)]  # fmt: skip
    return subprocess.run(cmd, capture_output=True, text=True, timeout=600)


def test_an_odom_frame_elsewhere_in_the_map_gives_the_same_episodes(tmp_path: Path) -> None:
    run = navigate(tmp_path, "none", "models/td3_default.pt", 2, *ORIGIN)
    assert run.returncode == 0, (run.stdout + run.stderr)[-4000:]
    got = json.loads((tmp_path / "summary.json").read_text())["episodes"]
    recorded = json.loads((Path(__file__).parent / "recorded/td3_static_4x4_seed77.json")
                          .read_text())["episodes"][:2]  # fmt: skip
    for g, r in zip(got, recorded, strict=True):
        assert (g["outcome"], g["steps"], g["goal"]) == (r["outcome"], r["steps"], r["goal"])
        assert g["path_length"] == pytest.approx(r["path_length"], abs=1e-6)
    # the planning chain too: the monitor's costmap and plans, the sub-goals, in the map
    hybrid = tmp_path / "hybrid"
    hybrid.mkdir()
    run = navigate(hybrid, "rrt", "models/td3_rrt_default.pt", 2, *ORIGIN)
    assert run.returncode == 0, (run.stdout + run.stderr)[-4000:]
    episodes = json.loads((hybrid / "summary.json").read_text())["episodes"]
    assert [e["outcome"] for e in episodes] == ["SUCCESS", "SUCCESS"], episodes


def test_without_map_to_odom_the_robot_waits_and_says_why(tmp_path: Path) -> None:
    run = navigate(tmp_path, "none", "models/td3_default.pt", 1, "publish_map_to_odom=false")
    assert run.returncode != 0
    assert "never started moving" in run.stderr + run.stdout
    log = (tmp_path / "logs" / "td3_controller.log").read_text()
    assert "no robot pose in 'map'" in log and "frame 'map' does not exist" in log


def test_a_localisers_map_to_odom_on_tf_takes_the_robot_to_the_goal(tmp_path, monkeypatch):
    """Bring-up in real time, the simulator's map -> odom off, its odometry from (0.6, -0.3,
    0.8 rad) in the map, and a localiser publishing that on /tf: a NavigateToPose goal in
    the map is reached where the map says, and feedback gives the pose in the map."""
    import math

    from action_msgs.msg import GoalStatus

    from hybridnav.task.transform_tree import Transform2D
    from hybridnav_ros.conversions import quaternion_yaw
    from hybridnav_ros.process_group import ProcessGroup, ros_args
    from tests.integration.test_navigator import START, Client, bring_up

    origin = Transform2D(0.6, -0.3, 0.8)
    sim_set = ["publish_map_to_odom=false", *(f"odom_origin_{k}={v}" for k, v in
               (("x", origin.x), ("y", origin.y), ("yaw", origin.yaw)))]  # fmt: skip
    where = ["--world", str(REPO / "worlds/static_4x4.yaml"), "--start", *map(str, START),
             *(f"--sim-set={kv}" for kv in sim_set)]  # fmt: skip
    gen = bring_up(tmp_path, monkeypatch, where)
    _, node = next(gen)
    peer = ProcessGroup(node.context.get_domain_id(), tmp_path / "peer")
    try:
        peer.start("localiser", REPO / "tests/integration/peers/localiser.py",
                   ros_args({"x": origin.x, "y": origin.y, "yaw": origin.yaw,
                             "use_sim_time": True}))  # fmt: skip
        c = Client(node)
        assert c.to_pose.wait_for_server(timeout_sec=10)
        c.spin_until(lambda: c.odom is not None, 10, "odometry")
        goal = (1.0, -0.6)
        feedback: list = []
        res = c.result(c.send(*goal, feedback=feedback), 120)
        assert res.status == GoalStatus.STATUS_SUCCEEDED, res.result.error_msg
        o = c.odom.pose.pose
        in_map = origin.compose(Transform2D(o.position.x, o.position.y,
                                            quaternion_yaw(o.orientation)))  # fmt: skip
        assert math.dist((in_map.x, in_map.y), goal) < 0.3
        assert math.dist((o.position.x, o.position.y), goal) > 0.5  # odom is not the map
        last = feedback[-1][1].current_pose.pose.position
        assert math.dist((last.x, last.y), goal) < 0.5
    finally:
        peer.stop_all()
        gen.close()
