#!/usr/bin/env python3
"""Write config/hybridnav.yaml: every node's parameters with their defaults and descriptions.

One parameter file for the whole stack, as Nav2's `nav2_params.yaml`: a section per node,
keyed `/**/NODE` so that it applies under any namespace, each parameter with the default the
node declares and, as a comment, the description `ros2 param describe` shows. The launcher
gives it to every node it starts (then a user's `--params-file`, then its own settings from
the command line), and a node started by hand with it starts as under the launcher:

    python nodes/simulator_node.py --ros-args --params-file config/hybridnav.yaml

The nodes' tables (`PARAMS` in nodes/*_node.py) are the source; tests check that the
committed file is this script's output. Usage: `scripts/make_params_file.py [-o FILE]`.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import sys
import textwrap
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
OUT = REPO / "config" / "hybridnav.yaml"
HEADER = """\
# hybridnav's parameters: every node's, with the defaults the nodes declare (one file for
# the stack, Nav2's nav2_params.yaml habit). Written by scripts/make_params_file.py from the
# nodes' tables: do not edit this one; copy it, change what you need, and pass the copy with
# `launch.py ... --params-file FILE` or `python nodes/NODE_node.py --ros-args --params-file FILE`.
# `/**/NODE` matches the node under any namespace (launch.py --namespace).
"""


def node_tables() -> dict[str, dict[str, tuple]]:
    """Node name -> its parameter table, for every node under nodes/."""
    sys.path.insert(0, str(REPO / "src"))
    tables = {}
    for path in sorted((REPO / "nodes").glob("*_node.py")):
        spec = importlib.util.spec_from_file_location(f"_params_{path.stem}", path)
        assert spec is not None and spec.loader is not None
        module = importlib.util.module_from_spec(spec)
        sys.modules[spec.name] = module  # dataclasses look their module up
        spec.loader.exec_module(module)
        table = getattr(module, "PARAMS", None)
        if table:
            tables[path.stem.removesuffix("_node")] = {**table, **lifecycle_params(module)}
    return tables


def lifecycle_params(module: object) -> dict[str, tuple]:
    """`autostart` for a module whose node is a managed (lifecycle) node."""
    from hybridnav_ros.lifecycle import LIFECYCLE_PARAMS, ManagedNode

    managed = any(
        isinstance(v, type) and issubclass(v, ManagedNode) and v is not ManagedNode
        for v in vars(module).values()
    )
    return LIFECYCLE_PARAMS if managed else {}


def yaml_value(value: object) -> str:
    """A YAML scalar (or flow list) that rcl's parameter parser reads as the same type."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        text = repr(value)
        return text if "." in text or "n" in text else text.replace("e", ".0e", 1)
    if isinstance(value, str):
        return json.dumps(value)  # a double-quoted YAML string
    if isinstance(value, list | tuple):
        return "[" + ", ".join(yaml_value(v) for v in value) + "]"
    raise TypeError(f"no YAML for parameter value {value!r}")


def params_text() -> str:
    lines = [HEADER.rstrip("\n")]
    for node, table in node_tables().items():
        lines += ["", f"/**/{node}:", "  ros__parameters:"]
        for name, entry in table.items():
            default, doc = entry[0], entry[1]
            if len(entry) > 2:
                lo, hi = entry[2]
                doc += f" (from {lo:g}" + ("" if hi >= sys.float_info.max else f" to {hi:g}") + ")"
            for comment in textwrap.wrap(doc, 92):
                lines.append(f"    # {comment}")
            lines.append(f"    {name}: {yaml_value(default)}")
    return "\n".join(lines) + "\n"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-o", "--out", type=Path, default=OUT)
    args = ap.parse_args()
    args.out.write_text(params_text())
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
