"""Node parameters declared from one table (name -> (default, description[, (lo, hi)])), as
Nav2 does: every parameter has a default and a description `ros2 param describe` shows,
and a number may carry its range there too (rclpy refuses a value outside it, at start-up
or on a set).

A parameter is read when the node starts, and its descriptor says so (read only, with the
reason in its constraints): `ros2 param set` on it is refused. One the node applies live
(`live`: name -> a function that takes the new value, or raises ValueError saying why not)
is not read only, so a set that reports success has taken effect."""

from __future__ import annotations

import sys
from collections.abc import Callable

from rcl_interfaces.msg import (
    FloatingPointRange,
    IntegerRange,
    ParameterDescriptor,
    SetParametersResult,
)
from rclpy.exceptions import InvalidParameterValueException
from rclpy.node import Node

from hybridnav.planning.obstacle_tracker import TrackerConfig
from hybridnav.planning.scan_age import ScanAge

ANY = sys.float_info.max  # no bound, in a range: (0.0, ANY) is ">= 0"


def nonnegative(value: object) -> float:
    """A live value that must be a number >= 0 (a timeout, a tolerance)."""
    v = float(value)  # type: ignore[arg-type]
    if not v >= 0:
        raise ValueError(f"expected a number >= 0, got {value}")
    return v


def descriptor(node: Node, name: str, entry: tuple, live: bool) -> ParameterDescriptor:
    default, doc = entry[0], entry[1]
    how = "applied at once" if live else "read at start-up"
    d = ParameterDescriptor(description=f"{doc} ({how})", read_only=not live)
    if not live:
        d.additional_constraints = (
            f"read when {node.get_name()} starts: restart the node (or the launcher) with the "
            "new value"
        )
    if len(entry) > 2:
        lo, hi = entry[2]
        if isinstance(default, bool) or not isinstance(default, int | float):
            raise TypeError(f"parameter {name}: a range needs a number, not {default!r}")
        if isinstance(default, int):
            hi = min(int(hi), 2**63 - 1)
            d.integer_range = [IntegerRange(from_value=int(lo), to_value=hi, step=0)]
        else:
            d.floating_point_range = [
                FloatingPointRange(from_value=float(lo), to_value=float(hi), step=0.0)
            ]
    return d


def declare_parameters(
    node: Node,
    table: dict[str, tuple],
    live: dict[str, Callable[[object], None]] | None = None,
) -> dict[str, object]:
    """Declare every parameter of `table` on `node`; returns their values. A value outside
    its range raises ValueError naming the parameter, the value and the range. A later
    change is applied through `live`."""
    appliers = live or {}
    for name, entry in table.items():
        d = descriptor(node, name, entry, name in appliers)
        try:
            node.declare_parameter(name, entry[0], d)
        except InvalidParameterValueException as exc:
            lo, hi = entry[2]
            raise ValueError(
                f"parameter {name}: not in [{lo}, {'inf' if hi == ANY else hi}] ({exc})"
            ) from None

    def on_set(params) -> SetParametersResult:
        for param in params:
            apply = appliers.get(param.name)
            if apply is None:
                continue  # rclpy's own (use_sim_time) and others'; ours are read only
            try:
                apply(param.value)
            except (TypeError, ValueError) as exc:
                return SetParametersResult(successful=False, reason=f"{param.name}: {exc}")
        return SetParametersResult(successful=True)

    node.add_on_set_parameters_callback(on_set)
    return {name: node.get_parameter(name).value for name in table}


# the parameters of every node that reads scans with odometry (real drivers' conventions)
# the nodes that track movers from the scans (hybridnav.planning.obstacle_tracker)
TRACKER_PARAMS: dict[str, tuple] = {
    "track_map_margin": (
        TrackerConfig.map_margin,
        "[m] a small scan cluster whose points lie this near /map's walls (median) is the map "
        "seen again, never a mover (a piece of wall seen between occlusions seems to slide as "
        "the robot drives by); 0: movers from the scan alone",
        (0.0, 1.0),
    ),
    "track_cut_map": (
        TrackerConfig.cut_map,
        "true: scan points within track_map_margin of /map's walls are cut out before the scan "
        "is split into clusters, so a walker beside a wall or a table is a cluster of its own; "
        "false: a cluster is judged whole, by its median",
    ),
    "track_min_speed_with_map": (
        TrackerConfig.min_speed_with_map,
        f"[m/s] once /map is in, the least speed of a moving track (before: "
        f"{TrackerConfig.min_speed}; still shapes seen from a moving robot seem to move, "
        "mostly the map's own, which it cuts out)",
        (0.0, 1.0),
    ),
    "track_max_extent_with_map": (
        TrackerConfig.max_extent_with_map,
        f"[m] once /map is in and its walls are cut out (track_cut_map), the widest scan "
        f"cluster that may be a mover (without the map: {TrackerConfig.max_extent}); 0.9 also "
        "follows a cart seen along its side, and two walkers side by side as one",
        (0.0, 5.0),
    ),
    "scan_max_lag": (
        ScanAge.max_lag,
        "odometry messages a scan may be older than its stamp says (a driver that stamps on "
        "arrival): each scan is placed from the one of these that fits /map's walls best "
        "(hybridnav.planning.scan_age; until /map is in, and with 0, from the odometry of "
        "its stamp)",
        (0, 10),
    ),
}


def tracker_config(p: dict[str, object]) -> TrackerConfig:
    """The tracker of a node's TRACKER_PARAMS values."""
    return TrackerConfig(
        map_margin=float(p["track_map_margin"]),  # type: ignore[arg-type]
        cut_map=bool(p["track_cut_map"]),
        min_speed_with_map=float(p["track_min_speed_with_map"]),  # type: ignore[arg-type]
        max_extent_with_map=float(p["track_max_extent_with_map"]),  # type: ignore[arg-type]
    )


# the nodes that place scans in the map by TF (hybridnav_ros.tf_buffer)
FRAME_PARAMS: dict[str, tuple] = {
    "robot_base_frame": (
        "base_footprint",
        "the robot's frame (REP 105), which the scan's frame_id hangs on in TF",
    ),
}
SENSOR_PARAMS: dict[str, tuple] = {
    "transform_tolerance": (
        0.05,
        "[s] a scan pairs with the odometry (and sub-goal) nearest its stamp within this, "
        "never by equal stamps; at most half a control period (in lockstep a step's scan "
        "must not pair with the step before's odometry)",
        (0.0, 1.0),
    ),
    "scan_qos": (
        "sensor_data",
        "QoS of the scan subscription: sensor_data (best effort, depth 5, as LiDAR drivers "
        "publish and Nav2 subscribes) or reliable (depth 10)",
    ),
}
