"""The stack on scans as a real LiDAR driver sends them (`peers/scan_driver.py`: best effort,
stamped 7 ms after the odometry, 0.0 for "no return"), read through `--remap
scan:=scan_driver`, and commands as Jazzy's diff_drive_controller takes them
(`--stamped-cmd-vel`: TwistStamped): the same episodes as on the simulator's own scans
(`recorded/`), and when the driver dies the robot stops within `source_timeout` and a
control period."""

from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path

import pytest

from hybridnav_ros.process_group import ProcessGroup, lease_domain_id, ros_args

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.integration
SAME = ("episode", "seed", "start", "goal", "outcome", "steps", "path_length",
        "cumulative_reward", "smoothness", "min_clearance")  # fmt: skip
SOURCE_TIMEOUT, PERIOD = 0.5, 0.1
DRIVER = REPO / "tests/integration/peers/scan_driver.py"


def navigate(tmp: Path, domain: int, episodes: int, *extra: str) -> subprocess.Popen:
    cmd = [sys.executable, str(REPO / "scripts/launch.py"), "navigate",
           "--world", str(REPO / "worlds/static_4x4.yaml"), "--policy",
           str(REPO / "models/td3_default.pt"), "--planner", "none", "--episodes",
           str(episodes), "--stall-window", "0",  # the recording's controller
           "--seed", "77", "--domain-id", str(domain),
           "--remap", "scan:=scan_driver", "--summary", str(tmp / "summary.json"),
           *extra]  # fmt: skip
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def free_domain() -> int:
    """A domain no run holds now: `navigate --domain-id` leases it, the peer joins it."""
    lease = lease_domain_id()
    lease.release()
    return lease.domain_id


def finish(run: subprocess.Popen, tmp: Path) -> dict:
    out, _ = run.communicate(timeout=600)
    assert run.returncode == 0, out[-4000:]
    return json.loads((tmp / "summary.json").read_text())


def test_scans_of_a_real_driver_give_the_same_episodes(tmp_path: Path) -> None:
    domain = free_domain()
    run = navigate(tmp_path, domain, 2, "--stamped-cmd-vel", "--record", str(tmp_path / "bag"))
    group = ProcessGroup(domain, tmp_path / "peer")
    try:
        group.start("scan_driver", DRIVER, ros_args())
        summary = finish(run, tmp_path)
    finally:
        group.stop_all()
        run.kill()
    recorded = json.loads((Path(__file__).parent / "recorded/td3_static_4x4_seed77.json")
                          .read_text())["episodes"][:2]  # fmt: skip
    assert [{k: e[k] for k in SAME} for e in summary["episodes"]] == recorded
    # the commands went out stamped, each with the time of the scan it answers
    from rosbags.highlevel import AnyReader

    from hybridnav_ros.bag import typestore
    from hybridnav_ros.conversions import stamp_ns

    with AnyReader([tmp_path / "bag"], default_typestore=typestore()) as reader:
        kinds = {c.topic: c.msgtype for c in reader.connections}
        assert kinds["/cmd_vel"] == kinds["/cmd_vel_nav"] == "geometry_msgs/msg/TwistStamped"
        msgs = [
            (con.topic, reader.deserialize(raw, con.msgtype))
            for con, _, raw in reader.messages()
            if con.topic in ("/cmd_vel_nav", "/scan")
        ]
    cmds = [m for t, m in msgs if t == "/cmd_vel_nav"]
    scans = {stamp_ns(m.header.stamp) for t, m in msgs if t == "/scan"}
    assert len(cmds) >= sum(e["steps"] for e in recorded)
    assert all(c.header.frame_id == "base_footprint" for c in cmds)
    # the driver's scan, 7 ms after the simulator's
    assert all(stamp_ns(c.header.stamp) - 7_000_000 in scans for c in cmds)


def test_the_robot_stops_when_the_scans_stop(tmp_path: Path) -> None:
    """In real time, as on a robot (in lockstep nothing would step the simulator on without
    a scan): once the robot drives, the driver is killed; the robot stands still from a
    control period after `source_timeout` on, and the collision monitor says why."""
    import signal

    import rclpy
    from hybridnav_msgs.msg import SafetyState
    from nav_msgs.msg import Odometry
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.qos import qos_profile_sensor_data
    from sensor_msgs.msg import LaserScan

    from hybridnav_ros.conversions import stamp_ns

    domain = free_domain()
    ctx = Context()
    rclpy.init(context=ctx, domain_id=domain)
    node = rclpy.create_node("stale_scan_watcher", context=ctx)
    executor = SingleThreadedExecutor(context=ctx)
    executor.add_node(node)
    odoms: list[Odometry] = []
    states: list[SafetyState] = []
    relayed: list[int] = []
    node.create_subscription(Odometry, "/odom", odoms.append, 100)
    node.create_subscription(SafetyState, "/safety/state", states.append, 100)
    node.create_subscription(LaserScan, "/scan_driver",
                             lambda m: relayed.append(stamp_ns(m.header.stamp)),
                             qos_profile_sensor_data)  # fmt: skip

    def t(o: Odometry) -> float:
        return stamp_ns(o.header.stamp) * 1e-9

    run = navigate(tmp_path, domain, 1, "--realtime")
    group = ProcessGroup(domain, tmp_path / "peer")
    try:
        driver = group.start("scan_driver", DRIVER, ros_args())
        end = time.monotonic() + 120

        def spin_until(done) -> None:
            while not done():
                assert run.poll() is None and time.monotonic() < end, run.stdout.read()[-4000:]
                executor.spin_once(timeout_sec=0.02)

        spin_until(lambda: sum(o.twist.twist.linear.x > 0.05 for o in odoms) >= 10)
        driver.stop(timeout=5.0)  # the LiDAR driver dies
        spin_until(lambda: relayed and t(odoms[-1]) > relayed[-1] * 1e-9 + 2.0)
        run.send_signal(signal.SIGINT)
        run.communicate(timeout=60)
    finally:
        group.stop_all()
        run.kill()
        node.destroy_node()
        ctx.try_shutdown()
    stale = [s for s in states if s.reason]
    assert stale and all(s.decision == SafetyState.STOPPED and s.v_out == 0.0 for s in stale)
    assert "old (source_timeout 0.5 s)" in stale[0].reason and "scan_driver" in stale[0].reason
    # by a control period after source_timeout from the last scan the robot has been told
    # to stop; the odometry of the period after that shows it standing
    last_scan = relayed[-1] * 1e-9
    after = [o for o in odoms if t(o) >= last_scan + SOURCE_TIMEOUT + 2 * PERIOD + 1e-3]
    assert len(after) >= 5
    assert all(o.twist.twist.linear.x == o.twist.twist.angular.z == 0.0 for o in after)
