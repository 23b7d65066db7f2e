"""hybridnav.task.transform_tree: chains, interpolation, tolerance, and the reasons it fails."""

from __future__ import annotations

import math

import pytest

from hybridnav.task.transform_tree import NS, Transform2D, TransformLookupError, TransformTree


def close(a: Transform2D, b: Transform2D) -> bool:
    return (
        math.isclose(a.x, b.x, abs_tol=1e-9)
        and math.isclose(a.y, b.y, abs_tol=1e-9)
        and (abs(math.remainder(a.yaw - b.yaw, math.tau)) < 1e-9)
    )


def robot_tree() -> TransformTree:
    """map -> odom (a localiser's correction) -> base_footprint (odometry) -> base_scan."""
    t = TransformTree()
    t.set("map", "odom", 0, Transform2D(1.0, 2.0, math.pi / 2), static=True)
    t.set("odom", "base_footprint", 1 * NS, Transform2D(0.0, 0.0, 0.0), static=False)
    t.set("odom", "base_footprint", 2 * NS, Transform2D(1.0, 0.0, math.pi / 2), static=False)
    t.set("base_footprint", "base_scan", 0, Transform2D(-0.032, 0.0, 0.0), static=True)
    return t


def test_compose_and_inverse() -> None:
    a, b = Transform2D(1.0, 2.0, 0.3), Transform2D(-0.5, 0.7, -1.1)
    assert close(a.compose(a.inverse()), Transform2D())
    x, y = a.compose(b).apply(0.2, 0.1)
    assert (x, y) == pytest.approx(a.apply(*b.apply(0.2, 0.1)))


def test_a_chain_through_the_tree_at_a_time_and_interpolated() -> None:
    t = robot_tree()
    # at 2 s the robot is at (1, 0) in odom facing +y; odom is rotated 90 deg at (1, 2) in map
    pose = t.lookup("map", "base_footprint", 2 * NS)
    assert close(pose, Transform2D(1.0, 3.0, math.pi))
    scan = t.lookup("map", "base_scan", 2 * NS)
    assert close(scan, Transform2D(1.032, 3.0, math.pi))  # 3.2 cm behind, facing -x
    half = t.lookup("odom", "base_footprint", int(1.5 * NS))
    assert close(half, Transform2D(0.5, 0.0, math.pi / 4))
    assert close(t.lookup("map", "base_footprint"), pose)  # stamp 0: the newest
    back = t.lookup("base_scan", "map", 2 * NS)  # the other way round is the inverse
    assert close(back.compose(scan), Transform2D())


def test_tolerance_and_the_reasons_a_lookup_fails() -> None:
    t = robot_tree()
    assert close(t.lookup("odom", "base_footprint", int(2.04 * NS), tolerance=0.05),
                 Transform2D(1.0, 0.0, math.pi / 2))  # fmt: skip
    with pytest.raises(TransformLookupError, match=r"after the newest.*tolerance 0\.05"):
        t.lookup("odom", "base_footprint", int(2.2 * NS), tolerance=0.05)
    with pytest.raises(TransformLookupError, match="frame 'base_link' does not exist"):
        t.lookup("map", "base_link")
    t.set("world", "other", 0, Transform2D(), static=True)
    with pytest.raises(TransformLookupError, match="not connected"):
        t.lookup("map", "other")


def test_history_is_kept_for_cache_s_and_a_new_parent_replaces_the_old() -> None:
    t = TransformTree(cache_s=1.0)
    for k in range(30):
        t.set("odom", "base_footprint", k * NS // 10, Transform2D(k, 0.0, 0.0), static=False)
    assert len(t.edges["base_footprint"].stamps) == 11  # 1.9 s back to 2.9 s
    t.set("map", "base_footprint", 0, Transform2D(), static=True)
    assert t.chain("base_footprint") == ["base_footprint", "map"]


def test_is_static_only_when_every_edge_between_is() -> None:
    t = robot_tree()
    assert t.is_static("map", "odom") and t.is_static("base_scan", "base_footprint")
    assert not t.is_static("map", "base_footprint")
    assert not t.is_static("map", "nowhere")


def test_newest_dynamic_says_up_to_when_a_chain_can_be_answered() -> None:
    tree = TransformTree()
    tree.set("base_footprint", "base_scan", 0, Transform2D(-0.03, 0.0, 0.0), static=True)
    assert tree.newest_dynamic("base_footprint", "base_scan") is None  # every edge static
    assert tree.newest_dynamic("map", "base_scan") is None  # not connected
    tree.set("map", "odom", 2 * NS, Transform2D(), static=False)
    tree.set("map", "odom", 3 * NS, Transform2D(), static=False)
    tree.set("odom", "base_footprint", 5 * NS, Transform2D(), static=False)
    assert tree.newest_dynamic("map", "base_scan") == 3 * NS  # the oldest edge's newest
