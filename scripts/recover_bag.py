#!/usr/bin/env python3
"""Recover a bag that a killed recorder left as DIR.partial: every complete chunk into DIR.

python scripts/recover_bag.py runs/nav/bag.partial     (or runs/nav/bag)
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "src"))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bag", type=Path, help="DIR.partial (or DIR) of the bag")
    args = ap.parse_args(argv)
    from hybridnav_ros.bag import recover

    try:
        path, count = recover(args.bag)
    except (FileNotFoundError, FileExistsError) as exc:
        sys.stderr.write(f"recover_bag.py: {exc}\n")
        return 2
    print(f"recovered {count} messages into {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
