#!/usr/bin/env python3
"""hybridnav launcher: starts each node as its own process on a private ROS domain.

    python scripts/launch.py navigate --world W --episodes N --seed S --policy P --planner rrt
    python scripts/launch.py train --algorithm td3 --planner rrt --world W --steps N --out DIR

`train` resumes when DIR holds a checkpoint (`--steps` is the total to reach).
Subcommands that are not built yet say so and exit with status 3; nothing is faked.
"""

from __future__ import annotations

import argparse
import signal
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "src"))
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


def watch(group, main, others_grace: float = 60.0) -> int:
    """Wait for `main` to exit; if another child dies first, say which and stop everyone.
    Ctrl-C is passed to `main` (which saves), then the rest are stopped."""
    try:
        while main.poll() is None:
            dead = next((c for c in group.children if c is not main and c.poll() is not None), None)
            if dead is not None:
                sys.stderr.write(
                    f"launch.py: node '{dead.name}' died with exit code {dead.poll()}; "
                    f"stopping the others. Its log ({dead.log_path}):\n{dead.log_tail(15)}\n"
                )
                main.stop(others_grace)
                return 1
            time.sleep(0.2)
    except KeyboardInterrupt:
        sys.stderr.write(f"launch.py: Ctrl-C: stopping '{main.name}' (it saves first)\n")
        main.stop(others_grace)
        return 130
    return main.poll()


def train_stage(
    args: argparse.Namespace, world: str, steps: int, out: Path, init_from: str | None
) -> int:
    from hybridnav.presets import load_preset
    from hybridnav.process_group import process_group, ros_args

    preset = load_preset(args.preset)
    hybrid = args.planner != "none"
    out.mkdir(parents=True, exist_ok=True)
    with process_group(out / "logs") as group:
        sim_params = {"world": world, "seed": args.seed}
        group.start(
            "simulator",
            REPO / "nodes/simulator_node.py",
            ros_args(sim_params, REPO / "config/simulator.yaml"),
        )
        if hybrid:
            group.start(
                "planner",
                REPO / "nodes/planner_node.py",
                ros_args({"algorithm": args.planner}, REPO / "config/planner.yaml"),
            )
            group.start(
                "subgoal_manager",
                REPO / "nodes/subgoal_manager_node.py",
                ros_args({"lookahead": preset.lookahead}),
            )
            group.start("replanning_monitor", REPO / "nodes/replanning_monitor_node.py", ros_args())
        params = {
            "algorithm": args.algorithm,
            "preset": args.preset,
            "use_subgoals": hybrid,
            "steps": steps,
            "seed": args.seed,
            "out": str(out.resolve()),
            "world": world,
        }
        if init_from:
            params["init_from"] = str(Path(init_from).resolve())
        trainer = group.start(
            "trainer", REPO / "nodes/trainer_node.py", ros_args(params), to_terminal=True
        )
        return watch(group, trainer)


def cmd_train(args: argparse.Namespace) -> int:
    from hybridnav.presets import load_preset

    out = Path(args.out)
    init_from = args.init_from
    if args.transfer:
        t = load_preset(args.preset).transfer
        source = out / "source"
        if not (out / "checkpoint.pt").exists():
            print(f"transfer, stage 1: {t.steps} steps in {t.world} -> {source}", flush=True)
            rc = train_stage(args, str(REPO / t.world), t.steps, source, None)
            if rc != 0:
                return rc
        init_from = str(source / "checkpoint.pt")
        print(f"transfer, stage 2: {args.steps} steps in {args.world} -> {out}", flush=True)
    return train_stage(args, args.world, args.steps, out, init_from)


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
    train.add_argument(
        "--transfer",
        action="store_true",
        help="first train in the preset's source world (static_4x4), then start from those weights",
    )
    train.add_argument("--out", required=True)
    train.set_defaults(func=cmd_train)
    return parser


def main(argv: list[str] | None = None) -> int:
    # Ctrl-C and SIGTERM stop the children cleanly, also when started in the background
    # (where a shell starts us with SIGINT ignored)
    signal.signal(signal.SIGINT, signal.default_int_handler)
    signal.signal(signal.SIGTERM, signal.default_int_handler)
    args = build_parser().parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
