"""The whole planning chain as processes: a box appears on the plan, the monitor re-plans."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from hybridnav_ros.process_group import ProcessGroup, ros_args
from tests.integration.scripted_robot import follow_subgoals

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.integration


def test_a_box_that_appears_on_the_path_triggers_a_replan_around_it(
    node_procs: ProcessGroup, ros_node
) -> None:
    from hybridnav_msgs.msg import SubGoal
    from nav_msgs.msg import OccupancyGrid
    from nav_msgs.msg import Path as PathMsg
    from rclpy.qos import DurabilityPolicy, QoSProfile
    from std_msgs.msg import UInt32

    from hybridnav_ros.conversions import stamp_ns
    from hybridnav_ros.lockstep import LockstepClient
    from hybridnav_ros.waiting import spin_until

    world = REPO / "tests" / "integration" / "worlds" / "box_on_path.yaml"
    node_procs.start(
        "simulator", REPO / "nodes" / "simulator_node.py", ros_args({"world": str(world)})
    )
    node_procs.start("planner", REPO / "nodes" / "planner_node.py", ros_args({}))
    node_procs.start(
        "subgoal_manager",
        REPO / "nodes" / "subgoal_manager_node.py",
        ros_args({"wait_for_monitor": True}),
    )
    monitor = node_procs.start(
        "replanning_monitor", REPO / "nodes" / "replanning_monitor_node.py", ros_args({})
    )
    latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)
    subgoals: list[SubGoal] = []
    plans: list[PathMsg] = []
    replans: list[int] = []
    costmaps: list[OccupancyGrid] = []
    ros_node.create_subscription(SubGoal, "/subgoal", subgoals.append, 10)
    ros_node.create_subscription(PathMsg, "/global_plan", plans.append, latched)
    ros_node.create_subscription(
        UInt32, "/navigation/replans", lambda m: replans.append(m.data), 10
    )
    ros_node.create_subscription(OccupancyGrid, "/global_costmap", costmaps.append, latched)
    client = LockstepClient(ros_node)
    client.wait_connected(30)
    spin_until(
        ros_node,
        lambda: (
            ros_node.count_subscribers("/subgoal") > 0
            and ros_node.count_publishers("/global_costmap") > 0
            and ros_node.count_subscribers("/goal_pose") >= 2
        ),
        30,
        client.executor,
        what="the planning chain",
    )
    # the chain plans when the episode's /goal_pose arrives and answers with the first /subgoal
    assert client.reset(1, start=(-1.5, 0.0, 0.0), goal=(1.5, 0.0)).success
    first_stamp = client.stamp()
    spin_until(
        ros_node,
        lambda: any(stamp_ns(s.header.stamp) == first_stamp for s in subgoals),
        30,
        client.executor,
        what="the first /subgoal of the episode",
    )

    def ends(plan: PathMsg) -> tuple[tuple[float, float], tuple[float, float]]:
        a, b = plan.poses[0].pose.position, plan.poses[-1].pose.position
        return (round(a.x, 2), round(a.y, 2)), (round(b.x, 2), round(b.y, 2))

    spin_until(  # the plan of this episode (one for the simulator's first episode may come too)
        ros_node,
        lambda: bool(plans) and ends(plans[-1]) == ((-1.5, 0.0), (1.5, 0.0)),
        10,
        client.executor,
        what="the plan from (-1.5, 0) to (1.5, 0)",
    )
    first_plan = [(p.pose.position.x, p.pose.position.y) for p in plans[-1].poses]
    assert min(math.hypot(x, y) for x, y in first_plan) < 0.1, first_plan  # straight via (0, 0)
    follow_subgoals(ros_node, client, subgoals, 300, 10)
    assert client.results, "the scripted robot did not finish"
    assert replans, "no re-plan after the box appeared"
    new_plan = [(p.pose.position.x, p.pose.position.y) for p in plans[-1].poses]
    # the box is 0.4 m square at (0, 0): the new route keeps the inflation (0.35 m) off it
    assert min(max(abs(x), abs(y)) for x, y in new_plan) > 0.2 + 0.3
    assert client.results[-1].outcome == 0, "expected SUCCESS along the re-planned route"
    # the box entered /global_costmap: obstacle cells near (0, 0) that /map does not have
    from hybridnav.world.occupancy import OCCUPIED
    from hybridnav_ros.conversions import grid_from_msg

    def box_marked(msg: OccupancyGrid) -> bool:
        g = grid_from_msg(msg)
        row, col = g.cell_of(0.0, 0.0)
        k = round(0.25 / g.resolution)
        return bool((g.data[row - k : row + k + 1, col - k : col + k + 1] == OCCUPIED).any())

    assert any(box_marked(c) for c in costmaps), "the box never entered /global_costmap"
    assert monitor.poll() is None
