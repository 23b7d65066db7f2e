"""The collision monitor node on its own: one /cmd_vel per /cmd_vel_nav, a wall ahead slows
it, a NaN command becomes a stop with a warning naming the values; scans as real drivers
send them (0.0 "no return", 270 beams from -135 degrees) read right; a scan older than
`source_timeout` by /clock stops the robot and says why; `ros2 param set` of
`source_timeout` takes effect, of a parameter read at start-up is refused with the reason."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from hybridnav_ros.process_group import ProcessGroup, ros_args

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.integration


def test_commands_are_checked_one_for_one_and_a_nan_becomes_a_stop(
    node_procs: ProcessGroup, ros_node
) -> None:
    from builtin_interfaces.msg import Time
    from geometry_msgs.msg import Twist
    from hybridnav_msgs.msg import SafetyState
    from nav_msgs.msg import Odometry
    from rcl_interfaces.srv import DescribeParameters, SetParameters
    from rclpy.parameter import Parameter
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import LaserScan

    from hybridnav_ros.waiting import call_service, spin_until

    mon = node_procs.start(
        "collision_monitor",
        REPO / "nodes/collision_monitor_node.py",
        ros_args({"use_sim_time": True, "source_timeout": 0.5}),
    )
    clock = ros_node.create_publisher(Clock, "/clock", 10)
    odom = ros_node.create_publisher(Odometry, "/odom", 10)
    scan = ros_node.create_publisher(LaserScan, "/scan", 10)
    nav = ros_node.create_publisher(Twist, "/cmd_vel_nav", 10)
    sent: list[Twist] = []
    states: list[SafetyState] = []
    ros_node.create_subscription(Twist, "/cmd_vel", sent.append, 10)
    ros_node.create_subscription(SafetyState, "/safety/state", states.append, 10)
    spin_until(
        ros_node,
        lambda: min(p.get_subscription_count() for p in (nav, odom, scan)) > 0,
        30,
        what="the monitor's subscriptions",
    )
    s = LaserScan()
    s.angle_increment = 2 * math.pi / 360
    # a wall 0.5 m ahead of the LiDAR, across the whole front half; nothing behind
    s.ranges = [0.5 / math.cos(math.radians(a)) if (a < 60 or a > 300) else math.inf
                for a in range(360)]  # fmt: skip
    o = Odometry()
    o.pose.pose.orientation.w = 1.0

    def command(v: float, w: float) -> tuple[Twist, SafetyState]:
        n = len(sent)
        cmd = Twist()
        cmd.linear.x, cmd.angular.z = v, w
        nav.publish(cmd)
        spin_until(ros_node, lambda: len(sent) > n and len(states) > n, 10, what="its answer")
        return sent[-1], states[-1]

    commands = 0
    for k in range(1, 20):  # /scan, /odom and /cmd_vel_nav are separate topics: the first
        s.header.stamp = o.header.stamp = Time(sec=k)  # commands may come before the scan
        clock.publish(Clock(clock=Time(sec=k)))
        odom.publish(o)
        scan.publish(s)
        full, state = command(0.5, 0.0)  # would reach the wall within 1 s
        commands += 1
        if math.isfinite(state.clearance):
            break
    assert math.isfinite(state.clearance), "the monitor never took the scan"
    assert 0.0 <= full.linear.x < 0.5 and state.decision != SafetyState.PASS
    assert state.ttc_in < 1.0
    bad, _ = command(math.nan, 0.3)
    commands += 1
    assert (bad.linear.x, bad.angular.z) == (0.0, 0.0)
    spin_until(ros_node, lambda: "is not finite" in mon.log_tail(), 5, what="the warning")
    assert len(sent) == len(states) == commands  # one /cmd_vel per /cmd_vel_nav

    def observe(scan_msg: LaserScan, sec: int, v: float) -> tuple[Twist, SafetyState]:
        """The scan and odometry of time `sec` in, then a command: what the monitor sent."""
        scan_msg.header.stamp = o.header.stamp = Time(sec=sec)
        clock.publish(Clock(clock=Time(sec=sec)))
        odom.publish(o)
        scan.publish(scan_msg)
        for _ in range(20):  # until it has them: the topics are separate
            out = command(v, 0.0)
            if out[1].header.stamp.sec == sec:
                return out
        raise AssertionError(f"the monitor never took the scan of {sec} s")

    # the LDS driver's "no return" everywhere: nothing is near, not a point at the LiDAR
    blank = LaserScan(angle_increment=s.angle_increment, range_min=0.12, range_max=3.5)
    blank.ranges = [0.0] * 360
    full, state = observe(blank, 30, 0.5)
    assert full.linear.x == 0.5 and state.decision == SafetyState.PASS
    assert not math.isfinite(state.clearance) and state.reason == ""
    # a 270-degree LiDAR from -135 degrees, the same wall 0.5 m ahead: read where it is
    wide = LaserScan(angle_min=math.radians(-135), angle_increment=math.radians(1),
                     range_min=0.12, range_max=3.5)  # fmt: skip
    wide.ranges = [0.5 / math.cos(math.radians(a)) if abs(a) < 60 else math.inf
                   for a in range(-135, 135)]  # fmt: skip
    slowed, state = observe(wide, 31, 0.5)  # would reach the wall within 1 s
    assert slowed.linear.x < 0.5 and state.decision != SafetyState.PASS
    assert state.clearance == pytest.approx(0.5, abs=0.01)
    # the clock goes on, the scans do not: older than source_timeout, every command stops
    clock.publish(Clock(clock=Time(sec=31, nanosec=600_000_000)))
    for _ in range(20):  # until the clock is in
        stopped, state = command(0.3, 0.0)
        if state.reason:
            break
    assert (stopped.linear.x, stopped.angular.z) == (0.0, 0.0)
    assert state.decision == SafetyState.STOPPED
    assert "'/scan' is 0.60 s old (source_timeout 0.5 s)" in state.reason

    # ros2 param set: source_timeout applies at once, a parameter read at start is refused
    def set_parameter(name: str, value: object):
        req = SetParameters.Request(parameters=[Parameter(name, value=value).to_parameter_msg()])
        return call_service(ros_node, params, req, 10.0, resend_after=5.0).results[0]

    params = ros_node.create_client(SetParameters, "/collision_monitor/set_parameters")
    applied = set_parameter("source_timeout", 2.0)
    assert applied.successful, applied.reason
    passed, state = command(0.3, 0.0)  # the same 0.6 s old scan is young enough now
    assert state.reason == "" and passed.linear.x > 0.0
    refused = set_parameter("horizon", 3.0)  # read only, and its descriptor says why
    assert not refused.successful and "read-only parameter: horizon" in refused.reason
    describe = ros_node.create_client(DescribeParameters, "/collision_monitor/describe_parameters")
    req = DescribeParameters.Request(names=["horizon", "source_timeout"])
    horizon, timeout = call_service(ros_node, describe, req, 10.0, resend_after=5.0).descriptors
    assert horizon.read_only and "read when collision_monitor starts" in (
        horizon.additional_constraints
    )
    assert not timeout.read_only and timeout.floating_point_range[0].from_value == 0.0
    assert not set_parameter("source_timeout", -1.0).successful  # out of range


def test_in_lockstep_a_command_waits_for_the_scan_of_its_step(
    node_procs: ProcessGroup, ros_node
) -> None:
    """The controller's command can reach the monitor before the simulator's scan of the same
    step (separate topics): in lockstep it is held until that scan is in and checked against
    it, never against the step before (an episode then depends on no arrival order)."""
    from builtin_interfaces.msg import Time
    from geometry_msgs.msg import Twist
    from hybridnav_msgs.msg import SafetyState
    from nav_msgs.msg import Odometry
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import LaserScan

    from hybridnav_ros.waiting import spin_until

    node_procs.start("collision_monitor", REPO / "nodes/collision_monitor_node.py",
                     ros_args({"use_sim_time": True, "lockstep": True}))  # fmt: skip
    clock = ros_node.create_publisher(Clock, "/clock", 10)
    odom = ros_node.create_publisher(Odometry, "/odom", 10)
    scan = ros_node.create_publisher(LaserScan, "/scan", 10)
    nav = ros_node.create_publisher(Twist, "/cmd_vel_nav", 10)
    states: list[SafetyState] = []
    ros_node.create_subscription(SafetyState, "/safety/state", states.append, 10)
    spin_until(ros_node, lambda: min(p.get_subscription_count() for p in (nav, odom, scan)) > 0,
               30, what="the monitor's subscriptions")  # fmt: skip
    s = LaserScan(angle_increment=2 * math.pi / 360, range_min=0.12, range_max=3.5)
    o = Odometry()
    o.pose.pose.orientation.w = 1.0

    def step(sec: int, wall: float | None) -> None:
        """The observation of `sec`: a wall `wall` m ahead (None: nothing near)."""
        s.ranges = [wall / math.cos(math.radians(a)) if wall and (a < 60 or a > 300)
                    else math.inf for a in range(360)]  # fmt: skip
        s.header.stamp = o.header.stamp = Time(sec=sec)
        clock.publish(Clock(clock=Time(sec=sec)))
        odom.publish(o)
        scan.publish(s)

    for sec in range(1, 30):  # until the monitor has matched the scans (discovery)
        step(sec, None)
        n = len(states)
        nav.publish(Twist())  # this step's command, after its scan
        spin_until(ros_node, lambda n=n: len(states) > n, 10, what="a check")
        if states[-1].header.stamp.sec == sec:
            break
    assert states[-1].header.stamp.sec == sec, "the monitor never took a scan"
    go = Twist()
    go.linear.x = 0.5
    n = len(states)
    nav.publish(go)  # the next step's command first ...
    step(sec + 1, 0.5)  # ... then its scan, with a wall 0.5 m ahead
    spin_until(ros_node, lambda: len(states) > n, 10, what="the next step's check")
    assert states[-1].header.stamp.sec == sec + 1  # checked against its own step's scan
    assert states[-1].decision != SafetyState.PASS and states[-1].v_out < 0.5
