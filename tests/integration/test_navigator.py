"""`launch.py bringup` and the navigator, driven as a Nav2 user drives Nav2: an outside
rclpy client with the vendored nav2_msgs (a goal, its feedback and success; a goal inside
an obstacle or outside the map refused with its reason; cancel; preemption) and an
RViz-style `goal_pose` publisher (volatile, stamped with the system clock). One bring-up,
real node processes over DDS, the simulator free-running at twice real time."""

from __future__ import annotations

import itertools
import math
import subprocess
import sys
import time
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.integration
START = (-1.2, -0.3, 0.0)
RATE = 2.0  # sim seconds per wall second
GOAL = (1.0, -0.6)


@pytest.fixture
def bringup(tmp_path: Path, monkeypatch: pytest.MonkeyPatch):
    yield from bring_up(tmp_path, monkeypatch, ["--world", str(REPO / "worlds/static_4x4.yaml"),
                                               "--start", *map(str, START)])  # fmt: skip


def bring_up(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, where: list[str], ready: str = "ready:",
    robot: dict | None = None,
):  # fmt: skip
    """The bring-up on a free domain (leased, let go, then taken by the launcher), and the
    test's own node on it, once the launcher prints a line starting with `ready`. With
    `robot` (the simulator's parameters), a simulator started by hand plays a robot that is
    not the launcher's (`bringup --no-simulator`)."""
    import rclpy
    from rclpy.context import Context

    from hybridnav_ros.process_group import ProcessGroup, lease_domain_id, ros_args

    lease = lease_domain_id()
    ros_domain = lease.domain_id
    lease.release()
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    outside = ProcessGroup(ros_domain, tmp_path / "robot_logs")
    if robot is not None:
        outside.start("robot", REPO / "nodes/simulator_node.py", ros_args(robot))
    cmd = [sys.executable, str(REPO / "scripts/launch.py"), "bringup", *where,
           "--rate", str(RATE), "--domain-id", str(ros_domain),
           "--log-dir", str(tmp_path / "logs")]  # fmt: skip
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    lines = []
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:
            line = proc.stdout.readline()
            if not line:
                break
            lines.append(line)
            if line.startswith(ready):
                break
        assert lines and lines[-1].startswith(ready), "".join(lines)
        ctx = Context()
        rclpy.init(context=ctx, domain_id=ros_domain)
        node = rclpy.create_node("nav2_style_client", context=ctx)
        try:
            yield proc, node
        finally:
            node.destroy_node()
            ctx.try_shutdown()
    finally:
        proc.send_signal(2)  # Ctrl-C, as a user stops it
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        outside.stop_all()


class Client:
    """The test's own rclpy node: an ActionClient for each action and the robot's /odom."""

    def __init__(self, node) -> None:
        from nav2_msgs.action import NavigateThroughPoses, NavigateToPose
        from nav_msgs.msg import Odometry
        from rclpy.action import ActionClient
        from rclpy.executors import SingleThreadedExecutor

        self.node = node
        self.to_pose = ActionClient(node, NavigateToPose, "navigate_to_pose")
        self.through = ActionClient(node, NavigateThroughPoses, "navigate_through_poses")
        from hybridnav_msgs.msg import NavigationEvent

        self.odom = None
        self.odoms = []
        self.events: list = []  # the chain's word to the navigator
        node.create_subscription(Odometry, "odom", self.on_odom, 10)
        node.create_subscription(NavigationEvent, "navigation/events", self.events.append, 50)
        self.ex = SingleThreadedExecutor(context=node.context)
        self.ex.add_node(node)

    def on_odom(self, msg) -> None:
        self.odom = msg
        self.odoms.append((time.monotonic(), msg))

    def spin_until(self, done, timeout: float, what: str) -> None:
        end = time.monotonic() + timeout
        while not done():
            assert time.monotonic() < end, f"timed out after {timeout} s waiting for {what}"
            self.ex.spin_once(timeout_sec=0.02)

    def sim_now(self) -> float:
        s = self.odom.header.stamp
        return s.sec + 1e-9 * s.nanosec

    def send(self, x: float, y: float, feedback: list | None = None, frame: str = "map"):
        from nav2_msgs.action import NavigateToPose

        goal = NavigateToPose.Goal()
        goal.pose.header.frame_id = frame
        goal.pose.pose.position.x, goal.pose.pose.position.y = x, y
        goal.pose.pose.orientation.w = 1.0

        def on_feedback(msg) -> None:
            if feedback is not None:
                feedback.append((time.monotonic(), msg.feedback))

        future = self.to_pose.send_goal_async(goal, feedback_callback=on_feedback)
        self.spin_until(future.done, 10, "the goal response")
        handle = future.result()
        assert handle.accepted
        return handle

    def result(self, handle, timeout: float):
        future = handle.get_result_async()
        self.spin_until(future.done, timeout, "the result")
        return future.result()


def distance(odom, x: float, y: float) -> float:
    p = odom.pose.pose.position
    return math.hypot(p.x - x, p.y - y)


def test_a_nav2_client_and_an_rviz_goal_drive_the_robot(bringup) -> None:
    from action_msgs.msg import GoalStatus
    from geometry_msgs.msg import PoseStamped
    from hybridnav_msgs.msg import NavigationEvent
    from nav2_msgs.action import NavigateToPose
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

    proc, ros_node = bringup
    c = Client(ros_node)
    t0 = time.monotonic()
    assert c.to_pose.wait_for_server(timeout_sec=10) and c.through.wait_for_server(timeout_sec=10)
    c.spin_until(lambda: c.odom is not None, 10, "odometry")

    # every node reports on /diagnostics: its inputs' ages and rates, its state
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus

    health: dict = {}
    ros_node.create_subscription(
        DiagnosticArray, "/diagnostics", lambda m: health.update({s.name: s for s in m.status}), 50
    )
    nodes = {"simulator", "planner", "replanning_monitor", "subgoal_manager", "td3_controller",
             "collision_monitor", "navigator"}  # fmt: skip
    c.spin_until(lambda: nodes <= set(health), 10, "every node's /diagnostics")

    def controller(key: str) -> str:
        return {kv.key: kv.value for kv in health["td3_controller"].values}.get(key, "")

    c.spin_until(lambda: controller("/scan age [s]") not in ("", "never"), 10, "a scan's age")
    assert float(controller("/scan age [s]")) < 1.0
    c.spin_until(lambda: float(controller("/scan rate [Hz]")) > 5.0, 10, "the scan rate")
    # no goal yet: no sub-goal has come, and the controller says so
    assert health["td3_controller"].level == DiagnosticStatus.WARN
    assert "/subgoal never received" in health["td3_controller"].message

    # refused with Nav2's codes and a reason: in an obstacle, outside the map, another frame
    for (x, y, frame), code, words in [
        ((0.0, 0.0, "map"), 206, "obstacle"),
        ((5.0, 5.0, "map"), 204, "outside the map"),
        ((0.5, 0.5, "base_link"), 202, "frame 'base_link'"),
    ]:
        handle = c.send(x, y, frame=frame)
        res = c.result(handle, 10)
        assert res.status == GoalStatus.STATUS_ABORTED
        assert res.result.error_code == code and words in res.result.error_msg, res.result

    # a goal reached: accepted within 1 s of being ready, feedback at >= 5 Hz, SUCCEEDED
    goal = (1.0, -0.6)
    feedback: list = []
    sent = time.monotonic()
    handle = c.send(*goal, feedback=feedback)
    assert time.monotonic() - sent < 1.0
    res = c.result(handle, 120)
    assert res.status == GoalStatus.STATUS_SUCCEEDED, res.result.error_msg
    assert res.result.error_code == NavigateToPose.Result.NONE
    assert distance(c.odom, *goal) < 0.25 + 0.05

    # the controller's goal checker said so, once, at the goal (the navigator only reports it;
    # the event reaches this client on its own topic, maybe after the result)
    def reached() -> list:
        return [e for e in c.events if e.event == NavigationEvent.REACHED]

    c.spin_until(reached, 10, "the controller's REACHED")
    assert [(e.position.x, e.position.y) for e in reached()] == [goal]
    stamps = [t for t, _ in feedback]
    assert len(stamps) >= 5
    gaps = [b - a for a, b in itertools.pairwise(stamps)]
    assert sorted(gaps)[len(gaps) // 2] <= 0.2  # median: >= 5 Hz
    first, last = feedback[0][1], feedback[-1][1]
    assert first.distance_remaining > last.distance_remaining
    assert first.distance_remaining >= math.dist(START[:2], goal) - 0.3
    assert last.navigation_time.sec + 1e-9 * last.navigation_time.nanosec > 1.0
    assert last.current_pose.header.frame_id == "map"

    # cancel: the robot stops within 0.2 s of sim time
    handle = c.send(-1.2, 1.0)
    c.spin_until(lambda: abs(c.odom.twist.twist.linear.x) > 0.05, 30, "the robot to move")
    cancel = handle.cancel_goal_async()
    c.spin_until(cancel.done, 10, "the cancel response")
    asked = c.sim_now()
    res = c.result(handle, 10)
    assert res.status == GoalStatus.STATUS_CANCELED
    c.spin_until(lambda: c.sim_now() > asked + 0.5, 10, "sim time")
    moving = [m for _, m in c.odoms if m.header.stamp.sec + 1e-9 * m.header.stamp.nanosec
              > asked + 0.2 and abs(m.twist.twist.linear.x) > 1e-3]  # fmt: skip
    assert not moving, f"still moving {len(moving)} odometry messages after the cancel"

    # preemption: a second goal replaces the first, which is aborted
    first_handle = c.send(-1.2, 1.0)
    second_handle = c.send(1.0, 0.8)
    res = c.result(first_handle, 10)
    assert res.status == GoalStatus.STATUS_ABORTED and "preempted" in res.result.error_msg
    res = c.result(second_handle, 120)
    assert res.status == GoalStatus.STATUS_SUCCEEDED, res.result.error_msg
    assert distance(c.odom, 1.0, 0.8) < 0.3

    # RViz's 2D Goal Pose: reliable, volatile, depth 5, stamped with the system clock
    rviz = QoSProfile(depth=5, reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.VOLATILE)  # fmt: skip
    pub = ros_node.create_publisher(PoseStamped, "goal_pose", rviz)
    c.spin_until(lambda: pub.get_subscription_count() > 0, 10, "the navigator's goal_pose")
    msg = PoseStamped()
    msg.header.frame_id = "map"
    msg.header.stamp = ros_node.get_clock().now().to_msg()  # wall clock, not sim time
    msg.pose.position.x, msg.pose.position.y, msg.pose.orientation.w = -1.0, 0.9, 1.0
    before = distance(c.odom, -1.0, 0.9)
    pub.publish(msg)
    c.spin_until(lambda: distance(c.odom, -1.0, 0.9) < 0.3, 120, "the robot at the RViz goal")
    assert before > 1.0
    assert proc.poll() is None, "bringup must still run"
    print(f"navigator test: {time.monotonic() - t0:.1f} s wall")


def test_bringup_on_a_users_map_server_map_in_its_own_frame(tmp_path, monkeypatch) -> None:
    """A map made by the test (static_4x4's occupancy as map_saver writes it, its origin
    moved to (10, -5)): the simulator extrudes it, publishes it as map_server does, and a
    goal in that frame is reached."""
    from action_msgs.msg import GoalStatus
    from nav_msgs.msg import OccupancyGrid
    from rclpy.qos import DurabilityPolicy, QoSProfile

    from hybridnav.world.map_file import save_map
    from hybridnav.world.occupancy import Grid, rasterize
    from hybridnav.world.scene import static_shapes
    from hybridnav.world.world_file import load_world

    world = load_world(REPO / "worlds/static_4x4.yaml")
    grid = rasterize(world, static_shapes(world), 0.05)
    dx, dy = 10.0 - grid.origin[0], -5.0 - grid.origin[1]  # map frame = world frame + (dx, dy)
    moved = Grid(grid.data, grid.resolution, (10.0, -5.0))
    path = save_map(moved, tmp_path / "my_map.yaml")
    start = (START[0] + dx, START[1] + dy, 0.0)
    gen = bring_up(tmp_path, monkeypatch, ["--map", str(path), "--start", *map(str, start)])
    _, node = next(gen)
    try:
        c = Client(node)
        assert c.to_pose.wait_for_server(timeout_sec=10)
        maps: list = []
        latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)
        node.create_subscription(OccupancyGrid, "map", maps.append, latched)
        c.spin_until(lambda: bool(maps) and c.odom is not None, 10, "map and odometry")
        m = maps[0]
        assert (m.info.origin.position.x, m.info.origin.position.y) == (10.0, -5.0)
        assert (m.info.width, m.info.height) == (moved.width, moved.height)
        assert list(m.data) == moved.data.ravel().tolist()
        assert distance(c.odom, start[0], start[1]) < 0.05  # the start in the map's frame
        res = c.result(c.send(1.0 + dx, -0.6 + dy), 120)
        assert res.status == GoalStatus.STATUS_SUCCEEDED, res.result.error_msg
        inside = c.result(c.send(0.0 + dx, 0.0 + dy), 10)  # the centre cylinder, moved too
        assert inside.status == GoalStatus.STATUS_ABORTED and inside.result.error_code == 206
    finally:
        gen.close()


def test_no_autostart_leaves_the_bring_up_to_the_users_lifecycle_manager(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """`bringup --no-autostart`: the managed nodes wait unconfigured (the navigator refuses
    goals) until the user's own lifecycle manager brings them up, as with Nav2's
    `autostart: false`; then a goal is accepted."""
    from nav2_msgs.action import NavigateToPose
    from rclpy.action import ActionClient

    from hybridnav_ros.lifecycle_manager import LifecycleManager
    from hybridnav_ros.waiting import spin_until

    where = ["--world", str(REPO / "worlds/static_4x4.yaml"), "--start", *map(str, START),
             "--no-autostart"]  # fmt: skip
    up = bring_up(tmp_path, monkeypatch, where, ready="--no-autostart:")
    proc, node = next(up)
    try:
        order = ["planner", "replanning_monitor", "subgoal_manager", "td3_controller",
                 "collision_monitor", "navigator"]  # fmt: skip
        manager = LifecycleManager(node, order)
        assert {manager.state(n, 30) for n in order} == {"unconfigured"}
        manager.startup(60)
        assert {manager.state(n) for n in order} == {"active"}
        goals = ActionClient(node, NavigateToPose, "navigate_to_pose")
        assert goals.wait_for_server(timeout_sec=30)
        goal = NavigateToPose.Goal()
        goal.pose.header.frame_id = "map"
        goal.pose.pose.position.x, goal.pose.pose.position.y = GOAL
        future = goals.send_goal_async(goal)
        spin_until(node, future.done, 30, what="the goal's answer")
        assert future.result().accepted
        assert proc.poll() is None
    finally:
        up.close()


def test_bringup_without_our_simulator_drives_a_robot_that_is_not_ours(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """`bringup --no-simulator --use-sim-time`: the launcher starts only the navigation
    nodes; the robot, its map, /tf and /clock come from a simulator started apart from it
    (as a user's Gazebo, or a TurtleBot3's drivers and map_server, would publish them), and
    a NavigateToPose goal is reached."""
    from action_msgs.msg import GoalStatus
    from geometry_msgs.msg import Pose2D
    from hybridnav_msgs.srv import ResetEpisode

    from hybridnav_ros.waiting import call_service

    robot = {"world": str(REPO / "worlds/static_4x4.yaml"), "mode": "realtime",
             "real_time_factor": RATE, "end_episodes": False, "publish_goal": False}  # fmt: skip
    up = bring_up(tmp_path, monkeypatch, ["--no-simulator", "--use-sim-time"], robot=robot)
    proc, node = next(up)
    try:
        c = Client(node)
        assert c.to_pose.wait_for_server(timeout_sec=10)
        req = ResetEpisode.Request(seed=0, use_start=True)
        req.start = Pose2D(x=START[0], y=START[1], theta=START[2])
        reset = node.create_client(ResetEpisode, "sim/reset")
        assert call_service(node, reset, req, 30.0, c.ex).success
        c.spin_until(lambda: c.odom is not None and distance(c.odom, *START[:2]) < 0.05, 10,
                     "the robot at its start")  # fmt: skip
        res = c.result(c.send(*GOAL), 120)
        assert res.status == GoalStatus.STATUS_SUCCEEDED, res.result.error_msg
        assert distance(c.odom, *GOAL) < 0.25
        assert proc.poll() is None
    finally:
        up.close()
    graph = (tmp_path / "logs").glob("*.log")
    assert "simulator" not in {p.stem for p in graph}  # the launcher started none of its own
