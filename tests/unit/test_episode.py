"""The episode engine: determinism, collision, goal, timeout, rewards, random boxes."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hybridnav.sim.episode import EpisodeEngine, SimConfig, sanitize_command
from hybridnav.sim.lidar import LidarSpec
from hybridnav.task.reward import Outcome, RewardConfig, step_reward
from hybridnav.world.occupancy import OCCUPIED, rasterize
from hybridnav.world.scenario import SpawnError, episode_seed
from hybridnav.world.world_file import load_world
from tests.unit.synthetic_worlds import box_world

CYL = {"id": "c", "type": "cylinder", "center": [1.0, 0.0], "radius": 0.25}


def test_same_seed_same_scans_and_obstacles() -> None:
    world = load_world("worlds/dynamic_8x8.yaml")
    runs = []
    for _ in range(2):
        e = EpisodeEngine(world, SimConfig(lidar=LidarSpec(noise_std=0.01)))
        r = e.reset(episode_seed(4, 2))
        scans, poses = [r.ranges], [e.scene.moving_at(r.t).circles.copy()]
        for i in range(99):
            if r.done:
                r = e.reset(episode_seed(4, 3 + i))
            r = e.step(0.3, 0.6 * math.sin(i / 7))
            scans.append(r.ranges)
            poses.append(e.scene.moving_at(r.t).circles.copy())
        runs.append((np.array(scans), np.array(poses), [b.row for b in e.scene.random]))
    np.testing.assert_array_equal(runs[0][0], runs[1][0])
    np.testing.assert_array_equal(runs[0][1], runs[1][1])
    assert all((a == b).all() for a, b in zip(runs[0][2], runs[1][2], strict=True))
    e = EpisodeEngine(world)
    assert e.reset(episode_seed(4, 2)).pose != e.reset(episode_seed(4, 5)).pose


def test_collision_by_lidar_rule() -> None:
    e = EpisodeEngine(box_world(static=[CYL]))
    e.reset(1, start=(0.0, 0.0, 0.0), goal=(-1.5, 1.5))
    outcomes = []
    for _ in range(30):
        r = e.step(0.5, 0.0)
        outcomes.append(r.outcome)
        if r.done:
            break
    assert r.outcome == Outcome.COLLISION
    # the LiDAR (0.032 m behind the axle) came within 0.2 m of the surface at x = 0.75
    assert 0.75 - (r.pose.x - 0.032) < 0.2 + 1e-9
    assert r.reward == -120.0


def test_footprint_check_catches_what_the_lidar_misses() -> None:
    # a low box under the scan plane: the LiDAR never sees it, the footprint does
    low = {"id": "low", "type": "box", "center": [0.6, 0.0], "size": [0.2, 1.0], "height": 0.1}
    e = EpisodeEngine(box_world(static=[low]))
    r = e.reset(1, start=(0.0, 0.0, 0.0), goal=(-1.5, 1.5))
    assert np.isinf(r.ranges[0]) or r.ranges[0] > 1.0
    while not r.done:
        r = e.step(0.5, 0.0)
    assert r.outcome == Outcome.COLLISION
    assert r.pose.x <= 0.5 - 0.105 + 0.05 + 1e-9


def test_goal_and_timeout() -> None:
    e = EpisodeEngine(box_world(), SimConfig(max_steps=50))
    e.reset(1, start=(0.0, 0.0, 0.0), goal=(1.02, 0.0))
    for _ in range(17):
        r = e.step(0.5, 0.0)
        if r.done:
            break
    assert r.outcome == Outcome.SUCCESS and r.reward == 100.0
    assert r.goal_distance < 0.2 and r.step == 17  # 0.85 m driven: 0.17 m short
    e.reset(1, start=(0.0, 0.0, 0.0), goal=(1.0, 0.0))
    for _ in range(50):
        r = e.step(0.0, 0.5)
    assert r.outcome == Outcome.TIMEOUT and r.reward == -120.0
    with pytest.raises(RuntimeError, match="reset"):
        e.step(0.1, 0.0)


def test_reward_values() -> None:
    cfg = RewardConfig()
    assert step_reward(cfg, Outcome.RUNNING, 2.0, 1.95) == pytest.approx(15.0)
    assert step_reward(cfg, Outcome.RUNNING, 2.0, 2.05) == pytest.approx(-15.0)
    assert step_reward(cfg, Outcome.SUCCESS, 0.3, 0.1) == 100.0
    assert step_reward(cfg, Outcome.COLLISION, 1.0, 0.9) == -120.0
    assert step_reward(cfg, Outcome.TIMEOUT, 1.0, 0.9) == -120.0
    shaped = RewardConfig(step_penalty=1.0)
    assert step_reward(shaped, Outcome.RUNNING, 2.0, 1.95) == pytest.approx(14.0)


def test_the_proximity_cost_grows_as_the_nearest_range_shrinks_below_its_range() -> None:
    cfg = RewardConfig(proximity_gain=5.0, proximity_range=1.0)
    far = step_reward(cfg, Outcome.RUNNING, 2.0, 1.95, min_range=1.5)
    assert far == pytest.approx(15.0)  # nothing within 1 m: no cost
    assert step_reward(cfg, Outcome.RUNNING, 2.0, 1.95, min_range=0.6) == pytest.approx(13.0)
    assert step_reward(cfg, Outcome.RUNNING, 2.0, 1.95, min_range=0.3) == pytest.approx(11.5)
    assert step_reward(cfg, Outcome.COLLISION, 2.0, 1.95, min_range=0.1) == -120.0
    assert step_reward(RewardConfig(), Outcome.RUNNING, 2.0, 1.95, min_range=0.3) == far


def test_the_intervention_cost_prices_how_far_the_safety_layer_moved_the_action() -> None:
    cfg = RewardConfig(intervention_penalty=5.0)
    assert step_reward(cfg, Outcome.RUNNING, 2.0, 1.95) == pytest.approx(15.0)  # untouched
    assert step_reward(cfg, Outcome.RUNNING, 2.0, 1.95, intervention=0.4) == pytest.approx(13.0)
    assert step_reward(cfg, Outcome.COLLISION, 2.0, 1.95, intervention=1.0) == -125.0
    # off by default: the paper's reward whatever the layer did
    assert step_reward(
        RewardConfig(), Outcome.RUNNING, 2.0, 1.95, intervention=2.0
    ) == pytest.approx(15.0)


def test_a_large_enough_intervention_ends_the_learners_trajectory_only_when_asked() -> None:
    from hybridnav.task.reward import ends_at_intervention

    cfg = RewardConfig(intervention_end=0.25)
    assert not ends_at_intervention(cfg, 0.0)
    assert not ends_at_intervention(cfg, 0.2)
    assert ends_at_intervention(cfg, 0.25) and ends_at_intervention(cfg, 1.5)
    assert not ends_at_intervention(RewardConfig(), 2.0)  # off by default


def test_strided_frames_show_the_scan_of_stride_periods_ago() -> None:
    from hybridnav.task.observation import ObservationBuilder, ObservationSpec

    spec = ObservationSpec(sectors=4, frames=3, frame_stride=3)
    b = ObservationBuilder(spec)
    inc = 2 * math.pi / 360
    seen = []
    for k in range(8):  # scan k: every range k / 10 + 0.5 m
        obs = b.build(np.full(360, 0.5 + k / 10), inc, 1.0, 0.0)
        seen.append(np.round(obs[: 4 * 3 : 4] * spec.range_max - 0.5, 3) * 10)
    assert spec.size == 4 * 3 + 2
    assert list(seen[0]) == [0, 0, 0]  # the first scan stands in for the older ones
    assert list(seen[4]) == [4, 1, 0]
    assert list(seen[7]) == [7, 4, 1]


def test_reward_is_measured_to_the_subgoal_in_force() -> None:
    e = EpisodeEngine(box_world())
    e.reset(1, start=(0.0, 0.0, 0.0), goal=(1.5, 1.5))
    r = e.step(0.5, 0.0, subgoal=(1.0, 0.0))
    assert r.reward == pytest.approx(300 * 0.05)
    # switching to a sub-goal that is farther away costs nothing in that step
    r = e.step(0.5, 0.0, subgoal=(0.1, 1.5))
    d0, d1 = math.hypot(0.1 - 0.05, 1.5), math.hypot(0.1 - 0.1, 1.5)
    assert r.reward == pytest.approx(300 * (d0 - d1))


def test_bad_start_and_goal_are_refused() -> None:
    e = EpisodeEngine(box_world(static=[CYL]))
    with pytest.raises(SpawnError, match="inside an obstacle"):
        e.reset(1, start=(1.0, 0.0, 0.0))
    with pytest.raises(SpawnError, match="outside the arena"):
        e.reset(1, goal=(3.0, 0.0))
    with pytest.raises(SpawnError, match=r"needs 0\.30 m clearance"):
        e.reset(1, start=(1.4, 0.0, 0.0))


def test_commands_are_clamped_and_nan_refused() -> None:
    assert sanitize_command(0.7, -3.0)[:2] == (0.5, -2.0)
    assert sanitize_command(-0.1, 0.0)[:2] == (0.0, 0.0)
    assert sanitize_command(-0.3, 0.0, min_linear=-0.1)[:2] == (-0.1, 0.0)  # --reverse 0.1
    v, w, why = sanitize_command(float("nan"), 0.3)
    assert (v, w) == (0.0, 0.0) and "non-finite" in why
    e = EpisodeEngine(box_world())
    e.reset(1)
    with pytest.raises(ValueError, match="non-finite"):
        e.step(0.1, float("inf"))


def test_random_boxes_appear_during_the_episode() -> None:
    rnd = {
        "id": "bb",
        "shape": {"type": "box", "size": [0.3, 0.3]},
        "count": [2, 2],
        "regions": [{"type": "rect", "x": [-1.5, 1.5], "y": [-1.5, 1.5]}],
        "clearance": 0.3,
        "appear": {"mode": "during_episode", "window": [1.0, 2.0]},
    }
    e = EpisodeEngine(box_world(random=[rnd]))
    e.reset(7)
    times = sorted(b.appear_time for b in e.scene.random)
    assert len(times) == 2 and 1.0 <= times[0] <= times[1] <= 2.0
    assert len(e.shapes_now(0.0).boxes) == 4  # only the arena walls
    for _ in range(21):
        r = e.step(0.0, 0.3)
    assert r.t >= 2.0 and len(e.appeared) == 2
    assert len(e.shapes_now(r.t).boxes) == 6


def test_occupancy_grid_conventions() -> None:
    world = box_world(static=[CYL])
    grid = rasterize(world, EpisodeEngine(world).scene.fixed, 0.05)
    assert grid.origin == (-2.1, -2.1) and grid.width == grid.height == 84
    row, col = grid.cell_of(1.0, 0.0)
    assert grid.data[row, col] == OCCUPIED
    assert grid.data[grid.cell_of(0.0, 0.0)] == 0
    assert grid.data[0, :].min() == OCCUPIED  # the bottom wall is row 0
    # cell (row, col) centre maps back into the same cell
    assert grid.cell_of(*grid.center_of(10, 20)) == (10, 20)


def test_a_box_never_appears_where_turning_in_place_would_collide() -> None:
    """A box due while the robot stands 0.21 m from where it would appear waits: turning in
    place swings the LiDAR, and 0.2 m from the LiDAR is a collision."""
    from hybridnav.sim.episode import EpisodeEngine

    box = {
        "id": "late", "shape": {"type": "box", "size": [0.2, 0.2], "height": 0.5},
        "count": [1, 1], "regions": [{"type": "rect", "x": [0.31, 0.311], "y": [0.0, 0.001]}],
        "clearance": 0.0, "appear": {"mode": "during_episode", "window": [0.5, 0.5]},
    }  # fmt: skip
    engine = EpisodeEngine(box_world(random=[box]))
    r = engine.reset(1, start=(0.0, 0.0, 0.0), goal=(-1.5, 1.5))
    for _ in range(40):  # 4 s turning in place, the box's edge 0.21 m from the robot's centre
        r = engine.step(0.0, 2.0)
        assert not r.done, r.outcome
    assert not engine.appeared


def drive_to_goal(start, goal, previous: np.ndarray, shim: bool, world=None):
    """The shipped TD3+RRT policy near `goal` (in an empty room unless `world`); `previous`
    is the previous action it is given at the first step. Returns the outcome and steps."""
    from hybridnav.learning.policy import load_policy
    from hybridnav.task.actions import from_command, to_command
    from hybridnav.task.goal_approach import GoalApproach
    from hybridnav.task.observation import ObservationBuilder, relative_target

    policy = load_policy("models/td3_rrt_default.pt")
    builder, approach = ObservationBuilder(policy.spec), GoalApproach()
    e = EpisodeEngine(world or box_world(), SimConfig(max_steps=150))
    r = e.reset(1, start=start, goal=goal)
    action = previous
    while not r.done:
        d, a = relative_target(r.pose.x, r.pose.y, r.pose.yaw, *goal)
        obs = builder.build(r.ranges, e.cfg.lidar.angle_increment, d, a, (d, a), action)
        v, w = to_command(policy.act(obs))
        if shim:
            v, w = approach.command(d, a, v, w)
        action = from_command(v, w)
        r = e.step(v, w)
    return r.outcome, r.step


# where a fixed-scenario episode (scenario seed 1000, episode 7) timed out: 0.31 m from
# the goal, 42-58 degrees to the left, standing, the last command a hard turn to the right
ROCK_START, ROCK_GOAL = (-2.989, -0.619, -1.645), (-2.754, -0.824)
ROCK_PREVIOUS = np.array([-1.0, -0.99], np.float32)


def test_the_policy_alone_rocks_in_place_near_the_goal() -> None:
    world = load_world("worlds/dynamic_8x8.yaml")
    outcome, _ = drive_to_goal(ROCK_START, ROCK_GOAL, ROCK_PREVIOUS, False, world)
    assert outcome == Outcome.TIMEOUT


def test_with_the_goal_approach_it_arrives() -> None:
    world = load_world("worlds/dynamic_8x8.yaml")
    outcome, steps = drive_to_goal(ROCK_START, ROCK_GOAL, ROCK_PREVIOUS, True, world)
    assert outcome == Outcome.SUCCESS and steps < 20


def test_a_robot_half_a_metre_from_a_goal_behind_it_arrives() -> None:
    outcome, steps = drive_to_goal((0.0, 0.0, 0.0), (-0.5, 0.0), np.zeros(2, np.float32), True)
    assert outcome == Outcome.SUCCESS and steps < 30


def test_sensor_faults_have_the_statistics_they_say_and_are_off_by_default() -> None:
    """LiDAR noise spread, the share of dropped returns, the latency in periods, odometry
    that drifts from the truth with slip and a heading bias; seeded per episode; and with
    every fault off the episode is the one it always was."""
    world = load_world("worlds/static_4x4.yaml")
    start, goal = (-1.2, -0.3, 0.0), (1.0, -0.6)

    def run(cfg: SimConfig, steps: int = 30, seed: int = 5) -> list:
        e = EpisodeEngine(world, cfg)
        out = [e.reset(seed, start=start, goal=goal)]
        for _ in range(steps):
            out.append(e.step(0.3, 0.2) if not out[-1].done else out[-1])
        return out

    clean = run(SimConfig())
    assert all(r.odom is None and r.odometry == r.pose for r in clean)
    noisy = run(SimConfig(lidar=LidarSpec(noise_std=0.01, dropout=0.05)))
    with np.errstate(invalid="ignore"):  # inf - inf: a free beam, both times
        err = np.concatenate([n.ranges - c.ranges for n, c in zip(noisy, clean, strict=True)])
    both = np.isfinite(err)
    assert 0.009 < float(np.std(err[both])) < 0.011  # the noise's sigma
    dropped = np.concatenate([np.isnan(n.ranges) for n in noisy]).mean()
    assert 0.04 < dropped < 0.06  # 5% of the returns
    assert run(SimConfig(lidar=LidarSpec(noise_std=0.01, dropout=0.05)))[9].ranges.tobytes() == (
        noisy[9].ranges.tobytes()
    )  # the same episode, the same faults
    late = run(SimConfig(scan_latency_periods=2))
    assert np.array_equal(late[0].ranges, clean[0].ranges)  # the first scan until two are in
    for k in range(2, 30):
        assert np.array_equal(late[k].ranges, clean[k - 2].ranges), k
    assert [r.pose for r in late] == [r.pose for r in clean]
    drift = run(SimConfig(odom_drift=0.2, wheel_slip=0.2))
    gaps = [math.dist((r.odometry.x, r.odometry.y), (r.pose.x, r.pose.y)) for r in drift]
    assert gaps[0] == 0.0 and gaps[-1] > 0.05 and gaps[-1] > gaps[10]  # it grows
    travelled = [r.path_length for r in drift][-1]
    assert travelled < [r.path_length for r in clean][-1]  # the slipping wheels drive less
