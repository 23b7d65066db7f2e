"""The episode's prisms as PyBullet bodies, for `rayTestBatch` and the wheel backend."""

from __future__ import annotations

import pybullet as pb

from hybridnav.world.scene import Scene, moving_position, shape_row
from hybridnav.world.shapes import ShapeSet

HIDDEN_Z = -50.0  # random obstacles wait here until they appear


def _body(client: int, is_circle: bool, row, height: float) -> int:
    if is_circle:
        shape = pb.createCollisionShape(
            pb.GEOM_CYLINDER, radius=float(row[2]), height=height, physicsClientId=client
        )
        yaw = 0.0
    else:
        shape = pb.createCollisionShape(
            pb.GEOM_BOX,
            halfExtents=[float(row[2]), float(row[3]), height / 2],
            physicsClientId=client,
        )
        yaw = float(row[4])
    q = pb.getQuaternionFromEuler([0, 0, yaw])
    return pb.createMultiBody(
        0,
        shape,
        basePosition=[float(row[0]), float(row[1]), height / 2],
        baseOrientation=q,
        physicsClientId=client,
    )


class BulletScene:
    """Owns a DIRECT PyBullet client; `update(t, appeared)` moves the bodies to time t."""

    def __init__(self, scene: Scene) -> None:
        self.client = pb.connect(pb.DIRECT)
        fixed: ShapeSet = scene.fixed
        for row, h in zip(fixed.circles, fixed.circle_height, strict=True):
            _body(self.client, True, row, float(h))
        for row, h in zip(fixed.boxes, fixed.box_height, strict=True):
            _body(self.client, False, row, float(h))
        self.moving = []
        for ob in scene.world.moving_obstacles:
            is_circle, row = shape_row(ob.shape, *moving_position(ob, 0.0))
            yaw = 0.0 if is_circle else float(row[4])
            q = pb.getQuaternionFromEuler([0, 0, yaw])
            self.moving.append((_body(self.client, is_circle, row, ob.shape.height), ob, q))
        self.random: list[tuple[int, float, list[float], tuple[float, ...]]] = []

    def set_random(self, scene: Scene) -> None:
        """Replace the random obstacles with those of a new episode."""
        for body, *_ in self.random:
            pb.removeBody(body, physicsClientId=self.client)
        self.random = []
        for rb in scene.random:
            body = _body(self.client, rb.is_circle, rb.row, rb.height)
            q = pb.getQuaternionFromEuler([0, 0, 0.0 if rb.is_circle else float(rb.row[4])])
            self.random.append((body, rb.height, [float(rb.row[0]), float(rb.row[1])], q))

    def update(self, t: float, appeared: set[int]) -> None:
        for body, ob, q in self.moving:
            x, y = moving_position(ob, t)
            pb.resetBasePositionAndOrientation(
                body, [x, y, ob.shape.height / 2], q, physicsClientId=self.client
            )
        for i, (body, h, xy, q) in enumerate(self.random):
            z = h / 2 if i in appeared else HIDDEN_Z
            pb.resetBasePositionAndOrientation(
                body, [xy[0], xy[1], z], q, physicsClientId=self.client
            )

    def close(self) -> None:
        if pb.isConnected(self.client):
            pb.disconnect(self.client)
