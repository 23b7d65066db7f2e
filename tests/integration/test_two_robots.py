"""Two TurtleBot3s in one simulator (issue 25): each robot's topics under its namespace, one
/clock and /sim/reset, each robot in the other's scan and on /sim/obstacles, lockstep over
both, and a contact that is a collision for both."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from hybridnav_ros.process_group import ProcessGroup, ros_args

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.integration


def room(name: str, size: float, spawn: str) -> str:
    """A world file of an empty square room of `size` m with the `spawn` section given."""
    return f"""\
format: hybridnav-world/1
name: {name}
arena: {{size: [{size}, {size}], wall_thickness: 0.15, wall_height: 0.5}}
walls: []
static_obstacles: []
moving_obstacles: []
random_obstacles: []
spawn:
{spawn}"""


OPEN_ROOM = room("open_room", 5.0, """\
  robot: {regions: [{type: rect, x: [-1.8, 1.8], y: [-1.8, 1.8]}], clearance: 0.4}
  goal:
    regions: [{type: rect, x: [-1.8, 1.8], y: [-1.8, 1.8]}]
    clearance: 0.4
    min_start_distance: 2.0
""")  # fmt: skip
EMPTY_ROOM = room("empty_room", 4.0, """\
  robot:
    regions: [{type: rect, x: [-1.5, -1.4], y: [-0.05, 0.05]}]
    clearance: 0.3
    yaw: [0.0, 0.0]
  goal: {regions: [{type: rect, x: [1.4, 1.5], y: [-0.05, 0.05]}], clearance: 0.3}
""")  # fmt: skip


def test_two_robots_in_one_simulator(node_procs: ProcessGroup, ros_node, tmp_path: Path) -> None:
    import rclpy
    from visualization_msgs.msg import MarkerArray

    from hybridnav_ros.conversions import stamp_ns
    from hybridnav_ros.lockstep import LockstepClient
    from hybridnav_ros.waiting import make_executor

    world = tmp_path / "empty_room.yaml"
    world.write_text(EMPTY_ROOM)
    params = {"world": str(world), "robots": 2, "pair_mode": "head_on", "check_episodes": 0}
    node_procs.start("simulator", REPO / "nodes/simulator_node.py", ros_args(params))
    ex = make_executor(ros_node.context)
    robots = []
    for ns in ("robot1", "robot2"):
        node = rclpy.create_node(f"test_{ns}", namespace=f"/{ns}", context=ros_node.context)
        robots.append(LockstepClient(node, executor=ex, reset_service="/sim/reset"))
    markers: list[MarkerArray] = []
    ros_node.create_subscription(MarkerArray, "/sim/obstacles", markers.append, 10)
    ex.add_node(ros_node)
    try:
        for r in robots:
            r.wait_connected(30)
        one, two = robots
        res = one.reset(5)
        assert res.success, res.message
        assert len(res.starts) == len(res.goals) == 2
        # head on: robot 2 starts at robot 1's goal, bound for robot 1's start, facing it
        s1, g1, s2, g2 = res.starts[0], res.goals[0], res.starts[1], res.goals[1]
        assert (s2.x, s2.y) == pytest.approx((g1.x, g1.y))
        assert (g2.x, g2.y) == pytest.approx((s1.x, s1.y))
        assert abs(math.cos(s2.theta - math.atan2(s1.y - s2.y, s1.x - s2.x)) - 1) < 1e-6
        first = two.wait_newer(stamp_ns(res.stamp) - 1, 10, after_reset=True)
        assert first == one.stamp()
        assert one.scan.header.frame_id == "robot1/base_scan"
        assert two.odom.header.frame_id == "robot2/odom"
        assert two.odom.child_frame_id == "robot2/base_footprint"
        # each robot sees the other ahead, at the distance between them less its radius
        gap = math.dist((s1.x, s1.y), (s2.x, s2.y))
        ahead = float(np.nanmin(np.array(one.scan.ranges)[[0, 1, 359]]))
        assert gap - 0.3 < ahead < gap

        # lockstep over both: robot 1's command alone does not step the world
        before = one.stamp()
        one.send(0.2, 0.0)
        end = ex_spin(ex, 0.3)
        assert one.stamp() == before and end
        two.send(0.2, 0.0)
        after = one.wait_newer(before, 10)
        assert two.wait_newer(before, 10) == after
        assert after - before == 100_000_000  # one control period, both robots
        assert one.odom.pose.pose.position.x == pytest.approx(s1.x + 0.02, abs=1e-6)
        assert two.odom.pose.pose.position.x == pytest.approx(s2.x - 0.02, abs=1e-6)
        assert any(m.ns == "robot" for a in markers for m in a.markers)

        # on towards each other until they touch: a collision for both, with the other robot
        for _ in range(200):
            if one.results and two.results:
                break
            stamp = one.stamp()
            one.send(0.2, 0.0)
            two.send(0.2, 0.0)
            one.wait_newer(stamp, 10, after_reset=True)
            spin_for_results(ex, one, two, stamp)
        assert one.results and two.results
        for r, other in ((one.results[-1], "robot2"), (two.results[-1], "robot1")):
            assert r.outcome == r.COLLISION
            assert (r.failure.hit_kind, r.failure.hit_id) == ("robot", other)
    finally:
        for r in robots:
            r.close()
            r.node.destroy_node()
        ex.remove_node(ros_node)


def ex_spin(ex, seconds: float) -> bool:
    """Spin for `seconds` of wall time (lets a command that should not step the world land)."""
    import time

    end = time.monotonic() + seconds
    while time.monotonic() < end:
        ex.spin_once(timeout_sec=0.01)
    return True


def spin_for_results(ex, one, two, stamp: int) -> None:
    """Until both robots' observation after `stamp` arrived or its result did."""
    import time

    end = time.monotonic() + 10
    while time.monotonic() < end:
        if all(c.stamp() > stamp or c.ended_at(c.stamp()) for c in (one, two)):
            return
        ex.spin_once(timeout_sec=0.01)


def test_navigate_two_robots_reports_both(tmp_path: Path) -> None:
    """`navigate --robots 2`: one simulator, two namespaced stacks on one domain, crossing
    routes; every episode has both robots' records and the summary both robots' rates."""
    import json
    import subprocess
    import sys

    summary = tmp_path / "two.json"
    cmd = [sys.executable, str(REPO / "scripts/launch.py"), "navigate", "--robots", "2",
           "--pair", "crossing", "--world", str(REPO / "worlds/static_4x4.yaml"),
           "--episodes", "2", "--seed", "3", "--summary", str(summary)]  # fmt: skip
    out = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    doc = json.loads(summary.read_text())
    assert doc["robots"] == 2 and doc["pair"] == "crossing"
    assert len(doc["episodes"]) == 2
    for episode in doc["episodes"]:
        one, two = episode["robot1"], episode["robot2"]
        assert one["seed"] == two["seed"] and one["start"] != two["start"]
        for rec in (one, two):
            assert rec["outcome"] in ("SUCCESS", "COLLISION", "TIMEOUT")
            assert rec["steps"] > 0 and rec["safety_commands"] > 0  # each its own monitor
    s = doc["summary"]
    assert {"robot1", "robot2", "robot_contact", "all_arrived"} <= set(s)
    assert 0.0 <= s["robot_contact"]["low"] <= s["robot_contact"]["rate"] <= 1.0
    assert "robot-robot contact" in out.stdout
    logs = tmp_path / "logs"
    assert (logs / "robot1" / "td3_controller.log").exists()
    assert (logs / "robot2" / "navigator.log").exists()


def test_bringup_two_robots_each_driven_by_its_own_goals(tmp_path: Path, monkeypatch) -> None:
    """`bringup --robots 2`: each robot's navigate_to_pose drives that robot (and only it)
    to its goal, the two routes crossing. An open room: a robot that has arrived stands
    where it is, and in static_4x4 it can stand in the other's only passage."""
    import time

    from action_msgs.msg import GoalStatus
    from nav2_msgs.action import NavigateToPose
    from nav_msgs.msg import Odometry
    from rclpy.action import ActionClient
    from rclpy.executors import SingleThreadedExecutor

    from hybridnav.sim.multi_robot import pair_scenario
    from hybridnav.world.scenario import episode_seed
    from hybridnav.world.scene import Scene
    from hybridnav.world.world_file import load_world
    from tests.integration.test_navigator import bring_up

    world_file = tmp_path / "open_room.yaml"
    world_file.write_text(OPEN_ROOM)
    world = load_world(world_file)
    pair = pair_scenario(world, Scene.of(world), episode_seed(3, 0), "crossing")
    where = ["--world", str(world_file), "--robots", "2", "--seed", "3"]
    up = bring_up(tmp_path, monkeypatch, where)  # the launcher, and our node on its domain
    _, node = next(up)
    try:
        ex = SingleThreadedExecutor(context=node.context)
        ex.add_node(node)

        def spin_until(done, timeout: float, what: str) -> None:
            end = time.monotonic() + timeout
            while not done():
                assert time.monotonic() < end, f"timed out waiting for {what}"
                ex.spin_once(timeout_sec=0.05)

        odoms = [Latest() for _ in pair]
        sent = []
        for k, sc in enumerate(pair):
            ns = f"/robot{k + 1}"
            node.create_subscription(Odometry, f"{ns}/odom", odoms[k].take, 10)
            client = ActionClient(node, NavigateToPose, f"{ns}/navigate_to_pose")
            assert client.wait_for_server(timeout_sec=20)
            goal = NavigateToPose.Goal()
            goal.pose.header.frame_id = "map"
            goal.pose.pose.position.x, goal.pose.pose.position.y = sc.goal
            goal.pose.pose.orientation.w = 1.0
            sent.append(client.send_goal_async(goal))
        spin_until(lambda: all(f.done() for f in sent), 20, "the goal responses")
        assert all(f.result().accepted for f in sent)
        results = [f.result().get_result_async() for f in sent]
        spin_until(lambda: all(r.done() for r in results), 90, "both robots' results")
        for sc, r, odom in zip(pair, results, odoms, strict=True):
            assert r.result().status == GoalStatus.STATUS_SUCCEEDED, r.result().result.error_msg
            p = odom.msg.pose.pose.position
            assert math.hypot(p.x - sc.goal[0], p.y - sc.goal[1]) < 0.3
        ex.remove_node(node)
    finally:
        up.close()  # Ctrl-C to the launcher


class Latest:
    """The newest message of a subscription."""

    msg = None

    def take(self, msg) -> None:
        self.msg = msg
