"""The live view: a real WebSocket client with the Foxglove subprotocol connects to the bridge
node, finds /scan advertised with its ros2msg schema, subscribes, and decodes a scan that a
ROS publisher sent, value for value."""

from __future__ import annotations

import contextlib
import json
import math
import re
import struct
import time
from pathlib import Path

import pytest

from hybridnav_ros.process_group import ProcessGroup, ros_args

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.integration


def start_bridge(node_procs: ProcessGroup, ros_node):
    """The bridge on a free port, once its log names the port."""
    from hybridnav_ros.waiting import spin_until

    bridge = node_procs.start(
        "foxglove_bridge", REPO / "nodes/foxglove_bridge_node.py", ros_args({"port": 0})
    )
    found: list[str] = []

    def port_logged() -> bool:
        found[:] = re.findall(r"ws://127\.0\.0\.1:(\d+)", bridge.log_tail())
        return bool(found)

    spin_until(ros_node, port_logged, 30, what="the bridge's port in its log")
    return bridge, found[0]


def test_a_foxglove_client_subscribes_to_scan_and_decodes_it(
    node_procs: ProcessGroup, ros_node
) -> None:
    from rclpy.serialization import deserialize_message
    from sensor_msgs.msg import LaserScan
    from websockets.sync.client import connect

    from hybridnav_ros.waiting import spin_until

    _, port = start_bridge(node_procs, ros_node)
    pub = ros_node.create_publisher(LaserScan, "/scan", 10)
    spin_until(ros_node, lambda: pub.get_subscription_count() > 0, 30, what="its /scan reader")
    scan = LaserScan()
    scan.header.frame_id = "base_scan"
    scan.angle_increment = 2 * math.pi / 360
    scan.range_min, scan.range_max = 0.12, 3.5
    scan.ranges = [1.0 + 0.01 * i for i in range(360)]

    with connect(f"ws://127.0.0.1:{port}", subprotocols=["foxglove.sdk.v1"]) as ws:
        assert ws.subprotocol == "foxglove.sdk.v1"
        channel = None
        deadline = time.monotonic() + 10
        while channel is None and time.monotonic() < deadline:
            msg = ws.recv(timeout=5)
            if isinstance(msg, str) and json.loads(msg).get("op") == "advertise":
                for ch in json.loads(msg)["channels"]:
                    if ch["topic"] == "/scan":
                        channel = ch
        assert channel is not None, "/scan was not advertised"
        assert channel["encoding"] == "cdr" and channel["schemaEncoding"] == "ros2msg"
        assert channel["schemaName"] == "sensor_msgs/msg/LaserScan"
        assert "float32[] ranges" in channel["schema"]
        ws.send(json.dumps({"op": "subscribe",
                            "subscriptions": [{"id": 7, "channelId": channel["id"]}]}))  # fmt: skip
        got = None
        deadline = time.monotonic() + 20
        while got is None and time.monotonic() < deadline:
            pub.publish(scan)  # until the subscription is in place on the server
            try:
                msg = ws.recv(timeout=0.5)
            except TimeoutError:
                continue
            if isinstance(msg, bytes) and msg[0] == 0x01:  # opcode: message data
                sub_id, _log_time = struct.unpack_from("<IQ", msg, 1)
                assert sub_id == 7
                got = deserialize_message(msg[13:], LaserScan)
    assert got is not None, "no /scan message came over the WebSocket"
    assert got.header.frame_id == "base_scan"
    assert list(got.ranges) == pytest.approx(list(scan.ranges), abs=1e-6)


def test_a_foxglove_client_publishes_a_goal_pose_and_nothing_else(
    node_procs: ProcessGroup, ros_node
) -> None:
    """Foxglove's 3D panel Publish tool: a client advertises `goal_pose` (PoseStamped, JSON)
    and sends a pose; the bridge republishes it as RViz would. `cmd_vel` is refused."""
    from geometry_msgs.msg import PoseStamped
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from websockets.sync.client import connect

    from hybridnav_ros.waiting import spin_until

    bridge, port = start_bridge(node_procs, ros_node)
    got: list[PoseStamped] = []
    rviz = QoSProfile(depth=5, reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.VOLATILE)  # fmt: skip
    ros_node.create_subscription(PoseStamped, "goal_pose", got.append, rviz)
    pose = {"header": {"stamp": {"sec": 1765000000, "nsec": 5}, "frame_id": "map"},
            "pose": {"position": {"x": 1.25, "y": -0.5, "z": 0.0},
                     "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}}}  # fmt: skip
    with connect(f"ws://127.0.0.1:{port}", subprotocols=["foxglove.sdk.v1"]) as ws:
        info = json.loads(ws.recv(timeout=5))
        assert info["op"] == "serverInfo" and "clientPublish" in info["capabilities"]
        assert "json" in info["supportedEncodings"]
        ws.send(json.dumps({"op": "advertise", "channels": [
            {"id": 1, "topic": "goal_pose", "encoding": "json",
             "schemaName": "geometry_msgs/msg/PoseStamped"},
            {"id": 2, "topic": "cmd_vel", "encoding": "json",
             "schemaName": "geometry_msgs/msg/Twist"}]}))  # fmt: skip
        spin_until(ros_node, lambda: ros_node.count_publishers("goal_pose") > 0, 10,
                   what="the bridge's goal_pose publisher")  # fmt: skip
        deadline = time.monotonic() + 20
        while not got and time.monotonic() < deadline:  # until the advertisement is in
            ws.send(struct.pack("<BI", 0x01, 1) + json.dumps(pose).encode())
            with contextlib.suppress(TimeoutError):
                spin_until(ros_node, lambda: bool(got), 0.5)
    assert got, "no goal_pose came from the client"
    assert got[0].header.frame_id == "map" and got[0].pose.position.x == 1.25
    assert got[0].pose.position.y == -0.5 and got[0].pose.orientation.w == 1.0
    assert ros_node.count_publishers("cmd_vel") == 0
    assert "'cmd_vel' (geometry_msgs/msg/Twist): refused" in bridge.log_tail()
