"""Ground truth for bags, plots and the live view: the moving obstacles and the appeared
boxes of an episode (and, in a world of several robots, the robots) as a
`visualization_msgs/MarkerArray` (frame `map`).

Per moving obstacle a CYLINDER or CUBE marker (namespace `moving`, its id in the text of
a label marker beside it); per random box once it has appeared a CUBE or CYLINDER
(namespace `appeared_box`) and a label with its id and the sim time it appeared. The first
array of an episode starts with DELETEALL, so an episode's markers never outlive it. No
navigation node may subscribe to it (a test checks the graph): a robot has no such truth.
"""

from __future__ import annotations

import math

from builtin_interfaces.msg import Time
from visualization_msgs.msg import Marker, MarkerArray

from hybridnav.sim.multi_robot import BODY_HEIGHT
from hybridnav.world.robot import FOOTPRINT_RADIUS
from hybridnav.world.scene import Scene, moving_position, shape_row
from hybridnav_ros.conversions import yaw_quaternion

MOVING_RGBA = (0.9, 0.35, 0.1, 0.9)
BOX_RGBA = (0.15, 0.35, 0.95, 0.9)
ROBOT_RGBA = (0.2, 0.8, 0.3, 0.9)


def shape_marker(ns: str, ident: int, is_circle: bool, row, height: float, rgba, stamp: Time):
    m = Marker(ns=ns, id=ident, action=Marker.ADD)
    m.header.frame_id, m.header.stamp = "map", stamp
    m.type = Marker.CYLINDER if is_circle else Marker.CUBE
    m.pose.position.x, m.pose.position.y, m.pose.position.z = (
        float(row[0]),
        float(row[1]),
        height / 2,
    )
    if is_circle:
        m.scale.x = m.scale.y = 2.0 * float(row[2])
        m.pose.orientation.w = 1.0
    else:
        m.scale.x, m.scale.y = 2.0 * float(row[2]), 2.0 * float(row[3])
        m.pose.orientation = yaw_quaternion(float(row[4]))
    m.scale.z = height
    m.color.r, m.color.g, m.color.b, m.color.a = rgba
    return m


def label_marker(ns: str, ident: int, x: float, y: float, text: str, stamp: Time) -> Marker:
    m = Marker(ns=ns, id=ident, action=Marker.ADD, type=Marker.TEXT_VIEW_FACING, text=text)
    m.header.frame_id, m.header.stamp = "map", stamp
    m.pose.position.x, m.pose.position.y, m.pose.position.z = x, y, 0.8
    m.pose.orientation.w = 1.0
    m.scale.z = 0.2
    m.color.r = m.color.g = m.color.b = m.color.a = 1.0
    return m


def obstacle_markers(
    scene: Scene,
    appeared_at: dict[int, float],
    t: float,
    stamp: Time,
    first: bool,
    robots: list[tuple[str, float, float]] = (),
) -> MarkerArray:
    """The markers at episode time `t` [s]; `first`: the episode's first array. `robots`
    (name, x, y): the robots of a world with several, each an obstacle to the others."""
    out = MarkerArray()
    if first:
        clear = Marker(action=Marker.DELETEALL)
        clear.header.frame_id, clear.header.stamp = "map", stamp
        out.markers.append(clear)
    for k, ob in enumerate(scene.world.moving_obstacles):
        x, y = moving_position(ob, t)
        is_circle, row = shape_row(ob.shape, x, y)
        h = ob.shape.height
        out.markers.append(shape_marker("moving", k, is_circle, row, h, MOVING_RGBA, stamp))
        out.markers.append(label_marker("moving_label", k, x, y, ob.id, stamp))
    for i, when in sorted(appeared_at.items()):
        rb = scene.random[i]
        out.markers.append(
            shape_marker("appeared_box", i, rb.is_circle, rb.row, rb.height, BOX_RGBA, stamp)
        )
        text = f"{rb.obstacle_id} at {when:.1f} s" if math.isfinite(when) else rb.obstacle_id
        x, y = float(rb.row[0]), float(rb.row[1])
        out.markers.append(label_marker("appeared_box_label", i, x, y, text, stamp))
    for k, (name, x, y) in enumerate(robots):
        row = (x, y, FOOTPRINT_RADIUS)
        out.markers.append(shape_marker("robot", k, True, row, BODY_HEIGHT, ROBOT_RGBA, stamp))
        out.markers.append(label_marker("robot_label", k, x, y, name, stamp))
    return out
