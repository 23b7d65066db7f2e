"""Test peer: a /plan_path (nav_msgs/GetPlan) server that never answers, as a planner that
hangs in a call would."""

from __future__ import annotations

import contextlib
import time

import rclpy
from nav_msgs.srv import GetPlan
from rclpy.node import Node


class HungPlanner(Node):
    def __init__(self) -> None:
        super().__init__("planner")
        self.create_service(GetPlan, "/plan_path", self.on_plan)

    def on_plan(self, request: GetPlan.Request, response: GetPlan.Response) -> GetPlan.Response:
        self.get_logger().info("a /plan_path call came; not answering")
        time.sleep(3600)
        return response


def main() -> None:
    rclpy.init()
    node = HungPlanner()
    with contextlib.suppress(KeyboardInterrupt):
        rclpy.spin(node)


if __name__ == "__main__":
    main()
