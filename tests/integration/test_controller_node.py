"""The controller node on its own: it stops the robot when its inputs go stale, and while
its sub-goal says wait; a `map -> odom` that comes late is looked up again."""

from __future__ import annotations

import contextlib
from pathlib import Path

import pytest

from hybridnav_ros.process_group import ProcessGroup, ros_args

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.integration


def untrained_policy(path: Path) -> Path:
    """A policy file in the trainer's format (networks untrained: only the plumbing is tested)."""
    from hybridnav.learning.agents.td3 import TD3
    from hybridnav.learning.presets import load_preset

    preset = load_preset("quick")
    TD3(preset.observation.size, 2).save(path, {"meta": {"preset": preset.to_dict()}})
    return path


class ControllerUnderTest:
    """The TD3 controller node with an untrained policy (no watchdog, no goal approach), this
    test's publishers of its inputs matched, its /cmd_vel collected, and the goal (2, 0) in
    the map at 2 s, as the navigator stamps it (the newest odometry's time)."""

    def __init__(self, node_procs: ProcessGroup, ros_node, tmp_path: Path) -> None:
        from builtin_interfaces.msg import Time
        from geometry_msgs.msg import PoseStamped, Twist
        from hybridnav_msgs.msg import SubGoal
        from nav_msgs.msg import Odometry
        from rclpy.qos import DurabilityPolicy, QoSProfile
        from sensor_msgs.msg import LaserScan

        from hybridnav_ros.waiting import make_executor, spin_until

        policy = untrained_policy(tmp_path / "p.pt")
        node_procs.start(
            "td3_controller", REPO / "nodes/td3_controller_node.py",
            ros_args({"policy": str(policy), "watchdog": False, "goal_approach": 0.0}),
        )  # fmt: skip
        latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)
        goal = ros_node.create_publisher(PoseStamped, "/navigation/goal", latched)
        self.odom = ros_node.create_publisher(Odometry, "/odom", 10)
        self.scan = ros_node.create_publisher(LaserScan, "/scan", 10)
        self.subgoal = ros_node.create_publisher(SubGoal, "/subgoal", 10)
        self.twists: list[Twist] = []
        ros_node.create_subscription(Twist, "/cmd_vel", self.twists.append, 10)
        self.ex = ex = make_executor(ros_node.context)
        ex.add_node(ros_node)
        pubs = (goal, self.odom, self.scan, self.subgoal)
        spin_until(ros_node, lambda: all(p.get_subscription_count() > 0 for p in pubs), 30, ex,
                   what="the controller subscribing")  # fmt: skip
        spin_until(ros_node, lambda: ros_node.count_subscribers("/cmd_vel") >= 1, 30, ex,
                   what="its /cmd_vel")  # fmt: skip
        g = PoseStamped()
        g.header.stamp, g.header.frame_id = Time(sec=2), "map"
        g.pose.position.x = 2.0
        goal.publish(g)


def test_stale_inputs_give_a_zero_twist_and_a_warning(
    node_procs: ProcessGroup, ros_node, tmp_path: Path
) -> None:
    from builtin_interfaces.msg import Time
    from geometry_msgs.msg import PoseStamped, Twist
    from nav_msgs.msg import Odometry
    from rclpy.qos import DurabilityPolicy, QoSProfile
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import LaserScan

    from hybridnav_ros.waiting import make_executor, spin_until

    policy = untrained_policy(tmp_path / "p.pt")
    ctrl = node_procs.start(
        "td3_controller",
        REPO / "nodes/td3_controller_node.py",
        ros_args({"policy": str(policy), "use_sim_time": True, "input_timeout": 0.5}),
    )
    latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)
    clock = ros_node.create_publisher(Clock, "/clock", 10)
    goal = ros_node.create_publisher(PoseStamped, "/navigation/goal", latched)
    odom = ros_node.create_publisher(Odometry, "/odom", 10)
    scan = ros_node.create_publisher(LaserScan, "/scan", 10)
    twists: list[Twist] = []
    ros_node.create_subscription(Twist, "/cmd_vel", twists.append, 10)
    spin_until(
        ros_node, lambda: scan.get_subscription_count() > 0, 30, what="the controller subscribing"
    )
    t1 = Time(sec=1)
    clock.publish(Clock(clock=t1))
    g = PoseStamped()
    g.header.stamp, g.header.frame_id = t1, "map"
    g.pose.position.x = 1.0
    goal.publish(g)
    o = Odometry()
    o.header.stamp = t1
    o.pose.pose.orientation.w = 1.0
    s = LaserScan()
    s.header.stamp = t1
    s.angle_increment = 6.283185307179586 / 360
    s.ranges = [2.0] * 360
    # no /subgoal comes: the controller must not act, and once its inputs are 0.5 s old
    # (sim time) it must publish a zero twist. The same scan and odometry (stamp 1 s) go
    # out with each tick, as one sent before the controller had matched it would be lost;
    # one executor spins throughout, so no twist arrives while none listens.
    ex = make_executor(ros_node.context)
    ex.add_node(ros_node)
    for tick in range(1, 40):  # sim time 1.1 s, 1.2 s, ...
        odom.publish(o)
        scan.publish(s)
        clock.publish(Clock(clock=Time(sec=1 + tick // 10, nanosec=100_000_000 * (tick % 10))))
        with contextlib.suppress(TimeoutError):
            spin_until(ros_node, lambda: bool(twists), 0.1, ex, what="a zero twist")
        if twists:
            break
    ex.remove_node(ros_node)
    ex.shutdown(timeout_sec=0)
    assert twists, "no zero twist for stale inputs"
    assert tick >= 5, "the controller stopped the robot before its inputs were 0.5 s old"
    assert all(t.linear.x == 0.0 and t.angular.z == 0.0 for t in twists)
    spin_until(ros_node, lambda: "stopping the robot" in ctrl.log_tail(), 5, what="the warning")
    assert ctrl.poll() is None


def test_a_subgoal_that_says_wait_gets_a_zero_twist_and_is_counted(
    node_procs: ProcessGroup, ros_node, tmp_path: Path
) -> None:
    from builtin_interfaces.msg import Time
    from geometry_msgs.msg import Twist
    from hybridnav_msgs.msg import ControlStats, EpisodeResult, SubGoal
    from nav_msgs.msg import Odometry
    from sensor_msgs.msg import LaserScan

    from hybridnav_ros.waiting import spin_until

    c = ControllerUnderTest(node_procs, ros_node, tmp_path)
    ex, odom, scan, subgoal, twists = c.ex, c.odom, c.scan, c.subgoal, c.twists
    result = ros_node.create_publisher(EpisodeResult, "/navigation/result", 10)
    stats: list[ControlStats] = []
    ros_node.create_subscription(ControlStats, "/navigation/control_stats", stats.append, 10)
    spin_until(ros_node, lambda: result.get_subscription_count() > 0, 30, ex,
               what="the controller subscribing /navigation/result")  # fmt: skip

    def observe(step: int, wait: bool) -> Twist:
        """The inputs of control step `step` (0.1 s apart from 2 s on), then the command."""
        t = Time(sec=2, nanosec=step * 100_000_000)
        o = Odometry()
        o.header.stamp = t
        o.pose.pose.orientation.w = 1.0
        sg = SubGoal(target=o.pose.pose.position, distance=1.0, angle=0.3, count=1, wait=wait)
        sg.header.stamp, sg.target.x = t, 1.0
        s = LaserScan(angle_increment=6.283185307179586 / 360, ranges=[2.0] * 360)
        s.header.stamp = t
        n = len(twists)
        for _ in range(20):  # again until answered: one sent before the match is lost
            odom.publish(o)
            subgoal.publish(sg)
            scan.publish(s)
            with contextlib.suppress(TimeoutError):
                spin_until(ros_node, lambda: len(twists) > n, 0.5, ex, what="a /cmd_vel")
            if len(twists) > n:
                return twists[-1]
        raise TimeoutError(f"no /cmd_vel for the observation of step {step}")

    waited = observe(0, wait=True)
    assert (waited.linear.x, waited.angular.z) == (0.0, 0.0)
    driven = observe(1, wait=False)  # the untrained policy's own command
    assert (driven.linear.x, driven.angular.z) != (0.0, 0.0)
    end = EpisodeResult()
    end.header.stamp = Time(sec=2, nanosec=200_000_000)
    result.publish(end)
    spin_until(ros_node, lambda: bool(stats), 10, ex, what="/navigation/control_stats")
    assert (stats[-1].steps, stats[-1].waits) == (2, 1)
    ex.remove_node(ros_node)
    ex.shutdown(timeout_sec=0)


def test_a_map_to_odom_that_comes_late_is_looked_up_again(
    node_procs: ProcessGroup, ros_node, tmp_path: Path
) -> None:
    """The odometry of a step comes before its `map -> odom` (a localiser behind): the
    controller must ask TF again when the step's sub-goal comes, not keep the failed lookup,
    or a lockstep chain waits for its command for ever."""
    from builtin_interfaces.msg import Time
    from hybridnav_msgs.msg import SubGoal
    from nav_msgs.msg import Odometry
    from sensor_msgs.msg import LaserScan
    from tf2_msgs.msg import TFMessage

    from hybridnav_ros.conversions import transform
    from hybridnav_ros.waiting import spin_until

    c = ControllerUnderTest(node_procs, ros_node, tmp_path)
    ex, odom, scan, subgoal, twists = c.ex, c.odom, c.scan, c.subgoal, c.twists
    tf = ros_node.create_publisher(TFMessage, "/tf", 100)

    def inputs(step: int) -> tuple[TFMessage, Odometry, SubGoal, LaserScan]:
        t = Time(sec=2, nanosec=step * 100_000_000)
        o = Odometry()
        o.header.stamp, o.header.frame_id = t, "odom"  # brought into the map by TF
        o.pose.pose.orientation.w = 1.0
        sg = SubGoal(target=o.pose.pose.position, distance=1.0, angle=0.3, count=1)
        sg.header.stamp, sg.target.x = t, 1.0
        s = LaserScan(angle_increment=6.283185307179586 / 360, ranges=[2.0] * 360)
        s.header.stamp = t
        return TFMessage(transforms=[transform("map", "odom", 0, 0, 0, 0, t)]), o, sg, s

    for _ in range(20):  # step 0, with its transform, until answered (/tf matched too)
        for msg, pub in zip(inputs(0), (tf, odom, subgoal, scan), strict=True):
            pub.publish(msg)
        with contextlib.suppress(TimeoutError):
            spin_until(ros_node, lambda: bool(twists), 0.5, ex, what="a /cmd_vel")
        if twists:
            break
    assert twists, "no /cmd_vel for step 0"
    n = len(twists)
    late, o, sg, s = inputs(1)
    odom.publish(o)
    scan.publish(s)  # no map -> odom for this step yet: no command
    with contextlib.suppress(TimeoutError):
        spin_until(ros_node, lambda: len(twists) > n, 1.0, ex, what="a /cmd_vel")
    assert len(twists) == n, "a command without the robot's pose in the map"
    tf.publish(late)
    spin_until(ros_node, lambda: tf.get_subscription_count() > 0, 5, ex, what="/tf matched")
    subgoal.publish(sg)
    spin_until(ros_node, lambda: len(twists) > n, 5, ex, what="the command of step 1")
    ex.remove_node(ros_node)
    ex.shutdown(timeout_sec=0)
