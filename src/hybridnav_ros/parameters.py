"""Node parameters declared from one table (name -> (default, description)), as Nav2 does:
every parameter has a default and a description `ros2 param describe` shows.

A parameter is read when the node starts. `ros2 param set` on one is refused with that
reason, unless the node applies it live (`live`: name -> a function that takes the new
value, or raises ValueError saying why not), so a set that reports success has taken
effect."""

from __future__ import annotations

from collections.abc import Callable

from rcl_interfaces.msg import ParameterDescriptor, SetParametersResult
from rclpy.node import Node


def nonnegative(value: object) -> float:
    """A live value that must be a number >= 0 (a timeout, a tolerance)."""
    v = float(value)  # type: ignore[arg-type]
    if not v >= 0:
        raise ValueError(f"expected a number >= 0, got {value}")
    return v


def declare_parameters(
    node: Node,
    table: dict[str, tuple[object, str]],
    live: dict[str, Callable[[object], None]] | None = None,
) -> dict[str, object]:
    """Declare every parameter of `table` on `node`; returns their values. A later change is
    applied through `live`, or refused with the reason."""
    appliers = live or {}
    for name, (default, doc) in table.items():
        how = "applied at once" if name in appliers else "read at start-up"
        node.declare_parameter(name, default, ParameterDescriptor(description=f"{doc} ({how})"))

    def on_set(params) -> SetParametersResult:
        for param in params:
            if param.name not in table:
                continue  # rclpy's own (use_sim_time) and others': not ours to refuse
            apply = appliers.get(param.name)
            if apply is None:
                return SetParametersResult(
                    successful=False,
                    reason=f"{param.name} is read when {node.get_name()} starts: restart the "
                    "node (or the launcher) with the new value",
                )
            try:
                apply(param.value)
            except (TypeError, ValueError) as exc:
                return SetParametersResult(successful=False, reason=f"{param.name}: {exc}")
        return SetParametersResult(successful=True)

    node.add_on_set_parameters_callback(on_set)
    return {name: node.get_parameter(name).value for name in table}


# the parameters of every node that reads scans with odometry (real drivers' conventions)
# the nodes that place scans in the map by TF (hybridnav_ros.tf_buffer)
FRAME_PARAMS: dict[str, tuple[object, str]] = {
    "robot_base_frame": (
        "base_footprint",
        "the robot's frame (REP 105), which the scan's frame_id hangs on in TF",
    ),
}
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
