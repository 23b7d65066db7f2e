#!/usr/bin/env python3
"""hybridnav launcher: starts each node as its own process on a private ROS domain.

    python scripts/launch.py navigate --world W --episodes N --seed S --policy P --planner rrt
    python scripts/launch.py train --algorithm td3 --planner rrt --world W --steps N --out DIR

    python scripts/launch.py evaluate --policy P --planner rrt --scenarios 100 --jobs 2 --out DIR

`train` resumes when DIR holds a checkpoint (`--steps` is the total to reach).
"""

from __future__ import annotations

import argparse
import sys
import time
from contextlib import contextmanager
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
# the shipped default (models/README.md): TD3 + RRT trained across generated worlds
DEFAULT_POLICY = "models/td3_rrt_worlds.pt"
SAFETY = {
    "choices": ["off", "monitor"],
    "default": "monitor",
    "help": "monitor: nodes/collision_monitor_node.py checks every command (default); "
    "off: the controller drives alone",
}
GOAL_APPROACH = {
    "type": float,
    "default": 0.5,
    "metavar": "M",
    "help": "within M metres of the final goal a go-to-goal law replaces the policy "
    "(hybridnav.task.goal_approach; default 0.5); 0: the policy alone",
}
STALL_WINDOW = {
    "type": int,
    "default": 10,
    "metavar": "N",
    "help": "a controller all but stopped (below 0.05 m/s, waits apart) for N commands gets "
    "the goal approach's law on its sub-goal for 20 (hybridnav.task.stall_recovery; "
    "default 10); 0: the controller alone",
}


def reverse_speed(text: str) -> float:
    """--reverse V: a speed in [0, 0.5] m/s."""
    v = float(text)
    if not 0.0 <= v <= 0.5:
        raise argparse.ArgumentTypeError(f"expected a speed in [0, 0.5] m/s, got {text}")
    return v


REVERSE = {
    "type": reverse_speed,
    "default": 0.1,
    "metavar": "V",
    "help": "let the collision monitor back the robot up at up to V m/s (the simulator's "
    "/cmd_vel box then starts at -V; the policy itself never reverses); default 0.1; 0: "
    "v >= 0 as in design section 4",
}
# the controller's goal checker in `navigate` and `evaluate`: the simulator's 0.2 m, any speed
EXPERIMENT_CHECKER = {"xy_goal_tolerance": 0.2, "trans_stopped_velocity": 1e9,
                      "rot_stopped_velocity": 1e9}  # fmt: skip
LOCALIZED_GOAL_TOLERANCE = 0.1  # [m] the same with --localizer (see navigation_nodes)
YIELD_ROOM = 0.8  # [m] a meeting this near a wall is waited for (the sub-goal manager's yield_room)
YIELD_REFUGE = 1.0  # [m] a robot in a mover's way steps aside this far at most (yield_refuge)
YIELD = {
    "dest": "yield_horizon",
    "type": float,
    "default": 6.0,
    "metavar": "S",
    "help": "wait (a zero twist) while going on along the plan would meet a tracked mover "
    f"within S seconds in a passage too narrow to share (a wall within {YIELD_ROOM} m of the "
    "meeting point; hybridnav.planning.yielding); default 6; 0: never",
}
MONITOR_SET = {
    "action": "append",
    "default": [],
    "metavar": "KEY=VALUE",
    "help": "set a parameter of the collision monitor (config/hybridnav.yaml, "
    "/**/collision_monitor), e.g. "
    "turn_back_ttc=1.0; repeatable",
}
SUBGOAL_SET = {
    "action": "append",
    "default": [],
    "metavar": "KEY=VALUE",
    "help": "set a parameter of the sub-goal manager (nodes/subgoal_manager_node.py), e.g. "
    "mover_horizon=2.0; repeatable",
}


def remap(text: str) -> str:
    src, sep, dst = text.partition(":=")
    if not sep or not src.strip("/") or not dst.strip("/") or " " in text:
        raise argparse.ArgumentTypeError(f"{text!r}: expected FROM:=TO (e.g. scan:=base_scan)")
    return text


REMAP = {
    "action": "append",
    "default": [],
    "type": remap,
    "metavar": "FROM:=TO",
    "help": "remap a topic of the navigation nodes (not of the simulator), as ROS's -r does, "
    "e.g. scan:=scan_filtered to read another LiDAR topic; repeatable",
}
sys.path.insert(0, str(REPO / "src"))


def namespace(args: argparse.Namespace) -> str:
    """`--namespace` as a ROS namespace: "/" or "/NS"."""
    ns = (getattr(args, "namespace", "") or "").strip("/")
    if ns and not all(part.isidentifier() for part in ns.split("/")):
        raise SystemExit(f"launch.py: --namespace {ns!r}: expected names like robot1 or a/b")
    return "/" + ns


def stack_topic(args: argparse.Namespace, name: str) -> str:
    """The name, relative to `--namespace`, the navigation nodes use for topic `name` (after
    `--remap`): what the launcher's node, in the same namespace, counts readers of."""
    for pair in getattr(args, "remap", []):
        src, _, dst = pair.partition(":=")
        if src.strip("/") == name.strip("/"):
            return dst.strip("/")
    return name.strip("/")


SIM_SET = {
    "action": "append",
    "default": [],
    "metavar": "KEY=VALUE",
    "help": "set a parameter of the simulator (config/hybridnav.yaml, /**/simulator), e.g. "
    "odom_origin_x=1.5 "
    "or publish_map_to_odom=false (a localiser owns map -> odom); repeatable",
}


def sim_params(pairs: list[str]) -> dict[str, object]:
    """--sim-set KEY=VALUE pairs: numbers as written, true / false as booleans."""
    flags = {"true": True, "false": False}
    out: dict[str, object] = {}
    numbers = []
    for pair in pairs:
        key, _, value = pair.partition("=")
        if key and value.lower() in flags:
            out[key] = flags[value.lower()]
        else:
            numbers.append(pair)
    return {**out, **number_params(numbers, "--sim-set")}


def number_params(pairs: list[str], flag: str = "--monitor-set") -> dict[str, str]:
    """`flag` KEY=VALUE pairs, checked to be numbers (every parameter they may set is one)
    and passed as written: 1.0 for a float parameter, 10 for an integer one."""
    out = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        try:
            float(value)
        except ValueError:
            sep = ""
        if not sep or not key:
            raise SystemExit(f"launch.py: {flag} {pair!r}: expected KEY=NUMBER")
        out[key] = value
    return out


def world_mix(pairs: list[str]) -> list[tuple[str, float]]:
    """`--mix WORLD=SHARE` pairs as [(world file, share)], each file checked to exist."""
    out = []
    for pair in pairs:
        world, _, share = pair.rpartition("=")
        try:
            value = float(share)
        except ValueError:
            world = ""
        if not world:
            raise SystemExit(
                f"launch.py: --mix {pair!r}: expected WORLD_FILE=SHARE (0 < SHARE < 1)"
            )
        if not Path(world).is_file():
            raise SystemExit(f"launch.py: --mix {pair!r}: no world file {world}")
        out.append((world, value))
    return out


class ChildDiedError(RuntimeError):
    pass


def versions() -> dict[str, str]:
    from importlib.metadata import PackageNotFoundError, version

    out = {"python": sys.version.split()[0]}
    for pkg in ("torch", "ompl", "pybullet", "numpy", "ros-jazzy-rclpy"):
        try:
            out[pkg] = version(pkg)
        except PackageNotFoundError:
            out[pkg] = "missing"
    from hybridnav.records.provenance import git_commit

    out["hybridnav_commit"] = git_commit()
    return out


def print_summary(records: list[dict]) -> dict:
    import numpy as np

    from hybridnav.evaluation.failure_analysis import failure_table
    from hybridnav.evaluation.outcome_rates import outcome_rates

    intervals = outcome_rates([r["outcome"] for r in records])
    out: dict = {k: v["rate"] for k, v in intervals.items()}  # success, collision, timeout
    out["intervals"] = intervals
    keys = ("steps", "path_length", "planning_time_total", "computation_time", "replans",
            "smoothness", "min_clearance", "cumulative_reward")  # fmt: skip
    print(f"\n{'metric':<22}{'mean':>12}{'std':>12}")
    for k, v in out["intervals"].items():
        print(f"{k + ' rate':<22}{v['rate']:>12.2f}   95% [{v['low']:.2f}, {v['high']:.2f}]")
    for k in keys:
        vals = np.array([r[k] for r in records if r[k] is not None], float)
        if len(vals):
            out[k] = {"mean": float(vals.mean()), "std": float(vals.std())}
            print(f"{k:<22}{vals.mean():>12.3f}{vals.std():>12.3f}")
    out["goal_checker"] = goal_checker_agreement(records)
    out["failures"] = failure_table([r.get("failure") for r in records])
    print_failures(out["failures"])
    out["safety"] = safety_account(records)
    waits, steps = sum(r.get("waits", 0) for r in records), sum(r["steps"] for r in records)
    out["waits"] = {"steps": waits, "share": waits / max(steps, 1)}
    if waits:
        print(f"yielding to movers: waited {waits} of {steps} control steps "
              f"({100 * waits / max(steps, 1):.1f}%)")  # fmt: skip
    return out


def goal_checker_agreement(records: list[dict]) -> dict:
    """Do the goal checker (the controller's, whose verdict the navigator reports) and the
    simulator's ground truth agree? An episode agrees when both say arrived (SUCCESS and
    SUCCEEDED) or neither does. With --localizer the goal checker aims inside the
    simulator's 0.2 m, so an arriving episode is mostly ended by the simulator first (the
    navigator then aborts with its SUCCESS): those are counted apart, as `first`."""
    first = [r["episode"] for r in records if r["outcome"] == "SUCCESS"
             and r.get("navigator_message", "").endswith("ended the episode: SUCCESS")]  # fmt: skip
    disagree = [r["episode"] for r in records if r["episode"] not in first
                and (r["outcome"] == "SUCCESS") != (r.get("navigator") == "SUCCEEDED")]  # fmt: skip
    ahead = f"; the simulator ended {len(first)} arriving first" if first else ""
    apart = f"; not episodes {disagree}" if disagree else ""
    print(f"goal checker and simulator: {len(records) - len(disagree)} of {len(records)} "
          f"episodes agree{ahead}{apart}")  # fmt: skip
    out: dict = {"episodes": len(records), "disagree": disagree}
    return {**out, "simulator_first": first} if first else out


def safety_account(records: list[dict]) -> dict | None:
    """What the collision monitor did over all episodes (None: it did not run)."""
    checked = sum(r["safety_commands"] for r in records)
    if not checked:
        print("safety monitor: off")
        return None
    acc = {k: sum(r[f"safety_{k}"] for r in records) for k in
           ("commands", "changed", "slowed", "steered", "stopped")}  # fmt: skip
    acc["changed_share"] = acc["changed"] / checked
    print(f"safety monitor: changed {acc['changed']} of {checked} commands "
          f"({100 * acc['changed_share']:.1f}%): slowed {acc['slowed']}, steered "
          f"{acc['steered']}, stopped {acc['stopped']}")  # fmt: skip
    return acc


def print_failures(table: dict) -> None:
    """Collisions by what was hit and from where; timeouts by kind."""
    if table["collisions"]:
        sectors = ("front", "side", "rear")
        print(f"\n{'collision with':<22}" + "".join(f"{s:>8}" for s in sectors))
        for kind, row in sorted(table["collisions"].items()):
            print(f"{kind:<22}" + "".join(f"{row.get(s, 0):>8}" for s in sectors))
    if table["timeouts"]:
        print("timeouts: " + ", ".join(f"{k} {v}" for k, v in sorted(table["timeouts"].items())))


def died(child) -> str:
    """One report of a dead child: its name, exit code and the tail of its log."""
    return (
        f"node '{child.name}' died with exit code {child.poll()}; the end of its log "
        f"({child.log_path}):\n{child.log_tail(15)}"
    )


@contextmanager
def domain_group(log_dir: Path, domain_id: int | None, ns: str = "/", discovery: str = "LOCALHOST"):
    """The run's process group on `--domain-id` (or a leased free one; with a namespace `ns`
    shared with runs in other namespaces), the domain printed so that a user can attach
    their own nodes and tools."""
    from hybridnav_ros.process_group import process_group

    exact = domain_id is not None
    with process_group(log_dir, domain_id, exact=exact, namespace=ns,
                       discovery=discovery) as group:  # fmt: skip
        print(
            f"domain: ROS_DOMAIN_ID={group.domain_id} (attach with ROS_DOMAIN_ID="
            f"{group.domain_id} ROS_AUTOMATIC_DISCOVERY_RANGE={discovery})",
            flush=True,
        )
        yield group


def report_bag(path: Path, code: int | None) -> None:
    """Say where the bag is; if the recorder died before closing it, recover its chunks."""
    from hybridnav_ros.bag import recover

    if path.is_dir():
        print(f"bag: {path} (recorder exit code {code})")
        return
    partial = path.with_name(path.name + ".partial")
    if not partial.is_dir():
        sys.stderr.write(
            f"launch.py: no bag at {path}: the recorder (exit code {code}) wrote none\n"
        )
        return
    try:
        _, count = recover(partial)
    except (FileNotFoundError, FileExistsError, KeyError) as exc:
        sys.stderr.write(f"launch.py: the recorder (exit code {code}) left {partial}: {exc}\n")
        return
    print(f"bag: {path} recovered from {partial} ({count} messages; recorder exit code {code})")


def chain_readers(args: argparse.Namespace, recording: bool) -> dict[str, int]:
    """How many subscriptions (at least) of /navigation/goal and of the scan the graph that
    `start_stack` starts has, by topic: the controller, the re-planning monitor and sub-goal
    manager (hybrid), the collision monitor (guarded), the recorder (of the simulator's
    /scan, which `--remap scan:=X` leaves to whoever relays it to X)."""
    hybrid, guarded = args.planner != "none", args.safety == "monitor"
    readers = {"navigation/goal": 1 + 2 * hybrid + guarded + recording}
    readers[stack_topic(args, "scan")] = 1 + hybrid + guarded
    readers["scan"] = readers.get("scan", 0) + recording
    return readers


def wait_recording(node, matching, recorded: set[str], executor, timeout: float = 10.0) -> None:
    """Until the recorder has matched every publisher of `recorded` this node sees (else
    their first messages would be missing from the bag); after `timeout` s, go on and
    say which it has not (a publisher whose QoS its subscription cannot take)."""
    end = time.monotonic() + timeout
    while (left := matching.unmatched(recorded)) and time.monotonic() < end:
        executor.spin_once(timeout_sec=0.02)
    if left:
        sys.stderr.write(
            f"launch.py: after {timeout:g} s the recorder has not matched every publisher of "
            f"{', '.join(left)}; the bag may lack their first messages\n"
        )


NODES = REPO / "nodes"
PARAMS_FILE = REPO / "config/hybridnav.yaml"  # every node's defaults (make_params_file.py)


def params_files(args: argparse.Namespace) -> list[Path]:
    """config/hybridnav.yaml, then the user's `--params-file`s (a later one wins)."""
    return [PARAMS_FILE, *(Path(f).resolve() for f in getattr(args, "params_file", []))]


def frame_ids(ns: str) -> dict[str, str]:
    """Under a namespace the robot's frames take it as a prefix (`robot1/odom`,
    `robot1/base_footprint`, `robot1/base_scan`), as multi-robot TF trees do; `map` is
    shared. At the root: the simulator's own defaults."""
    prefix = ns.strip("/")
    if not prefix:
        return {}
    return {"odom_frame": f"{prefix}/odom", "robot_base_frame": f"{prefix}/base_footprint",
            "scan_frame": f"{prefix}/base_scan"}  # fmt: skip


def recorded_names(node, args: argparse.Namespace) -> set[str]:
    """The full names the recorder subscribes to: `bag.TOPICS` through the stack's namespace
    remaps (/tf, /tf_static and /clock become the namespace's), resolved in the launcher's
    namespace, which is the recorder's."""
    from hybridnav_ros.bag import TOPICS
    from hybridnav_ros.process_group import namespace_remaps

    rules = dict(r.split(":=", 1) for r in namespace_remaps(namespace(args))
                 if not r.startswith("__"))  # fmt: skip
    return {node.resolve_topic_name(rules.get(t, t)) for t, _, _ in TOPICS}


# the managed nodes in the order they are brought up: a node is activated after those it
# asks (the planner before the monitor, the navigator, which accepts goals, last)
MANAGED_ORDER = ("localizer", "planner", "replanning_monitor", "subgoal_manager", "td3_controller",
                 "dwa_controller", "collision_monitor", "navigator")  # fmt: skip


def bring_up(node, group, executor, alive) -> None:
    """The lifecycle manager's part: configure, then activate, the group's managed nodes (a
    node already active, having started itself, is only asked its state)."""
    from hybridnav_ros.lifecycle_manager import LifecycleError, LifecycleManager

    children = {c.name: c for c in group.children}
    # by MANAGED_ORDER, each step over every robot (robot1/planner, robot2/planner, ...)
    rank = {name: k for k, name in enumerate(MANAGED_ORDER)}
    managed = sorted((n for n in children if n.rpartition("/")[2] in rank),
                     key=lambda n: (rank[n.rpartition("/")[2]], n))  # fmt: skip
    try:
        LifecycleManager(node, managed, executor).startup(60.0, alive)
    except LifecycleError as exc:
        child = children[exc.node]
        raise RuntimeError(
            f"node '{exc.node}' failed to {exc.transition}; the end of its log "
            f"({child.log_path}):\n{child.log_tail(15)}"
        ) from None


def robot_names(args: argparse.Namespace) -> list[str]:
    """The robots' names in one simulator: "" for the one robot, robot1, robot2, ... for
    `--robots N` (the simulator's `robot_prefix`)."""
    n = getattr(args, "robots", 1)
    return [""] if n == 1 else [f"robot{i + 1}" for i in range(n)]


def robot_namespace(args: argparse.Namespace, robot: str) -> str:
    """A robot's stack's namespace: `--namespace`, and the robot's name under it."""
    ns = namespace(args).rstrip("/")
    return f"{ns}/{robot}" if robot else ns or "/"


def stack_graph(args: argparse.Namespace, policy, bringup: bool = False) -> list:
    """The navigation graph of `navigate` and `evaluate` (or, with `bringup`, of `bringup`:
    a free-running simulator in real time, the navigator, the goal checker's stop) as data,
    in start order. The managed nodes get `autostart:=false`: the launcher brings them up
    in order (`bring_up`). With `--robots N` one simulator holds the N robots and each
    robot's stack runs under its own namespace (robot1/, robot2/: its nodes' logs too), on
    the one /clock."""
    from hybridnav_ros.launch_graph import NodeSpec
    from hybridnav_ros.process_group import namespace_remaps

    every = namespace_remaps(namespace(args))  # the simulator's and recorder's
    realtime = bringup or args.realtime
    clock = sim_clock(args, realtime)
    viewers_clock = always_sim_clock(args, realtime)
    sim = {"world": args.world, "seed": args.seed, "mode": "realtime" if realtime else "lockstep",
           "min_linear": -args.reverse or 0.0}  # fmt: skip
    if getattr(args, "map", None):
        sim["map"] = str(Path(args.map).resolve())
    sim["publish_goal"] = False  # goals come from the navigator
    if bringup:
        sim.update({"real_time_factor": args.rate, "end_episodes": False})
    stamped = {"enable_stamped_cmd_vel": bool(getattr(args, "stamped_cmd_vel", False))}
    sim.update(stamped)
    robots = robot_names(args)
    if len(robots) > 1:  # the simulator names each robot's topics and frames
        sim.update({"robots": len(robots), "pair_mode": args.pair})
    else:
        sim.update(frame_ids(namespace(args)))
    sim.update(sim_params(getattr(args, "sim_set", [])))
    if getattr(args, "localizer", False):
        sim["publish_map_to_odom"] = False  # the localiser owns it
    graph = [] if external_robot(args) else [
        NodeSpec("simulator", NODES / "simulator_node.py", sim, every)]  # fmt: skip
    for robot in robots:
        ns = robot_namespace(args, robot)
        # one robot: its own clock under --namespace; several: the simulator's one /clock
        remaps = namespace_remaps(ns, own_clock=not robot) + list(getattr(args, "remap", []))
        frames = frame_ids(robot or namespace(args))
        nodes = navigation_nodes(args, policy, frames, realtime, bringup, stamped, clock)
        for name, params in nodes:
            params = {**params, "autostart": False}  # every one is managed
            prefix = f"{robot}/" if robot else ""
            graph.append(NodeSpec(prefix + name, NODES / f"{name}_node.py", params, remaps))
    if args.foxglove is not None:
        params = {"port": args.foxglove, "use_sim_time": viewers_clock, **stamped}
        graph.append(NodeSpec("foxglove_bridge", NODES / "foxglove_bridge_node.py", params, every))
    if args.record:
        params = {"output": str(Path(args.record).resolve()),
                  "use_sim_time": viewers_clock, **stamped}  # fmt: skip
        graph.append(NodeSpec("recorder", NODES / "recorder_node.py", params, every))
    return graph


def print_graph(args: argparse.Namespace, graph: list) -> int:
    """`--print-graph`: the graph as YAML on stdout, nothing started."""
    from hybridnav_ros.launch_graph import graph_yaml

    print(graph_yaml(graph, params_files(args), getattr(args, "log_level", None)), end="")
    return 0


def start_stack(group, args: argparse.Namespace, policy, bringup: bool = False):
    """Start `stack_graph`; returns the recorder's child, or None."""
    from hybridnav_ros.launch_graph import start_graph

    children = start_graph(group, stack_graph(args, policy, bringup), params_files(args),
                           getattr(args, "log_level", None))  # fmt: skip
    if args.foxglove is not None:
        print(f"live view: Foxglove, Open connection, ws://127.0.0.1:{args.foxglove}, "
              f"layout {REPO / 'config/foxglove_layout.json'}", flush=True)  # fmt: skip
    return children.get("recorder")


def external_robot(args: argparse.Namespace) -> bool:
    """`bringup --no-simulator`: the robot, its map and its clock are someone else's."""
    return not getattr(args, "simulator", True)


def sim_clock(args: argparse.Namespace, realtime: bool) -> bool:
    """Whether the navigation nodes run on /clock. In lockstep every message carries its
    stamp and the simulator waits for each command: only realtime needs /clock (and the
    controller's stale-input watchdog). Without our simulator: `--use-sim-time` (a
    simulator of yours publishes /clock) or the wall clock (a physical robot)."""
    if external_robot(args):
        return bool(args.use_sim_time)
    return bool(realtime)


def always_sim_clock(args: argparse.Namespace, realtime: bool) -> bool:
    """Whether the nodes that age or stamp by /clock even in lockstep (the collision
    monitor's fail-safe stop, the recorder, the live view) run on it: whenever our
    simulator runs, else as `sim_clock` says."""
    return sim_clock(args, realtime) or not external_robot(args)


def navigation_nodes(
    args: argparse.Namespace, policy, frames: dict, realtime: bool, bringup: bool,
    stamped: dict, clock: bool,
) -> list[tuple[str, dict]]:  # fmt: skip
    """One robot's navigation nodes and their parameters, in start order; `clock`: on
    /clock (`use_sim_time`)."""
    hybrid = args.planner != "none"
    lookahead = float(policy.meta.get("preset", {}).get("lookahead", 1.5))
    sim_time = {"use_sim_time": clock}
    base = {"robot_base_frame": frames["robot_base_frame"]} if frames else {}
    nodes: list[tuple[str, dict]] = []
    if getattr(args, "localizer", False):
        origin = sim_params(getattr(args, "sim_set", []))
        initial = [float(origin.get(f"odom_origin_{k}", 0.0)) for k in ("x", "y", "yaw")]  # type: ignore[arg-type]
        nodes.append(("localizer", {"initial_map_to_odom": initial, **sim_time, **base}))
    if hybrid:
        nodes.append(("planner", {"algorithm": args.planner, **sim_time}))
        nodes.append(("subgoal_manager", {
            "lookahead": lookahead,
            "wait_for_monitor": True,
            "yield_horizon": args.yield_horizon,
            "yield_room": YIELD_ROOM,
            "yield_refuge": YIELD_REFUGE,
            **sim_time,
            **base,
            **number_params(args.subgoal_set, "--subgoal-set"),
        }))  # fmt: skip
        nodes.append(("replanning_monitor", {**sim_time, **base}))
    guarded = args.safety == "monitor"
    # the experiments' goal checker judges as the simulator does: 0.2 m, at any speed
    checker = {"xy_goal_tolerance": args.xy_goal_tolerance} if bringup else EXPERIMENT_CHECKER
    if getattr(args, "localizer", False) and not bringup:
        # its map pose is a few cm off the truth the simulator judges by: the stack aims
        # inside the 0.2 m, or it would stop short of it about every other time
        checker = {**checker, "xy_goal_tolerance": LOCALIZED_GOAL_TOLERANCE}
    nodes.append((f"{args.controller}_controller", {  # td3 or dwa
        "policy": str(Path(args.policy).resolve()), "use_subgoals": hybrid,
        "watchdog": bool(realtime), **sim_time,
        "cmd_topic": "cmd_vel_nav" if guarded else "cmd_vel",
        "goal_approach": args.goal_approach, "stall_window": args.stall_window,
        "publish_stop": bool(realtime),
        **checker, **stamped,
    }))  # fmt: skip
    if guarded:
        # sim time in lockstep too: its fail-safe stop ages the sources by /clock
        nodes.append(("collision_monitor", {
            "use_sim_time": always_sim_clock(args, realtime),
            "lockstep": not realtime,
            "min_linear": -args.reverse or 0.0,
            **stamped,
            **base,
            **number_params(args.monitor_set),
        }))  # fmt: skip
    nodes.append(("navigator", sim_time))
    return nodes


def checked_policy(args: argparse.Namespace, command: str):
    """The run's policy, or None after one line saying why not (a bad policy file, or a
    --record directory that exists)."""
    from hybridnav.learning.agents.checkpoint import CheckpointError
    from hybridnav.learning.policy import load_policy

    try:
        policy = load_policy(args.policy)
    except CheckpointError as e:
        sys.stderr.write(f"launch.py {command}: {e}\n")
        return None
    if args.record and Path(args.record).exists():
        sys.stderr.write(f"launch.py {command}: {args.record} exists; choose another --record\n")
        return None
    if getattr(args, "robots", 1) > 1 and (args.record or args.foxglove is not None):
        sys.stderr.write(f"launch.py {command}: --record and --foxglove take one robot's "
                         "topics; not with --robots 2\n")  # fmt: skip
        return None
    return policy


STOPS = (KeyboardInterrupt, TimeoutError, RuntimeError)  # what ends a run early


def report_stop(exc: BaseException) -> int:
    """One line on why a run stopped early (a child died, Ctrl-C, a timeout); its exit code."""
    if isinstance(exc, KeyboardInterrupt):
        sys.stderr.write("launch.py: Ctrl-C: stopping every node\n")
        return 130
    more = "\nstopping the others" if isinstance(exc, ChildDiedError) else ""
    sys.stderr.write(f"launch.py: {exc}{more}\n")
    return 1


def navigate_log_dir(args: argparse.Namespace) -> Path:
    """The nodes' logs: --log-dir, else logs/ beside --summary (runs/navigate/logs)."""
    if args.log_dir:
        return Path(args.log_dir)
    return (Path(args.summary).parent if args.summary else Path("runs/navigate")) / "logs"


def child_watch(group):
    """`alive()`: raises ChildDiedError naming the first child that has exited, else True."""

    def alive() -> bool:
        dead = group.first_dead()
        if dead is not None:
            raise ChildDiedError(died(dead))
        return True

    return alive


def launcher_node(group, ns: str):
    """The launcher's own rclpy context and node on the group's domain, in namespace `ns`
    (not our CLI's arguments; discovery as the group's children have it: loopback unless
    `--discovery-range SUBNET`)."""
    import os

    import rclpy
    from rclpy.context import Context

    os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = group.discovery
    ctx = Context()
    rclpy.init(args=[], context=ctx, domain_id=group.domain_id)
    return ctx, rclpy.create_node("launcher", context=ctx, namespace=ns)


def cmd_navigate(args: argparse.Namespace) -> int:

    from hybridnav.records.atomic_write import write_json_atomic
    from hybridnav.world.scenario import episode_seed

    policy = checked_policy(args, "navigate")
    if policy is None:
        return 2
    if args.print_graph:
        return print_graph(args, stack_graph(args, policy))
    if args.robots > 1:
        return navigate_robots(args, policy)
    hybrid = args.planner != "none"
    guarded = args.safety == "monitor"
    with domain_group(navigate_log_dir(args), args.domain_id, namespace(args)) as group:
        recorder = start_stack(group, args, policy)
        print("nodes: " + ", ".join(f"{c.name} (pid {c.pid})" for c in group.children), flush=True)
        alive = child_watch(group)

        from hybridnav_ros.episode_monitor import EpisodeMonitor
        from hybridnav_ros.recorder_matching import RecorderMatching
        from hybridnav_ros.waiting import spin_until

        ctx, node = launcher_node(group, namespace(args))
        records: list[dict] = []
        rc = 0
        try:
            mon = EpisodeMonitor(
                node, planning=hybrid, safety=guarded, stamped=bool(args.stamped_cmd_vel)
            )
            mon.client.wait_connected(60, alive)
            bring_up(node, group, mon.client.executor, alive)
            names = {c.name for c in group.children}
            recorded = recorded_names(node, args)
            matching = RecorderMatching(node)
            # controller, re-planning monitor and sub-goal manager, collision monitor, recorder
            readers = chain_readers(args, recorder is not None)

            def recording() -> bool:
                """The recorder's name shows before its subscriptions do (CI once recorded
                no /odom of a 1 s episode): wait for every one of them."""
                if recorder is None:
                    return True
                subs = node.get_subscriber_names_and_types_by_node("recorder", namespace(args))
                return recorded <= {t for t, _ in subs}

            spin_until(
                node,
                lambda: (
                    (alive() or True)
                    and names <= set(node.get_node_names())
                    and node.count_publishers("cmd_vel") >= 2  # the controller's and ours
                    # every goal reader is up (the controller's name shows before it has
                    # loaded its policy and subscribed: it would miss the first observation)
                    and all(node.count_subscribers(t) >= n for t, n in readers.items())
                    and (not guarded or node.count_publishers("cmd_vel_nav") >= 1)
                    and mon.publishers_ready()
                    and recording()
                ),
                60,
                mon.client.executor,
                what=f"nodes {sorted(names)} and their topics",
            )
            if recorder is not None:
                wait_recording(node, matching, recorded, mon.client.executor)
            limit = 60.0 * 10 if args.realtime else 300.0
            for k in range(args.first_episode, args.first_episode + args.episodes):
                rec = mon.run_episode(k, episode_seed(args.seed, k), limit, alive).as_dict()
                records.append(rec)
                print(
                    f"episode {k}: {rec['outcome']:<9} {rec['sim_time']:6.1f} s sim  "
                    f"{rec['path_length']:5.2f} m  re-plans {rec['replans']}  "
                    f"({rec['wall_time']:.1f} s wall)",
                    flush=True,
                )
        except STOPS as e:
            rc = report_stop(e)
        finally:
            node.destroy_node()
            ctx.try_shutdown()
            codes = {}
            if recorder is not None:  # first, and with time to close the bag
                codes["recorder"] = recorder.stop(30.0)
            codes.update(group.stop_all())
        if recorder is not None:
            report_bag(Path(args.record), codes.get("recorder"))
    if records:
        summary = print_summary(records)
        steps = sum(r["steps"] for r in records)
        wall = sum(r["wall_time"] for r in records)

        def median_ms(key: str) -> str:
            vals = sorted(r[key] for r in records if r[key] is not None)
            return f"{1e3 * vals[len(vals) // 2]:.2f} ms" if vals else "n/a"

        print(
            f"{steps} control steps in {wall:.1f} s: {steps / max(wall, 1e-9):.0f} steps/s; "
            f"controller: /scan -> /cmd_vel median {median_ms('control_latency_median')}, "
            f"own compute median {median_ms('inference_time_median')}"
        )
        if args.summary:
            write_json_atomic(
                args.summary,
                {
                    **run_settings(args),
                    "seed": args.seed,
                    "mode": "realtime" if args.realtime else "lockstep",
                    "episodes": records,
                    "summary": summary,
                    "steps_per_s": steps / max(wall, 1e-9),
                },
            )
    return rc


def navigate_robots(args: argparse.Namespace, policy) -> int:
    """`navigate --robots N`: each episode starts every robot's episode of its seed at once
    (robot 2's route from `--pair`), each robot's goal goes to its own navigate_to_pose,
    and the episode is over when every robot's is; per robot the rates and failures, and
    the episodes with a robot-robot contact, with Wilson intervals."""

    import rclpy

    from hybridnav.evaluation.outcome_rates import wilson_interval
    from hybridnav.records.atomic_write import write_json_atomic
    from hybridnav.world.scenario import episode_seed
    from hybridnav_ros.episode_monitor import EpisodeMonitor, run_together
    from hybridnav_ros.waiting import make_executor, spin_until

    hybrid, guarded = args.planner != "none", args.safety == "monitor"
    robots = robot_names(args)
    episodes: list[dict[str, dict]] = []
    rc = 0
    with domain_group(navigate_log_dir(args), args.domain_id, namespace(args)) as group:
        start_stack(group, args, policy)
        print("nodes: " + ", ".join(f"{c.name} (pid {c.pid})" for c in group.children), flush=True)
        alive = child_watch(group)
        ctx, launcher = launcher_node(group, namespace(args))
        ex = make_executor(ctx)
        ex.add_node(launcher)
        reset = launcher.resolve_service_name("sim/reset")
        stamped = bool(args.stamped_cmd_vel)
        monitors = []
        for r in robots:
            node = rclpy.create_node("launcher", context=ctx, namespace=robot_namespace(args, r))
            monitors.append(EpisodeMonitor(node, hybrid, guarded, stamped, ex, reset))
        readers = chain_readers(args, False)

        def ready(m: EpisodeMonitor) -> bool:
            n = m.node
            return (
                n.count_publishers("cmd_vel") >= 2  # the controller's (or monitor's) and ours
                and all(n.count_subscribers(t) >= k for t, k in readers.items())
                and (not guarded or n.count_publishers("cmd_vel_nav") >= 1)
                and m.publishers_ready()
            )

        try:
            for m in monitors:
                m.client.wait_connected(60, alive)
            bring_up(launcher, group, ex, alive)
            spin_until(launcher, lambda: (alive() or True) and all(ready(m) for m in monitors),
                       60, ex, what=f"the stacks of {', '.join(robots)}")  # fmt: skip
            limit = 600.0 if args.realtime else 300.0
            for k in range(args.first_episode, args.first_episode + args.episodes):
                recs = run_together(monitors, k, episode_seed(args.seed, k), limit, alive)
                episodes.append({r: rec.as_dict() for r, rec in zip(robots, recs, strict=True)})
                line = "  ".join(f"{r} {rec.outcome:<9} {rec.sim_time:5.1f} s"
                                 for r, rec in zip(robots, recs, strict=True))  # fmt: skip
                print(f"episode {k}: {line}", flush=True)
        except STOPS as e:
            rc = report_stop(e)
        finally:
            for m in monitors:
                m.client.close()
                m.node.destroy_node()
            ex.remove_node(launcher)
            launcher.destroy_node()
            ctx.try_shutdown()
            group.stop_all()
    if not episodes:
        return rc
    summary: dict = {}
    for r in robots:
        print(f"\n== {r} ==")
        summary[r] = print_summary([e[r] for e in episodes])

    def share(name: str, hits: int) -> dict:
        lo, hi = wilson_interval(hits, len(episodes))
        print(f"{name}: {hits} of {len(episodes)} episodes ({100 * hits / len(episodes):.0f}%, "
              f"95% [{100 * lo:.0f}, {100 * hi:.0f}])")  # fmt: skip
        return {"episodes": hits, "rate": hits / len(episodes), "low": lo, "high": hi}

    print()
    contact = [any((rec.get("failure") or {}).get("hit_kind") == "robot" for rec in e.values())
               for e in episodes]  # fmt: skip
    summary["robot_contact"] = share("robot-robot contact", sum(contact))
    arrived = [all(rec["outcome"] == "SUCCESS" for rec in e.values()) for e in episodes]
    summary["all_arrived"] = share("every robot arrived", sum(arrived))
    if args.summary:
        write_json_atomic(args.summary, {
            **run_settings(args), "robots": len(robots), "pair": args.pair, "seed": args.seed,
            "mode": "realtime" if args.realtime else "lockstep",
            "episodes": episodes, "summary": summary,
        })  # fmt: skip
    return rc


def cmd_bringup(args: argparse.Namespace) -> int:
    """The stack up with the simulator free-running in real time, waiting for goals on
    `navigate_to_pose`, `navigate_through_poses` and `goal_pose` until Ctrl-C."""
    policy = checked_policy(args, "bringup")
    if policy is None:
        return 2
    refused = external_robot_refusal(args)
    if refused:
        sys.stderr.write(f"launch.py bringup: {refused}\n")
        return 2
    if args.print_graph:
        return print_graph(args, stack_graph(args, policy, bringup=True))
    rc = 0
    with domain_group(
        Path(args.log_dir or "runs/bringup/logs"),
        args.domain_id,
        namespace(args),
        args.discovery_range,
    ) as group:
        recorder = start_stack(group, args, policy, bringup=True)
        print("nodes: " + ", ".join(f"{c.name} (pid {c.pid})" for c in group.children), flush=True)
        from geometry_msgs.msg import Pose2D
        from hybridnav_msgs.srv import ResetEpisode

        from hybridnav_ros.recorder_matching import RecorderMatching
        from hybridnav_ros.waiting import call_service, make_executor, spin_until

        ctx, node = launcher_node(group, namespace(args))
        ex = make_executor(ctx)
        ex.add_node(node)
        alive = child_watch(group)

        goal_readers = chain_readers(args, recorder is not None)["navigation/goal"]
        stacks = [robot_namespace(args, r).rstrip("/") for r in robot_names(args)]

        def serving() -> bool:
            names = {n for n, _ in node.get_service_names_and_types()}
            return alive() and all(
                f"{ns}/navigate_to_pose/_action/send_goal" in names
                and node.count_subscribers(f"{ns}/navigation/goal") >= goal_readers
                and node.count_publishers(f"{ns}/subgoal") >= (args.planner != "none")
                for ns in stacks
            )

        matching = RecorderMatching(node)
        try:
            if not args.autostart:
                managed = [c.name for c in group.children
                           if c.name.rpartition("/")[2] in MANAGED_ORDER]  # fmt: skip
                print(
                    f"--no-autostart: {', '.join(managed)} wait unconfigured for a "
                    "lifecycle manager (configure, then activate, in that order)",
                    flush=True,
                )
                while alive():
                    ex.spin_once(timeout_sec=0.1)
            bring_up(node, group, ex, alive)
            spin_until(node, serving, 60, ex, what="the navigator's navigate_to_pose")
            if recorder is not None:
                recorded = recorded_names(node, args)
                wait_recording(node, matching, recorded, ex)
            if args.start is not None and len(stacks) > 1:
                raise RuntimeError("--start takes one robot: with --robots 2 the starts come "
                                   "from --seed and --pair")  # fmt: skip
            if args.start is not None:
                req = ResetEpisode.Request(seed=args.seed, use_start=True)
                req.start = Pose2D(x=args.start[0], y=args.start[1], theta=args.start[2])
                client = node.create_client(ResetEpisode, "sim/reset")
                res = call_service(node, client, req, 30.0, ex, resend_after=10.0)
                if not res.success:
                    raise RuntimeError(
                        f"--start {args.start}: the simulator refused: {res.message}"
                    )
            if external_robot(args):
                wait_robot_topics(node, args, ex)
            goals = " and ".join(f"{ns}/navigate_to_pose" for ns in stacks)
            print(
                f"ready: send a nav2_msgs/action/NavigateToPose goal to {goals} (or "
                "NavigateThroughPoses to navigate_through_poses beside it), or publish a "
                "geometry_msgs/PoseStamped in frame map on goal_pose beside it (RViz's 2D Goal "
                "Pose, Foxglove's 3D panel); Ctrl-C stops",
                flush=True,
            )
            while alive():
                ex.spin_once(timeout_sec=0.1)
        except ChildDiedError as e:
            sys.stderr.write(f"launch.py: {e}\nstopping the others\n")
            rc = 1
        except KeyboardInterrupt:
            sys.stderr.write("launch.py: Ctrl-C: stopping every node\n")
        except (TimeoutError, RuntimeError) as e:
            sys.stderr.write(f"launch.py: {e}\n")
            rc = 1
        finally:
            ex.remove_node(node)
            node.destroy_node()
            ctx.try_shutdown()
            codes = {}
            if recorder is not None:
                codes["recorder"] = recorder.stop(30.0)
            codes.update(group.stop_all())
        if recorder is not None:
            report_bag(Path(args.record), codes.get("recorder"))
    return rc


def external_robot_refusal(args: argparse.Namespace) -> str:
    """Why `bringup`'s options do not go together around `--no-simulator` ('' when they do)."""
    if not external_robot(args):
        return "--use-sim-time goes with --no-simulator (our simulator's /clock is always used)" \
            if args.use_sim_time else ""  # fmt: skip
    for flag, given in (("--start", args.start is not None), ("--map", args.map),
                        ("--robots", getattr(args, "robots", 1) > 1)):  # fmt: skip
        if given:
            return (f"{flag} needs our simulator; with --no-simulator the robot is where your "
                    "localiser says, the map is your map_server's, and one launcher runs one "
                    "robot's stack (another under --namespace)")  # fmt: skip
    return ""


ROBOT_TOPICS = {"scan": "your LiDAR driver", "odom": "your base's odometry",
                "map": "your map_server (latched)"}  # fmt: skip


def wait_robot_topics(node, args: argparse.Namespace, executor, timeout: float = 10.0) -> None:
    """With `--no-simulator`: wait a while for someone to publish the robot's scan, odometry
    and map, and name those nobody publishes (the stack stays up; goals wait for them)."""
    topics = {stack_topic(args, name): who for name, who in ROBOT_TOPICS.items()}
    end = time.monotonic() + timeout
    while (missing := [t for t in topics if node.count_publishers(t) == 0]) and (
        time.monotonic() < end
    ):
        executor.spin_once(timeout_sec=0.1)
    for t in missing:
        sys.stderr.write(f"launch.py bringup: nobody publishes {node.resolve_topic_name(t)} "
                         f"after {timeout:g} s ({topics[t]}); the robot will not move "
                         "until it does\n")  # fmt: skip


def run_settings(args: argparse.Namespace) -> dict:
    """What `navigate` and `evaluate` ran with, for their summary JSON."""
    from hybridnav.records.provenance import repo_relative

    return {
        "command": sys.argv,
        "versions": versions(),
        "world": repo_relative(args.world),
        "policy": repo_relative(args.policy),
        "controller": args.controller,
        "planner": args.planner,
        "safety": args.safety,
        "goal_approach": args.goal_approach,
        "stall_window": args.stall_window,
        "reverse": args.reverse,
        "yield_horizon": args.yield_horizon,
        "monitor_set": number_params(args.monitor_set),
        "subgoal_set": number_params(args.subgoal_set, "--subgoal-set"),
        "sim_set": sim_params(getattr(args, "sim_set", [])),
        "stamped_cmd_vel": bool(getattr(args, "stamped_cmd_vel", False)),
        "localizer": bool(getattr(args, "localizer", False)),
        "remap": list(getattr(args, "remap", [])),
        "namespace": namespace(args),
    }


def load_suite(path: str) -> tuple[dict, list[dict]]:
    """A suite file (`format: hybridnav-suite/1`): its settings and its worlds, each with its
    episodes and scenario seed; an error names the file and the entry."""
    import yaml

    try:
        data = yaml.safe_load(Path(path).read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise ValueError(f"{path}: cannot read the suite: {exc}") from None
    if not isinstance(data, dict) or data.get("format") != "hybridnav-suite/1":
        raise ValueError(f"{path}: format: expected 'hybridnav-suite/1'")
    entries = []
    for i, entry in enumerate(data.get("worlds") or []):
        if not isinstance(entry, dict) or "world" not in entry:
            raise ValueError(f"{path}: worlds[{i}]: expected {{world: FILE, ...}}")
        unknown = set(entry) - {"world", "episodes", "scenario_seed"}
        if unknown:
            raise ValueError(f"{path}: worlds[{i}]: unknown key(s) {sorted(unknown)}")
        world = Path(entry["world"])
        world = world if world.is_absolute() else REPO / world
        if not world.exists():
            raise ValueError(f"{path}: worlds[{i}].world: no file {world}")
        episodes = int(entry.get("episodes", data.get("episodes", 50)))
        seed = int(entry.get("scenario_seed", data.get("scenario_seed", 5000)))
        entries.append(
            {"world": str(world), "name": world.stem, "episodes": episodes, "scenario_seed": seed}
        )
    if not entries:
        raise ValueError(f"{path}: worlds: the suite lists no world")
    return data, entries


def cmd_evaluate_suite(args: argparse.Namespace) -> int:
    """`evaluate --suite FILE`: every world of the suite as `evaluate` runs one (a world
    whose summary is there with the same settings is not run again), then per world and
    pooled rates with Wilson intervals, the failure table and the time score."""
    import copy
    import json

    from hybridnav.evaluation.time_score import astar_lengths, optimal_time, time_score
    from hybridnav.records.atomic_write import write_json_atomic
    from hybridnav.world.world_file import load_world

    try:
        suite, entries = load_suite(args.suite)
    except ValueError as e:
        sys.stderr.write(f"launch.py evaluate: {e}\n")
        return 2
    out = Path(args.out)
    rows, pooled = [], []
    for entry in entries:
        sub = copy.copy(args)
        sub.suite, sub.world = None, entry["world"]
        sub.scenarios, sub.scenario_seed = entry["episodes"], entry["scenario_seed"]
        sub.out = str(out / entry["name"])
        done = Path(sub.out) / "summary.json"
        settings = {**run_settings(sub), "scenario_seed": sub.scenario_seed,
                    "scenarios": sub.scenarios}  # fmt: skip
        summary = json.loads(done.read_text()) if done.exists() else {}
        if not same_settings(summary, settings):
            print(f"suite: {entry['name']} ({entry['episodes']} episodes)", flush=True)
            rc = cmd_evaluate(sub)
            if rc != 0:
                return rc
            summary = json.loads(done.read_text())
        records = summary["episodes"]
        pairs = [(tuple(r["start"][:2]), tuple(r["goal"])) for r in records]
        lengths = astar_lengths(load_world(entry["world"]), pairs)
        for r, n in zip(records, lengths, strict=True):
            t_opt = None if n is None else optimal_time(n)
            r["time_score"] = time_score(r["outcome"] == "SUCCESS", r["sim_time"], t_opt)
        rows.append(suite_row(entry["name"], records))
        pooled += records
    rows.append(suite_row("pooled", pooled))
    write_json_atomic(out / "suite_summary.json", {
        **run_settings(args), "suite": str(Path(args.suite).resolve()),
        "suite_name": suite.get("name"), "worlds": rows,
    })  # fmt: skip
    table = suite_table(rows)
    (out / "suite.md").write_text(table)
    print("\n" + table + f"\nsuite summary: {out / 'suite_summary.json'}, {out / 'suite.md'}")
    return 0


def same_settings(summary: dict, settings: dict) -> bool:
    """The same run (what ran it, and the code's version, may differ)."""
    return all(summary.get(k) == v for k, v in settings.items() if k not in ("command", "versions"))


def suite_row(name: str, records: list[dict]) -> dict:
    """A world's (or the pooled) row: rates with intervals, mean time score, failures."""
    from hybridnav.evaluation.failure_analysis import failure_table
    from hybridnav.evaluation.outcome_rates import outcome_rates

    rates = outcome_rates([r["outcome"] for r in records])
    scores = [r["time_score"] for r in records]
    return {"world": name, "episodes": len(records), "rates": rates,
            "time_score": sum(scores) / max(len(scores), 1),
            "failures": failure_table([r.get("failure") for r in records])}  # fmt: skip


def suite_table(rows: list[dict]) -> str:
    """Markdown: per world and pooled, the rates with their 95% Wilson intervals, the time
    score, and what the collisions hit."""

    def rate(r: dict) -> str:
        return f"{100 * r['rate']:.0f}% [{100 * r['low']:.0f}, {100 * r['high']:.0f}]"

    lines = ["| world | episodes | success | collision | timeout | time score | collisions with |",
             "| --- | --- | --- | --- | --- | --- | --- |"]  # fmt: skip
    for row in rows:
        hits = ", ".join(f"{kind} {sum(v.values())}"
                         for kind, v in sorted(row["failures"]["collisions"].items()))  # fmt: skip
        r = row["rates"]
        lines.append(f"| {row['world']} | {row['episodes']} | {rate(r['success'])} | "
                     f"{rate(r['collision'])} | {rate(r['timeout'])} | "
                     f"{row['time_score']:.3f} | {hits or '-'} |")  # fmt: skip
    return "\n".join(lines) + "\n"


def cmd_evaluate(args: argparse.Namespace) -> int:
    """The fixed-scenario evaluation: episodes 0..N-1 of --scenario-seed over --jobs chains."""
    if getattr(args, "suite", None):
        return cmd_evaluate_suite(args)
    from hybridnav.learning.agents.checkpoint import CheckpointError
    from hybridnav.learning.policy import load_policy
    from hybridnav.records.atomic_write import write_json_atomic
    from hybridnav_ros.evaluation_jobs import Shard, ShardFailedError, run_shards, shard_bounds

    try:
        load_policy(args.policy)  # a bad policy file fails here, once, not in every shard
    except CheckpointError as e:
        sys.stderr.write(f"launch.py evaluate: {e}\n")
        return 2
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    cmd = [sys.executable, str(Path(__file__).resolve()), "navigate", "--world", args.world,
           "--policy", args.policy, "--controller", args.controller,
           "--planner", args.planner, "--safety", args.safety,
           "--goal-approach", str(args.goal_approach), "--reverse", str(args.reverse),
           "--stall-window", str(args.stall_window),
           "--yield", str(args.yield_horizon),
           *(f"--monitor-set={kv}" for kv in args.monitor_set),
           *(f"--subgoal-set={kv}" for kv in args.subgoal_set),
           *(f"--sim-set={kv}" for kv in getattr(args, "sim_set", [])),
           *(["--stamped-cmd-vel"] if getattr(args, "stamped_cmd_vel", False) else []),
           *(["--localizer"] if getattr(args, "localizer", False) else []),
           *(f"--remap={kv}" for kv in getattr(args, "remap", [])),
           *(f"--params-file={Path(f).resolve()}" for f in getattr(args, "params_file", [])),
           *([f"--log-level={args.log_level}"] if getattr(args, "log_level", None) else []),
           f"--namespace={namespace(args)}",
           "--seed", str(args.scenario_seed)]  # fmt: skip
    logs = out / "shards"
    shards = [
        Shard(first, count, logs / f"{first:05d}.json", logs / f"{first:05d}.log")
        for first, count in shard_bounds(args.scenarios, args.jobs)
    ]
    print(f"evaluate: {args.scenarios} episodes of scenario seed {args.scenario_seed} in "
          f"{len(shards)} run(s); logs in {out / 'shards'}", flush=True)  # fmt: skip
    t0 = time.monotonic()
    try:
        records = run_shards(cmd, shards)
    except ShardFailedError as e:
        sys.stderr.write(f"launch.py evaluate: {e}\n")
        return 1
    except KeyboardInterrupt:
        sys.stderr.write("launch.py evaluate: Ctrl-C: every run stopped\n")
        return 130
    wall = time.monotonic() - t0
    summary = print_summary(records)
    steps = sum(r["steps"] for r in records)
    print(f"{len(records)} episodes, {steps} control steps in {wall:.1f} s wall ({args.jobs} jobs)")
    write_json_atomic(
        out / "summary.json",
        {
            **run_settings(args),
            "scenario_seed": args.scenario_seed,
            "scenarios": args.scenarios,
            "jobs": args.jobs,
            "mode": "lockstep",
            "episodes": records,
            "summary": summary,
            "wall_s": wall,
        },
    )
    print(f"summary: {out / 'summary.json'}")
    return 0


def watch(group, main, others_grace: float = 60.0) -> int:
    """Wait for `main` to exit; if another child dies first, say which and stop everyone.
    Ctrl-C is passed to `main` (which saves), then the rest are stopped."""
    try:
        while main.poll() is None:
            dead = group.first_dead(ignore=main)
            if dead is not None:
                sys.stderr.write(f"launch.py: {died(dead)}\nstopping the others\n")
                main.stop(others_grace)
                return 1
            time.sleep(0.2)
    except KeyboardInterrupt:
        sys.stderr.write(f"launch.py: Ctrl-C: stopping '{main.name}' (it saves first)\n")
        main.stop(others_grace)
        return 130
    return main.poll()


def train_stage(
    args: argparse.Namespace,
    world: str,
    steps: int,
    out: Path,
    init_from: str | None,
    mix: list[tuple[str, float]] | None = None,
    worlds: Path | None = None,
    faults: bool = False,
) -> int:
    """One training stage (through ROS, or `--in-process`, there with a world `mix`, a pool of
    `worlds` and sensor `faults`), then its final evaluation (in `world`)."""
    from hybridnav.learning.presets import load_preset

    preset = load_preset(args.preset)
    out.mkdir(parents=True, exist_ok=True)
    if args.in_process:
        rc = train_stage_in_process(args, world, steps, out, init_from, mix, worlds, faults)
    else:
        rc = train_stage_ros(args, world, steps, out, init_from)
    if rc != 0:
        return rc
    episodes = preset.training.final_eval_episodes if args.final_eval is None else args.final_eval
    return final_evaluation(out, world, args.planner, preset.training.eval_seed, episodes, args)


def training_graph(
    args: argparse.Namespace, world: str, steps: int, out: Path, init_from: str | None
) -> list:
    """The graph of a training stage through ROS, as data: the simulator, the planning
    chain (and the collision monitor) and the trainer node, whose progress bar goes to
    the terminal. Its nodes start themselves (`autostart`): the trainer waits for them."""
    from hybridnav.learning.presets import load_preset
    from hybridnav_ros.launch_graph import NodeSpec

    preset = load_preset(args.preset)
    hybrid = args.planner != "none"
    graph = [
        NodeSpec("simulator", NODES / "simulator_node.py", {"world": world, "seed": args.seed})
    ]
    if hybrid:
        graph += [
            NodeSpec("planner", NODES / "planner_node.py", {"algorithm": args.planner}),
            NodeSpec("subgoal_manager", NODES / "subgoal_manager_node.py",
                     {"lookahead": preset.lookahead, "wait_for_monitor": True}),
            NodeSpec("replanning_monitor", NODES / "replanning_monitor_node.py"),
        ]  # fmt: skip
    if args.safety == "monitor":  # in the loop, without reverse (the simulator's v >= 0)
        params = {"use_sim_time": True, "lockstep": True}
        graph.append(NodeSpec("collision_monitor", NODES / "collision_monitor_node.py", params))
    params = {
        "algorithm": args.algorithm,
        "preset": args.preset,
        "use_subgoals": hybrid,
        "steps": steps,
        "seed": args.seed,
        "out": str(out.resolve()),
        "world": world,
        "safety": args.safety == "monitor",
    }
    if init_from:
        params["init_from"] = str(Path(init_from).resolve())
    params["final_eval"] = 0  # evaluated below, over parallel chains
    graph.append(NodeSpec("trainer", NODES / "trainer_node.py", params, to_terminal=True))
    return graph


def train_stage_ros(
    args: argparse.Namespace, world: str, steps: int, out: Path, init_from: str | None
) -> int:
    """The stage through ROS: the simulator, the planning chain (and the collision monitor)
    and the trainer node on a private domain."""
    from hybridnav_ros.launch_graph import start_graph

    with domain_group(out / "logs", args.domain_id) as group:
        graph = training_graph(args, world, steps, out, init_from)
        children = start_graph(group, graph, params_files(args), getattr(args, "log_level", None))
        trainer = children["trainer"]
        return watch(group, trainer)


def train_stage_in_process(
    args: argparse.Namespace,
    world: str,
    steps: int,
    out: Path,
    init_from: str | None,
    mix: list[tuple[str, float]] | None = None,
    worlds: Path | None = None,
    faults: bool = False,
) -> int:
    """`--in-process`: the stage in this process on the Gymnasium environment (no nodes)."""
    from hybridnav.learning.in_process import train_in_process
    from hybridnav.learning.world_pool import Curriculum
    from hybridnav.sim.sensor_faults import FaultDistribution

    also = "".join(f", {Path(w).stem} {s:.0%}" for w, s in mix or [])
    also += f", the worlds under {worlds} {args.worlds_share:.0%}" if worlds else ""
    also += ", sensor faults" if faults else ""
    print(f"training in process (no ROS nodes): {steps} steps in {world}{also} -> {out}",
          flush=True)  # fmt: skip

    summary = train_in_process(
        algorithm=args.algorithm, preset=args.preset, world=world,
        planner=None if args.planner == "none" else args.planner, steps=steps, seed=args.seed,
        out=out, init_from=str(Path(init_from).resolve()) if init_from else None, mix=mix,
        worlds=worlds, worlds_share=args.worlds_share,
        curriculum=Curriculum(args.curriculum_ramp),
        faults=FaultDistribution() if faults else None,
    )  # fmt: skip
    return 130 if summary["interrupted"] else 0


def final_evaluation(
    out: Path, world: str, planner: str, scenario_seed: int, episodes: int, args
) -> int:
    """The run's checkpoint on the fixed scenarios, by `evaluate` over `--eval-jobs` chains
    without the collision monitor;
    written to OUT/final_eval.json (the rows `ship_model.py` reads) and OUT/final_eval/."""
    import json

    from hybridnav.records.atomic_write import write_json_atomic

    progress = json.loads((out / "progress.json").read_text())
    done = out / "final_eval.json"
    if episodes <= 0 or (
        done.exists() and json.loads(done.read_text()).get("global_step") == progress["global_step"]
    ):
        return 0  # skipped, or this run was already evaluated at this step
    print(f"final evaluation: {episodes} episodes of scenario seed {scenario_seed}", flush=True)
    ev_dir = out / "final_eval"
    ev_args = argparse.Namespace(
        world=world, policy=str(out / "checkpoint.pt"), planner=planner, scenarios=episodes,
        scenario_seed=scenario_seed, jobs=args.eval_jobs, out=str(ev_dir),
        safety="off", goal_approach=0.0, stall_window=0, reverse=0.0,  # the controller alone
        monitor_set=[],
        subgoal_set=[], yield_horizon=0.0, controller="td3",  # the trained policy
    )  # fmt: skip
    rc = cmd_evaluate(ev_args)
    if rc != 0:
        return rc
    summary = json.loads((ev_dir / "summary.json").read_text())
    eps = summary["episodes"]
    rows = [{"seed": e["seed"], "return": e["cumulative_reward"], "outcome": e["outcome"],
             "path_length": e["path_length"], "steps": e["steps"]} for e in eps]  # fmt: skip
    rates = {k: v["rate"] for k, v in summary["summary"]["intervals"].items()}
    write_json_atomic(done, {
        "episodes": len(rows), **rates, "intervals": summary["summary"]["intervals"],
        "mean_return": sum(r["return"] for r in rows) / max(len(rows), 1), "rows": rows,
        "global_step": progress["global_step"], "wall_s": round(summary["wall_s"], 1),
        "summary": str(ev_dir / "summary.json"),
    })  # fmt: skip
    return 0


def cmd_train(args: argparse.Namespace) -> int:
    from hybridnav.learning.presets import load_preset

    if args.in_process and args.safety == "monitor":
        sys.stderr.write(
            "launch.py train: --in-process runs no collision monitor node; "
            "use --safety off with it, or train through ROS\n"
        )
        return 2
    pooled = [f for f, on in (("--mix", args.mix), ("--worlds", args.worlds),
                              ("--sensor-faults", args.sensor_faults)) if on]  # fmt: skip
    if pooled and not args.in_process:
        sys.stderr.write(
            f"launch.py train: {', '.join(pooled)}: needs --in-process (a simulator node "
            "runs one world, with the faults of its parameters)\n"
        )
        return 2
    if not 0.0 < args.worlds_share < 1.0:
        sys.stderr.write(f"launch.py train: --worlds-share {args.worlds_share}: expected (0, 1)\n")
        return 2
    mix = world_mix(args.mix)
    out = Path(args.out)
    init_from = args.init_from
    if args.transfer:
        t = load_preset(args.preset).transfer
        source = out / "source"
        done = (source / "final_eval.json").exists()  # the source stage ran to its end
        if not (out / "checkpoint.pt").exists() and not done:
            print(f"transfer, stage 1: {t.steps} steps in {t.world} -> {source}", flush=True)
            rc = train_stage(args, str(REPO / t.world), t.steps, source, None)
            if rc != 0:
                return rc
        init_from = str(source / "checkpoint.pt")
        print(f"transfer, stage 2: {args.steps} steps in {args.world} -> {out}", flush=True)
    return train_stage(args, args.world, args.steps, out, init_from, mix, args.worlds,
                       args.sensor_faults)  # fmt: skip


def add_params_arguments(p: argparse.ArgumentParser) -> None:
    """Every node's parameter file and log level (navigate, evaluate, bringup, train)."""
    p.add_argument(
        "--params-file", action="append", default=[], metavar="FILE",
        help="a ROS parameter file for the nodes, over config/hybridnav.yaml (copy that one "
        "and change what you need; `/**/NODE:` sections); repeatable, a later one wins; "
        "this command's own options win over it",
    )  # fmt: skip
    p.add_argument(
        "--log-level", choices=["debug", "info", "warn", "error", "fatal"],
        help="every node's log level (--ros-args --log-level); default info",
    )  # fmt: skip


def add_stack_arguments(p: argparse.ArgumentParser) -> None:
    """The navigation stack's options, the same for navigate, evaluate and bringup."""
    p.add_argument("--policy", default=str(REPO / DEFAULT_POLICY))
    p.add_argument(
        "--controller", choices=["td3", "dwa"], default="td3",
        help="the local controller: td3 (the trained --policy) or dwa (the dynamic window "
        "approach, a classical baseline on the same sub-goals, nodes/dwa_controller_node.py)",
    )  # fmt: skip
    p.add_argument("--planner", choices=["rrt", "astar", "prm", "none"], default="rrt")
    p.add_argument("--safety", **SAFETY)
    p.add_argument("--goal-approach", **GOAL_APPROACH)
    p.add_argument("--stall-window", **STALL_WINDOW)
    p.add_argument("--reverse", **REVERSE)
    p.add_argument("--monitor-set", **MONITOR_SET)
    p.add_argument("--yield", **YIELD)
    p.add_argument("--subgoal-set", **SUBGOAL_SET)
    p.add_argument("--sim-set", **SIM_SET)
    p.add_argument(
        "--localizer", action="store_true",
        help="nodes/localizer_node.py owns map -> odom, fitting each scan to /map (AMCL's "
        "place; for odometry that drifts: --sim-set odom_drift=0.05, wheel_slip=0.1, or a "
        "real robot); the simulator then publishes no map -> odom",
    )  # fmt: skip
    p.add_argument(
        "--stamped-cmd-vel", action="store_true",
        help="velocity commands as geometry_msgs/TwistStamped (Jazzy's diff_drive_controller; "
        "Nav2's enable_stamped_cmd_vel) for the controller, collision monitor and simulator",
    )  # fmt: skip
    p.add_argument("--remap", **REMAP)
    add_params_arguments(p)
    p.add_argument(
        "--print-graph", action="store_true",
        help="print the node graph this command would start (each node's executable, "
        "parameters over the parameter files, remaps) as YAML, and start nothing",
    )  # fmt: skip
    p.add_argument(
        "--namespace", default="", metavar="NS",
        help="run the whole stack under the ROS namespace NS (its topics, services and "
        "actions, e.g. /NS/scan and /NS/navigate_to_pose; /tf and /tf_static become NS/tf and "
        "NS/tf_static, as Nav2's bring-up remaps them); /clock stays global",
    )  # fmt: skip


def add_robots_arguments(p: argparse.ArgumentParser) -> None:
    """Several robots in one simulator (navigate, bringup)."""
    p.add_argument(
        "--robots", type=int, choices=[1, 2], default=1,
        help="TurtleBot3s in the one simulator (default 1); 2: each robot's stack under its "
        "own namespace (robot1/, robot2/ under --namespace: robot1/navigate_to_pose, "
        "robot1/scan, robot1/tf, ...), each robot an obstacle in the other's scan, one /clock",
    )  # fmt: skip
    p.add_argument(
        "--pair", choices=["crossing", "head_on", "independent"], default="crossing",
        help="--robots 2: robot 2's route against robot 1's, from the scenario seed: crossing "
        "it (default), head_on (robot 1's reversed) or independent (its own draw)",
    )  # fmt: skip


def build_parser() -> argparse.ArgumentParser:
    from hybridnav_ros.process_group import DISCOVERY_RANGES

    parser = argparse.ArgumentParser(prog="launch.py", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)

    nav = sub.add_parser("navigate", help="run navigation episodes with a trained policy")
    nav.add_argument("--world", default=str(REPO / "worlds/dynamic_8x8.yaml"))
    nav.add_argument("--episodes", type=int, default=5)
    nav.add_argument("--seed", type=int, default=0, help="scenario seed")
    nav.add_argument(
        "--first-episode", type=int, default=0, help="run episodes K.. of the scenario seed"
    )
    add_stack_arguments(nav)
    add_robots_arguments(nav)
    nav.add_argument("--realtime", action="store_true")
    nav.add_argument(
        "--log-dir", metavar="DIR", help="the nodes' logs (default: logs/ beside --summary)"
    )
    nav.add_argument(
        "--foxglove", nargs="?", type=int, const=8765, metavar="PORT",
        help="stream the run live over the Foxglove WebSocket protocol on 127.0.0.1:PORT "
        "(default 8765); add --realtime to watch at 1x",
    )  # fmt: skip
    nav.add_argument("--record", metavar="DIR")
    nav.add_argument("--summary", metavar="FILE")
    nav.add_argument(
        "--domain-id", type=int, metavar="N", help="ROS_DOMAIN_ID to run on (default: a free one)"
    )
    nav.set_defaults(func=cmd_navigate)

    up = sub.add_parser(
        "bringup", help="the stack up, the simulator free-running in real time, waiting for goals"
    )
    where = up.add_mutually_exclusive_group()
    where.add_argument("--world", default=str(REPO / "worlds/dynamic_8x8.yaml"))
    where.add_argument(
        "--map", metavar="MAP.yaml",
        help="a map_server map (YAML + PGM/PNG) instead of --world: its occupied cells become "
        "walls, it is published on map as map_server does; scripts/map_to_world.py writes "
        "the same as a world file to add movers to",
    )  # fmt: skip
    up.add_argument("--seed", type=int, default=0, help="scenario seed: the start (and boxes)")
    up.add_argument(
        "--start", type=float, nargs=3, metavar=("X", "Y", "YAW"),
        help="the robot's start in the map frame (default: the scenario's first start)",
    )  # fmt: skip
    up.add_argument(
        "--rate", type=float, default=1.0, metavar="R", help="R times real time (default 1)"
    )
    add_stack_arguments(up)
    add_robots_arguments(up)
    up.add_argument(
        "--xy-goal-tolerance", type=float, default=0.25, metavar="M",
        help="the goal checker's tolerance [m] (Nav2's default 0.25)",
    )  # fmt: skip
    up.add_argument(
        "--no-autostart", dest="autostart", action="store_false",
        help="leave the managed nodes unconfigured, for your own lifecycle manager to bring "
        "up through their ~/change_state services (Nav2's lifecycle_manager autostart: false)",
    )  # fmt: skip
    up.add_argument(
        "--no-simulator", dest="simulator", action="store_false",
        help="start only the navigation nodes, for a robot that is not ours: a physical "
        "TurtleBot3 or your own simulator publishes scan, odom, /tf (odom -> base_footprint), "
        "/tf_static (base_footprint -> the LiDAR), map (map_server) and map -> odom (a "
        "localiser); --world, --map, --seed, --start, --rate and --sim-set do not apply",
    )  # fmt: skip
    up.add_argument(
        "--use-sim-time", action="store_true",
        help="with --no-simulator: the nodes follow /clock (your simulator's, as Nav2's "
        "use_sim_time:=True); without it they run on the wall clock, as on a physical robot",
    )  # fmt: skip
    up.add_argument(
        "--discovery-range", choices=DISCOVERY_RANGES, default="LOCALHOST",
        help="ROS_AUTOMATIC_DISCOVERY_RANGE of every node (default LOCALHOST); SUBNET to "
        "reach a robot's drivers on another machine (then the DDS traffic leaves loopback)",
    )  # fmt: skip
    up.add_argument("--log-dir", metavar="DIR", help="the nodes' logs (runs/bringup/logs)")
    up.add_argument(
        "--foxglove", nargs="?", type=int, const=8765, metavar="PORT",
        help="live view over the Foxglove WebSocket protocol on 127.0.0.1:PORT (default 8765)",
    )  # fmt: skip
    up.add_argument("--record", metavar="DIR")
    up.add_argument(
        "--domain-id", type=int, metavar="N", help="ROS_DOMAIN_ID to run on (default: a free one)"
    )
    up.set_defaults(func=cmd_bringup)

    ev = sub.add_parser(
        "evaluate", help="the fixed-scenario evaluation of a policy, over parallel chains"
    )
    ev.add_argument("--world", default=str(REPO / "worlds/dynamic_8x8.yaml"))
    add_stack_arguments(ev)
    ev.add_argument("--scenarios", type=int, default=100, help="episodes 0..N-1")
    ev.add_argument("--scenario-seed", type=int, default=1000)
    ev.add_argument("--jobs", type=int, default=1, help="chains run side by side")
    ev.add_argument("--out", required=True, help="directory for summary.json and the logs")
    ev.add_argument(
        "--suite", metavar="FILE",
        help="a suite of worlds (suites/heldout.yaml): each for its episodes and scenario "
        "seed, into OUT/WORLD/; then per-world and pooled rates, failures and the time score "
        "in OUT/suite_summary.json and OUT/suite.md (a world already evaluated with the same "
        "settings is not run again)",
    )  # fmt: skip
    ev.set_defaults(func=cmd_evaluate)

    train = sub.add_parser("train", help="train a policy through ROS")
    train.add_argument("--algorithm", choices=["td3", "ddpg", "sac"], default="td3")
    train.add_argument("--planner", choices=["rrt", "none"], default="rrt")
    train.add_argument("--world", default=str(REPO / "worlds/dynamic_8x8.yaml"))
    train.add_argument("--steps", type=int, default=300_000)
    train.add_argument("--seed", type=int, default=0)
    add_params_arguments(train)
    train.add_argument(
        "--preset", default="default", help="paper | default | quick, or a preset YAML file"
    )
    train.add_argument("--init-from", metavar="CKPT")
    train.add_argument(
        "--safety", choices=["off", "monitor"], default="off",
        help="monitor: train with nodes/collision_monitor_node.py between the agent and the "
        "simulator (forward only); the preset's reward.intervention_penalty prices each change "
        "it makes; the final evaluation is still the controller alone (default: off)",
    )  # fmt: skip
    train.add_argument(
        "--in-process", action="store_true",
        help="train in this one process on the Gymnasium environment (the same core, loop "
        "and run directory, no ROS nodes; see bench_train for its speed); the final evaluation "
        "still runs through ROS. Not with --safety monitor",
    )  # fmt: skip
    train.add_argument(
        "--mix", action="append", default=[], metavar="WORLD_FILE=SHARE",
        help="with --in-process: also train in this world, on that share of the episodes "
        "(repeatable; --world gets the rest and stays the world of every evaluation; the "
        "transfer's source stage is not mixed)",
    )  # fmt: skip
    train.add_argument(
        "--worlds", type=Path, metavar="DIR",
        help="with --in-process: also train in every world under DIR (as scripts/"
        "generate_worlds.py writes, with its index.json difficulties), drawn per episode "
        "with a curriculum over difficulty, on --worlds-share of the episodes",
    )  # fmt: skip
    train.add_argument(
        "--worlds-share", type=float, default=0.75, metavar="SHARE",
        help="the share of episodes played in the --worlds pool (default: 0.75)",
    )  # fmt: skip
    train.add_argument(
        "--curriculum-ramp", type=float, default=0.5, metavar="SHARE",
        help="the share of the run over which the pool's hardest allowed difficulty rises "
        "from its easiest to its hardest (0: all from the start; default: 0.5)",
    )  # fmt: skip
    train.add_argument(
        "--sensor-faults", action="store_true",
        help="with --in-process: draw LiDAR noise, dropped returns and scan latency per "
        "training episode (hybridnav.sim.sensor_faults; evaluations stay fault-free)",
    )  # fmt: skip
    train.add_argument(
        "--transfer",
        action="store_true",
        help="first train in the preset's source world (static_4x4), then start from those weights",
    )
    train.add_argument("--out", required=True)
    train.add_argument(
        "--final-eval", type=int, metavar="N",
        help="episodes of the final evaluation (default: the preset's; 0 skips it)",
    )  # fmt: skip
    train.add_argument("--eval-jobs", type=int, default=2, help="chains for the final evaluation")
    train.add_argument(
        "--domain-id", type=int, metavar="N", help="ROS_DOMAIN_ID to run on (default: a free one)"
    )
    train.set_defaults(func=cmd_train)
    return parser


def main(argv: list[str] | None = None) -> int:
    # Ctrl-C and SIGTERM stop the children cleanly, also when started in the background
    # (where a shell starts us with SIGINT ignored)
    from hybridnav_ros.interrupts import install_interrupt_handlers

    install_interrupt_handlers()
    parser = build_parser()
    args = parser.parse_args(argv)
    domain = getattr(args, "domain_id", None)
    if domain is not None and not 0 <= domain <= 101:
        parser.error(f"--domain-id {domain}: use 0..101 (Fast DDS's port mapping on Linux)")
    from hybridnav_ros.process_group import DomainInUseError

    try:
        return args.func(args)
    except DomainInUseError as e:
        sys.stderr.write(f"launch.py: {e}\n")
        return 2


if __name__ == "__main__":
    sys.exit(main())
