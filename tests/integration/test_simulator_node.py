"""The simulator node in lockstep, driven over DDS by the test process."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from hybridnav_ros.process_group import ProcessGroup, ros_args, ros_env

REPO = Path(__file__).resolve().parents[2]
SIM = REPO / "nodes" / "simulator_node.py"
pytestmark = pytest.mark.integration


def start_sim(node_procs: ProcessGroup, **params: object):
    p = {"world": str(REPO / "worlds" / "static_4x4.yaml"), "seed": 3}
    p.update(params)
    return node_procs.start("simulator", SIM, ros_args(p))


@pytest.fixture
def lockstep(node_procs: ProcessGroup, ros_node):
    from hybridnav_ros.lockstep import LockstepClient

    sim = start_sim(node_procs)
    client = LockstepClient(ros_node)
    client.wait_connected(30)
    yield client, sim
    client.close()


def test_scan_odom_clock_in_lockstep(lockstep) -> None:
    from hybridnav_ros.conversions import quaternion_yaw, to_seconds

    client, sim = lockstep
    res = client.reset(11, start=(-1.0, 0.8, 0.0), goal=(1.0, 0.8))
    assert res.success, res.message
    t0 = to_seconds(client.scan.header.stamp)
    scan = client.scan
    assert len(scan.ranges) == 360
    assert scan.header.frame_id == "base_scan"
    assert scan.range_min == pytest.approx(0.12) and scan.range_max == pytest.approx(3.5)
    r = np.array(scan.ranges)
    finite = r[np.isfinite(r)]
    assert len(finite) > 300 and finite.min() >= 0.12 and finite.max() <= 3.5
    # 10 steps at v = 0.2 m/s straight ahead: 0.2 m along +x, 1.0 s of sim time
    for _ in range(10):
        client.step(0.2, 0.0)
    o = client.odom
    assert o.header.frame_id == "odom" and o.child_frame_id == "base_footprint"
    assert o.pose.pose.position.x == pytest.approx(-0.8, abs=1e-6)
    assert o.pose.pose.position.y == pytest.approx(0.8, abs=1e-6)
    assert o.twist.twist.linear.x == pytest.approx(0.2)
    assert to_seconds(client.scan.header.stamp) - t0 == pytest.approx(1.0, abs=1e-6)
    # a quarter turn in place: 10 steps at pi/4 rad/s keeps the position
    for _ in range(10):
        client.step(0.0, math.pi / 4)
    assert quaternion_yaw(client.odom.pose.pose.orientation) == pytest.approx(math.pi / 4)
    assert client.odom.pose.pose.position.x == pytest.approx(-0.8, abs=1e-6)
    assert sim.poll() is None


def test_nan_and_out_of_range_commands(lockstep) -> None:
    client, sim = lockstep
    assert client.reset(5, start=(-1.0, 0.8, 0.0), goal=(1.0, 0.8)).success
    client.step(float("nan"), 1.0)
    assert client.odom.pose.pose.position.x == pytest.approx(-1.0)
    assert client.odom.twist.twist.angular.z == 0.0
    client.step(float("inf"), 0.0)
    client.step(9.0, -7.0)  # clamped to 0.5, -2.0
    assert client.odom.twist.twist.linear.x == pytest.approx(0.5)
    assert client.odom.twist.twist.angular.z == pytest.approx(-2.0)
    assert sim.poll() is None
    assert "non-finite command" in sim.log_tail()


def test_reset_inside_obstacle_or_outside_arena_is_refused(lockstep) -> None:
    client, sim = lockstep
    bad = client.reset(1, start=(0.0, 0.0, 0.0))  # the cylinder c1 stands there
    assert not bad.success and "inside an obstacle" in bad.message
    bad = client.reset(1, goal=(5.0, 0.0))
    assert not bad.success and "outside the arena" in bad.message
    ok = client.reset(1)
    assert ok.success
    client.step(0.1, 0.0)
    assert sim.poll() is None


def test_same_seed_same_episode_and_result_published(lockstep) -> None:
    client, _ = lockstep
    a = client.reset(123)
    scan_a = np.array(client.scan.ranges)
    client.step(0.3, 0.2)
    b = client.reset(123)
    scan_b = np.array(client.scan.ranges)
    assert (a.start.x, a.start.y, a.goal.x) == (b.start.x, b.start.y, b.goal.x)
    np.testing.assert_array_equal(scan_a, scan_b)
    # drive into the cylinder at the centre: the episode ends with a collision result
    assert client.reset(1, start=(-1.0, 0.0, 0.0), goal=(0.0, 1.6)).success
    from hybridnav_ros.lockstep import EpisodeEndedError

    with pytest.raises(EpisodeEndedError):
        for _ in range(60):
            client.step(0.5, 0.0)
    from hybridnav_msgs.msg import EpisodeResult

    assert client.results, "no /navigation/result after driving into an obstacle"
    res = client.results[-1]
    assert res.outcome == EpisodeResult.COLLISION
    assert res.cumulative_reward < 0  # -120 for the collision outweighs the progress
    assert res.path_length == pytest.approx(res.steps * 0.05, abs=1e-6)


def test_map_and_static_tf_are_latched(lockstep, ros_node) -> None:
    from nav_msgs.msg import OccupancyGrid
    from rclpy.qos import DurabilityPolicy, QoSProfile
    from tf2_msgs.msg import TFMessage

    from hybridnav_ros.waiting import spin_until

    got: dict[str, object] = {}
    latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)
    ros_node.create_subscription(OccupancyGrid, "/map", lambda m: got.setdefault("map", m), latched)
    ros_node.create_subscription(
        TFMessage, "/tf_static", lambda m: got.setdefault("tf", m), latched
    )
    spin_until(ros_node, lambda: len(got) == 2, 10, what="/map and /tf_static")
    grid = got["map"]
    assert grid.info.resolution == pytest.approx(0.05)
    assert grid.info.width == grid.info.height == 86  # (4 + 2 * 0.15) / 0.05
    data = np.array(grid.data).reshape(grid.info.height, grid.info.width)
    assert data[0, :].min() == 100 and data[43, 43] == 100  # outer wall, central cylinder
    assert (data == 0).mean() > 0.6
    frames = {(t.header.frame_id, t.child_frame_id) for t in got["tf"].transforms}
    assert frames == {("map", "odom"), ("base_footprint", "base_link"), ("base_link", "base_scan")}


def test_malformed_world_exits_2_naming_file_and_key(tmp_path: Path, ros_domain: int) -> None:
    bad = tmp_path / "bad.yaml"
    text = (REPO / "worlds" / "static_4x4.yaml").read_text().replace("radius: 0.2", "radius: -1")
    bad.write_text(text)
    proc = subprocess.run(
        [sys.executable, str(SIM), *ros_args({"world": str(bad)})],
        env=ros_env(ros_domain),
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert proc.returncode == 2
    assert str(bad) in proc.stderr and "static_obstacles[0].radius" in proc.stderr


def test_a_world_that_cannot_be_placed_fails_at_load_time_naming_the_episode(
    tmp_path: Path, ros_domain: int
) -> None:
    """Episode 0 of the seed places, a later one does not: the simulator says so before its
    first episode, not when a run reaches it."""
    from hybridnav.world.scenario import unplaceable_episodes
    from hybridnav.world.scene import Scene
    from hybridnav.world.world_file import load_world
    from tests.unit.synthetic_worlds import crowded_world

    path = crowded_world(tmp_path, count=(0, 6))
    world = load_world(path)
    scene = Scene.of(world)
    seed, first_bad = next((s, bad[0]) for s in range(100)
                           if (bad := unplaceable_episodes(world, scene, s, 20, first_only=True))
                           and bad[0].episode > 0)  # fmt: skip
    proc = subprocess.run(
        [sys.executable, str(SIM), *ros_args({"world": str(path), "seed": seed})],
        env=ros_env(ros_domain), capture_output=True, text=True, timeout=60,
    )  # fmt: skip
    assert proc.returncode == 2, proc.stderr[-2000:]
    assert f"cannot be placed (episode {first_bad.episode}: " in proc.stderr, proc.stderr
    assert "no valid random obstacle crate" in proc.stderr
    assert str(path) in proc.stderr


def test_realtime_mode_advances_the_clock_by_itself(node_procs: ProcessGroup, ros_node) -> None:
    from rosgraph_msgs.msg import Clock

    from hybridnav_ros.conversions import to_seconds
    from hybridnav_ros.waiting import spin_until

    start_sim(node_procs, mode="realtime", real_time_factor=5.0)
    stamps: list[float] = []
    ros_node.create_subscription(Clock, "/clock", lambda m: stamps.append(to_seconds(m.clock)), 10)
    spin_until(ros_node, lambda: len(stamps) >= 20, 30, what="20 /clock messages")
    steps = np.diff(stamps)
    assert np.all(steps > 0)
    assert np.median(steps) == pytest.approx(0.1, abs=1e-6)
