"""Robot motion: a kinematic differential drive, and a PyBullet-wheel backend to check it.

The kinematic drive integrates the unicycle exactly over each control period
(constant v, w over the period: an arc). The optional acceleration limit acts on
the wheel rims: each wheel's speed may change by at most `accel * dt` from one
period to the next, after which the period is again integrated exactly.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

from hybridnav.world.robot import WHEEL_ACCEL_LIMIT, WHEEL_RADIUS, WHEEL_SEPARATION


@dataclass
class Pose2:
    x: float
    y: float
    yaw: float


def wrap_angle(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def integrate_arc(p: Pose2, v: float, w: float, dt: float) -> Pose2:
    """Exact pose after moving at constant (v, w) for dt."""
    if abs(w) < 1e-9:
        return Pose2(p.x + v * dt * math.cos(p.yaw), p.y + v * dt * math.sin(p.yaw), p.yaw)
    yaw1 = p.yaw + w * dt
    r = v / w
    return Pose2(
        p.x + r * (math.sin(yaw1) - math.sin(p.yaw)),
        p.y - r * (math.cos(yaw1) - math.cos(p.yaw)),
        wrap_angle(yaw1),
    )


def limit_wheels(
    v: float,
    w: float,
    v_prev: float,
    w_prev: float,
    dt: float,
    accel: float,
    separation: float = WHEEL_SEPARATION,
) -> tuple[float, float]:
    """(v, w) with each wheel-rim speed within accel*dt of its previous value."""
    half = separation / 2
    dl, dr = v - w * half, v + w * half
    pl, pr = v_prev - w_prev * half, v_prev + w_prev * half
    step = accel * dt
    dl = min(max(dl, pl - step), pl + step)
    dr = min(max(dr, pr - step), pr + step)
    return (dl + dr) / 2, (dr - dl) / separation


class Drive(Protocol):
    """What the episode engine needs of a robot motion backend."""

    pose: Pose2
    v: float
    w: float

    def reset(self, pose: Pose2) -> None: ...

    def step(self, v: float, w: float, dt: float) -> None: ...


class KinematicDrive:
    """Exact arcs, optional wheel-rim acceleration limit."""

    def __init__(self, accel_limit: float | None = None) -> None:
        self.accel_limit = accel_limit
        self.pose = Pose2(0.0, 0.0, 0.0)
        self.v = self.w = 0.0

    def reset(self, pose: Pose2) -> None:
        self.pose, self.v, self.w = Pose2(pose.x, pose.y, pose.yaw), 0.0, 0.0

    def step(self, v: float, w: float, dt: float) -> None:
        if self.accel_limit is not None:
            v, w = limit_wheels(v, w, self.v, self.w, dt, self.accel_limit)
        self.pose = integrate_arc(self.pose, v, w, dt)
        self.v, self.w = v, w


class BulletWheelDrive:
    """The URDF on the PyBullet floor, driven by wheel velocity motors (validation only).

    Slower and less exact than `KinematicDrive`; it exists to check that the
    kinematic model matches a robot that rolls on real wheels with friction.
    """

    SUBSTEPS_PER_SECOND = 240

    def __init__(
        self, client: int, urdf: str, accel_limit: float | None = WHEEL_ACCEL_LIMIT
    ) -> None:
        import pybullet as pb

        self.pb, self.client = pb, client
        self.accel_limit = accel_limit
        pb.setGravity(0, 0, -9.81, physicsClientId=client)
        pb.setTimeStep(1.0 / self.SUBSTEPS_PER_SECOND, physicsClientId=client)
        plane = pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=client)
        pb.createMultiBody(0, plane, physicsClientId=client)  # the floor
        self.body = pb.loadURDF(urdf, [0, 0, 0.001], physicsClientId=client)
        names = {
            pb.getJointInfo(self.body, j, physicsClientId=client)[1].decode(): j
            for j in range(pb.getNumJoints(self.body, physicsClientId=client))
        }
        self.left, self.right = names["wheel_left_joint"], names["wheel_right_joint"]
        caster = names["caster_back_joint"]
        pb.changeDynamics(self.body, caster, lateralFriction=0.0, physicsClientId=client)
        for j in (self.left, self.right):
            pb.changeDynamics(self.body, j, lateralFriction=1.5, physicsClientId=client)
        self.pose = Pose2(0.0, 0.0, 0.0)
        self.v = self.w = 0.0

    def reset(self, pose: Pose2) -> None:
        pb = self.pb
        q = pb.getQuaternionFromEuler([0, 0, pose.yaw])
        pb.resetBasePositionAndOrientation(
            self.body, [pose.x, pose.y, 0.001], q, physicsClientId=self.client
        )
        pb.resetBaseVelocity(self.body, [0, 0, 0], [0, 0, 0], physicsClientId=self.client)
        for _ in range(24):  # settle on the floor
            pb.stepSimulation(physicsClientId=self.client)
        self._read()
        self.v = self.w = 0.0

    def _read(self) -> None:
        pos, q = self.pb.getBasePositionAndOrientation(self.body, physicsClientId=self.client)
        yaw = self.pb.getEulerFromQuaternion(q)[2]
        self.pose = Pose2(pos[0], pos[1], yaw)

    def step(self, v: float, w: float, dt: float) -> None:
        pb = self.pb
        if self.accel_limit is not None:
            v, w = limit_wheels(v, w, self.v, self.w, dt, self.accel_limit)
        half = WHEEL_SEPARATION / 2
        for joint, rim in ((self.left, v - w * half), (self.right, v + w * half)):
            pb.setJointMotorControl2(
                self.body,
                joint,
                pb.VELOCITY_CONTROL,
                targetVelocity=rim / WHEEL_RADIUS,
                force=5.0,
                physicsClientId=self.client,
            )
        for _ in range(max(1, round(dt * self.SUBSTEPS_PER_SECOND))):
            pb.stepSimulation(physicsClientId=self.client)
        self._read()
        self.v, self.w = v, w
