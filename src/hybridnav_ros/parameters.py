"""Node parameters declared from one table (name -> (default, description)), as Nav2 does:
every parameter has a default and a description `ros2 param describe` shows."""

from __future__ import annotations

from rcl_interfaces.msg import ParameterDescriptor
from rclpy.node import Node


def declare_parameters(node: Node, table: dict[str, tuple[object, str]]) -> dict[str, object]:
    """Declare every parameter of `table` on `node`; returns their values."""
    for name, (default, doc) in table.items():
        node.declare_parameter(name, default, ParameterDescriptor(description=doc))
    return {name: node.get_parameter(name).value for name in table}


# the parameters of every node that reads scans with odometry (real drivers' conventions)
SENSOR_PARAMS: dict[str, tuple[object, str]] = {
    "transform_tolerance": (
        0.05,
        "[s] a scan pairs with the odometry (and sub-goal) nearest its stamp within this, "
        "never by equal stamps; at most half a control period (in lockstep a step's scan "
        "must not pair with the step before's odometry)",
    ),
    "scan_qos": (
        "sensor_data",
        "QoS of the scan subscription: sensor_data (best effort, depth 5, as LiDAR drivers "
        "publish and Nav2 subscribes) or reliable (depth 10)",
    ),
}
