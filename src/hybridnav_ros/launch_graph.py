"""A launch graph as data, as a launch file writes it: each node's name, executable,
parameters and remaps, in start order (`NodeSpec`). `scripts/launch.py` builds one graph
per command (navigate, evaluate and bringup share theirs, ROS training has its own) and
starts it with `start_graph`; `--print-graph` prints it as YAML instead of starting it.

The parameter files (config/hybridnav.yaml, then the user's) and the log level are the
run's, the same for every node, and go on each node's command line after its remaps."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import yaml

from hybridnav_ros.process_group import NodeProcess, ProcessGroup, ros_args


@dataclass
class NodeSpec:
    name: str  # what the launcher calls it, and its log's name: planner, robot1/planner
    executable: Path  # nodes/NAME_node.py
    params: dict[str, object] = field(default_factory=dict)  # over the parameter files
    remaps: list[str] = field(default_factory=list)  # FROM:=TO, __ns:=/NS first
    to_terminal: bool = False  # its output to our terminal (a progress bar), not a log


def start_graph(
    group: ProcessGroup,
    graph: list[NodeSpec],
    params_files: list[Path],
    log_level: str | None = None,
) -> dict[str, NodeProcess]:
    """Start every node of `graph` in order; the children by name."""
    children = {}
    for spec in graph:
        args = ros_args(spec.params, params_files, remaps=spec.remaps, log_level=log_level)
        children[spec.name] = group.start(
            spec.name, spec.executable, args, to_terminal=spec.to_terminal
        )
    return children


def graph_yaml(graph: list[NodeSpec], params_files: list[Path], log_level: str | None) -> str:
    """The graph as YAML: what a user reads to see what runs, with what."""
    nodes = [{"name": s.name, "executable": str(s.executable), "parameters": dict(s.params),
              "remaps": list(s.remaps)} for s in graph]  # fmt: skip
    doc = {"params_files": [str(f) for f in params_files], "log_level": log_level or "info",
           "nodes": nodes}  # fmt: skip
    return yaml.safe_dump(doc, sort_keys=False)
