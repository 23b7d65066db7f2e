"""`call_service(..., resend_after=...)`: a request whose answer does not come is sent again,
and the caller gets the answer to the second (Fast DDS can drop the first answer of a server
that has not yet matched a new client; a reset with its seed may be served twice)."""

from __future__ import annotations

import threading

import pytest

pytestmark = pytest.mark.integration


def test_an_unanswered_request_is_sent_again_and_the_second_answer_is_taken(ros_node) -> None:
    import rclpy
    from hybridnav_msgs.srv import ResetEpisode
    from rclpy.callback_groups import ReentrantCallbackGroup
    from rclpy.executors import MultiThreadedExecutor

    from hybridnav_ros.waiting import call_service

    server = rclpy.create_node("slow_server", context=ros_node.context)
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

    server.create_service(
        ResetEpisode, "sim/reset", on_reset, callback_group=ReentrantCallbackGroup()
    )
    ex = MultiThreadedExecutor(num_threads=2, context=ros_node.context)
    ex.add_node(server)
    thread = threading.Thread(target=ex.spin, daemon=True)
    thread.start()
    try:
        client = ros_node.create_client(ResetEpisode, "sim/reset")
        res = call_service(ros_node, client, ResetEpisode.Request(seed=7), 10.0, resend_after=1.0)
        assert res.message == "answer 2"
        assert served == [7, 7]
    finally:
        second_came.set()
        ex.shutdown(timeout_sec=2.0)
        server.destroy_node()


def test_an_answer_in_time_is_taken_and_nothing_sent_again(ros_node) -> None:
    import rclpy
    from hybridnav_msgs.srv import ResetEpisode
    from rclpy.executors import SingleThreadedExecutor

    from hybridnav_ros.waiting import call_service

    server = rclpy.create_node("server", context=ros_node.context)
    served: list[int] = []

    def on_reset(req: ResetEpisode.Request, res: ResetEpisode.Response) -> ResetEpisode.Response:
        served.append(req.seed)
        res.success, res.message = True, f"answer {len(served)}"
        return res

    server.create_service(ResetEpisode, "sim/reset", on_reset)
    ex = SingleThreadedExecutor(context=ros_node.context)
    ex.add_node(server)
    thread = threading.Thread(target=ex.spin, daemon=True)
    thread.start()
    try:
        client = ros_node.create_client(ResetEpisode, "sim/reset")
        res = call_service(ros_node, client, ResetEpisode.Request(seed=3), 10.0, resend_after=5.0)
        assert (res.message, served) == ("answer 1", [3])
    finally:
        ex.shutdown(timeout_sec=2.0)
        server.destroy_node()
