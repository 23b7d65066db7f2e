"""The scan's lag read off the map: a weaving robot in a corridor, scans one step late or not."""

from __future__ import annotations

from hybridnav.planning.scan_age import ScanAge
from hybridnav.planning.wall_distance import WallDistance
from hybridnav.sim.drive import Pose2, integrate_arc
from tests.unit.test_safety import CORRIDOR, INC, lidar_at, map_of, scan


def lags(late: int, steps: int = 30) -> list[int]:
    """ScanAge's answer per step for scans `late` steps older than their odometry."""
    walls, age = WallDistance(map_of(CORRIDOR)), ScanAge(max_lag=3)
    poses, out = [Pose2(-2.0, 0.1, 0.0)], []
    for k in range(steps):
        w = 1.2 if k % 6 < 3 else -1.2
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


def test_a_robot_standing_still_keeps_the_lag_it_had() -> None:
    walls, age = WallDistance(map_of(CORRIDOR)), ScanAge(max_lag=2, lag=1)
    p = Pose2(-1.0, 0.0, 0.3)
    for _ in range(20):
        assert age.update([(*lidar_at(p), p.yaw)] * 3, scan(CORRIDOR, p), INC, walls) == 1
