"""Two whole stacks on one ROS domain, each under its own `--namespace`: neither hears the
other (their lockstep episodes are exactly those of a stack alone, `recorded/`), and every
name of each is under its namespace, /tf and /clock included, and so is every frame id
of the robot (`robot_a/odom`, `robot_a/base_footprint`, `robot_a/base_scan`)."""

from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path

import pytest

from hybridnav_ros.process_group import lease_domain_id
from tests.integration.test_navigate import read_bag

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.integration
SAME = ("episode", "seed", "start", "goal", "outcome", "steps", "path_length",
        "cumulative_reward", "smoothness", "min_clearance")  # fmt: skip
NAMES = ("scan", "odom", "cmd_vel", "tf", "tf_static", "clock", "map", "navigation/goal",
         "sim/reset", "navigate_to_pose/_action/send_goal")  # fmt: skip


def test_two_namespaced_stacks_share_a_domain(tmp_path: Path) -> None:
    import rclpy
    from rclpy.context import Context

    lease = lease_domain_id()
    domain = lease.domain_id
    lease.release()  # the two runs share it, each holding its namespace, and so does this test
    watching = lease_domain_id(domain, exact=True, namespace="namespace_watcher")
    runs = {}
    for ns in ("robot_a", "robot_b"):
        cmd = [sys.executable, str(REPO / "scripts/launch.py"), "navigate",
               "--world", str(REPO / "worlds/static_4x4.yaml"), "--policy",
               str(REPO / "models/td3_default.pt"), "--planner", "none", "--episodes", "2",
               "--stall-window", "0",  # the recording's controller
               "--seed", "77", "--domain-id", str(domain), "--namespace", ns,
               "--summary", str(tmp_path / ns / "summary.json"),
               *(["--record", str(tmp_path / "bag_a")] if ns == "robot_a" else [])]  # fmt: skip
        runs[ns] = subprocess.Popen(
            cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True
        )
    from nav_msgs.msg import Odometry
    from rclpy.executors import SingleThreadedExecutor
    from sensor_msgs.msg import LaserScan

    ctx = Context()
    rclpy.init(context=ctx, domain_id=domain)
    node = rclpy.create_node("namespace_watcher", context=ctx)
    names: set[str] = set()
    frames: dict[str, set[str]] = {ns: set() for ns in runs}
    for ns, seen in frames.items():

        def on_odom(m: Odometry, seen: set[str] = seen) -> None:
            seen.update((m.header.frame_id, m.child_frame_id))

        def on_scan(m: LaserScan, seen: set[str] = seen) -> None:
            seen.add(m.header.frame_id)

        node.create_subscription(Odometry, f"/{ns}/odom", on_odom, 10)
        node.create_subscription(LaserScan, f"/{ns}/scan", on_scan, 10)
    ex = SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    try:
        while any(r.poll() is None for r in runs.values()):
            names |= {n for n, _ in node.get_topic_names_and_types()}
            names |= {n for n, _ in node.get_service_names_and_types()}
            end = time.monotonic() + 0.2
            while time.monotonic() < end:
                ex.spin_once(timeout_sec=0.05)
        outputs = {ns: r.communicate(timeout=60)[0] for ns, r in runs.items()}
    finally:
        for r in runs.values():
            r.kill()
        node.destroy_node()
        ctx.try_shutdown()
        watching.release()
    recorded = json.loads((Path(__file__).parent / "recorded/td3_static_4x4_seed77.json")
                          .read_text())["episodes"][:2]  # fmt: skip
    for ns, run in runs.items():
        assert run.returncode == 0, outputs[ns][-4000:]
        summary = json.loads((tmp_path / ns / "summary.json").read_text())
        assert [{k: e[k] for k in SAME} for e in summary["episodes"]] == recorded, ns
        for name in NAMES:
            assert f"/{ns}/{name}" in names, (ns, name)
        assert frames[ns] == {f"{ns}/odom", f"{ns}/base_footprint", f"{ns}/base_scan"}
    # a namespaced stack's bag holds its own topics (the recorder's /tf, /tf_static and /clock
    # are the namespace's, as the launcher waits for them)
    counts = read_bag(tmp_path / "bag_a")
    for topic in ("scan", "odom", "tf", "clock", "cmd_vel", "safety/state"):
        assert counts[f"/robot_a/{topic}"] >= 71, (topic, counts)
    at_root = {"/scan", "/odom", "/cmd_vel", "/tf", "/map", "/sim/reset"} & names
    assert not at_root, f"names outside the namespaces: {sorted(at_root)}"
