"""The scan's lag read off the map: a weaving robot in a corridor, scans one step late or not."""

from __future__ import annotations

from hybridnav.planning.scan_age import ScanAge
from hybridnav.planning.wall_distance import WallDistance
from hybridnav.sim.drive import Pose2, integrate_arc
from hybridnav.world.robot import LIDAR_OFFSET_X as LIDAR_X
from tests.unit.test_safety import CORRIDOR, INC, lidar_at, map_of, scan, scene, wall


def lags(late: int, steps: int = 30, straight: int = 0) -> list[int]:
    """ScanAge's answer per step for scans `late` steps older than their odometry, the robot
    weaving after `straight` steps straight on."""
    walls, age = WallDistance(map_of(CORRIDOR)), ScanAge(max_lag=3)
    poses, out = [Pose2(-2.5, 0.1, 0.0)], []
    for k in range(steps):
        w = 0.0 if k < straight else 1.2 if k % 6 < 3 else -1.2
        poses.append(integrate_arc(poses[-1], 0.3, w, 0.1))
        measured = scan(CORRIDOR, poses[max(len(poses) - 1 - late, 0)])
        origins = [(*lidar_at(p), p.yaw) for p in reversed(poses[-4:])]  # newest first
        out.append(age.update(origins, measured, INC, walls))
    return out


def test_scans_on_time_keep_lag_zero() -> None:
    assert set(lags(0)) == {0}


def test_a_scan_one_step_late_is_found_one_step_late() -> None:
    found = lags(1)
    assert found[-10:] == [1] * 10, found
    assert lags(2)[-10:] == [2] * 10


def test_only_scans_taken_while_turning_count() -> None:
    """Driving straight, the candidates are too alike to tell (and a thick wall biases the
    fit): late scans leave the lag at 0 until the robot turns, and the first turns find it."""
    found = lags(1, steps=24, straight=8)
    assert found[:8] == [0] * 8, found
    assert found[-10:] == [1] * 10, found


def test_driving_away_from_a_thick_block_on_time_keeps_lag_zero() -> None:
    """The older poses lie behind the robot: placed from them, the block's points sink into
    it, onto occupied cells (distance 0), and fit better than on its face; counted, those
    scans set a lag of 1-3 with none there (the warehouse's shelves)."""
    block = scene(boxes=[(-2.5, 0.0, 0.6, 2.0, 0.0), wall((-3, 0.8), (3, 0.8)),
                         wall((-3, -0.8), (3, -0.8))])  # fmt: skip
    walls, age = WallDistance(map_of(block)), ScanAge(max_lag=3)
    poses = [Pose2(-2.0, 0.0, 0.0)]
    for _ in range(20):
        poses.append(integrate_arc(poses[-1], 0.22, 0.0, 0.1))
        origins = [(*lidar_at(p), p.yaw) for p in reversed(poses[-4:])]
        assert age.update(origins, scan(block, poses[-1]), INC, walls) == 0


def test_a_robot_standing_still_keeps_the_lag_it_had() -> None:
    walls, age = WallDistance(map_of(CORRIDOR)), ScanAge(max_lag=2, lag=1)
    p = Pose2(-1.0, 0.0, 0.3)
    for _ in range(20):
        assert age.update([(*lidar_at(p), p.yaw)] * 3, scan(CORRIDOR, p), INC, walls) == 1


def test_the_first_scans_do_not_pull_towards_the_candidates_seen_least() -> None:
    """Each candidate's average starts from its own first fit: on time, the lag stays 0 from
    the first scan on, however many older poses come in one by one."""
    walls, age = WallDistance(map_of(CORRIDOR)), ScanAge(max_lag=3)
    poses = [Pose2(-2.0, 0.0, 0.0)]
    for _ in range(8):  # a gentle turn (0.08 rad a step): every scan counts
        poses.append(integrate_arc(poses[-1], 0.5, 0.8, 0.1))
        origins = [(*lidar_at(p), p.yaw) for p in reversed(poses[-4:])]
        assert age.update(origins, scan(CORRIDOR, poses[-1]), INC, walls) == 0


def test_poses_before_a_jump_are_no_candidates() -> None:
    walls, age = WallDistance(map_of(CORRIDOR)), ScanAge(max_lag=3)
    now = (200, (0.0, 0.0, 0.0))
    history = [now, (100, (2.0, 0.3, 1.0)), (0, (2.0, 0.3, 1.0))]  # the last episode's end
    p = Pose2(0.0, 0.0, 0.0)
    assert age.pick(history, (LIDAR_X, 0.0, 0.0), scan(CORRIDOR, p), INC, walls) == now
    assert len(age.counts) == 4 and age.counts.tolist() == [1, 0, 0, 0]
