#!/usr/bin/env python3
"""Speed of the whole node chain: `launch.py navigate` and `launch.py train` end to end.

For each code tree (this checkout, and with `--baseline DIR` an older checkout run
side by side, rounds interleaved so both see the same machine):
- `navigate` in lockstep on dynamic_8x8 with the shipped TD3+RRT policy, with and without
  the recorder: control steps per second, CPU ms per control step of every process after
  the first episode (start-up excluded; sampled from /proc), plan calls, failed plan calls
  and their wall time, the controller's scan -> cmd_vel latency, and bag bytes per step;
  all without the collision monitor (the baseline's five nodes), and for this checkout once
  more with it (`--safety monitor` and yielding to movers, what a plain `navigate` runs;
  the runs without the monitor pass `--yield 0`);
- the simulator node alone, stepped by an outside client with rclpy's defaults
  (SingleThreadedExecutor, subscribed to /scan, /odom and /clock), in every round;
- hybrid training (TD3+RRT, default preset, one update per step): steps per second, one
  run per tree after the rounds (some 200 s each; not interleaved, so noisier).

Writes results/bench_chain.json (date, commit, cpus, and whether other jobs ran beside it:
the load average before the run).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import threading
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "src"))

from hybridnav.records.atomic_write import write_json_atomic  # noqa: E402
from hybridnav.records.provenance import measurement_context  # noqa: E402

sys.path.insert(0, str(REPO / "scripts"))
from bench_train import bench_ros  # noqa: E402

TICKS = os.sysconf("SC_CLK_TCK")
WORLD = "worlds/dynamic_8x8.yaml"
FAILED_PLAN_S = 0.9  # a plan call this long counts as failed in a summary that has no count


def tree_env(tree: Path) -> dict[str, str]:
    env = dict(os.environ, PYTHONPATH=str(tree / "src"), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    env.pop("ROS_DOMAIN_ID", None)
    return env


def descendants(root: int) -> dict[int, tuple[int, str]]:
    """pid -> (utime + stime in ticks, name) for `root` and every process below it."""
    procs: dict[int, tuple[int, int, str]] = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            stat = Path(f"/proc/{entry}/stat").read_text()
            cmd = Path(f"/proc/{entry}/cmdline").read_bytes().split(b"\0")
        except OSError:
            continue
        fields = stat[stat.rindex(")") + 2 :].split()
        ppid, cpu = int(fields[1]), int(fields[11]) + int(fields[12])
        script = next((c.decode() for c in cmd if c.endswith(b".py")), "")
        procs[int(entry)] = (ppid, cpu, Path(script).stem.removesuffix("_node") or "other")
    keep, todo = {}, [root]
    while todo:
        pid = todo.pop()
        if pid in procs:
            keep[pid] = (procs[pid][1], procs[pid][2])
            todo += [p for p, (pp, _, _) in procs.items() if pp == pid]
    return keep


class CpuSampler:
    """CPU seconds per process name of a process tree, sampled every `period` s until it ends
    (the last sample of each process counts)."""

    def __init__(self, root: int, period: float = 0.2) -> None:
        self.root, self.period, self.last = root, period, {}
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _sample(self) -> None:
        for pid, (cpu, name) in descendants(self.root).items():
            # a zombie's cmdline is empty: keep the name it had while it ran
            self.last[pid] = (cpu, self.last.get(pid, (0, name))[1])

    def _run(self) -> None:
        while not self._stop.is_set():
            self._sample()
            self._stop.wait(self.period)

    def snapshot(self) -> dict[str, float]:
        """CPU seconds per process name now."""
        self._sample()
        return self._by_name()

    def stop(self) -> dict[str, float]:
        self._stop.set()
        self._thread.join()
        return self._by_name()

    def _by_name(self) -> dict[str, float]:
        out: dict[str, float] = {}
        for cpu, name in self.last.values():
            out[name] = out.get(name, 0.0) + cpu / TICKS
        return out


def navigate(tree: Path, episodes: int, record: bool, seed: int, safety: str = "off") -> dict:
    """One `navigate` run in `tree`; the collision monitor (`--safety`, where the tree has
    it) and yielding are off unless the monitor is asked for, so that old and new trees run
    the same five nodes."""
    with tempfile.TemporaryDirectory() as tmp:
        summary = Path(tmp) / "summary.json"
        cmd = [
            sys.executable, str(tree / "scripts/launch.py"), "navigate", "--world",
            str(tree / WORLD), "--episodes", str(episodes), "--seed", str(seed),
            "--policy", str(tree / "models/td3_rrt_default.pt"), "--planner", "rrt",
            "--summary", str(summary),
        ]  # fmt: skip
        if record:
            cmd += ["--record", str(Path(tmp) / "bag")]
        launch = (tree / "scripts/launch.py").read_text()
        if "--safety" in launch:
            cmd += ["--safety", safety]
        elif safety != "off":
            raise ValueError(f"{tree}: this launch.py has no collision monitor")
        if safety == "off" and "--yield" in launch:
            cmd += [
                "--yield",
                "0",
            ]  # the baseline's five nodes: the sub-goal manager tracks no movers
        proc = subprocess.Popen(
            cmd, cwd=tree, env=tree_env(tree), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
            text=True,
        )  # fmt: skip
        sampler = CpuSampler(proc.pid)
        # CPU between the end of the first episode (start-up, imports and policy load behind
        # us) and the end of the last (before the tear-down)
        lines, after_first, after_last = [], None, None
        for line in proc.stdout:
            lines.append(line)
            if line.startswith("episode "):
                after_last = sampler.snapshot()
                after_first = after_first or after_last
        proc.wait(timeout=1800)
        cpu = sampler.stop()
        if proc.returncode != 0:
            raise RuntimeError(f"navigate failed in {tree}:\n{''.join(lines)[-3000:]}")
        data = json.loads(summary.read_text())
        bag_bytes = sum(f.stat().st_size for f in (Path(tmp) / "bag").glob("*")) if record else 0
    eps = data["episodes"]
    steps = sum(e["steps"] for e in eps)
    later = max(steps - eps[0]["steps"], 1)  # steps of the episodes after the first
    calls = [t for e in eps for t in e["planning_time_per_call"]]
    if all("planning_failed" in e for e in eps):
        failed = sum(e["planning_failed"] for e in eps)
        failed_s = sum(e.get("planning_failed_time", 0.0) for e in eps)
    else:
        failed = sum(t >= FAILED_PLAN_S for t in calls)
        failed_s = sum(t for t in calls if t >= FAILED_PLAN_S)
    lat = [e["control_latency_median"] for e in eps if e["control_latency_median"] is not None]
    return {
        "record": record,
        "episodes": episodes,
        "outcomes": [e["outcome"] for e in eps],
        "steps": steps,
        "steps_per_s": data["steps_per_s"],
        "cpu_ms_per_step_incl_startup": {
            k: round(1e3 * v / steps, 3) for k, v in sorted(cpu.items())
        },
        "cpu_ms_per_step": {
            k: round(1e3 * (v - after_first.get(k, 0.0)) / later, 3)
            for k, v in sorted(after_last.items())
        },
        "cpu_ms_per_step_total": round(
            1e3 * (sum(after_last.values()) - sum(after_first.values())) / later, 3
        ),
        "plan_calls": len(calls),
        "plan_calls_failed": failed,
        "failed_plan_wall_s": round(failed_s, 3),
        "wall_s": round(sum(e["wall_time"] for e in eps), 3),
        "control_latency_median_ms": round(1e3 * statistics.median(lat), 3) if lat else None,
        "bag_bytes_per_step": round(bag_bytes / steps, 1) if record else None,
    }


SIM_CLIENT = r"""
import sys, time
import rclpy
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan
from hybridnav_msgs.srv import ResetEpisode
rclpy.init()
node = rclpy.create_node("bench_client")
got = {}
node.create_subscription(LaserScan, "/scan", lambda m: got.__setitem__("scan", m.header.stamp), 10)
node.create_subscription(Odometry, "/odom", lambda m: got.__setitem__("odom", m.header.stamp), 10)
node.create_subscription(Clock, "/clock", lambda m: None, 10)
pub = node.create_publisher(Twist, "/cmd_vel", 10)
reset = node.create_client(ResetEpisode, "/sim/reset")
reset.wait_for_service(timeout_sec=30)
while pub.get_subscription_count() == 0:
    rclpy.spin_once(node, timeout_sec=0.05)
def key(): return (got.get("scan"), got.get("odom"))
def fresh(before):
    s, o = key()
    return s is not None and s == o and s != before[0]
def new_episode(seed):
    f = reset.call_async(ResetEpisode.Request(seed=seed))
    while not f.done():
        rclpy.spin_once(node, timeout_sec=0.05)
    time.sleep(0.05)
    for _ in range(20):
        rclpy.spin_once(node, timeout_sec=0.01)
steps, n, seed = int(sys.argv[1]), 0, 1
new_episode(seed)
cmd = Twist(); cmd.angular.z = 1.0  # turning in place: no episode ends by collision
t0 = time.perf_counter()
while n < steps:
    before = key()
    pub.publish(cmd)
    while not fresh(before):
        rclpy.spin_once(node, timeout_sec=1.0)
    n += 1
    if n % 500 == 0:
        seed += 1
        t = time.perf_counter(); new_episode(seed); t0 += time.perf_counter() - t
print(steps / (time.perf_counter() - t0))
"""


def sim_outside_client(tree: Path, steps: int) -> float:
    env = tree_env(tree)
    with tempfile.TemporaryDirectory() as tmp:
        env["ROS_DOMAIN_ID"] = str(150 + os.getpid() % 60)
        log = Path(tmp) / "sim.log"
        with open(log, "wb") as f:
            sim = subprocess.Popen(
                [sys.executable, str(tree / "nodes/simulator_node.py"), "--ros-args", "-p",
                 f"world:={tree / WORLD}", "-p", "max_episode_steps:=100000"],
                cwd=tree, env=env, stdout=f, stderr=subprocess.STDOUT,
            )  # fmt: skip
        try:
            run = subprocess.run(
                [sys.executable, "-c", SIM_CLIENT, str(steps)],
                cwd=tree, env=env, capture_output=True, text=True, timeout=600,
            )  # fmt: skip
        finally:
            sim.terminate()
            try:
                sim.wait(10)
            except subprocess.TimeoutExpired:  # an old baseline may not stop on SIGTERM
                sim.kill()
                sim.wait()
        if run.returncode != 0:
            raise RuntimeError(f"outside client failed: {run.stderr[-2000:]}")
        return float(run.stdout.strip().splitlines()[-1])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline", type=Path, help="an older checkout, run side by side")
    ap.add_argument(
        "--baseline-commit", metavar="REV",
        help="check REV out into a temporary worktree and run it side by side",
    )  # fmt: skip
    ap.add_argument("--episodes", type=int, default=3)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--train-steps", type=int, default=4000)
    ap.add_argument("--sim-steps", type=int, default=3000)
    ap.add_argument("--skip-train", action="store_true")
    ap.add_argument("--out", type=Path, default=REPO / "results" / "bench_chain.json")
    args = ap.parse_args()
    worktree = None
    if args.baseline_commit:
        worktree = Path(tempfile.mkdtemp(prefix="hybridnav-baseline-"))
        git = ["git", "-C", str(REPO), "worktree"]
        subprocess.run([*git, "add", "--detach", str(worktree), args.baseline_commit], check=True)
        args.baseline = worktree
    try:
        return run(args)
    finally:
        if worktree is not None:
            subprocess.run([*git, "remove", "--force", str(worktree)], check=False)


def run(args: argparse.Namespace) -> int:
    trees = {"current": REPO} | ({"baseline": args.baseline.resolve()} if args.baseline else {})
    load_before = os.getloadavg()
    res: dict[str, dict] = {name: {"navigate": [], "navigate_no_record": []} for name in trees}
    res["current"]["navigate_monitor"] = []
    for k in range(args.rounds):
        for name, tree in trees.items():
            runs = [(True, "navigate", "off"), (False, "navigate_no_record", "off")]
            if name == "current":  # what a plain `navigate` runs: with the collision monitor
                runs.append((True, "navigate_monitor", "monitor"))
            for record, key, safety in runs:
                r = navigate(tree, args.episodes, record, seed=0, safety=safety)
                res[name][key].append(r)
                print(f"round {k} {name} {key}: {r['steps_per_s']:.0f} steps/s, "
                      f"{r['cpu_ms_per_step_total']:.1f} CPU ms/step", flush=True)  # fmt: skip
            # in every round too: measured once per tree it swung from 0.68x to 1.05x
            rate = sim_outside_client(tree, args.sim_steps)
            res[name].setdefault("sim_outside_client_runs", []).append(rate)
            print(f"round {k} {name}: simulator from an outside client {rate:.0f} steps/s",
                  flush=True)  # fmt: skip
    for name, tree in trees.items():
        runs = res[name]["sim_outside_client_runs"]
        res[name]["sim_outside_client_steps_per_s"] = statistics.median(runs)
        if not args.skip_train:
            res[name]["train_hybrid"] = bench_ros("rrt", args.train_steps, 1000, tree)
            print(f"{name}: hybrid training {res[name]['train_hybrid']}", flush=True)
    for r in res.values():
        for key in ("navigate", "navigate_no_record", "navigate_monitor"):
            if key not in r:
                continue
            runs = r[key]
            r[key + "_median"] = {
                m: statistics.median(x[m] for x in runs)
                for m in ("steps_per_s", "cpu_ms_per_step_total", "failed_plan_wall_s",
                          "control_latency_median_ms", "plan_calls", "plan_calls_failed")
            } | ({"bag_bytes_per_step": statistics.median(x["bag_bytes_per_step"] for x in runs)}
                 if key != "navigate_no_record" else {})  # fmt: skip
    baseline_commit = None
    if args.baseline:
        git = ["git", "rev-parse", "HEAD"]
        baseline_commit = subprocess.run(
            git, cwd=args.baseline, capture_output=True, text=True
        ).stdout.strip()
    out = {
        **measurement_context(load_before),
        "baseline_commit": baseline_commit,
        "episodes_per_run": args.episodes,
        "rounds": args.rounds,
        "results": res,
    }
    if args.baseline:
        cur, base = res["current"], res["baseline"]
        out["ratios_current_over_baseline"] = {
            "navigate_steps_per_s": cur["navigate_median"]["steps_per_s"]
            / base["navigate_median"]["steps_per_s"],
            "cpu_ms_per_step": cur["navigate_median"]["cpu_ms_per_step_total"]
            / base["navigate_median"]["cpu_ms_per_step_total"],
            "sim_outside_client": cur["sim_outside_client_steps_per_s"]
            / base["sim_outside_client_steps_per_s"],
        }
    write_json_atomic(args.out, out)
    print(json.dumps(out.get("ratios_current_over_baseline", {}), indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
