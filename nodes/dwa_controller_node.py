#!/usr/bin/env python3
"""Classical local controller: the controller node with the dynamic window approach.

A thin shell, as a Nav2 controller plugin behind the controller server: the same node as
`td3_controller_node.py` (its inputs, sub-goals and pairing, goal approach, goal checker,
yielding's waits, fail-safe stop, accounts), with `controller: dwa`
(`hybridnav.planning.dwa.DwaController`) in place of the trained policy. `launch.py ...
--controller dwa` runs it; it needs no policy file.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import td3_controller_node  # the node this one is (nodes/ is on the path)

PARAMS: dict[str, tuple] = {
    **td3_controller_node.PARAMS,
    "controller": ("dwa", td3_controller_node.PARAMS["controller"][1]),
}


class DwaControllerNode(td3_controller_node.ControllerNode):
    NAME = "dwa_controller"
    TABLE = PARAMS


if __name__ == "__main__":
    sys.exit(td3_controller_node.main(node_class=DwaControllerNode))
