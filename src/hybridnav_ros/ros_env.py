"""The training environment over ROS: the simulator node (and the planning chain) in lockstep.

`send` publishes /cmd_vel and returns; `receive` waits for the /scan and /odom of
the new stamp, and in hybrid mode for the /subgoal of that stamp, then builds the
observation with the same `ObservationBuilder` the controller node uses. The
reward is computed here from odometry, against the sub-goal that was in force
during the step (design section 6), with the outcome the simulator reports.

With `safety` the commands go to /cmd_vel_nav and the collision monitor node sends
what it lets through; its /safety/state for each command says how far it moved it,
which the reward's `intervention_penalty` prices. The agent's own action is what is
learned from (the monitor is part of the environment it acts in). With the reward's
`intervention_end`, a large enough change ends the learner's trajectory there, priced as
a collision (SAILR), while the episode goes on under the monitor.
"""

from __future__ import annotations

import math
import time

import numpy as np
from hybridnav_msgs.msg import SafetyState, SubGoal
from rclpy.node import Node

from hybridnav.learning.training import Step
from hybridnav.task.actions import from_command, to_command
from hybridnav.task.observation import ObservationBuilder, ObservationSpec, relative_target
from hybridnav.task.reward import Outcome, RewardConfig, ends_at_intervention, step_reward
from hybridnav_ros.conversions import odom_pose, scan_ranges, stamp_ns
from hybridnav_ros.lockstep import LockstepClient
from hybridnav_ros.waiting import spin_until

OUTCOMES = {0: Outcome.SUCCESS, 1: Outcome.COLLISION, 2: Outcome.TIMEOUT, 3: Outcome.ABORTED}


class RosNavigationEnv:
    def __init__(
        self,
        node: Node,
        spec: ObservationSpec,
        reward: RewardConfig,
        use_subgoals: bool,
        timeout: float = 10.0,
        safety: bool = False,
    ) -> None:
        self.node, self.reward, self.use_subgoals, self.timeout = (
            node,
            reward,
            use_subgoals,
            timeout,
        )
        self.safety = safety
        self.client = LockstepClient(node, command_topic="cmd_vel_nav" if safety else "cmd_vel")
        self.states: list[SafetyState] = []
        if safety:
            node.create_subscription(SafetyState, "safety/state", self.states.append, 10)
        self.builder = ObservationBuilder(spec)
        self.subgoals: dict[int, SubGoal] = {}
        node.create_subscription(SubGoal, "subgoal", self._on_subgoal, 10)
        self.goal = (0.0, 0.0)
        self.target = (0.0, 0.0)  # the sub-goal in force for the next step
        self.action = np.zeros(2, np.float32)
        self.pending = -1
        self.sent_states = 0  # /safety/state messages in before the last command
        self.interventions_ended = 0  # learner trajectories ended by the monitor (SAILR)

    def _on_subgoal(self, msg: SubGoal) -> None:
        self.subgoals[stamp_ns(msg.header.stamp)] = msg
        if len(self.subgoals) > 32:
            del self.subgoals[min(self.subgoals)]

    def wait_connected(self, timeout: float = 30.0) -> None:
        self.client.wait_connected(timeout)
        if self.use_subgoals:
            spin_until(
                self.node,
                lambda: (
                    self.node.count_publishers("subgoal") > 0
                    and self.node.count_publishers("global_costmap") > 0
                    and any(
                        n == self.node.resolve_service_name("plan_path")
                        for n, _ in self.node.get_service_names_and_types()
                    )
                ),
                timeout,
                self.client.executor,
                what="the planning chain (/subgoal, /global_costmap, /plan_path)",
            )

    def _pose(self) -> tuple[float, float, float]:
        return odom_pose(self.client.odom)

    def _wait_subgoal(self, stamp: int, timeout: float) -> SubGoal | None:
        try:
            spin_until(
                self.node,
                lambda: stamp in self.subgoals,
                timeout,
                self.client.executor,
                what=f"the /subgoal of stamp {stamp} ns",
            )
        except TimeoutError:
            return None
        return self.subgoals[stamp]

    def _observe(self, stamp: int | None) -> np.ndarray:
        """The observation now; the sub-goal of `stamp` becomes the target (None: keep it)."""
        x, y, yaw = self._pose()
        if stamp is not None:
            if self.use_subgoals:
                sg = self.subgoals[stamp]
                self.target = (sg.target.x, sg.target.y)
            else:
                self.target = self.goal
        d, a = relative_target(x, y, yaw, *self.target)
        ranges, increment = scan_ranges(self.client.scan)
        goal = relative_target(x, y, yaw, *self.goal)
        return self.builder.build(ranges, increment, d, a, goal, self.action)

    def reset(self, seed: int) -> np.ndarray:
        """Start episode `seed`; in hybrid mode wait for its first sub-goal. A reset whose
        first /odom a freshly started chain missed is repeated (a reset is idempotent)."""
        for _ in range(3):
            res = self.client.reset(seed, timeout=self.timeout)
            if not res.success:
                raise RuntimeError(f"/sim/reset refused seed {seed}: {res.message}")
            self.goal = (res.goal.x, res.goal.y)
            stamp = self.client.stamp()
            if not self.use_subgoals or self._wait_subgoal(stamp, 5.0) is not None:
                break
        else:
            raise TimeoutError(f"no /subgoal for the start of episode seed {seed}")
        self.builder.reset()
        self.action = np.zeros(2, np.float32)
        return self._observe(stamp)

    def send(self, action: np.ndarray) -> None:
        self.action = np.asarray(action, np.float32)
        self.prev_pose = self._pose()
        self.sent_states = len(self.states)
        self.pending = self.client.send(*to_command(self.action))

    def _intervention(self) -> float:
        """How far the collision monitor moved the command just sent (normalised units)."""
        if not self.safety:
            return 0.0
        spin_until(
            self.node,
            lambda: len(self.states) > self.sent_states,
            self.timeout,
            self.client.executor,
            what="the /safety/state of the command sent",
        )
        st = self.states[-1]
        self.states.clear()
        moved = from_command(st.v_out, st.w_out) - from_command(st.v_in, st.w_in)
        return float(np.hypot(*moved))

    def _settle(self, stamp: int) -> bool:
        """After the observation of `stamp`: True if it ended the episode. The simulator sends
        the result before /odom and /scan, but the three are separate topics, so take what is
        already delivered; in hybrid mode wait for the sub-goal of `stamp` or the result."""
        deadline = time.monotonic() + self.timeout
        while True:
            for _ in range(3):
                self.client.executor.spin_once(timeout_sec=0)
            if self.client.ended_at(stamp):
                return True
            if not self.use_subgoals or stamp in self.subgoals:
                return False
            if time.monotonic() > deadline:
                raise TimeoutError(f"no /subgoal for stamp {stamp} ns within {self.timeout} s")
            self.client.executor.spin_once(timeout_sec=0.005)

    def receive(self) -> Step:
        stamp = self.client.wait_newer(self.pending, self.timeout)
        x, y, _ = self._pose()
        px, py, _ = self.prev_pose
        tx, ty = self.target
        d_prev, d_now = math.hypot(tx - px, ty - py), math.hypot(tx - x, ty - y)
        moved = self._intervention()
        if self._settle(stamp):
            res = self.client.results[-1]
            outcome = OUTCOMES.get(res.outcome, Outcome.ABORTED)
            r = step_reward(self.reward, outcome, d_prev, d_now, intervention=moved)
            obs = self._observe(None)  # no sub-goal comes for a terminal step
            info = {"outcome": outcome.name, "path_length": res.path_length, "steps": res.steps}
            terminated = outcome in (Outcome.SUCCESS, Outcome.COLLISION)
            return Step(obs, r, terminated, not terminated, info)
        if ends_at_intervention(self.reward, moved):
            self.interventions_ended += 1
            # valued as the collision the monitor prevented (step_reward's terminal price)
            r = step_reward(self.reward, Outcome.COLLISION, d_prev, d_now, intervention=moved)
            return Step(self._observe(stamp), r, False, False, absorbing=True)
        r = step_reward(self.reward, Outcome.RUNNING, d_prev, d_now, self._min_range(), moved)
        return Step(self._observe(stamp), r, False, False)

    def _min_range(self) -> float:
        r = np.asarray(self.client.scan.ranges, float)
        r = r[np.isfinite(r)]
        return float(r.min()) if len(r) else math.inf
