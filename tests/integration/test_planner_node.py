"""Simulator and planner as processes; this test calls /plan_path over DDS."""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pytest

from hybridnav_ros.process_group import ProcessGroup, ros_args
from tests.integration.plan_client import plan_when_map_ready

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.integration


def request(sx: float, sy: float, gx: float, gy: float, frame: str = "map"):
    from nav_msgs.srv import GetPlan

    req = GetPlan.Request()
    req.start.header.frame_id = req.goal.header.frame_id = frame
    req.start.pose.position.x, req.start.pose.position.y = sx, sy
    req.goal.pose.position.x, req.goal.pose.position.y = gx, gy
    return req


@pytest.mark.parametrize("algorithm", ["rrt", "astar"])
def test_plan_path_service(node_procs: ProcessGroup, ros_node, algorithm: str) -> None:
    from nav_msgs.srv import GetPlan

    from hybridnav.planning.costmap import Costmap
    from hybridnav.planning.planner import path_is_free
    from hybridnav.world.occupancy import rasterize
    from hybridnav.world.scene import Scene
    from hybridnav.world.world_file import load_world
    from hybridnav_ros.waiting import call_service

    world = REPO / "worlds" / "dynamic_8x8.yaml"
    node_procs.start(
        "simulator", REPO / "nodes" / "simulator_node.py", ros_args({"world": str(world)})
    )
    planner = node_procs.start(
        "planner", REPO / "nodes" / "planner_node.py", ros_args({"algorithm": algorithm})
    )
    client = ros_node.create_client(GetPlan, "/plan_path")
    res = plan_when_map_ready(ros_node, client, request(-3.0, 3.0, 3.0, -3.0))
    pts = [(p.pose.position.x, p.pose.position.y) for p in res.plan.poses]
    assert len(pts) > 5 and pts[0] == pytest.approx((-3.0, 3.0)) and pts[-1] == (3.0, -3.0)
    w = load_world(world)
    cm = Costmap(rasterize(w, Scene.of(w).fixed, 0.05))
    assert path_is_free(cm, pts)
    length = sum(np.hypot(*np.subtract(b, a)) for a, b in itertools.pairwise(pts))
    assert length > 1.3 * np.hypot(6.0, 6.0)  # the walls force a detour

    # bad requests: empty plan, one line naming the reason, the node keeps serving
    # (the client's first call, in plan_when_map_ready, has matched its replies: no resend)
    assert not call_service(ros_node, client, request(-3.0, 3.0, 9.0, 0.0), 30).plan.poses
    assert not call_service(ros_node, client, request(0.0, 0.0, 3.0, -3.0), 30).plan.poses
    assert not call_service(ros_node, client, request(-3.0, 3.0, 3.0, -3.0, "odom"), 30).plan.poses
    log = planner.log_tail()
    assert "outside the map" in log and "inflated obstacle" in log and "frame 'odom'" in log
    assert call_service(ros_node, client, request(-3.0, 3.0, 3.0, -3.0), 30).plan.poses
    assert planner.poll() is None


def test_a_corridor_the_costmap_fills_is_planned_on_the_map(
    node_procs: ProcessGroup, ros_node
) -> None:
    """The re-planning monitor's /global_costmap has a walker across the corridor: with no
    /map the planner refuses at once, naming the cut; once /map comes, it answers with the
    route along the corridor on /map (a global costmap that marks people would otherwise
    leave the robot without any plan)."""
    import time

    from nav_msgs.msg import OccupancyGrid
    from nav_msgs.srv import GetPlan
    from rclpy.qos import DurabilityPolicy, QoSProfile

    from hybridnav.planning.planner import path_is_free
    from hybridnav_ros.conversions import grid_message
    from hybridnav_ros.waiting import call_service
    from tests.unit.test_planning import corridor

    latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)
    stamp = ros_node.get_clock().now().to_msg()
    marked, alone = corridor(marked=True), corridor(marked=False)
    ros_node.create_publisher(OccupancyGrid, "/global_costmap", latched).publish(
        grid_message(marked.as_grid(), "map", stamp)
    )
    planner = node_procs.start(
        "planner", REPO / "nodes" / "planner_node.py", ros_args({"inflation_radius": 0.15})
    )
    client = ros_node.create_client(GetPlan, "/plan_path")
    deadline = time.monotonic() + 30.0
    while "no free cells join start (-2.50, 0.00)" not in planner.log_tail():
        assert time.monotonic() < deadline, planner.log_tail()
        assert not call_service(
            ros_node, client, request(-2.5, 0.0, 2.5, 0.0), 30, resend_after=5.0
        ).plan.poses
    ros_node.create_publisher(OccupancyGrid, "/map", latched).publish(
        grid_message(alone.static, "map", stamp)
    )
    res = plan_when_map_ready(ros_node, client, request(-2.5, 0.0, 2.5, 0.0))
    pts = [(p.pose.position.x, p.pose.position.y) for p in res.plan.poses]
    assert pts, planner.log_tail()
    assert path_is_free(alone, pts) and not path_is_free(marked, pts)
