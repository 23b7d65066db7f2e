"""The failure classifier on hand-built scenes: the engine plays a scripted robot into each
kind of failure, and the analysis must say what happened."""

from __future__ import annotations

import math

import pytest

from hybridnav.evaluation.failure_analysis import (
    Trace,
    analyse,
    classify_timeout,
    failure_table,
)  # fmt: skip
from hybridnav.sim.episode import EpisodeEngine, SimConfig
from hybridnav.world.scene import Scene
from tests.unit.synthetic_worlds import box_world


def crossing(frm: tuple[float, float], to: tuple[float, float], speed: float = 0.3) -> dict:
    return {
        "id": "runner",
        "shape": {"type": "cylinder", "radius": 0.15, "height": 0.5},
        "motion": {"type": "waypoints", "points": [list(frm), list(to)], "speed": speed,
                   "loop": False},
    }  # fmt: skip


def play(world, start, goal, command, steps: int = 600, max_steps: int = 600):
    """Run the engine with a fixed command; return (engine, trace, outcome)."""
    engine = EpisodeEngine(world, SimConfig(max_steps=max_steps))
    r = engine.reset(1, start=start, goal=goal)
    trace = Trace()
    trace.add(r.t, r.pose.x, r.pose.y, r.pose.yaw, r.v, r.w, None)
    for k in range(steps):
        v, w = command(k)
        r = engine.step(v, w)
        trace.add(r.t, r.pose.x, r.pose.y, r.pose.yaw, r.v, r.w, goal)
        if r.done:
            break
    return engine, trace, r.outcome.name


def test_driving_into_a_wall_is_a_front_hit_on_the_arena_wall() -> None:
    world = box_world()
    engine, trace, outcome = play(world, (0.0, 0.0, 0.0), (-1.5, 1.5), lambda k: (0.3, 0.0))
    assert outcome == "COLLISION"
    rep = analyse(engine.scene, engine.appeared_at, trace, outcome)
    assert (rep.hit_kind, rep.hit_id, rep.sector) == ("arena wall", "east", "front")
    assert abs(rep.bearing_deg) < 10 and rep.robot_speed == pytest.approx(0.3, abs=0.01)
    assert rep.obstacle_speed == 0.0 and rep.robot_closing_speed > 0.25
    assert rep.visible_s > 3.0  # the wall was in the scan from the start
    # the sub-goal (the goal, behind the robot) is nowhere near the wall ahead
    assert rep.subgoal_through_inflation is False


def test_a_cylinder_from_the_side_hits_a_robot_standing_still() -> None:
    world = box_world(moving=[crossing((0.0, 1.6), (0.0, -1.6))])
    engine, trace, outcome = play(world, (0.0, 0.0, 0.0), (1.5, 1.5), lambda k: (0.0, 0.0))
    assert outcome == "COLLISION"
    rep = analyse(engine.scene, engine.appeared_at, trace, outcome)
    assert (rep.hit_kind, rep.hit_id, rep.sector) == ("moving obstacle", "runner", "side")
    assert 60 < rep.bearing_deg < 120
    assert rep.robot_speed == 0.0 and rep.obstacle_speed == pytest.approx(0.3, abs=0.01)
    assert rep.obstacle_closing_speed == pytest.approx(0.3, abs=0.05)
    assert rep.visible_s == pytest.approx(trace.t[-1], abs=0.15)  # seen from the first scan
    # a second before the impact the segment to the goal (1.5, 1.5) ran past the cylinder
    assert rep.subgoal_through_inflation is True


def test_a_cylinder_from_behind_is_a_rear_hit() -> None:
    world = box_world(moving=[crossing((-1.6, 0.0), (1.6, 0.0))])
    engine, trace, outcome = play(world, (0.0, 0.0, 0.0), (1.5, 1.5), lambda k: (0.0, 0.0))
    rep = analyse(engine.scene, engine.appeared_at, trace, outcome)
    assert outcome == "COLLISION" and rep.sector == "rear" and abs(rep.bearing_deg) > 150


def test_timeouts_are_stuck_or_oscillating() -> None:
    world = box_world()
    still = play(world, (0.0, 0.0, 0.0), (1.5, 1.5), lambda k: (0.0, 0.0), max_steps=150)
    assert still[2] == "TIMEOUT"
    assert analyse(still[0].scene, {}, still[1], "TIMEOUT").timeout_class == "stuck"
    rocking = play(world, (0.0, 0.0, 0.0), (1.5, 1.5),
                   lambda k: (0.0, 2.0 if (k // 3) % 2 else -2.0), max_steps=150)  # fmt: skip
    assert classify_timeout(rocking[0].scene, {}, rocking[1]) == "oscillating"
    circling = play(world, (0.0, 0.0, 0.0), (1.5, 1.5), lambda k: (0.3, 0.6), max_steps=150)
    assert classify_timeout(circling[0].scene, {}, circling[1]) == "wandering"


def test_a_success_has_no_failure_and_the_table_counts_failures() -> None:
    scene = Scene.of(box_world())
    assert analyse(scene, {}, Trace(), "SUCCESS").hit_kind == ""
    rows = [
        {"outcome": "COLLISION", "hit_kind": "moving obstacle", "sector": "side",
         "timeout_class": ""},
        {"outcome": "COLLISION", "hit_kind": "moving obstacle", "sector": "side",
         "timeout_class": ""},
        {"outcome": "TIMEOUT", "hit_kind": "", "sector": "", "timeout_class": "stuck"},
        None,
    ]  # fmt: skip
    table = failure_table(rows)
    assert table == {"collisions": {"moving obstacle": {"side": 2}}, "timeouts": {"stuck": 1}}
    assert math.isnan(analyse(scene, {}, Trace(), "SUCCESS").bearing_deg)
