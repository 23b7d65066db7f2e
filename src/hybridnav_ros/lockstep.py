"""A client that drives the simulator in lockstep: send /cmd_vel, wait for the new stamp.

Used by the trainer, the benchmarks and the integration tests, so every one of
them waits for exactly the same thing: the /scan and /odom of the step it caused.
"""

from __future__ import annotations

import time
from collections.abc import Callable

from geometry_msgs.msg import Pose2D
from hybridnav_msgs.msg import EpisodeResult
from hybridnav_msgs.srv import ResetEpisode
from nav_msgs.msg import Odometry
from rclpy.node import Node
from sensor_msgs.msg import LaserScan

from hybridnav_ros.cmd_vel import CmdVelPublisher
from hybridnav_ros.conversions import stamp_ns
from hybridnav_ros.waiting import SpinExecutor, call_service, make_executor

RESET_TRIES = 3  # resets of one seed until its first observation arrives


class EpisodeEndedError(RuntimeError):
    """The episode of the current observation has ended; /sim/reset before the next step."""


class LockstepClient:
    """`with_scan=False` (a watcher such as the launcher, which only needs to know that the
    episode moves on): /odom alone marks a new observation, and no scan is delivered to it.
    `command_topic` "cmd_vel_nav" sends the commands through the collision monitor;
    `stamped` sends them as TwistStamped (a stack with `enable_stamped_cmd_vel`).

    One robot of several in one simulator: `node` in the robot's namespace, `reset_service`
    the simulator's (`/sim/reset`, one for all), and one `executor` shared by the robots'
    clients."""

    def __init__(
        self,
        node: Node,
        with_scan: bool = True,
        command_topic: str = "cmd_vel",
        stamped: bool = False,
        executor: SpinExecutor | None = None,
        reset_service: str = "sim/reset",
    ) -> None:
        self.node = node
        self.with_scan = with_scan
        self.own_executor = executor is None
        self.executor = make_executor(node.context) if executor is None else executor
        self.executor.add_node(node)
        self.stamped = stamped
        self.cmd_vel = CmdVelPublisher(node, command_topic, stamped)
        self.reset_client = node.create_client(ResetEpisode, reset_service)
        self.scan: LaserScan | None = None
        self.odom: Odometry | None = None
        self.results: list[EpisodeResult] = []
        if with_scan:
            node.create_subscription(LaserScan, "scan", self._on_scan, 10)
        node.create_subscription(Odometry, "odom", self._on_odom, 10)
        node.create_subscription(EpisodeResult, "navigation/result", self.results.append, 10)

    def _on_scan(self, msg: LaserScan) -> None:
        self.scan = msg

    def _on_odom(self, msg: Odometry) -> None:
        self.odom = msg

    def stamp(self) -> int:
        """Newest stamp for which both /scan and /odom have arrived (ns), or -1."""
        if self.odom is None:
            return -1
        if not self.with_scan:
            return stamp_ns(self.odom.header.stamp)
        if self.scan is None:
            return -1
        s, o = stamp_ns(self.scan.header.stamp), stamp_ns(self.odom.header.stamp)
        return s if s == o else -1

    def ended_at(self, stamp: int) -> bool:
        """An episode result carries the stamp of its last observation."""
        return bool(self.results) and stamp_ns(self.results[-1].header.stamp) == stamp

    def wait_newer(self, than: int, timeout: float = 10.0, after_reset: bool = False) -> int:
        """Spin until /scan and /odom newer than `than` arrive; raise EpisodeEndedError as soon as
        the result of the episode that ended at `than` arrives instead (unless `after_reset`:
        then the next episode's first observation is on its way)."""
        deadline = time.monotonic() + timeout
        while self.stamp() <= than:
            if not after_reset and than >= 0 and self.ended_at(than):
                raise EpisodeEndedError(f"the episode ended at stamp {than} ns; reset first")
            if time.monotonic() > deadline:
                raise TimeoutError(f"no /scan and /odom newer than {than} ns within {timeout} s")
            self.executor.spin_once(timeout_sec=0.01)
        return self.stamp()

    def wait_connected(
        self, timeout: float = 20.0, alive: Callable[[], None] | None = None
    ) -> None:
        """Until the simulator subscribes to /cmd_vel, publishes /scan and /odom, and its reset
        service is up: an observation sent before that would be lost. `alive()` is called
        as it waits and may raise (a launcher's child died: say so now, not at the timeout)."""
        deadline = time.monotonic() + timeout

        def ready() -> bool:
            node = self.node
            return (
                self.cmd_vel.pub.get_subscription_count() > 0
                and node.count_publishers("scan") > 0
                and node.count_publishers("odom") > 0
                and node.count_publishers("navigation/result") > 0
                and self.reset_client.service_is_ready()
            )

        while not ready():
            if alive is not None:
                alive()
            if time.monotonic() > deadline:
                raise TimeoutError(
                    f"simulator not connected ({self.cmd_vel.pub.topic_name}, /scan, /odom, "
                    "/sim/reset)"
                )
            self.executor.spin_once(timeout_sec=0.05)

    def reset(
        self,
        seed: int,
        start: tuple[float, float, float] | None = None,
        goal: tuple[float, float] | None = None,
        timeout: float = 10.0,
    ) -> ResetEpisode.Response:
        req = ResetEpisode.Request(seed=int(seed))
        if start is not None:
            req.use_start, req.start = True, Pose2D(x=start[0], y=start[1], theta=start[2])
        if goal is not None:
            req.use_goal, req.goal = True, Pose2D(x=goal[0], y=goal[1], theta=0.0)
        for _ in range(RESET_TRIES):
            res = call_service(
                self.node, self.reset_client, req, timeout, self.executor, resend_after=timeout / 3
            )  # a reset with its seed may be served twice: the same episode
            if not res.success:
                return res
            try:  # the episode's first observation (not an older one still in flight)
                self.wait_newer(stamp_ns(res.stamp) - 1, timeout / RESET_TRIES, after_reset=True)
                return res
            except TimeoutError:
                # the simulator publishes it before it answers: a reader it had not matched
                # yet never gets it (CI once timed out here); the same seed again is the same
                # episode, published to the readers it has matched since
                continue
        raise TimeoutError(
            f"no /scan and /odom of episode seed {seed} after {RESET_TRIES} resets in {timeout} s"
        )

    def send(self, v: float, w: float) -> int:
        """Send one command; returns the stamp it answers (pass it to `wait_newer`).

        Raises EpisodeEndedError when the current observation ended the episode (the simulator
        ignores the command then)."""
        before = self.stamp()
        self.executor.spin_once(timeout_sec=0)  # a result that is already here ends it now
        if before >= 0 and self.ended_at(before):
            raise EpisodeEndedError(f"the episode ended at stamp {before} ns; reset first")
        self.cmd_vel.publish(
            float(v), float(w), None if self.odom is None else self.odom.header.stamp
        )
        return before

    def step(self, v: float, w: float, timeout: float = 10.0) -> int:
        """Send one command and wait for the observation it produced; returns its stamp."""
        return self.wait_newer(self.send(v, w), timeout)

    def close(self) -> None:
        self.executor.remove_node(self.node)
        if self.own_executor:
            self.executor.shutdown(timeout_sec=0)
