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
