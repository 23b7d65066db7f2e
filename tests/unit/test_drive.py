"""Kinematics: exact arcs, the wheel acceleration limit, and the PyBullet-wheel check."""

from __future__ import annotations

import math

import pybullet as pb
import pytest

from hybridnav.sim.drive import BulletWheelDrive, KinematicDrive, Pose2, integrate_arc
from hybridnav.world.robot import URDF


def run(drive, v: float, w: float, seconds: float, dt: float = 0.1) -> Pose2:
    for _ in range(round(seconds / dt)):
        drive.step(v, w, dt)
    return drive.pose


def test_straight_one_second_at_0_2() -> None:
    d = KinematicDrive()
    d.reset(Pose2(0.0, 0.0, 0.0))
    p = run(d, 0.2, 0.0, 1.0)
    assert p.x == pytest.approx(0.20, abs=0.01) and p.y == pytest.approx(0.0, abs=1e-12)


def test_pure_rotation_keeps_position() -> None:
    d = KinematicDrive()
    d.reset(Pose2(1.0, -2.0, 0.3))
    p = run(d, 0.0, 1.5, 2.0)
    assert (p.x, p.y) == (1.0, -2.0)
    assert p.yaw == pytest.approx(math.remainder(0.3 + 3.0, 2 * math.pi))


def test_arc_is_exact_circle() -> None:
    # v = 0.5, w = 0.5: radius 1; a half turn lands 2 m to the left
    p = integrate_arc(Pose2(0, 0, 0), 0.5, 0.5, math.pi / 0.5)
    assert p.x == pytest.approx(0.0, abs=1e-12) and p.y == pytest.approx(2.0)
    # ten exact steps equal one long one
    q = Pose2(0, 0, 0)
    for _ in range(10):
        q = integrate_arc(q, 0.5, 0.5, math.pi / 5)
    assert (q.x, q.y) == pytest.approx((p.x, p.y), abs=1e-9)


def test_acceleration_limit_ramps_the_wheels() -> None:
    d = KinematicDrive(accel_limit=1.0)
    d.reset(Pose2(0, 0, 0))
    speeds = []
    for _ in range(7):
        d.step(0.5, 0.0, 0.1)
        speeds.append(d.v)
    assert speeds == pytest.approx([0.1, 0.2, 0.3, 0.4, 0.5, 0.5, 0.5])


def test_bullet_wheels_agree_with_kinematics() -> None:
    client = pb.connect(pb.DIRECT)
    try:
        wheels = BulletWheelDrive(client, str(URDF), accel_limit=1.0)
        kin = KinematicDrive(accel_limit=1.0)
        for d in (wheels, kin):
            d.reset(Pose2(0.0, 0.0, 0.0))
        for v, w in [(0.2, 0.0)] * 20 + [(0.2, 0.8)] * 20:
            wheels.step(v, w, 0.1)
            kin.step(v, w, 0.1)
        assert math.hypot(wheels.pose.x - kin.pose.x, wheels.pose.y - kin.pose.y) < 0.05
        assert abs(math.remainder(wheels.pose.yaw - kin.pose.yaw, 2 * math.pi)) < 0.1
    finally:
        pb.disconnect(client)
