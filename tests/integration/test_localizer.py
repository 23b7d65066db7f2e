"""Odometry that drifts, with and without the localiser (nodes/localizer_node.py), as
processes: the drift fools the goal checker alone; the localiser holds the map pose, and
an initial pose (RViz's 2D Pose Estimate) puts the robot where it says."""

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


def test_an_initial_pose_puts_the_robot_where_it_says(node_procs, ros_node) -> None:
    """RViz's 2D Pose Estimate on /initialpose, as nodes: the localiser's map -> odom on /tf
    becomes the pose given composed with the odometry's inverse (the robot is in the map
    where the estimate says)."""
    from geometry_msgs.msg import PoseWithCovarianceStamped
    from tf2_msgs.msg import TFMessage

    from hybridnav.task.transform_tree import Transform2D
    from hybridnav_ros.conversions import odom_pose, quaternion_yaw
    from hybridnav_ros.lockstep import LockstepClient
    from hybridnav_ros.process_group import ros_args
    from hybridnav_ros.waiting import spin_until

    repo = Path(__file__).resolve().parents[2]
    world = str(repo / "worlds" / "static_4x4.yaml")
    node_procs.start("simulator", repo / "nodes" / "simulator_node.py",
                     ros_args({"world": world, "publish_map_to_odom": False}))  # fmt: skip
    node_procs.start("localizer", repo / "nodes" / "localizer_node.py",
                     ros_args({"use_sim_time": True}))  # fmt: skip
    seen: list[Transform2D] = []

    def on_tf(msg: TFMessage) -> None:
        for t in msg.transforms:
            if (t.header.frame_id, t.child_frame_id) == ("map", "odom"):
                p, q = t.transform.translation, t.transform.rotation
                seen.append(Transform2D(p.x, p.y, quaternion_yaw(q)))

    ros_node.create_subscription(TFMessage, "/tf", on_tf, 100)
    pub = ros_node.create_publisher(PoseWithCovarianceStamped, "/initialpose", 10)
    client = LockstepClient(ros_node)
    client.wait_connected(30)
    assert client.reset(3).success
    odom = Transform2D(*odom_pose(client.odom))
    estimate = Transform2D(0.5, -0.2, 0.4)
    want = estimate.compose(odom.inverse())
    msg = PoseWithCovarianceStamped()
    msg.header.frame_id = "map"
    msg.pose.pose.position.x, msg.pose.pose.position.y = estimate.x, estimate.y
    msg.pose.pose.orientation.z, msg.pose.pose.orientation.w = math.sin(0.2), math.cos(0.2)

    def corrected() -> bool:  # sent again until the localiser has /map, /odom and it
        if pub.get_subscription_count() > 0:
            pub.publish(msg)
        return bool(seen) and math.dist((seen[-1].x, seen[-1].y), (want.x, want.y)) < 1e-6

    spin_until(ros_node, corrected, 20, client.executor, what="map -> odom from the estimate")
    assert abs(seen[-1].yaw - want.yaw) < 1e-6
    in_map = seen[-1].compose(odom)
    assert math.dist((in_map.x, in_map.y), (0.5, -0.2)) < 1e-6
    client.close()
