#!/usr/bin/env python3
"""Classical local controller: the controller server with the dynamic window approach.

A thin shell, as a Nav2 controller plugin behind the controller server: the same node as
`td3_controller_node.py` (`hybridnav_ros.controller_server`: its inputs, sub-goals and
pairing, goal approach, goal checker, yielding's waits, fail-safe stop, accounts), with
`controller: dwa` (`hybridnav.planning.dwa.DwaController`) in place of the trained
policy. `launch.py ... --controller dwa` runs it; it needs no policy file.
"""

from __future__ import annotations

import sys

from hybridnav_ros import controller_server

PARAMS: dict[str, tuple] = {
    **controller_server.PARAMS,
    "controller": ("dwa", controller_server.PARAMS["controller"][1]),
}


class DwaControllerNode(controller_server.ControllerNode):
    NAME = "dwa_controller"
    TABLE = PARAMS


if __name__ == "__main__":
    sys.exit(controller_server.main(node_class=DwaControllerNode))
