"""Nodes started by hand, as a ROS user starts them, from a copy of config/hybridnav.yaml
under a namespace: the `/**/NODE` sections reach them, every parameter of the file is the
node's, and a changed value is taken. Real node processes over DDS."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from hybridnav_ros.process_group import ProcessGroup, lease_domain_id, ros_args

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.integration
CHANGED = {"simulator": {"lidar_beams": 270, "world": str(REPO / "worlds/static_4x4.yaml")},
           "planner": {"waypoint_spacing": 0.3}, "collision_monitor": {"horizon": 2.0}}  # fmt: skip


def test_nodes_started_by_hand_take_the_params_file(tmp_path: Path) -> None:
    import rclpy
    from rcl_interfaces.srv import GetParameters
    from rclpy.context import Context
    from rclpy.parameter import parameter_value_to_python

    from hybridnav_ros.waiting import call_service, make_executor

    data = yaml.safe_load((REPO / "config/hybridnav.yaml").read_text())
    for node, values in CHANGED.items():
        data[f"/**/{node}"]["ros__parameters"].update(values)
    mine = tmp_path / "my_params.yaml"
    mine.write_text(yaml.safe_dump(data))
    lease = lease_domain_id()
    group = ProcessGroup(lease.domain_id, tmp_path / "logs")
    ctx = Context()
    rclpy.init(context=ctx, domain_id=lease.domain_id)
    probe = rclpy.create_node("params_probe", context=ctx)
    ex = make_executor(ctx)
    ex.add_node(probe)
    try:
        for node in CHANGED:
            group.start(node, REPO / f"nodes/{node}_node.py",
                        ros_args(None, mine, remaps=["__ns:=/robot9"]))  # fmt: skip
        for node in CHANGED:
            expected = data[f"/**/{node}"]["ros__parameters"]
            client = probe.create_client(GetParameters, f"/robot9/{node}/get_parameters")
            res = call_service(
                probe, client, GetParameters.Request(names=list(expected)), 60, ex, resend_after=5.0
            )
            got = dict(zip(expected, map(parameter_value_to_python, res.values), strict=True))
            assert got == expected, (node, group.children[-1].log_tail())
    finally:
        group.stop_all()
        probe.destroy_node()
        ctx.try_shutdown()
        lease.release()
