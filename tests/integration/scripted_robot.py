"""A scripted robot for the planning-chain tests: each step it drives towards the /subgoal
of its current observation (`go_to_goal`), until the episode ends."""

from __future__ import annotations


def follow_subgoals(ros_node, client, subgoals: list, max_steps: int, timeout: float) -> list[int]:
    """Drive `client` (a LockstepClient) along `subgoals` (the received /subgoal messages);
    returns the sub-goal index used at each step."""
    from hybridnav.sim.go_to_goal import go_to_goal
    from hybridnav_ros.conversions import quaternion_yaw, stamp_ns
    from hybridnav_ros.lockstep import EpisodeEndedError
    from hybridnav_ros.waiting import spin_until

    indices = []
    for _ in range(max_steps):
        stamp = client.stamp()
        spin_until(  # no sub-goal comes for the observation that ended the episode
            ros_node,
            lambda s=stamp: stamp_ns(subgoals[-1].header.stamp) >= s or client.ended_at(s),
            timeout,
            client.executor,
            what="the /subgoal of this step",
        )
        if client.ended_at(stamp):
            break
        sg = subgoals[-1]
        indices.append(sg.index)
        o = client.odom.pose.pose
        cmd = go_to_goal(
            o.position.x, o.position.y, quaternion_yaw(o.orientation), sg.target.x, sg.target.y
        )
        try:
            client.step(*cmd)
        except EpisodeEndedError:
            break
    return indices
