"""The `main()` every node shares: init, build, spin until Ctrl-C, shut down cleanly."""

from __future__ import annotations

import sys
from collections.abc import Callable

import rclpy
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

from hybridnav_ros.interrupts import install_interrupt_handlers
from hybridnav_ros.lifecycle import ManagedNode
from hybridnav_ros.waiting import spin


def run_node(
    name: str,
    make: Callable[[], Node],
    argv: list[str] | None = None,
    fatal: tuple[type[Exception], ...] = (ValueError,),
    on_exit: Callable[[Node], None] | None = None,
    spin_node: Callable[[Node], None] | None = None,
) -> int:
    """Exit code 2 with one line naming the problem when `make` raises one of `fatal`.
    `spin_node` replaces `spin`; it then handles SIGINT and SIGTERM itself. rclpy's own
    handlers are never installed: `spin` stops on the KeyboardInterrupt of
    `install_interrupt_handlers`, raised only between dispatches.

    A managed node (`lifecycle.ManagedNode`) with `autostart` is configured and activated
    here, and a configure that fails is the same exit 2 with its reason; without
    `autostart` it waits, unconfigured, for a lifecycle manager (a configure that fails
    then leaves it unconfigured, its reason in its log)."""
    rclpy.init(args=argv, signal_handler_options=SignalHandlerOptions.NO)
    if spin_node is None:
        install_interrupt_handlers()
    node = None
    try:
        node = make()
        if isinstance(node, ManagedNode) and node.autostart:
            node.start()
    except fatal as exc:
        sys.stderr.write(f"{name}: {exc}\n")
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
        return 2
    try:
        (spin_node or spin)(node)
    finally:
        if on_exit is not None:
            on_exit(node)
        node.destroy_node()
        rclpy.try_shutdown()
    return 0
