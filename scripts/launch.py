#!/usr/bin/env python3
"""hybridnav launcher: starts each node as its own process on a private ROS domain.

    python scripts/launch.py navigate --world W --episodes N --seed S --policy P --planner rrt
    python scripts/launch.py train --algorithm td3 --planner rrt --world W --steps N --out DIR

Subcommands that are not built yet say so and exit with status 3; nothing is faked.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
NOT_BUILT = 3


def not_built(what: str, needs: str) -> int:
    sys.stderr.write(
        f"launch.py: '{what}' is not built yet: it needs {needs}.\n"
        "See the open issues (`issues`) for the plan; nothing was run.\n"
    )
    return NOT_BUILT


def cmd_navigate(args: argparse.Namespace) -> int:
    return not_built(
        "navigate",
        "the TD3 controller node, the planner chain and a trained policy "
        f"({args.policy}); train one with `scripts/launch.py train` once it exists",
    )


def cmd_train(args: argparse.Namespace) -> int:
    return not_built("train", "the trainer node and the TD3/DDPG/SAC agents")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="launch.py", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)

    nav = sub.add_parser("navigate", help="run navigation episodes with a trained policy")
    nav.add_argument("--world", default=str(REPO / "worlds/dynamic_8x8.yaml"))
    nav.add_argument("--episodes", type=int, default=5)
    nav.add_argument("--seed", type=int, default=0)
    nav.add_argument("--policy", default=str(REPO / "models/td3_rrt_default.pt"))
    nav.add_argument("--planner", choices=["rrt", "astar", "prm", "none"], default="rrt")
    nav.add_argument("--realtime", action="store_true")
    nav.add_argument("--record", metavar="DIR")
    nav.add_argument("--summary", metavar="FILE")
    nav.set_defaults(func=cmd_navigate)

    train = sub.add_parser("train", help="train a policy through ROS")
    train.add_argument("--algorithm", choices=["td3", "ddpg", "sac"], default="td3")
    train.add_argument("--planner", choices=["rrt", "none"], default="rrt")
    train.add_argument("--world", default=str(REPO / "worlds/dynamic_8x8.yaml"))
    train.add_argument("--steps", type=int, default=300_000)
    train.add_argument("--seed", type=int, default=0)
    train.add_argument("--preset", choices=["paper", "default", "quick"], default="default")
    train.add_argument("--init-from", metavar="CKPT")
    train.add_argument("--out", required=True)
    train.set_defaults(func=cmd_train)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
