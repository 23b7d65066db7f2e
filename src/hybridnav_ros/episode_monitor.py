"""What the launcher watches during `navigate`: episodes started by /sim/reset, and every
metric of design section 7 collected from the topics the nodes publish.

Per episode: outcome, steps, sim time, path length (odometry), planning time (sum and
per call, the planner service's wall clock as the monitor measured it), computation
time (planning plus policy inference), re-plans, smoothness (mean |w_t - w_(t-1)| of
/cmd_vel), minimum clearance (the smallest LiDAR range), cumulative reward.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field

import numpy as np
from geometry_msgs.msg import Twist
from hybridnav_msgs.msg import EpisodeResult
from rclpy.node import Node
from sensor_msgs.msg import LaserScan
from std_msgs.msg import Float64, UInt32

from hybridnav.task.reward import Outcome
from hybridnav_ros.lockstep import LockstepClient

OUTCOME_NAMES = {o.value: o.name for o in Outcome}


@dataclass
class EpisodeRecord:
    episode: int
    seed: int
    start: list[float]
    goal: list[float]
    outcome: str = "ABORTED"
    steps: int = 0
    sim_time: float = 0.0
    path_length: float = 0.0
    planning_calls: int = 0
    planning_time_total: float = 0.0
    planning_time_per_call: list[float] = field(default_factory=list)
    inference_time_total: float = 0.0  # the controller's own compute, summed
    inference_time_median: float = math.nan
    control_latency_median: float = math.nan  # /scan received -> /cmd_vel sent
    computation_time: float = 0.0
    replans: int = 0
    smoothness: float = math.nan
    min_clearance: float = math.inf
    cumulative_reward: float = 0.0
    wall_time: float = 0.0

    def as_dict(self) -> dict:
        d = asdict(self)
        return {
            k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in d.items()
        }


class EpisodeMonitor:
    """Subscribes to the metric topics and runs episodes one after another."""

    def __init__(self, node: Node) -> None:
        self.node = node
        self.client = LockstepClient(node)
        self._reset_episode()
        node.create_subscription(Twist, "/cmd_vel", self._on_cmd, 10)
        node.create_subscription(LaserScan, "/scan", self._on_scan, 10)
        node.create_subscription(Float64, "/navigation/planning_time", self._on_plan_time, 10)
        node.create_subscription(UInt32, "/navigation/replans", self._on_replans, 10)
        node.create_subscription(Float64, "/navigation/control_latency", self._on_latency, 10)
        node.create_subscription(Float64, "/navigation/inference_time", self._on_compute, 10)

    def _reset_episode(self) -> None:
        self.ws: list[float] = []
        self.min_range = math.inf
        self.plan_times: list[float] = []
        self.replans = 0
        self.latencies: list[float] = []
        self.compute: list[float] = []
        self.active = False

    def _on_cmd(self, msg: Twist) -> None:
        if self.active:
            self.ws.append(msg.angular.z)

    def _on_scan(self, msg: LaserScan) -> None:
        if self.active:
            r = np.asarray(msg.ranges, float)
            r = r[np.isfinite(r)]
            if len(r):
                self.min_range = min(self.min_range, float(r.min()))

    def _on_plan_time(self, msg: Float64) -> None:
        if self.active:
            self.plan_times.append(msg.data)

    def _on_replans(self, msg: UInt32) -> None:
        if self.active:
            self.replans = max(self.replans, int(msg.data))

    def _on_latency(self, msg: Float64) -> None:
        if self.active:
            self.latencies.append(msg.data)

    def _on_compute(self, msg: Float64) -> None:
        if self.active:
            self.compute.append(msg.data)

    def run_episode(
        self,
        index: int,
        seed: int,
        timeout: float,
        alive: Callable[[], None],
        stall: float = 3.0,
    ) -> EpisodeRecord:
        """Reset to `seed` and wait for its result. `alive()` raises if a child died. An episode
        whose first observation a node missed (no /clock progress for `stall` s right after
        the reset) is reset again: a reset is deterministic."""
        self._reset_episode()  # a repeated reset keeps what the first one measured (its plan)
        for attempt in range(3):
            n_results = len(self.client.results)
            self.active = True
            res = self.client.reset(seed, timeout=30.0)
            if not res.success:
                raise RuntimeError(f"/sim/reset refused seed {seed}: {res.message}")
            rec = EpisodeRecord(
                index, seed, [res.start.x, res.start.y, res.start.theta], [res.goal.x, res.goal.y]
            )
            t0 = time.monotonic()
            first = self.client.stamp()
            last_progress = (first, t0)
            while len(self.client.results) <= n_results:
                alive()
                self.client.executor.spin_once(timeout_sec=0.05)
                now = time.monotonic()
                stamp = self.client.stamp()
                if stamp != last_progress[0]:
                    last_progress = (stamp, now)
                if now - t0 > timeout:
                    raise TimeoutError(f"episode {index} (seed {seed}) not over after {timeout} s")
                if stamp == first and now - last_progress[1] > stall:
                    break  # nobody acted on the first observation: reset again
            else:
                return self._finish(rec, self.client.results[-1], time.monotonic() - t0)
            self.node.get_logger().warning(
                f"episode {index}: no step within {stall} s of the reset (try {attempt + 1}); "
                "resetting again"
            )
        raise TimeoutError(f"episode {index} (seed {seed}) never started moving")

    def _finish(self, rec: EpisodeRecord, res: EpisodeResult, wall: float) -> EpisodeRecord:
        # let the last metric messages of the episode arrive
        end = time.monotonic() + 0.05
        while time.monotonic() < end:
            self.client.executor.spin_once(timeout_sec=0.01)
        self.active = False
        rec.outcome = OUTCOME_NAMES.get(res.outcome, "ABORTED")
        rec.steps, rec.sim_time = int(res.steps), float(res.sim_time)
        rec.path_length, rec.cumulative_reward = (
            float(res.path_length),
            float(res.cumulative_reward),
        )
        rec.planning_calls = len(self.plan_times)
        rec.planning_time_per_call = [round(t, 6) for t in self.plan_times]
        rec.planning_time_total = float(sum(self.plan_times))
        rec.inference_time_total = float(sum(self.compute))
        if self.compute:
            rec.inference_time_median = float(np.median(self.compute))
        if self.latencies:
            rec.control_latency_median = float(np.median(self.latencies))
        rec.computation_time = rec.planning_time_total + rec.inference_time_total
        rec.replans = self.replans
        if len(self.ws) > 1:
            rec.smoothness = float(np.mean(np.abs(np.diff(self.ws))))
        rec.min_clearance = self.min_range
        rec.wall_time = wall
        return rec
