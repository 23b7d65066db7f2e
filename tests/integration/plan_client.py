"""Ask /plan_path until the planner has a map: it answers empty until /map reaches it."""

from __future__ import annotations

import time

from hybridnav_ros.waiting import call_service, spin_until


def plan_when_map_ready(node, client, request, executor=None, timeout: float = 30.0):
    """The first non-empty plan, retried every 0.1 s; the last (empty) answer at the timeout."""
    deadline = time.monotonic() + timeout
    while True:
        res = call_service(node, client, request, timeout, executor, resend_after=5.0)
        if res.plan.poses or time.monotonic() > deadline:
            return res
        pause = time.monotonic() + 0.1
        spin_until(node, lambda p=pause: time.monotonic() > p, 1.0, executor, what="a pause")
