"""Spinning and waiting on the ROS graph, on the executor every process here shares.

rclpy's `spin_until_future_complete` called in a loop accumulates callbacks (a
known rclpy issue), so every wait here drives `spin_once` itself. The executor is
rclpy's EventsExecutor: a two-process ping-pong answers 1.35x faster than with the
default SingleThreadedExecutor at half the CPU. In this rclpy it delivers nothing
through `rclpy.spin` or `spin()` / `spin_once()` without a timeout (and then ignores
SIGINT), so it is only ever driven by `spin_once(timeout_sec=...)` loops, as here.
An action server's `async def` execute callback runs on it (the navigator's, tested in
test_navigator.py); other callbacks here are plain functions.

Its `spin_once` holds Ctrl-C until the dispatch is over (see `interrupts`).
"""

from __future__ import annotations

import signal
import time
from collections.abc import Callable, Iterable
from typing import Any

from rclpy.client import Client
from rclpy.context import Context
from rclpy.executors import Executor, ExternalShutdownException
from rclpy.experimental import EventsExecutor
from rclpy.node import Node

from hybridnav_ros.interrupts import held

SPIN_PERIOD = 0.1  # [s] the longest a spin loop sleeps before it looks at shutdown again


class SpinExecutor:
    """The EventsExecutor, with interrupts held while it dispatches."""

    def __init__(self, context: Context) -> None:
        self.inner: Executor = EventsExecutor(context=context)

    def add_node(self, node: Node) -> None:
        self.inner.add_node(node)

    def remove_node(self, node: Node) -> None:
        self.inner.remove_node(node)

    def shutdown(self, timeout_sec: float | None = None) -> None:
        self.inner.shutdown(timeout_sec=timeout_sec)

    def spin_once(self, timeout_sec: float) -> None:
        with held():
            self.inner.spin_once(timeout_sec=timeout_sec)


def make_executor(context: Context) -> SpinExecutor:
    """The executor of every node and client here (see the module docstring)."""
    return SpinExecutor(context)


def spin(node: Node) -> None:
    """Run `node`'s callbacks until its context shuts down (SIGINT, SIGTERM) or Ctrl-C."""
    ex = make_executor(node.context)
    ex.add_node(node)
    try:
        while node.context.ok():
            ex.spin_once(timeout_sec=SPIN_PERIOD)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        ex.remove_node(node)
        ex.shutdown(timeout_sec=0)


def spin_then_drain(
    node: Node, last_arrival: Callable[[], float], quiet: float = 0.25, limit: float = 5.0
) -> None:
    """Like `spin`, but SIGINT or SIGTERM only asks to stop: spinning goes on until nothing
    has arrived for `quiet` s (at most `limit` s), so messages still in flight when a
    stop was asked for are not lost. `last_arrival()` is the monotonic time of the last
    callback. The process must have been initialised without rclpy's signal handlers."""
    asked: list[float] = []

    def ask(_signum: int, _frame: object) -> None:
        if not asked:
            asked.append(time.monotonic())

    signal.signal(signal.SIGINT, ask)
    signal.signal(signal.SIGTERM, ask)
    ex = make_executor(node.context)
    ex.add_node(node)
    try:
        while node.context.ok():
            ex.spin_once(timeout_sec=0.05)
            if asked:
                now = time.monotonic()
                if now - max(asked[0], last_arrival()) >= quiet or now - asked[0] >= limit:
                    break
    except ExternalShutdownException:
        pass
    finally:
        ex.remove_node(node)
        ex.shutdown(timeout_sec=0)


def spin_until(
    node: Node,
    done: Callable[[], bool],
    timeout: float,
    executor: SpinExecutor | None = None,
    what: str = "condition",
) -> None:
    """Spin `node` until `done()` is true; raise TimeoutError naming `what` after `timeout` s."""
    own = executor is None
    ex = executor or make_executor(node.context)
    if own:
        ex.add_node(node)
    try:
        deadline = time.monotonic() + timeout
        while not done():
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise TimeoutError(f"timed out after {timeout:.1f} s waiting for {what}")
            ex.spin_once(timeout_sec=min(0.05, remaining))
    finally:
        if own:
            ex.remove_node(node)
            ex.shutdown(timeout_sec=0)


def wait_for_nodes(node: Node, names: Iterable[str], timeout: float = 20.0) -> None:
    """Wait until every node name in `names` is discoverable from `node`."""
    wanted = {n.lstrip("/") for n in names}

    def seen() -> bool:
        return wanted <= set(node.get_node_names())

    spin_until(node, seen, timeout, what=f"nodes {sorted(wanted)}")


def call_service(
    node: Node,
    client: Client,
    request: Any,
    timeout: float = 10.0,
    executor: SpinExecutor | None = None,
    resend_after: float | None = None,
) -> Any:
    """Call a service and wait for the response, spinning once at a time.

    `resend_after` (only for a request that may be served twice, such as a reset with its
    seed): with no answer by then, forget the request and send it again, and wait for the
    answer to the second (a first that was only slow is then served first, and the second
    reset is the one the caller sees). Fast DDS drops a response when the server's reply
    writer has not yet matched a client it has just discovered ("failed to send response
    (timeout)"), which a loaded host shows on the first call; `wait_for_service` cannot tell
    that from the client's side."""
    srv = client.srv_name
    if not client.wait_for_service(timeout_sec=timeout):
        raise TimeoutError(f"service {srv} not available after {timeout:.1f} s")
    deadline = time.monotonic() + timeout
    future = client.call_async(request)
    what = f"response of {srv}"
    if resend_after is not None and resend_after < timeout:
        try:
            spin_until(node, future.done, resend_after, executor, what=what)
        except TimeoutError:
            client.remove_pending_request(future)
            future = client.call_async(request)
            what += " (sent twice)"
    spin_until(node, future.done, max(0.0, deadline - time.monotonic()), executor, what=what)
    exc = future.exception()
    if exc is not None:
        raise RuntimeError(f"service {srv} failed: {exc}") from exc
    return future.result()
