"""The lifecycle manager role (Nav2's `lifecycle_manager`): bring a list of managed nodes up
in order through their `~/change_state` services, every node configured before any is
activated, and say which node and which transition failed.

Configuring all first lets their subscriptions match their publishers before anything
acts (see `lifecycle`); activating in order (the planner before the monitor that asks
it, the navigator, which accepts goals, last) means a goal is accepted only once the
chain that serves it is acting.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

from lifecycle_msgs.msg import Transition
from lifecycle_msgs.srv import ChangeState, GetState
from rclpy.client import Client
from rclpy.node import Node

from hybridnav_ros.waiting import SpinExecutor, spin_until

# transition -> (its id, the state it leads to)
TRANSITIONS = {
    "configure": (Transition.TRANSITION_CONFIGURE, "inactive"),
    "activate": (Transition.TRANSITION_ACTIVATE, "active"),
    "deactivate": (Transition.TRANSITION_DEACTIVATE, "inactive"),
    "cleanup": (Transition.TRANSITION_CLEANUP, "unconfigured"),
}
# [s] how long a lifecycle service's answer is awaited before asking again (the state, for a
# transition): an answer can be lost while DDS still matches the service's reply writer to a
# new client. A transition that takes longer is no problem: the node answers the state
# question once the transition is over.
ANSWER_WAIT = 2.0


class LifecycleError(RuntimeError):
    def __init__(self, node: str, transition: str) -> None:
        super().__init__(f"lifecycle: {node} failed to {transition} (its log says why)")
        self.node, self.transition = node, transition


class LifecycleManager:
    def __init__(self, node: Node, names: list[str], executor: SpinExecutor | None = None) -> None:
        """`names`: the managed nodes in bring-up order, relative to `node`'s namespace."""
        self.node, self.names, self.executor = node, list(names), executor
        self.clients = {n: node.create_client(ChangeState, f"{n}/change_state") for n in names}
        self.state_clients = {n: node.create_client(GetState, f"{n}/get_state") for n in names}

    def startup(self, timeout: float = 60.0, alive: Callable[[], None] | None = None) -> None:
        """Configure every node, then activate every node; raises LifecycleError naming the
        node whose transition failed (its log says why), TimeoutError when one never
        offers its service. `alive()` is called while waiting (to raise when a node died).
        A node already past a step (configured by hand, or active) skips it."""
        past = {"configure": ("inactive", "active"), "activate": ("active",)}
        for transition in ("configure", "activate"):
            for name in self.names:
                if self.state(name, timeout, alive) not in past[transition]:
                    self.change(name, transition, timeout, alive)

    def change(
        self,
        name: str,
        transition: str,
        timeout: float = 60.0,
        alive: Callable[[], None] | None = None,
    ) -> None:
        deadline = time.monotonic() + timeout
        self.wait_offered(name, timeout, alive)
        req = ChangeState.Request()
        req.transition.id, target = TRANSITIONS[transition]
        while True:
            answer = self._call(self.clients[name], req, alive)
            if answer is not None:
                if not answer.success:
                    raise LifecycleError(name, transition)
                return
            # no answer within ANSWER_WAIT: the request or its answer was lost, or the
            # transition takes long; ask the state before asking again (a transition must
            # not run twice)
            state = self.state(name, max(deadline - time.monotonic(), 1.0), alive)
            if state == target:
                return
            if time.monotonic() > deadline:
                raise TimeoutError(
                    f"lifecycle: no answer from {name} to {transition} in {timeout:.0f} s "
                    f"(it is {state})"
                )

    def _call(self, client: Client, request: object, alive: Callable[[], None] | None) -> Any:
        """The service's answer, or None when none came within ANSWER_WAIT."""
        future = client.call_async(request)
        end = time.monotonic() + ANSWER_WAIT

        def done() -> bool:
            if alive is not None:
                alive()
            return future.done() or time.monotonic() > end

        spin_until(self.node, done, ANSWER_WAIT + 1.0, self.executor,
                   what=f"an answer from {client.srv_name}")  # fmt: skip
        if not future.done():
            client.remove_pending_request(future)
            return None
        if future.exception() is not None:
            raise RuntimeError(f"lifecycle: {client.srv_name} failed: {future.exception()}")
        return future.result()

    def wait_offered(
        self, name: str, timeout: float, alive: Callable[[], None] | None = None
    ) -> None:
        client = self.clients[name]
        deadline = time.monotonic() + timeout
        while not client.wait_for_service(timeout_sec=0.1):
            if alive is not None:
                alive()
            if time.monotonic() > deadline:
                raise TimeoutError(
                    f"lifecycle: {client.srv_name} not offered after {timeout:.0f} s "
                    f"(is {name} a managed node?)"
                )

    def state(
        self, name: str, timeout: float = 10.0, alive: Callable[[], None] | None = None
    ) -> str:
        """The node's lifecycle state label (unconfigured, inactive, active, finalized)."""
        client = self.state_clients[name]
        deadline = time.monotonic() + timeout
        while True:
            if client.wait_for_service(timeout_sec=0.1):
                answer = self._call(client, GetState.Request(), alive)
                if answer is not None:
                    return answer.current_state.label
            if time.monotonic() > deadline:
                raise TimeoutError(f"lifecycle: no state from {name} in {timeout:.0f} s")
