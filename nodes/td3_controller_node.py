#!/usr/bin/env python3
"""Learned local controller: /scan + /odom + /subgoal -> /cmd_vel, with a trained policy.

The controller server (`hybridnav_ros.controller_server`, where its inputs, pairing, goal
approach, goal checker, fail-safe stop and parameters are described) with `controller:
td3`: the policy file's actor on the observation training built.
"""

from __future__ import annotations

import sys

from hybridnav_ros.controller_server import PARAMS, ControllerNode, main

__all__ = ["PARAMS", "ControllerNode"]

if __name__ == "__main__":
    sys.exit(main())
