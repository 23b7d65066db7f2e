"""The core's layout is a rule, not a habit: each wing of `src/hybridnav` imports only from
itself and the wings below it, and nothing in the core imports ROS.

A new wing goes into `WINGS` at its place in the order (and its `__init__` says so).
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
CORE = REPO / "src" / "hybridnav"
# lowest first: a module may import its own wing and the ones before it
WINGS = ("records", "world", "task", "planning", "safety", "sim", "learning", "evaluation")
ROS_ROOTS = ("rclpy", "rcl", "rmw", "rosidl", "rosgraph_msgs", "builtin_interfaces", "tf2")


def imported_modules(path: Path) -> list[tuple[int, str]]:
    """Every module a file imports, at any depth (function-local imports count too)."""
    tree = ast.parse(path.read_text(), filename=str(path))
    found: list[tuple[int, str]] = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found += [(node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            found.append((node.lineno, node.module))
            if node.module == "hybridnav":  # `from hybridnav import world`
                found += [(node.lineno, f"hybridnav.{a.name}") for a in node.names]
    return found


def is_ros(module: str) -> bool:
    root = module.split(".")[0]
    return root == "hybridnav_ros" or root.endswith("_msgs") or root in ROS_ROOTS


def layering_violations(core: Path, wings: tuple[str, ...]) -> list[str]:
    """What breaks the rule in the core tree at `core`, one line each (empty when clean)."""
    problems: list[str] = []
    rank = {w: i for i, w in enumerate(wings)}
    for entry in sorted(core.iterdir()):
        if entry.name.startswith((".", "__")):
            continue
        if entry.is_dir() and entry.name not in rank:
            problems.append(f"{entry.name}/: a wing not in WINGS; give it its place in the order")
        elif entry.is_file() and entry.suffix == ".py":
            problems.append(f"{entry.name}: a module outside every wing; move it into one")
    for path in sorted(core.rglob("*.py")):
        rel = path.relative_to(core)
        if len(rel.parts) == 1:
            continue
        wing = rel.parts[0]
        if wing not in rank:
            continue
        for line, module in imported_modules(path):
            where = f"{rel}:{line}"
            if is_ros(module):
                problems.append(f"{where}: the core imports ROS ({module})")
            parts = module.split(".")
            if parts[0] != "hybridnav" or len(parts) < 2:
                continue
            target = parts[1]
            if target not in rank:
                problems.append(f"{where}: imports {module}, which is in no wing")
            elif rank[target] > rank[wing]:
                problems.append(f"{where}: {wing} imports {module} from the higher wing {target}")
    return problems


def test_every_wing_imports_only_downward_and_never_ros() -> None:
    assert layering_violations(CORE, WINGS) == []


def test_every_wing_says_what_it_is() -> None:
    for wing in WINGS:
        doc = ast.get_docstring(ast.parse((CORE / wing / "__init__.py").read_text()))
        assert doc and "Imports" in doc, f"{wing}/__init__.py must say what it is and imports"


@pytest.mark.parametrize(
    ("module", "source", "expected"),
    [
        ("world/bad.py", "from hybridnav.planning.costmap import Costmap\n", "higher wing"),
        ("world/bad.py", "def f():\n    import hybridnav.task.reward\n", "higher wing"),
        ("task/bad.py", "import rclpy\n", "imports ROS"),
        ("task/bad.py", "from geometry_msgs.msg import Twist\n", "imports ROS"),
        ("task/bad.py", "from hybridnav_ros.lockstep import LockstepClient\n", "imports ROS"),
        ("loose.py", "x = 1\n", "outside every wing"),
        ("extra/mod.py", "x = 1\n", "not in WINGS"),
    ],
)
def test_the_checker_catches_each_kind_of_violation(
    tmp_path: Path, module: str, source: str, expected: str
) -> None:
    for wing in ("world", "planning", "task"):
        (tmp_path / wing).mkdir()
        (tmp_path / wing / "__init__.py").write_text('"""A wing."""\n')
    (tmp_path / "world" / "fine.py").write_text("from hybridnav.world.fine import x\n")
    bad = tmp_path / module
    bad.parent.mkdir(exist_ok=True)
    bad.write_text(source)
    problems = layering_violations(tmp_path, ("world", "task", "planning"))
    assert len(problems) == 1 and expected in problems[0], problems


def test_importing_the_whole_core_loads_no_ros() -> None:
    modules = [
        ".".join(("hybridnav", *p.relative_to(CORE).with_suffix("").parts)).removesuffix(
            ".__init__"
        )
        for p in sorted(CORE.rglob("*.py"))
    ]
    code = (
        "import importlib, sys\n"
        f"for m in {modules!r}: importlib.import_module(m)\n"
        "bad = sorted(m for m in sys.modules if m.split('.')[0] in ('rclpy', 'hybridnav_ros'))\n"
        "print(bad)\n"
        "sys.exit(1 if bad else 0)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stdout + out.stderr


def test_no_node_imports_another_node() -> None:
    nodes = {p.stem for p in (REPO / "nodes").glob("*_node.py")}
    for path in sorted((REPO / "nodes").glob("*.py")):
        for line, module in imported_modules(path):
            assert module.split(".")[0] not in nodes, f"nodes/{path.name}:{line} imports {module}"
