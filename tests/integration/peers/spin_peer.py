"""The `main()` of a test peer: init with its command line, spin its node until Ctrl-C."""

from __future__ import annotations

import contextlib
import sys
from collections.abc import Callable

import rclpy
from rclpy.node import Node


def spin_peer(make: Callable[[], Node]) -> int:
    rclpy.init(args=sys.argv)
    node = make()
    with contextlib.suppress(KeyboardInterrupt):
        rclpy.spin(node)
    return 0
