"""Point the ROS wheels' CMake exports at this interpreter's headers.

The ros-jazzy wheels were built in a manylinux container and their CMake
export files hard-code that container's Python and numpy include directories
(`/opt/python/cp311-cp311/...`).  Building `msgs/` against them fails until
those paths name this interpreter's include dir and numpy's include dir.
Idempotent: a second run finds nothing to rewrite.
"""

from __future__ import annotations

import re
import sys
import sysconfig
from pathlib import Path

import numpy

BUILD_PREFIX = re.compile(r"/opt/python/cp3\d+-cp3\d+")
PY_INCLUDE = re.compile(r"/opt/python/cp3\d+-cp3\d+/include/python3\.\d+")
NUMPY_INCLUDE = re.compile(
    r"/opt/python/cp3\d+-cp3\d+/lib/python3\.\d+/site-packages/numpy/_core/include"
)


def rewrite(text: str, py_include: str, np_include: str) -> str:
    text = NUMPY_INCLUDE.sub(np_include, text)
    return PY_INCLUDE.sub(py_include, text)


def main(prefix: Path) -> int:
    py_include = sysconfig.get_paths()["include"]
    np_include = numpy.get_include()
    changed = 0
    for path in (prefix / "share").rglob("*.cmake"):
        text = path.read_text(encoding="utf-8", errors="surrogateescape")
        if not BUILD_PREFIX.search(text):
            continue
        new = rewrite(text, py_include, np_include)
        if new != text:
            path.write_text(new, encoding="utf-8", errors="surrogateescape")
            changed += 1
    print(f"fix_ros_cmake: rewrote {changed} CMake file(s) under {prefix / 'share'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path(sys.prefix)))
