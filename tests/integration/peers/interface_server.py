"""Test peer: publishes a SubGoal and a TFMessage and serves /sim/reset."""

from __future__ import annotations

import rclpy
from geometry_msgs.msg import Pose2D, TransformStamped
from hybridnav_msgs.msg import SubGoal
from hybridnav_msgs.srv import ResetEpisode
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile
from tf2_msgs.msg import TFMessage


class InterfaceServer(Node):
    def __init__(self) -> None:
        super().__init__("interface_server")
        latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.subgoal_pub = self.create_publisher(SubGoal, "/subgoal", latched)
        self.tf_pub = self.create_publisher(TFMessage, "/tf_static", latched)
        self.create_service(ResetEpisode, "/sim/reset", self.on_reset)
        sg = SubGoal()
        sg.header.frame_id = "map"
        sg.target.x, sg.target.y = 1.5, -0.25
        sg.distance, sg.angle = 1.25, -0.5
        sg.index, sg.count, sg.is_final = 3, 7, True
        self.subgoal_pub.publish(sg)
        tf = TransformStamped()
        tf.header.frame_id = "base_footprint"
        tf.child_frame_id = "base_scan"
        tf.transform.translation.z = 0.182
        tf.transform.rotation.w = 1.0
        self.tf_pub.publish(TFMessage(transforms=[tf]))

    def on_reset(
        self, request: ResetEpisode.Request, response: ResetEpisode.Response
    ) -> ResetEpisode.Response:
        response.success = request.use_start
        response.message = f"seed {request.seed}"
        response.start = request.start
        response.goal = Pose2D(x=request.goal.x + 1.0, y=request.goal.y, theta=0.0)
        return response


def main() -> None:
    rclpy.init()
    node = InterfaceServer()
    try:
        rclpy.spin(node)
    except KeyboardInterrupt:
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == "__main__":
    main()
