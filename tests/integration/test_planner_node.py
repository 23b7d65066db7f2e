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
    assert not call_service(ros_node, client, request(-3.0, 3.0, 9.0, 0.0), 30).plan.poses
    assert not call_service(ros_node, client, request(0.0, 0.0, 3.0, -3.0), 30).plan.poses
    assert not call_service(ros_node, client, request(-3.0, 3.0, 3.0, -3.0, "odom"), 30).plan.poses
    log = planner.log_tail()
    assert "outside the map" in log and "inflated obstacle" in log and "frame 'odom'" in log
    assert call_service(ros_node, client, request(-3.0, 3.0, 3.0, -3.0), 30).plan.poses
    assert planner.poll() is None
