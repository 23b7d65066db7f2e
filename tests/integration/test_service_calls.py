"""`call_service(..., resend_after=...)`: a request whose answer does not come is sent again,
and the caller gets the answer to the second (Fast DDS can drop the first answer of a server
that has not yet matched a new client; a reset with its seed may be served twice)."""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager

import pytest

pytestmark = pytest.mark.integration


@contextmanager
def reset_server(ros_node, on_reset: Callable, threads: int) -> Iterator[None]:
    """A `sim/reset` server in this process, spun on its own thread(s)."""
    import rclpy
    from hybridnav_msgs.srv import ResetEpisode
    from rclpy.callback_groups import ReentrantCallbackGroup
    from rclpy.executors import MultiThreadedExecutor

    server = rclpy.create_node("reset_server", context=ros_node.context)
    server.create_service(
        ResetEpisode, "sim/reset", on_reset, callback_group=ReentrantCallbackGroup()
    )
    ex = MultiThreadedExecutor(num_threads=threads, context=ros_node.context)
    ex.add_node(server)
    spinner = threading.Thread(target=ex.spin, daemon=True)
    spinner.start()
    try:
        yield
    finally:
        ex.shutdown(timeout_sec=2.0)
        spinner.join(timeout=5.0)
        server.destroy_node()


def test_an_unanswered_request_is_sent_again_and_the_second_answer_is_taken(ros_node) -> None:
    from hybridnav_msgs.srv import ResetEpisode

    from hybridnav_ros.waiting import call_service

    served: list[int] = []
    second_came = threading.Event()

    def on_reset(req: ResetEpisode.Request, res: ResetEpisode.Response) -> ResetEpisode.Response:
        served.append(req.seed)
        n = len(served)
        if n == 1:  # the first answer is held back until the request comes again
            second_came.wait(timeout=15.0)
        else:
            second_came.set()
        res.success, res.message = True, f"answer {n}"
        return res

    try:
        with reset_server(ros_node, on_reset, threads=2):
            client = ros_node.create_client(ResetEpisode, "sim/reset")
            req = ResetEpisode.Request(seed=7)
            res = call_service(ros_node, client, req, 10.0, resend_after=1.0)
            assert res.message == "answer 2"
            assert served == [7, 7]
    finally:
        second_came.set()


def test_an_answer_in_time_is_taken_and_nothing_sent_again(ros_node) -> None:
    from hybridnav_msgs.srv import ResetEpisode

    from hybridnav_ros.waiting import call_service

    served: list[int] = []

    def on_reset(req: ResetEpisode.Request, res: ResetEpisode.Response) -> ResetEpisode.Response:
        served.append(req.seed)
        res.success, res.message = True, f"answer {len(served)}"
        return res

    with reset_server(ros_node, on_reset, threads=2):
        client = ros_node.create_client(ResetEpisode, "sim/reset")
        res = call_service(ros_node, client, ResetEpisode.Request(seed=3), 10.0, resend_after=5.0)
        assert (res.message, served) == ("answer 1", [3])
