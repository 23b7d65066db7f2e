"""The whole planning chain as processes: a box appears on the plan, the monitor re-plans."""

from __future__ import annotations

import math

import pytest

from hybridnav_ros.process_group import ProcessGroup
from tests.integration.planning_chain import REPO, Chain, points
from tests.integration.scripted_robot import follow_subgoals

pytestmark = pytest.mark.integration
PEERS = REPO / "tests" / "integration" / "peers"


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
    """A planner that finds no re-plan at all (no time for one, and no A* fallback, which would
    find the detour): the box blocks the route, every re-plan fails, the first plan stays in
    force (never the goal alone) and the chain steps on to the episode's end; the monitor's
    episode account counts the failures."""
    from hybridnav_ros.waiting import spin_until

    chain = Chain(node_procs, ros_node, {"replan_timeout": 1e-9, "fallback_algorithm": "none"})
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


def test_a_plan_call_with_no_answer_counts_as_failed_and_the_chain_steps_on(
    node_procs: ProcessGroup, ros_node
) -> None:
    """A planner that hangs in every call: after plan_call_timeout the monitor gives the call
    up as a plan not found (the goal alone for the first), its tick comes, and the lockstep
    chain steps on to the episode's end; every call of the episode is counted as failed."""
    from hybridnav_ros.waiting import spin_until

    chain = Chain(node_procs, ros_node, {}, planner=PEERS / "hung_planner.py",
                  monitor_params={"plan_call_timeout": 0.5})  # fmt: skip
    assert points(chain.plans[-1]) == [(1.5, 0.0)], "the goal alone while no plan comes"
    steps = follow_subgoals(ros_node, chain.client, chain.subgoals, 300, 10)
    # straight for the goal it meets the box on the way: the episode ends, and not by a stall
    assert chain.client.results and len(steps) > 10, "the chain stopped stepping"
    spin_until(ros_node, lambda: bool(chain.stats), 10, chain.client.executor,
               what="planning_stats")  # fmt: skip
    stats = chain.stats[0]
    assert stats.calls >= 2 and stats.failed == stats.calls, stats
    assert all(t >= 0.5 for t in stats.time_per_call), stats.time_per_call
    assert chain.monitor.poll() is None
