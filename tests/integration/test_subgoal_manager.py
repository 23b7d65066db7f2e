"""Simulator, planner and sub-goal manager as processes: a scripted robot drives the plan;
a robot standing at a walker's way is told to wait until the walker has passed; an /odom
whose `map -> odom` comes late is answered once it comes."""

from __future__ import annotations

import contextlib
import math
from pathlib import Path

import pytest

from hybridnav_ros.process_group import ProcessGroup, ros_args
from tests.integration.plan_client import plan_when_map_ready
from tests.integration.planning_chain import Chain
from tests.integration.scripted_robot import follow_subgoals

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.integration


def drive_episode_start(ros_node, subgoals: list):
    """Static_4x4 from (-1.5, 0.5) to (1.5, 0.5): the episode reset, its plan asked for, and
    the robot stood still until the manager answers (an /odom sent before it subscribed is
    lost). Returns the LockstepClient and the plan's poses."""
    from nav_msgs.srv import GetPlan

    from hybridnav_ros.lockstep import LockstepClient
    from hybridnav_ros.waiting import spin_until

    client = LockstepClient(ros_node)
    client.wait_connected(30)
    start, goal = (-1.5, 0.5, 0.0), (1.5, 0.5)
    assert client.reset(1, start=start, goal=goal).success
    req = GetPlan.Request()
    req.start.header.frame_id = req.goal.header.frame_id = "map"
    req.start.pose.position.x, req.start.pose.position.y = start[0], start[1]
    req.goal.pose.position.x, req.goal.pose.position.y = goal
    planner_client = ros_node.create_client(GetPlan, "/plan_path")
    plan = plan_when_map_ready(ros_node, planner_client, req, client.executor).plan.poses
    assert plan
    for _ in range(100):
        client.step(0.0, 0.0)
        with contextlib.suppress(TimeoutError):
            spin_until(ros_node, lambda: bool(subgoals), 0.1, client.executor, what="/subgoal")
        if subgoals:
            break
    assert subgoals, "no /subgoal from the sub-goal manager"
    return client, plan


def test_subgoal_advances_as_a_scripted_robot_drives_the_plan(
    node_procs: ProcessGroup, ros_node
) -> None:
    from hybridnav_msgs.msg import SubGoal

    world = REPO / "worlds" / "static_4x4.yaml"
    node_procs.start(
        "simulator", REPO / "nodes" / "simulator_node.py", ros_args({"world": str(world)})
    )
    node_procs.start("planner", REPO / "nodes" / "planner_node.py", ros_args({}))
    manager = node_procs.start(
        "subgoal_manager", REPO / "nodes" / "subgoal_manager_node.py", ros_args({"lookahead": 0.8})
    )
    subgoals: list[SubGoal] = []
    ros_node.create_subscription(SubGoal, "/subgoal", subgoals.append, 10)
    client, plan = drive_episode_start(ros_node, subgoals)
    indices = follow_subgoals(ros_node, client, subgoals, 200, 5)
    assert client.results, "the scripted robot did not finish"
    assert client.results[-1].outcome == 0, "expected SUCCESS following the plan"
    assert indices == sorted(indices) and indices[-1] == len(plan) - 1
    assert subgoals[-1].is_final and subgoals[-1].count == len(plan)
    assert len(set(indices)) > 3
    assert manager.poll() is None


def test_a_robot_is_told_to_wait_while_a_walker_crosses_its_way(
    node_procs: ProcessGroup, ros_node
) -> None:
    from hybridnav_ros.conversions import stamp_ns
    from hybridnav_ros.waiting import spin_until

    world = REPO / "tests" / "integration" / "worlds" / "walker_crossing.yaml"
    chain = Chain(
        node_procs, ros_node, {}, world=world, start=(0.0, -1.5, math.pi / 2), goal=(0.0, 1.5),
        subgoal_params={"yield_horizon": 6.0},
    )  # fmt: skip
    client, subgoals = chain.client, chain.subgoals
    waits = []
    for _ in range(150):  # 15 s standing still; the walker crosses x = 0 at 6 s
        stamp = client.stamp()
        spin_until(
            ros_node,
            lambda s=stamp: stamp_ns(subgoals[-1].header.stamp) >= s,
            10,
            client.executor,
            what="the /subgoal of this step",
        )
        waits.append(bool(subgoals[-1].wait))
        client.step(0.0, 0.0)
    shown = "".join("W" if w else "." for w in waits)  # one per step
    # no wait before the walker is tracked; a wait while the robot, driven up the route at
    # 0.4 m/s, would come within 0.47 m of it (its radius and the clearance) within 6 s; none
    # once it has crossed the route and walks away (it turns back at 12 s, and is waited for
    # again)
    assert not waits[0], shown
    assert all(waits[15:40]), shown
    assert not any(waits[100:120]), shown


def test_an_odom_whose_map_to_odom_comes_late_is_answered_when_it_comes(
    node_procs: ProcessGroup, ros_node
) -> None:
    """A localiser behind on a loaded machine (or a /tf message lost) must not stall a
    lockstep chain: the step's sub-goal comes once its transform does, seconds later."""
    from hybridnav_msgs.msg import SubGoal
    from nav_msgs.msg import Odometry
    from tf2_msgs.msg import TFMessage

    from hybridnav_ros.conversions import stamp_ns, transform
    from hybridnav_ros.waiting import spin_until

    world = REPO / "worlds" / "static_4x4.yaml"
    sim = {"world": str(world), "publish_map_to_odom": False}  # the test is the localiser
    node_procs.start("simulator", REPO / "nodes" / "simulator_node.py", ros_args(sim))
    node_procs.start("planner", REPO / "nodes" / "planner_node.py", ros_args({}))
    manager = node_procs.start(
        "subgoal_manager", REPO / "nodes" / "subgoal_manager_node.py", ros_args({})
    )
    subgoals: list[SubGoal] = []
    ros_node.create_subscription(SubGoal, "/subgoal", subgoals.append, 10)
    pub_tf = ros_node.create_publisher(TFMessage, "/tf", 100)
    withheld: list[Odometry] = []
    late = {"armed": False}  # the next /odom's map -> odom is held back

    def localise(msg: Odometry) -> None:
        if late["armed"] and not withheld:
            withheld.append(msg)
            return
        pub_tf.publish(
            TFMessage(transforms=[transform("map", "odom", 0, 0, 0, 0, msg.header.stamp)])
        )

    ros_node.create_subscription(Odometry, "/odom", localise, 10)
    client, _ = drive_episode_start(ros_node, subgoals)
    for _ in range(3):  # answered step by step
        stamp = client.stamp()
        spin_until(
            ros_node,
            lambda s=stamp: stamp_ns(subgoals[-1].header.stamp) >= s,
            5,
            client.executor,
            what="the /subgoal of this step",
        )
        client.step(0.0, 0.0)
    late["armed"] = True
    stamp = client.step(0.0, 0.0)  # this step's map -> odom is held back 1.5 s (wall)
    with contextlib.suppress(TimeoutError):
        spin_until(ros_node, lambda: False, 1.5, client.executor, what="1.5 s")
    assert withheld and stamp_ns(withheld[0].header.stamp) == stamp
    assert stamp_ns(subgoals[-1].header.stamp) < stamp, "answered without its transform"
    odom = withheld[-1]
    pub_tf.publish(TFMessage(transforms=[transform("map", "odom", 0, 0, 0, 0, odom.header.stamp)]))
    spin_until(
        ros_node,
        lambda: stamp_ns(subgoals[-1].header.stamp) == stamp,
        5,
        client.executor,
        what="the /subgoal of the step whose map -> odom came late",
    )
    assert manager.poll() is None
