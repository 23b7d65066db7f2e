"""The planning chain as node processes (simulator, planner, sub-goal manager, re-planning
monitor) on a test world, with what they publish collected, for the integration tests."""

from __future__ import annotations

from pathlib import Path

from hybridnav_ros.process_group import ProcessGroup, ros_args

REPO = Path(__file__).resolve().parents[2]
WORLD = REPO / "tests" / "integration" / "worlds" / "box_on_path.yaml"


class Chain:
    """Simulator, planner, sub-goal manager and monitor as processes, on `world` (box_on_path),
    with what they publish collected; the episode from `start` to `goal` started. `planner`:
    the planner's script (a test peer in its place plans nothing: the goal alone is waited
    for as the plan)."""

    def __init__(
        self,
        node_procs: ProcessGroup,
        ros_node,
        planner_params: dict,
        world: Path = WORLD,
        start: tuple[float, float, float] = (-1.5, 0.0, 0.0),
        goal: tuple[float, float] = (1.5, 0.0),
        subgoal_params: dict | None = None,
        planner: Path = REPO / "nodes" / "planner_node.py",
        monitor_params: dict | None = None,
    ) -> None:
        from hybridnav_msgs.msg import PlanningStats, SubGoal
        from nav_msgs.msg import OccupancyGrid
        from nav_msgs.msg import Path as PathMsg
        from rclpy.qos import DurabilityPolicy, QoSProfile
        from std_msgs.msg import UInt32

        from hybridnav_ros.conversions import stamp_ns
        from hybridnav_ros.lockstep import LockstepClient
        from hybridnav_ros.waiting import spin_until

        node_procs.start(
            "simulator", REPO / "nodes" / "simulator_node.py", ros_args({"world": str(world)})
        )
        node_procs.start("planner", planner, ros_args(planner_params))
        node_procs.start(
            "subgoal_manager",
            REPO / "nodes" / "subgoal_manager_node.py",
            ros_args({"wait_for_monitor": True, **(subgoal_params or {})}),
        )
        self.monitor = node_procs.start(
            "replanning_monitor",
            REPO / "nodes" / "replanning_monitor_node.py",
            ros_args(monitor_params or {}),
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
                and ros_node.count_subscribers("/navigation/goal") >= 2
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
            assert client.reset(1, start=start, goal=goal).success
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
        want = ((round(start[0], 2), round(start[1], 2)), (round(goal[0], 2), round(goal[1], 2)))
        if planner.name != "planner_node.py":  # a test peer: no route, the goal alone at most
            want = (want[1], want[1])
        spin_until(  # the plan of this episode (one for the simulator's first episode may come)
            ros_node,
            lambda: bool(self.plans) and ends(self.plans[-1]) == want,
            10,
            client.executor,
            what=f"the plan from {want[0]} to {want[1]}",
        )


def ends(plan) -> tuple[tuple[float, float], tuple[float, float]]:
    a, b = plan.poses[0].pose.position, plan.poses[-1].pose.position
    return (round(a.x, 2), round(a.y, 2)), (round(b.x, 2), round(b.y, 2))


def points(plan) -> list[tuple[float, float]]:
    return [(p.pose.position.x, p.pose.position.y) for p in plan.poses]
