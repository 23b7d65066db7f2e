"""What the launcher watches during `navigate`: episodes started by /sim/reset, and every
metric of design section 7, from one message per node per episode.

Per episode: outcome, steps, sim time, path length (odometry), smoothness (mean
|w_t - w_(t-1)| of the commands) and minimum clearance (the smallest LiDAR range), all
from the simulator's /navigation/result; planning time (sum and per call, the planner
service's wall clock as the monitor measured it), failed plan calls and re-plans from the
monitor's /navigation/planning_stats; the controller's latency and own compute from its
/navigation/control_stats; what the collision monitor (with `--safety monitor`) did from
its /safety/stats; computation time = planning plus policy inference. Nothing
reaches the launcher per control step but /odom, which tells it the episode moves on.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field

from action_msgs.msg import GoalStatus
from hybridnav_msgs.msg import ControlStats, EpisodeResult, PlanningStats, SafetyStats
from nav2_msgs.action import NavigateToPose
from rclpy.action import ActionClient
from rclpy.node import Node

from hybridnav.task.reward import Outcome
from hybridnav_ros.conversions import ns_time, stamp_ns
from hybridnav_ros.lockstep import LockstepClient
from hybridnav_ros.waiting import SpinExecutor

OUTCOME_NAMES = {o.value: o.name for o in Outcome}
GOAL_STATUS = {GoalStatus.STATUS_SUCCEEDED: "SUCCEEDED", GoalStatus.STATUS_ABORTED: "ABORTED",
               GoalStatus.STATUS_CANCELED: "CANCELED"}  # fmt: skip
STATS_WAIT = 2.0  # [s] wall time to wait for the nodes' per-episode accounts after a result
# [s] wall time after the navigator ended a goal with the simulator's episode still on (its
# goal checker, on drifting odometry, saw the robot arrive where it is not): in lockstep
# nothing steps the simulator any more, so the launcher sends it zero twists (the robot
# stands where the stack stopped it) until the episode ends as the simulator judges it
GOAL_ENDED_WAIT = 0.5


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
    planning_failed: int = 0  # plan calls that found no path
    planning_failed_time: float = 0.0  # their wall time [s]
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
    failure: dict | None = None  # why it failed (hybridnav_msgs/FailureAnalysis), else None
    safety_commands: int = 0  # commands the collision monitor checked (0: no monitor)
    safety_changed: int = 0  # of them, sent changed: slowed + steered + stopped
    safety_slowed: int = 0
    safety_steered: int = 0
    safety_stopped: int = 0
    waits: int = 0  # control steps the robot waited for a mover (/subgoal `wait`)
    # the navigator's result for the episode's NavigateToPose goal (its goal checker's
    # verdict: SUCCEEDED, or ABORTED with the simulator's outcome), and its message
    navigator: str = "NO RESULT"
    navigator_message: str = ""

    def as_dict(self) -> dict:
        d = asdict(self)
        return {
            k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in d.items()
        }


def failure_dict(res: EpisodeResult, outcome: str, plan: PlanningStats | None) -> dict:
    """The simulator's failure analysis, plus the seconds since the last plan call."""
    f = res.failure
    out: dict = {"outcome": outcome}
    for name in ("hit_kind", "hit_id", "sector", "timeout_class"):
        out[name] = getattr(f, name)
    for name in ("bearing_deg", "visible_s", "robot_speed", "obstacle_speed",
                 "robot_closing_speed", "obstacle_closing_speed"):  # fmt: skip
        v = float(getattr(f, name))
        out[name] = round(v, 3) if math.isfinite(v) else None
    through = int(f.subgoal_through_inflation)
    out["subgoal_through_inflation"] = None if through < 0 else bool(through)
    end = stamp_ns(res.header.stamp) * 1e-9
    stamps = list(plan.call_stamps) if plan is not None else []
    out["since_last_plan_s"] = round(end - max(stamps), 3) if stamps else None
    return out


class EpisodeMonitor:
    """Runs episodes one after another and gathers each one's account from the nodes.

    `planning`: a re-planning monitor runs and sends /navigation/planning_stats; `safety`: a
    collision monitor runs and sends /safety/stats. One robot of several in one simulator:
    `node` in the robot's namespace, `executor` shared, `reset_service` the simulator's
    (`run_together` runs their episodes)."""

    def __init__(
        self,
        node: Node,
        planning: bool,
        safety: bool = False,
        stamped: bool = False,
        executor: SpinExecutor | None = None,
        reset_service: str = "sim/reset",
    ) -> None:
        self.node = node
        self.planning = planning
        self.safety = safety
        self.safety_stats: dict[int, SafetyStats] = {}
        self.client = LockstepClient(node, False, "cmd_vel", stamped, executor, reset_service)
        # every episode's goal goes to the navigator as a user's would
        self.navigator = ActionClient(node, NavigateToPose, "navigate_to_pose")
        self.goal_result = None  # the navigator's answer for the running episode's goal
        self.goal_handle = None
        self.goal_ended_at = math.inf  # monotonic time the navigator ended the goal
        self.stood_at = -1  # the stamp of the last zero twist `stand_if_ended` sent
        self.planning_stats: dict[int, PlanningStats] = {}
        self.control_stats: dict[int, ControlStats] = {}
        node.create_subscription(PlanningStats, "navigation/planning_stats", self._on_plan, 10)
        node.create_subscription(ControlStats, "navigation/control_stats", self._on_control, 10)
        if safety:
            node.create_subscription(SafetyStats, "safety/stats", self._on_safety, 10)

    def _on_plan(self, msg: PlanningStats) -> None:
        self.planning_stats[stamp_ns(msg.header.stamp)] = msg

    def _on_control(self, msg: ControlStats) -> None:
        self.control_stats[stamp_ns(msg.header.stamp)] = msg

    def _on_safety(self, msg: SafetyStats) -> None:
        self.safety_stats[stamp_ns(msg.header.stamp)] = msg

    def publishers_ready(self) -> bool:
        """Every node whose account the launcher reads is there."""
        topics = ["navigation/control_stats"]
        if self.planning:
            topics += ["navigation/planning_stats", "subgoal"]
        if self.safety:
            topics += ["safety/stats"]
        ready = all(self.node.count_publishers(t) > 0 for t in topics)
        return ready and self.navigator.server_is_ready()

    def send_goal(self, x: float, y: float, stamp: int, timeout: float = 10.0) -> None:
        """The episode's goal through `navigate_to_pose`, stamped with the episode's first
        observation (`stamp`, ns: the navigator may not have seen it yet); its result lands
        in goal_result."""
        goal = NavigateToPose.Goal()
        goal.pose.header.frame_id = "map"
        goal.pose.header.stamp = ns_time(stamp)
        goal.pose.pose.position.x, goal.pose.pose.position.y = x, y
        goal.pose.pose.orientation.w = 1.0
        self.goal_result = None
        sent = self.navigator.send_goal_async(goal)
        end = time.monotonic() + timeout
        while not sent.done():
            if time.monotonic() > end:
                raise TimeoutError(f"navigate_to_pose gave no goal response in {timeout} s")
            self.client.executor.spin_once(timeout_sec=0.01)
        handle = sent.result()
        if not handle.accepted:
            raise RuntimeError(f"navigate_to_pose rejected the goal ({x:.2f}, {y:.2f})")
        self.goal_handle, self.goal_result = handle, handle.get_result_async()

    def cancel_goal(self, timeout: float = 10.0) -> None:
        """Cancel the running goal and wait for its end: before a reset that follows no
        episode result, so that no node acts on the next episode's first observation
        with this goal (the navigator's goal_ended reaches them first)."""
        if self.goal_handle is None or self.goal_result is None or self.goal_result.done():
            return
        self.goal_handle.cancel_goal_async()
        end = time.monotonic() + timeout
        while not self.goal_result.done():
            if time.monotonic() > end:
                raise TimeoutError(f"navigate_to_pose did not cancel in {timeout} s")
            self.client.executor.spin_once(timeout_sec=0.01)

    def run_episode(
        self,
        index: int,
        seed: int,
        timeout: float,
        alive: Callable[[], None],
        stall: float = 3.0,
    ) -> EpisodeRecord:
        """Reset to `seed` and wait for its result. `alive()` raises if a child died. An episode
        whose first observation a node missed (no /odom progress for `stall` s right after
        the reset) is reset again: a reset is deterministic."""
        for attempt in range(3):
            n_results = len(self.client.results)
            res = self.reset_seen_by_all(seed, alive)
            rec = EpisodeRecord(
                index, seed, [res.start.x, res.start.y, res.start.theta], [res.goal.x, res.goal.y]
            )
            t0 = time.monotonic()
            first = self.client.stamp()
            self.send_goal(res.goal.x, res.goal.y, stamp_ns(res.stamp))
            last_progress = (first, t0)
            while len(self.client.results) <= n_results:
                alive()
                self.client.executor.spin_once(timeout_sec=0.05)
                now = time.monotonic()
                stamp = self.client.stamp()
                if stamp != last_progress[0]:
                    last_progress = (stamp, now)
                self.stand_if_ended(now, stamp)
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
            self.cancel_goal()
        raise TimeoutError(f"episode {index} (seed {seed}) never started moving")

    def stand_if_ended(self, now: float, stamp: int) -> None:
        """Once the navigator has ended the goal (`GOAL_ENDED_WAIT` ago) and the episode goes
        on, one zero twist per step: the robot stands and the simulator's time goes on."""
        if self.goal_result is None or not self.goal_result.done():
            self.goal_ended_at = math.inf
            return
        self.goal_ended_at = min(self.goal_ended_at, now)
        if now - self.goal_ended_at > GOAL_ENDED_WAIT and stamp != self.stood_at:
            self.client.cmd_vel.publish(0.0, 0.0)
            self.stood_at = stamp

    def reset_seen_by_all(self, seed: int, alive: Callable[[], None], timeout: float = 30.0):
        """Reset to `seed` until every /scan and /odom reader the graph shows had matched the
        simulator's publishers when the first observation went out (a reader that had not,
        at start-up, never sees it and the lockstep chain would wait for it)."""
        end = time.monotonic() + timeout
        while True:
            want = (self.node.count_subscribers("scan"), self.node.count_subscribers("odom"))
            res = self.client.reset(seed, timeout=30.0)
            if not res.success:
                raise RuntimeError(f"/sim/reset refused seed {seed}: {res.message}")
            if (res.scan_subscribers, res.odom_subscribers) >= want or time.monotonic() > end:
                return res
            alive()
            wait = time.monotonic() + 0.05
            while time.monotonic() < wait:  # matching goes on meanwhile
                self.client.executor.spin_once(timeout_sec=0.01)

    def _finish(self, rec: EpisodeRecord, res: EpisodeResult, wall: float) -> EpisodeRecord:
        """The record from the result and the nodes' accounts of the same stamp (a repeated
        reset's first try, which nobody acted on, has none: its planning went into this one)."""
        stamp = stamp_ns(res.header.stamp)

        def arrived() -> bool:
            return (
                self.goal_result is not None
                and self.goal_result.done()
                and stamp in self.control_stats
                and (not self.planning or stamp in self.planning_stats)
                and (not self.safety or stamp in self.safety_stats)
            )

        end = time.monotonic() + STATS_WAIT
        while not arrived() and time.monotonic() < end:
            self.client.executor.spin_once(timeout_sec=0.01)
        rec.outcome = OUTCOME_NAMES.get(res.outcome, "ABORTED")
        rec.steps, rec.sim_time = int(res.steps), float(res.sim_time)
        rec.path_length = float(res.path_length)
        rec.cumulative_reward = float(res.cumulative_reward)
        rec.smoothness, rec.min_clearance = float(res.smoothness), float(res.min_clearance)
        plan = self.planning_stats.pop(stamp, None)
        if plan is not None:
            rec.planning_calls, rec.planning_failed = int(plan.calls), int(plan.failed)
            rec.planning_time_per_call = [round(float(t), 6) for t in plan.time_per_call]
            rec.planning_time_total = float(sum(plan.time_per_call))
            rec.planning_failed_time = float(plan.failed_time)
            rec.replans = int(plan.replans)
        ctrl = self.control_stats.pop(stamp, None)
        if ctrl is not None:
            rec.inference_time_total = float(ctrl.compute_total)
            rec.inference_time_median = float(ctrl.compute_median)
            rec.control_latency_median = float(ctrl.latency_median)
            rec.waits = int(ctrl.waits)
        safe = self.safety_stats.pop(stamp, None)
        if safe is not None:
            rec.safety_commands = int(safe.commands)
            rec.safety_slowed, rec.safety_steered = int(safe.slowed), int(safe.steered)
            rec.safety_stopped = int(safe.stopped)
            rec.safety_changed = rec.safety_slowed + rec.safety_steered + rec.safety_stopped
        rec.computation_time = rec.planning_time_total + rec.inference_time_total
        if self.goal_result is not None and self.goal_result.done():
            answer = self.goal_result.result()
            rec.navigator = GOAL_STATUS.get(answer.status, f"STATUS {answer.status}")
            rec.navigator_message = answer.result.error_msg
        if rec.outcome in ("COLLISION", "TIMEOUT"):
            rec.failure = failure_dict(res, rec.outcome, plan)
        rec.wall_time = wall
        return rec


def run_together(
    monitors: list[EpisodeMonitor], index: int, seed: int, timeout: float, alive: Callable[[], None]
) -> list[EpisodeRecord]:
    """One episode of several robots in one simulator (its `robots`), one monitor each, in
    the simulator's order: one reset starts every robot's episode of `seed`, each robot's
    navigator gets its goal, and the episode is over when every robot's result is in."""
    lead = monitors[0]
    before = [len(m.client.results) for m in monitors]
    end = time.monotonic() + 30.0
    while True:  # as reset_seen_by_all, over every robot's readers
        want = min(m.node.count_subscribers("scan") for m in monitors)
        res = lead.client.reset(seed, timeout=30.0)
        if not res.success:
            raise RuntimeError(f"/sim/reset refused seed {seed}: {res.message}")
        if res.scan_subscribers >= want or time.monotonic() > end:
            break
        alive()
    first = stamp_ns(res.stamp)
    for m in monitors[1:]:
        m.client.wait_newer(first - 1, 30.0, after_reset=True)
    t0 = time.monotonic()
    records = []
    for m, start, goal in zip(monitors, res.starts, res.goals, strict=True):
        records.append(
            EpisodeRecord(index, seed, [start.x, start.y, start.theta], [goal.x, goal.y])
        )
        m.send_goal(goal.x, goal.y, first)
    while any(len(m.client.results) <= n for m, n in zip(monitors, before, strict=True)):
        alive()
        lead.client.executor.spin_once(timeout_sec=0.05)
        for m, n in zip(monitors, before, strict=True):
            if len(m.client.results) <= n:  # its episode goes on
                m.stand_if_ended(time.monotonic(), m.client.stamp())
        if time.monotonic() - t0 > timeout:
            raise TimeoutError(f"episode {index} (seed {seed}) not over after {timeout} s")
    wall = time.monotonic() - t0
    return [m._finish(rec, m.client.results[-1], wall)
            for m, rec in zip(monitors, records, strict=True)]  # fmt: skip
