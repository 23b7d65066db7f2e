"""The whole planning chain as processes: a box appears on the plan, the monitor re-plans."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from hybridnav_ros.process_group import ProcessGroup, ros_args
from tests.integration.scripted_robot import follow_subgoals

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.integration


WORLD = REPO / "tests" / "integration" / "worlds" / "box_on_path.yaml"


class Chain:
    """Simulator, planner, sub-goal manager and monitor as processes, on box_on_path, with
    what they publish collected; the episode from (-1.5, 0) to (1.5, 0) started."""

    def __init__(self, node_procs: ProcessGroup, ros_node, planner_params: dict) -> None:
        from hybridnav_msgs.msg import PlanningStats, SubGoal
        from nav_msgs.msg import OccupancyGrid
        from nav_msgs.msg import Path as PathMsg
        from rclpy.qos import DurabilityPolicy, QoSProfile
        from std_msgs.msg import UInt32

        from hybridnav_ros.conversions import stamp_ns
        from hybridnav_ros.lockstep import LockstepClient
        from hybridnav_ros.waiting import spin_until

        node_procs.start(
            "simulator", REPO / "nodes" / "simulator_node.py", ros_args({"world": str(WORLD)})
        )
        node_procs.start("planner", REPO / "nodes" / "planner_node.py", ros_args(planner_params))
        node_procs.start(
            "subgoal_manager",
            REPO / "nodes" / "subgoal_manager_node.py",
            ros_args({"wait_for_monitor": True}),
        )
        self.monitor = node_procs.start(
            "replanning_monitor", REPO / "nodes" / "replanning_monitor_node.py", ros_args({})
        )
        latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.subgoals: list[SubGoal] = []
        self.plans: list[PathMsg] = []
        self.replans: list[int] = []
        self.costmaps: list[OccupancyGrid] = []
        self.stats: list[PlanningStats] = []
        ros_node.create_subscription(SubGoal, "/subgoal", self.subgoals.append, 10)
        ros_node.create_subscription(PathMsg, "/global_plan", self.plans.append, latched)
        ros_node.create_subscription(
            UInt32, "/navigation/replans", lambda m: self.replans.append(m.data), 10
        )
        ros_node.create_subscription(
            OccupancyGrid, "/global_costmap", self.costmaps.append, latched
        )
        ros_node.create_subscription(
            PlanningStats, "/navigation/planning_stats", self.stats.append, 10
        )
        self.client = client = LockstepClient(ros_node)
        client.wait_connected(30)
        spin_until(
            ros_node,
            lambda: (
                ros_node.count_publishers("/subgoal") > 0
                and ros_node.count_publishers("/global_costmap") > 0
                and ros_node.count_subscribers("/goal_pose") >= 2
            ),
            30,
            client.executor,
            what="the planning chain",
        )
        # the chain plans when the episode's /goal_pose arrives and answers with the first
        # /subgoal; a node that matched the simulator's /odom only after that first
        # observation never answers it, so the reset is repeated, as `RosNavigationEnv.reset`
        # and the launcher's episodes do (CI once timed out here)
        for _ in range(3):
            assert client.reset(1, start=(-1.5, 0.0, 0.0), goal=(1.5, 0.0)).success
            first_stamp = client.stamp()
            try:
                spin_until(
                    ros_node,
                    lambda t=first_stamp: any(stamp_ns(s.header.stamp) == t for s in self.subgoals),
                    10,
                    client.executor,
                    what="the first /subgoal of the episode",
                )
                break
            except TimeoutError:
                continue
        else:
            raise TimeoutError("no /subgoal for the episode's first observation in 3 resets")
        spin_until(  # the plan of this episode (one for the simulator's first episode may come)
            ros_node,
            lambda: bool(self.plans) and ends(self.plans[-1]) == ((-1.5, 0.0), (1.5, 0.0)),
            10,
            client.executor,
            what="the plan from (-1.5, 0) to (1.5, 0)",
        )


def ends(plan) -> tuple[tuple[float, float], tuple[float, float]]:
    a, b = plan.poses[0].pose.position, plan.poses[-1].pose.position
    return (round(a.x, 2), round(a.y, 2)), (round(b.x, 2), round(b.y, 2))


def points(plan) -> list[tuple[float, float]]:
    return [(p.pose.position.x, p.pose.position.y) for p in plan.poses]


def test_a_box_that_appears_on_the_path_triggers_a_replan_around_it(
    node_procs: ProcessGroup, ros_node
) -> None:
    from nav_msgs.msg import OccupancyGrid

    chain = Chain(node_procs, ros_node, {})
    client, plans, subgoals = chain.client, chain.plans, chain.subgoals
    first_plan = points(plans[-1])
    assert min(math.hypot(x, y) for x, y in first_plan) < 0.1, first_plan  # straight via (0, 0)
    follow_subgoals(ros_node, client, subgoals, 300, 10)
    assert client.results, "the scripted robot did not finish"
    assert chain.replans, "no re-plan after the box appeared"
    new_plan = points(plans[-1])
    # the box is 0.4 m square at (0, 0): the new route keeps the inflation (0.35 m) off it, less
    # what the 0.05 m grid gives away (the marked cell and the route's cell: up to 0.07 m; the
    # old bound of 0.3 failed 2 runs in 10 with routes at 0.483 and 0.495 m)
    assert min(max(abs(x), abs(y)) for x, y in new_plan) > 0.2 + 0.35 - 0.08
    assert client.results[-1].outcome == 0, "expected SUCCESS along the re-planned route"
    # the box entered /global_costmap: obstacle cells near (0, 0) that /map does not have
    from hybridnav.world.occupancy import OCCUPIED
    from hybridnav_ros.conversions import grid_from_msg

    def box_marked(msg: OccupancyGrid) -> bool:
        g = grid_from_msg(msg)
        row, col = g.cell_of(0.0, 0.0)
        k = round(0.25 / g.resolution)
        return bool((g.data[row - k : row + k + 1, col - k : col + k + 1] == OCCUPIED).any())

    assert any(box_marked(c) for c in chain.costmaps), "the box never entered /global_costmap"
    assert chain.monitor.poll() is None


def test_a_failed_replan_keeps_the_last_plan_and_the_chain_stepping(
    node_procs: ProcessGroup, ros_node
) -> None:
    """A planner that finds no re-plan at all (no time for one): the box blocks the route, every
    re-plan fails, the first plan stays in force (never the goal alone) and the chain steps on
    to the episode's end; the monitor's episode account counts the failures."""
    from hybridnav_ros.waiting import spin_until

    chain = Chain(node_procs, ros_node, {"replan_timeout": 1e-9})
    client, plans = chain.client, chain.plans
    first_plan, n_plans = points(plans[-1]), len(plans)
    steps = follow_subgoals(ros_node, client, chain.subgoals, 300, 10)
    assert client.results, "the chain stopped stepping"
    assert len(steps) > 20
    spin_until(ros_node, lambda: bool(chain.stats), 5, client.executor, what="planning_stats")
    stats = chain.stats[-1]
    assert stats.failed >= 1 and stats.replans >= 1 and stats.calls >= 2, stats
    assert len(stats.time_per_call) == stats.calls
    assert len(plans) == n_plans and points(plans[-1]) == first_plan, "the plan changed"
    assert chain.monitor.poll() is None
