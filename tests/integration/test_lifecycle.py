"""Lifecycle bring-up (issue 25): the planner and the navigator as real managed nodes over
DDS, driven by `LifecycleManager` through their `~/change_state` services. Unconfigured
they offer nothing; inactive they keep their subscriptions but do not act (the planner's
service answers empty, the navigator refuses goals); active they serve; deactivated they
stop again; cleaned up their services are gone; a configure that fails leaves the node
unconfigured, names the node and the transition, and its log and /diagnostics say why."""

from __future__ import annotations

from pathlib import Path

import pytest

from hybridnav_ros.process_group import ProcessGroup, ros_args
from tests.integration.plan_client import plan_when_map_ready
from tests.integration.test_planner_node import request

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.integration


def services_of(node, name: str) -> set[str]:
    if name not in node.get_node_names():
        return set()
    return {s for s, _ in node.get_service_names_and_types_by_node(name, "/")}


def test_managed_nodes_act_only_while_active(node_procs: ProcessGroup, ros_node) -> None:
    from nav2_msgs.action import NavigateToPose
    from nav_msgs.srv import GetPlan
    from rclpy.action import ActionClient

    from hybridnav_ros.lifecycle_manager import LifecycleManager
    from hybridnav_ros.waiting import call_service, spin_until

    world = REPO / "worlds" / "dynamic_8x8.yaml"
    node_procs.start("simulator", REPO / "nodes/simulator_node.py",
                     ros_args({"world": str(world)}))  # fmt: skip
    off = {"autostart": False}
    node_procs.start("planner", REPO / "nodes/planner_node.py", ros_args(off))
    node_procs.start("navigator", REPO / "nodes/navigator_node.py", ros_args(off))
    manager = LifecycleManager(ros_node, ["planner", "navigator"])
    spin_until(ros_node, lambda: "/planner/change_state" in services_of(ros_node, "planner"),
               30, what="the planner's lifecycle services")  # fmt: skip
    assert manager.state("planner") == "unconfigured"
    assert "/plan_path" not in services_of(ros_node, "planner")  # nothing built yet

    for name in ("planner", "navigator"):
        manager.change(name, "configure")
    assert manager.state("planner") == manager.state("navigator") == "inactive"
    client = ros_node.create_client(GetPlan, "/plan_path")
    # inactive: the service exists and its map subscription has the latched /map, but it
    # answers empty
    assert not call_service(
        ros_node, client, request(-3.0, 3.0, 3.0, -3.0), 30, resend_after=5.0
    ).plan.poses
    goals = ActionClient(ros_node, NavigateToPose, "/navigate_to_pose")
    assert goals.wait_for_server(timeout_sec=30)

    def send_goal() -> bool:
        goal = NavigateToPose.Goal()
        goal.pose.header.frame_id = "map"
        goal.pose.pose.position.x, goal.pose.pose.position.y = 3.0, -3.0
        future = goals.send_goal_async(goal)
        spin_until(ros_node, future.done, 30, what="the goal's answer")
        return future.result().accepted

    assert not send_goal()  # an inactive navigator refuses goals

    manager.startup(30)  # both configured: startup activates them
    assert manager.state("planner") == manager.state("navigator") == "active"
    res = plan_when_map_ready(ros_node, client, request(-3.0, 3.0, 3.0, -3.0))
    assert res.plan.poses  # the latched /map that arrived while inactive was kept
    assert send_goal()

    manager.change("planner", "deactivate")
    assert not call_service(ros_node, client, request(-3.0, 3.0, 3.0, -3.0), 30).plan.poses
    manager.change("planner", "cleanup")
    spin_until(ros_node, lambda: "/plan_path" not in services_of(ros_node, "planner"), 30,
               what="/plan_path to go")  # fmt: skip
    assert manager.state("planner") == "unconfigured"
    manager.change("planner", "configure")  # and it can be built again
    manager.change("planner", "activate")
    assert plan_when_map_ready(ros_node, client, request(-3.0, 3.0, 3.0, -3.0)).plan.poses


def test_a_failed_configure_names_the_node_and_the_reason(
    node_procs: ProcessGroup, ros_node
) -> None:
    from diagnostic_msgs.msg import DiagnosticArray

    from hybridnav_ros.lifecycle_manager import LifecycleError, LifecycleManager
    from hybridnav_ros.waiting import spin_until

    bad = {"autostart": False, "algorithm": "teleport"}
    planner = node_procs.start("planner", REPO / "nodes/planner_node.py", ros_args(bad))
    statuses: list = []
    ros_node.create_subscription(DiagnosticArray, "/diagnostics",
                                 lambda m: statuses.extend(m.status), 10)  # fmt: skip
    manager = LifecycleManager(ros_node, ["planner"])
    with pytest.raises(LifecycleError, match="planner failed to configure"):
        manager.startup(30)
    assert manager.state("planner") == "unconfigured"
    assert "configure failed" in planner.log_tail() and "teleport" in planner.log_tail()

    def says_why() -> bool:
        return any("configure failed" in s.message and "teleport" in s.message
                   for s in statuses)  # fmt: skip

    spin_until(ros_node, says_why, 10, what="/diagnostics to say why")
    assert planner.poll() is None  # it waits to be configured again, as Nav2's nodes do
