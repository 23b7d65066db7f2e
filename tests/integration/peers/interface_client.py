"""Test peer: receives the SubGoal and TFMessage, calls /sim/reset, prints what it got as JSON."""

from __future__ import annotations

import json
import sys

import rclpy
from geometry_msgs.msg import Pose2D
from hybridnav_msgs.msg import SubGoal
from hybridnav_msgs.srv import ResetEpisode
from rclpy.qos import DurabilityPolicy, QoSProfile
from tf2_msgs.msg import TFMessage

from hybridnav_ros.waiting import call_service, spin_until


def main() -> None:
    rclpy.init()
    node = rclpy.create_node("interface_client")
    got: dict[str, object] = {}
    latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)

    def on_subgoal(msg: SubGoal) -> None:
        got["subgoal"] = {
            "frame_id": msg.header.frame_id,
            "x": msg.target.x,
            "y": msg.target.y,
            "distance": msg.distance,
            "angle": msg.angle,
            "index": msg.index,
            "count": msg.count,
            "is_final": msg.is_final,
        }

    def on_tf(msg: TFMessage) -> None:
        t = msg.transforms[0]
        got["tf"] = {
            "parent": t.header.frame_id,
            "child": t.child_frame_id,
            "z": t.transform.translation.z,
            "n": len(msg.transforms),
        }

    node.create_subscription(SubGoal, "/subgoal", on_subgoal, latched)
    node.create_subscription(TFMessage, "/tf_static", on_tf, latched)
    spin_until(node, lambda: "subgoal" in got and "tf" in got, 20.0, what="subgoal and tf")
    client = node.create_client(ResetEpisode, "/sim/reset")
    req = ResetEpisode.Request(
        seed=42,
        use_start=True,
        start=Pose2D(x=0.5, y=-1.0, theta=0.3),
        use_goal=True,
        goal=Pose2D(x=2.0, y=1.0, theta=0.0),
    )
    res = call_service(node, client, req, 20.0)
    got["reset"] = {
        "success": res.success,
        "message": res.message,
        "start": [res.start.x, res.start.y, res.start.theta],
        "goal": [res.goal.x, res.goal.y],
    }
    sys.stdout.write(json.dumps(got) + "\n")
    node.destroy_node()
    rclpy.try_shutdown()


if __name__ == "__main__":
    main()
