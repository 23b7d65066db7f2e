#!/usr/bin/env python3
"""Reproduce the paper's evaluation: train, evaluate, and write Tables 1-3 and Figures 5-9.

    python scripts/reproduce.py --seeds 3 --jobs 1          # the campaign (paper preset, 300k)
    python scripts/reproduce.py --quick                     # 20k steps, 2 seeds, 20 scenarios
                                                            # (runs/ and results/paper_quick)

Runs (each its own `launch.py` chain on its own ROS domain, one torch thread): TD3+RRT with
transfer, TD3, DDPG and SAC alone, and TD3+RRT without transfer (Figure 8), `--seeds` each,
with the `paper` preset; each trained run's final evaluation on the fixed scenarios (the
learned controller alone); then the TD3+RRT controllers with A* and PRM (Table 3), and one
fixed scenario recorded for TD3+RRT, TD3 and SAC (Figure 9). Everything goes under `--runs`;
the tables, figures and `campaign.json` (budgets, seeds, wall time per job) under `--out`.
Resumable: a finished job is never run again, a killed training resumes from its last
checkpoint with the same command. `--jobs N` runs N jobs side by side; `--ray ADDRESS` (or
`local`) sends them to a Ray cluster instead (`pip install -e '.[cluster]'`; the runs
directory must be shared by the cluster's machines).
"""

from __future__ import annotations

import argparse
import contextlib
import itertools
import json
import signal
import sys
import threading
import time
import warnings
from collections.abc import Callable
from concurrent.futures import FIRST_COMPLETED, Future, ThreadPoolExecutor, wait
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "src"))
sys.path.insert(0, str(REPO / "scripts"))  # its siblings plot_bag and ship_model, imported lazily
LAUNCH = [sys.executable, str(REPO / "scripts/launch.py")]
DEFAULT_WORLD = REPO / "worlds/dynamic_8x8.yaml"
FIG9_COLOURS = {"td3_rrt": "red", "td3": "gold", "sac": "green"}
# The extra rows: the shipped `default`-preset TD3+RRT policies (trained outside the campaign,
# see their cards), evaluated on the campaign's scenarios alone and as `navigate` runs them.
DEFAULT_POLICIES = ["models/td3_rrt_default.pt", "models/td3_rrt_default_seed1.pt"]
# the learned controller alone: no monitor, goal approach, stall recovery, reverse or yield
ALONE = ["--safety", "off", "--goal-approach", "0", "--stall-window", "0", "--reverse", "0",
         "--yield", "0"]  # fmt: skip
DEFAULT_FLAGS = {
    "default_alone": ALONE,
    # launch.py's defaults: collision monitor, reverse 0.1, approach 0.5, yield 6
    "default_navigate": [],
}
# A classical baseline the paper did not run (issue 27), in every world: the dynamic window
# approach (nodes/dwa_controller_node.py) on the RRT's sub-goals and straight to the goal,
# alone as the learned controllers are; deterministic, so one evaluation each. Run name ->
# planner.
DWA_RUNS = {"dwa_rrt": "rrt", "dwa": "none"}


@dataclass(frozen=True)
class Config:
    name: str
    algorithm: str
    planner: str  # rrt | none
    transfer: bool


CONFIGS = [
    Config("td3_rrt", "td3", "rrt", True),
    Config("td3", "td3", "none", False),
    Config("ddpg", "ddpg", "none", False),
    Config("sac", "sac", "none", False),
    Config("td3_rrt_scratch", "td3", "rrt", False),
]
TABLE2_CONFIGS = CONFIGS[:4]


def is_default_world(world: Path) -> bool:
    """The campaign's own world (dynamic_8x8) runs everything; another world (`--world`, issue
    27: the paper's course) runs Table 2's four configurations and their figures only."""
    return world.resolve() == DEFAULT_WORLD.resolve()


def configs_for(world: Path) -> list[Config]:
    return CONFIGS if is_default_world(world) else TABLE2_CONFIGS


@dataclass
class Job:
    name: str
    cmd: list[str]
    done: Path  # exists (and is complete) once the job has finished
    log: Path
    steps: int = 0  # training steps, for the per-run rate
    needs: list[str] = field(default_factory=list)

    @property
    def training(self) -> bool:
        return self.done.name == "final_eval.json"

    def finished(self) -> bool:
        if not self.done.exists():
            return False
        if self.training:  # finished at its full budget
            return json.loads(self.done.read_text()).get("global_step", -1) >= self.steps
        return True

    def progress(self) -> str:
        """Where a training stands, from the last row of its train.csv ("source": its
        transfer stage); an evaluation says nothing."""
        if not self.training:
            return ""
        run = self.done.parent
        step = last_step(run / "train.csv")
        if step is not None:
            return f"{step // 1000}k/{self.steps // 1000}k"
        source = last_step(run / "source" / "train.csv")
        return f"source {source // 1000}k" if source is not None else "starting"


def last_step(train_csv: Path) -> int | None:
    """The global step of a train.csv's last row (None: no file or no row yet)."""
    try:
        with open(train_csv, "rb") as f:
            f.seek(max(f.seek(0, 2) - 4096, 0))
            rows = f.read().decode(errors="replace").strip().splitlines()
    except FileNotFoundError:
        return None
    field0 = rows[-1].split(",")[0] if rows else ""
    return int(field0) if field0.isdigit() else None


def derived_preset(base: str, steps: int, transfer_steps: int, scenarios: int, runs: Path) -> Path:
    """The base preset with the campaign's transfer budget and final-evaluation size (and, for
    tiny test budgets, fewer random steps before learning)."""
    data = yaml.safe_load((REPO / "config/presets" / f"{base}.yaml").read_text())
    data.setdefault("transfer", {})["steps"] = transfer_steps
    tr = data.setdefault("training", {})
    tr["final_eval_episodes"] = scenarios
    tr["learning_starts"] = min(int(tr.get("learning_starts", 5000)), max(steps // 4, 100))
    tr["eval_every"] = min(int(tr.get("eval_every", 25_000)), max(steps // 4, 100))
    tr["eval_episodes"] = min(int(tr.get("eval_episodes", 20)), scenarios)
    tr["checkpoint_every"] = min(int(tr.get("checkpoint_every", 10_000)), max(steps // 4, 100))
    path = runs / "presets" / f"{base}_{steps}_steps_{transfer_steps}_transfer.yaml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def campaign(args: argparse.Namespace, runs: Path) -> list[Job]:
    preset = derived_preset(args.preset, args.steps, args.transfer_steps, args.scenarios, runs)
    world = str(args.world)
    jobs = []
    for seed in range(args.seeds):
        for c in configs_for(args.world):
            out = runs / f"{c.name}_seed{seed}"
            cmd = [*LAUNCH, "train", "--algorithm", c.algorithm, "--planner", c.planner,
                   "--world", world, "--steps", str(args.steps), "--preset", str(preset),
                   "--seed", str(seed), "--out", str(out), "--final-eval", str(args.scenarios),
                   "--eval-jobs", "1", *(["--transfer"] if c.transfer else []),
                   *(["--in-process"] if args.in_process else [])]  # fmt: skip
            log = runs / "logs" / f"{out.name}.log"
            jobs.append(Job(out.name, cmd, out / "final_eval.json", log, args.steps))
        if not is_default_world(args.world):
            continue
        trained = runs / f"td3_rrt_seed{seed}"
        for planner in ("astar", "prm"):  # Table 3; its RRT row is the training's own evaluation
            out = runs / f"table3_{planner}_seed{seed}"
            cmd = [*LAUNCH, "evaluate", "--world", world,
                   "--policy", str(trained / "checkpoint.pt"), "--planner", planner,
                   *ALONE, "--scenarios", str(args.scenarios),
                   "--scenario-seed", "1000", "--jobs", "1",
                   "--out", str(out)]  # fmt: skip
            jobs.append(Job(out.name, cmd, out / "summary.json", runs / "logs" / f"{out.name}.log",
                            needs=[trained.name]))  # fmt: skip
    for name, planner in DWA_RUNS.items():
        out = runs / name
        cmd = [*LAUNCH, "evaluate", "--world", world, "--controller", "dwa", "--planner", planner,
               *ALONE, "--scenarios", str(args.scenarios), "--scenario-seed", "1000",
               "--jobs", "1", "--out", str(out)]  # fmt: skip
        jobs.append(Job(name, cmd, out / "summary.json", runs / "logs" / f"{name}.log"))
    if not is_default_world(args.world):
        return jobs
    shipped = range(min(args.seeds, len(DEFAULT_POLICIES)))  # one shipped policy per seed
    for (name, flags), k in itertools.product(DEFAULT_FLAGS.items(), shipped):
        out = runs / f"{name}_seed{k}"
        cmd = [*LAUNCH, "evaluate", "--world", world, "--policy", str(REPO / DEFAULT_POLICIES[k]),
               "--planner", "rrt", *flags, "--scenarios", str(args.scenarios),
               "--scenario-seed", "1000", "--jobs", "1", "--out", str(out)]  # fmt: skip
        jobs.append(Job(out.name, cmd, out / "summary.json", runs / "logs" / f"{out.name}.log"))
    for name in FIG9_COLOURS:  # Figure 9: one fixed scenario, seed 0's policies
        trained = runs / f"{name}_seed0"
        bag = runs / "fig9" / f"{name}_bag"
        planner = "rrt" if name == "td3_rrt" else "none"
        cmd = [*LAUNCH, "navigate", "--world", world, "--policy", str(trained / "checkpoint.pt"),
               "--planner", planner, *ALONE, "--episodes", "1", "--seed", "1000",
               "--first-episode", str(args.fig9_episode), "--record", str(bag),
               "--summary", str(runs / "fig9" / f"{name}.json")]  # fmt: skip
        jobs.append(Job(f"fig9_{name}", cmd, runs / "fig9" / f"{name}.json",
                        runs / "logs" / f"fig9_{name}.log", needs=[trained.name]))  # fmt: skip
    return jobs


def run_jobs(jobs: list[Job], args: argparse.Namespace, record: dict,
             record_path: Path | None = None) -> list[str]:  # fmt: skip
    """Run the unfinished jobs, those another job needs first; the names of the failed ones.
    Each job's exit code and wall time go into `record`, saved to `record_path` as it ends."""
    from tqdm import tqdm

    from hybridnav.records.atomic_write import write_json_atomic
    from hybridnav_ros.campaign_jobs import allow_starts, run_command

    allow_starts()

    finished = {j.name for j in jobs if j.finished()}
    todo = [j for j in jobs if j.name not in finished]
    skipped = [j.name for j in jobs if j.name in finished]
    print(f"reproduce: {len(jobs)} jobs, {len(skipped)} finished before, {len(todo)} to run",
          flush=True)  # fmt: skip
    failed: list[str] = []
    bar = tqdm(total=len(todo), unit="job", desc="reproduce")
    done_names = set(skipped)

    running: dict[str, Job] = {}  # the pool's jobs that run now, by name
    last = ""  # how the last job ended

    def note(job: Job, rc: int, wall: float) -> None:
        nonlocal last
        # A training's wall includes its transfer stage and evaluation. A job stopped and
        # resumed adds up the wall of every recorded call; its rate is given once finished.
        before = record["jobs"].get(job.name, {})
        resumed = before.get("exit_code", 0) != 0
        total = wall + (before.get("wall_s", 0.0) if resumed else 0.0)
        ok = rc == 0 and job.finished()
        record["jobs"][job.name] = {
            "exit_code": rc, "wall_s": round(total, 1), "steps": job.steps,
            "calls": (before.get("calls", 1) + 1) if resumed else 1,
            "steps_per_wall_s": round(job.steps / total, 1) if job.steps and ok else None,
        }  # fmt: skip
        if ok:
            done_names.add(job.name)
        else:
            failed.append(job.name)
        if record_path is not None:  # a campaign killed later keeps what it measured
            write_json_atomic(record_path, record)
        last = f"{job.name}: {'ok' if job.name in done_names else f'exit {rc}'}"
        bar.update()
        show()

    def blocked(job: Job) -> None:  # a job it needs failed: it cannot run
        failed.append(job.name)
        bar.update()

    def show() -> None:
        now = ", ".join(f"{j.name} {j.progress()}".strip() for j in list(running.values()))
        bar.set_postfix_str("; ".join(t for t in (last, now and f"running {now}") if t))

    def tracked(job: Job) -> tuple[int, float]:
        running[job.name] = job
        try:
            return run_command(job.cmd, str(job.log), str(REPO))
        finally:
            running.pop(job.name, None)

    def tick() -> None:  # a campaign's trainings run for hours: their steps on the bar
        while not ticking.wait(30):
            show()

    ticking = threading.Event()
    threading.Thread(target=tick, daemon=True).start()

    try:
        if args.ray:
            run_on_ray(todo, args, done_names, note, blocked)
        else:
            run_in_pool(todo, args.jobs, tracked, done_names, note, blocked)
    finally:
        ticking.set()
        bar.close()
    return failed


def next_ready(waiting: list[Job], done: set[str]) -> Job | None:
    """The first waiting job whose needs have all finished: trainings before evaluations (the
    longest first keeps the slots full at the end), else in campaign order."""
    ready = [j for j in waiting if set(j.needs) <= done]
    return min(ready, key=lambda j: not j.training) if ready else None


def drop_blocked(
    waiting: list[Job], done: set[str], running: list[Job], blocked: Callable[[Job], None]
) -> None:
    """Take out the jobs that can never run: one they need is neither finished, running, nor
    waiting (it failed)."""
    alive = done | {j.name for j in running} | {j.name for j in waiting}
    for j in [j for j in waiting if not set(j.needs) <= alive]:
        waiting.remove(j)
        blocked(j)
    if waiting and not running and next_ready(waiting, done) is None:  # needs nothing here runs
        for j in list(waiting):
            waiting.remove(j)
            blocked(j)


def schedule(
    todo: list[Job],
    slots: int,
    submit: Callable[[Job], Any],
    wait_one: Callable[[list], tuple[Any, tuple[int, float]]],
    running: dict,
    done: set[str],
    note: Callable[[Job, int, float], None],
    blocked: Callable[[Job], None],
) -> None:
    """At most `slots` jobs at a time; each starts as soon as a slot is free and the jobs it
    needs have finished (an evaluation need not wait for the last, unrelated training).
    `submit` starts a job and gives its handle (kept in `running`), `wait_one` waits for one
    of the handles to end: (handle, (exit code, wall s))."""
    waiting = list(todo)
    while True:
        drop_blocked(waiting, done, list(running.values()), blocked)
        while len(running) < slots and (job := next_ready(waiting, done)) is not None:
            waiting.remove(job)
            running[submit(job)] = job
        if not running:
            break
        handle, result = wait_one(list(running))
        note(running.pop(handle), *result)


def run_in_pool(
    todo: list[Job],
    slots: int,
    tracked: Callable[[Job], tuple[int, float]],
    done: set[str],
    note: Callable[[Job, int, float], None],
    blocked: Callable[[Job], None],
) -> None:
    """`schedule` on a thread pool of `slots` workers."""
    running: dict[Future, Job] = {}
    pool = ThreadPoolExecutor(max_workers=slots)

    def wait_one(futures: list[Future]) -> tuple[Future, tuple[int, float]]:
        fut = next(iter(wait(futures, return_when=FIRST_COMPLETED)[0]))
        return fut, fut.result()

    try:
        schedule(todo, slots, lambda j: pool.submit(tracked, j), wait_one, running, done,
                 note, blocked)  # fmt: skip
    except BaseException:
        # Ctrl-C (a terminal's reached the running jobs too, and they save), SIGTERM (see
        # stop) or an error: start no other job; note the ones that were running once ended
        pool.shutdown(wait=True, cancel_futures=True)
        for fut, j in running.items():
            if fut.done() and not fut.cancelled():
                note(j, *fut.result())
        raise
    pool.shutdown()


def stop(signum: int, frame: object) -> None:
    """SIGTERM (`kill -TERM`) as Ctrl-C: the running jobs get SIGINT and save, none queued
    starts."""
    from hybridnav_ros.campaign_jobs import interrupt_running

    n = interrupt_running()
    with contextlib.suppress(OSError):  # its terminal or pipe may be gone (a parent killed)
        sys.stderr.write(f"reproduce.py: signal {signum}: stopping {n} running job(s)\n")
    raise KeyboardInterrupt


def run_on_ray(
    todo: list[Job],
    args: argparse.Namespace,
    done: set[str],
    note: Callable[[Job, int, float], None],
    blocked: Callable[[Job], None],
) -> None:
    """Every job as a Ray task claiming `--cpus-per-job` CPUs, submitted once the jobs it
    needs have finished; the cluster queues what it cannot run yet."""
    try:
        import ray
    except ImportError:
        raise SystemExit("reproduce.py: --ray needs ray: pip install -e '.[cluster]'") from None
    from hybridnav_ros.campaign_jobs import run_command

    if not ray.is_initialized():
        if args.ray == "local":  # a one-machine cluster, on loopback only
            ray.init(num_cpus=args.jobs * args.cpus_per_job, include_dashboard=False,
                     log_to_driver=False, _node_ip_address="127.0.0.1")  # fmt: skip
        else:
            ray.init(address=args.ray, log_to_driver=False)
    remote = ray.remote(num_cpus=args.cpus_per_job)(run_command)

    def wait_one(refs: list) -> tuple[Any, tuple[int, float]]:
        ready, _ = ray.wait(refs, num_returns=1)
        return ready[0], ray.get(ready[0])

    schedule(todo, len(todo), lambda j: remote.remote(j.cmd, str(j.log), str(REPO)), wait_one,
             {}, done, note, blocked)  # fmt: skip


# -- the outputs ------------------------------------------------------------------------------
def trained(run: Path) -> bool:
    """A training counts in the tables and figures once its final evaluation is written (a run
    still training would mix a shorter curve into the seeds' mean)."""
    return (run / "final_eval" / "summary.json").exists()


def load_summaries(runs: Path, seeds: int) -> tuple[dict, dict, dict, dict]:
    def read(path: Path) -> dict | None:
        return json.loads(path.read_text()) if path.exists() else None

    table2, table3 = {}, {"astar": [], "rrt": [], "prm": []}
    for c in CONFIGS:
        found = [read(runs / f"{c.name}_seed{k}" / "final_eval" / "summary.json")
                 for k in range(seeds)]  # fmt: skip
        table2[c.name] = [s for s in found if s]
    table3["rrt"] = table2["td3_rrt"]
    for planner in ("astar", "prm"):
        found = [read(runs / f"table3_{planner}_seed{k}" / "summary.json") for k in range(seeds)]
        table3[planner] = [s for s in found if s]
    extra = {"td3_rrt": table2["td3_rrt"]}
    for name in DEFAULT_FLAGS:
        found = [read(runs / f"{name}_seed{k}" / "summary.json") for k in range(seeds)]
        extra[name] = [s for s in found if s]
    dwa = {name: [s] for name in DWA_RUNS if (s := read(runs / name / "summary.json"))}
    return table2, table3, extra, dwa


def binned(run: Path, steps: int, bins: int, what: str) -> list[float]:
    """One value per step bin of a run: mean episode return, collision share, or mean Q."""
    import csv

    import numpy as np

    edges = np.linspace(0, steps, bins + 1)
    name = "train.csv" if what == "q" else "episodes.csv"
    with open(run / name, newline="") as f:
        rows = list(csv.DictReader(f))
    out = []
    for lo, hi in itertools.pairwise(edges):
        sel = [r for r in rows if lo < int(r["global_step"]) <= hi]
        if what == "return":
            vals = [float(r["return"]) for r in sel]
        elif what == "collision":
            vals = [float(r["outcome"] == "COLLISION") for r in sel]
        else:
            vals = [float(r["q"]) for r in sel if r["q"] not in ("", "nan")]
        out.append(float(np.mean(vals)) if vals else float("nan"))
    return out


def curve_figure(runs: Path, names: list[str], seeds: int, steps: int, what: str, title: str,
                 ylabel: str, png: Path, world: str) -> None:  # fmt: skip
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    from hybridnav.evaluation.paper_tables import NAMES

    bins = 30
    x = (np.arange(bins) + 0.5) * steps / bins
    fig, ax = plt.subplots(figsize=(7, 4))
    for name in names:
        dirs = [runs / f"{name}_seed{k}" for k in range(seeds)]
        ys = np.array([binned(d, steps, bins, what) for d in dirs if trained(d)])
        if not len(ys):
            continue
        with warnings.catch_warnings():  # a bin no seed has data in is NaN, and says so
            warnings.simplefilter("ignore", RuntimeWarning)
            m, s = np.nanmean(ys, axis=0), np.nanstd(ys, axis=0)
        seeds_text = f"{len(ys)} seed" + ("s" if len(ys) > 1 else "")
        (line,) = ax.plot(x, m, label=f"{NAMES[name]} ({seeds_text})")
        ax.fill_between(x, m - s, m + s, color=line.get_color(), alpha=0.2)
    ax.set_xlabel(f"training steps in {world}")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend()
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)


def trajectories_figure(runs: Path, episode: int, png: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    import plot_bag
    from hybridnav.evaluation.paper_tables import NAMES

    fig, ax = plt.subplots(figsize=(6, 6))
    drawn_map = False
    for name, colour in FIG9_COLOURS.items():
        bag = runs / "fig9" / f"{name}_bag"
        if not bag.exists():
            continue
        data = plot_bag.read_bag(bag)
        m = data["map"]
        if m is not None and not drawn_map:
            grid = np.asarray(m.data, np.int16).reshape(m.info.height, m.info.width)
            ox, oy, r = m.info.origin.position.x, m.info.origin.position.y, m.info.resolution
            ax.imshow(grid >= 50, origin="lower", cmap="Greys", alpha=0.6,
                      extent=(ox, ox + m.info.width * r, oy, oy + m.info.height * r))  # fmt: skip
            drawn_map = True
        xy = np.array([(x, y) for _t, x, y in data["odom"]]).reshape(-1, 2)
        if not len(xy):
            sys.stderr.write(f"reproduce: Figure 9: {bag} has no /odom; {name} left out\n")
            continue
        outcome = json.loads((runs / "fig9" / f"{name}.json").read_text())["episodes"][0]["outcome"]
        ax.plot(xy[:, 0], xy[:, 1], color=colour, lw=2, label=f"{NAMES[name]}: {outcome.lower()}")
        ax.plot(*xy[-1], "x", color=colour, ms=9, mew=2)  # where it ended (also if it never moved)
        if data["goals"]:
            ax.add_patch(plt.Circle(data["goals"][0], 0.2, color="red", fill=False, lw=2))
        ax.plot(*xy[0], "ko")
    ax.set_aspect("equal")
    ax.set_title(f"episode {episode} of scenario seed 1000 (dynamic_8x8)")
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc="upper right", fontsize=8)
    else:  # the campaign records these after all its trainings
        ax.text(0.5, 0.5, "no trajectory recorded yet:\nreproduce.py records Figure 9 after\n"
                "the campaign's trainings, with seed 0's\nTD3+RRT, TD3 and SAC policies",
                ha="center", va="center", transform=ax.transAxes)  # fmt: skip
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)


def training_time(run: Path) -> tuple[int, float]:
    """Steps and seconds of a run's training loops (the transfer stage's too), as its
    train.csv files log them (ship_model's count; periodic evaluations included)."""
    from ship_model import logged_training as logged

    parts = [logged(p) for p in (run / "source" / "train.csv", run / "train.csv") if p.exists()]
    return sum(p[0] for p in parts), sum(p[1] for p in parts)


def cost_table(runs: Path, record: dict) -> str:
    lines = ["| run | steps (transfer stage included) | training time (h) | steps per second |",
             "| --- | --- | --- | --- |"]  # fmt: skip
    total_steps, total_s = 0, 0.0
    rows = []
    for run in sorted(p for p in runs.glob("*_seed*") if trained(p)):
        steps, seconds = training_time(run)
        total_steps, total_s = total_steps + steps, total_s + seconds
        rows.append((run.name, steps, seconds))
    for name, steps, seconds in [*rows, ("all", total_steps, total_s)]:
        rate = f"{steps / seconds:.0f}" if seconds else "n/a (no 1000-step window logged)"
        lines.append(f"| {name} | {steps} | {seconds / 3600:.2f} | {rate} |")
    calls = record.get("wall_s_by_call", [])
    lines += ["", f"Wall time of the {len(calls)} recorded call(s) of this command: "
              f"{sum(calls) / 3600:.2f} h, {record.get('jobs_side_by_side', '?')} job(s) side "
              "by side in the last; per job in `campaign.json`."]  # fmt: skip
    return "\n".join(lines)


def write_outputs(args: argparse.Namespace, runs: Path, out: Path, record: dict) -> None:
    from hybridnav.evaluation.paper_tables import (
        NAMES,
        steps_text,
        table1,
        table2,
        table2_worlds,
        table3,
        table_default,
        table_dwa,
        table_outcomes,
    )
    from hybridnav.records.atomic_write import write_json_atomic, write_text_atomic
    from hybridnav.records.provenance import repo_relative

    out.mkdir(parents=True, exist_ok=True)
    t2, t3, extra, dwa = load_summaries(runs, args.seeds)
    configs = configs_for(args.world)
    dirs = {c.name: [runs / f"{c.name}_seed{k}" for k in range(args.seeds)
                     if trained(runs / f"{c.name}_seed{k}")]
            for c in configs}  # fmt: skip
    t2 = {c.name: t2[c.name] for c in configs}
    window = min(50_000, args.steps // 2)
    world = args.world.stem
    head = [
        "# The paper's tables, from our runs",
        "",
        f"Written by `scripts/reproduce.py {' '.join(sys.argv[1:])}` from the runs in "
        f"`{repo_relative(runs)}`: "
        f"preset `{args.preset}`, {args.steps} {world} steps, TD3+RRT after "
        f"{args.transfer_steps} "
        f"static_4x4 steps, seeds 0..{args.seeds - 1}, {args.scenarios} fixed scenarios of "
        f"{world} (seed 1000), the learned controller alone (no collision monitor, no goal "
        "approach). Across seeds: mean ± std [95% t-interval]. Numbers under `paper:` are the "
        "paper's.",
        "",
        f"## Table 1: convergence over the last {steps_text(window)} training steps",
        "",
        table1(dirs, window),
        "",
        "## Table 2: overall comparison",
        "",
        table2({k: v for k, v in t2.items() if k != "td3_rrt_scratch"}),
        "",
        "## A classical baseline the paper did not run: DWA",
        "",
        "The dynamic window approach (`launch.py evaluate --controller dwa`), alone as the "
        "learned controllers above are (no collision monitor, no goal approach, no yielding), "
        f"on the same {args.scenarios} scenarios: on the RRT's sub-goals as TD3+RRT, and "
        "straight to the goal as TD3. It has no seed (one evaluation each); its computation "
        "time is the controller's own, as the learned ones' is theirs.",
        "",
        table_dwa({**t2, **dwa}),
        "",
    ]  # fmt: skip
    default_world_only = [
        "## Table 3: global planner with the same TD3+RRT controller",
        "",
        table3(t3),
        "",
        "## Extra rows: the `default` preset, what the project recommends",
        "",
        "The shipped `default`-preset TD3+RRT policies (`models/td3_rrt_default.pt`, seed 0, and "
        "`models/td3_rrt_default_seed1.pt`; 50k static_4x4 + 120k dynamic_8x8 steps, trained "
        "outside this campaign: see their cards in `models/`), on the same scenarios, beside "
        "this campaign's `paper`-preset TD3+RRT and the paper's.",
        "",
        table_default(extra),
        "",
    ]  # fmt: skip
    full = is_default_world(args.world)
    both = []
    if not full and (args.compare_runs / "campaign.json").exists():
        c2, _, _, c_dwa = load_summaries(args.compare_runs, args.seeds)
        there = json.loads((args.compare_runs / "campaign.json").read_text())
        seeds = ", ".join(f"{NAMES[c.name]} {len(c2.get(c.name, []))} / {len(t2.get(c.name, []))}"
                          for c in TABLE2_CONFIGS)  # fmt: skip
        both = [
            "## Table 2 in both worlds",
            "",
            f"This campaign's final evaluations beside those of the {DEFAULT_WORLD.stem} "
            f"campaign in `{repo_relative(args.compare_runs)}` (preset `{there.get('preset')}`, "
            f"{there.get('steps')} steps, "
            f"TD3+RRT after {there.get('transfer_steps')} static_4x4 steps, "
            f"{there.get('scenarios')} scenarios), "
            f"and the paper's; Welch's p-value between the two worlds, seed against seed "
            f"(seeds in {DEFAULT_WORLD.stem} / {world}: {seeds}; DWA has one evaluation a "
            "world). The paper gives collisions only for TD3+RRT (\"near 8%\", section 5.2).",
            "",
            table2_worlds({**c2, **c_dwa}, {**t2, **dwa}, DEFAULT_WORLD.stem, world),
            "",
        ]  # fmt: skip
    tail = [
        "## How the episodes ended",
        "",
        "The final evaluations above, each episode's end in % of the scenarios (mean over "
        "seeds): collisions by what was hit, timeouts by class (`launch.py evaluate`'s "
        "failure table; stuck: hardly moves, oscillating: turns back and forth, blocked: an "
        "appeared box in the way, wandering: moves about without arriving).",
        "",
        table_outcomes({**t2, **dwa}),
        "",
        "## What the campaign cost",
        "",
        cost_table(runs, record),
        "",
    ]  # fmt: skip
    text = "\n".join([*head, *(default_world_only if full else []), *both, *tail])
    write_text_atomic(out / "tables.md", text)
    four = [c.name for c in TABLE2_CONFIGS]
    curve = {"runs": runs, "seeds": args.seeds, "steps": args.steps, "world": world}
    curve_figure(**curve, names=four, what="return", title="Figure 5: episode return",
                 ylabel="return (mean ± std over seeds)", png=out / "fig5_reward.png")  # fmt: skip
    curve_figure(**curve, names=four, what="collision", title="Figure 6: collision rate",
                 ylabel="share of episodes ending in a collision",
                 png=out / "fig6_collision.png")  # fmt: skip
    curve_figure(**curve, names=four, what="q", title="Figure 7: value estimate",
                 ylabel="mean Q of a sampled batch (every 1000 steps)",
                 png=out / "fig7_value.png")  # fmt: skip
    if full:
        curve_figure(**curve, names=["td3_rrt", "td3_rrt_scratch"], what="return",
                     title="Figure 8: with and without transfer",
                     ylabel="return (mean ± std over seeds)",
                     png=out / "fig8_transfer.png")  # fmt: skip
        trajectories_figure(runs, args.fig9_episode, out / "fig9_trajectories.png")
    write_json_atomic(out / "campaign.json", record)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--quick", action="store_true",
        help="20k steps, 10k transfer steps, 2 seeds, 20 scenarios (unless given); sized for "
        "the 60 min target with --jobs 2 on 2 cores",
    )  # fmt: skip
    ap.add_argument("--seeds", type=int, help="seeds 0..N-1 (default 3; --quick 2)")
    ap.add_argument(
        "--world", type=Path, default=DEFAULT_WORLD,
        help="the campaign's world (default dynamic_8x8: everything; another world, such as "
        "worlds/paper_8x8.yaml: Table 2's four configurations, Tables 1-2, Figures 5-7)",
    )  # fmt: skip
    ap.add_argument("--steps", type=int, help="steps per run in --world (default 300000)")
    ap.add_argument("--transfer-steps", type=int, help="static_4x4 steps first (default 50000)")
    ap.add_argument("--scenarios", type=int, help="fixed scenarios per evaluation (default 100)")
    ap.add_argument("--preset", default="paper", help="training preset (config/presets)")
    ap.add_argument("--fig9-episode", type=int, default=0, help="Figure 9's fixed scenario")
    ap.add_argument(
        "--jobs", type=int, default=1,
        help="jobs side by side (a training takes one core; through ROS, or an evaluation, two)",
    )  # fmt: skip
    ap.add_argument(
        "--in-process", action=argparse.BooleanOptionalAction, default=True,
        help="train with `launch.py train --in-process` (the default: one process per run, no "
        "nodes, about a third of the CPU a step, see bench_train; evaluations still run "
        "through ROS); --no-in-process trains through the ROS trainer node",
    )  # fmt: skip
    ap.add_argument(
        "--report", action="store_true",
        help="run nothing: write the tables and figures from the runs finished so far",
    )  # fmt: skip
    ap.add_argument(
        "--compare-runs", type=Path, default=REPO / "models/in_training/paper",
        help="with another --world: dynamic_8x8's runs, whose final evaluations Table 2 in "
        "both worlds sets beside this world's (default: the committed campaign's)",
    )  # fmt: skip
    ap.add_argument("--ray", metavar="ADDRESS", help="run the jobs on Ray: an address or local")
    ap.add_argument("--cpus-per-job", type=int, default=2, help="CPUs each Ray task claims")
    ap.add_argument("--runs", help="where the runs go (runs/paper, runs/paper_WORLD for another "
                    "--world; --quick adds _quick)")  # fmt: skip
    ap.add_argument("--out", help="tables and figures (results/paper, results/paper_WORLD; "
                    "--quick adds _quick)")  # fmt: skip
    args = ap.parse_args(argv)
    quick = {"seeds": 2, "steps": 20_000, "transfer_steps": 10_000, "scenarios": 20}
    full = {"seeds": 3, "steps": 300_000, "transfer_steps": 50_000, "scenarios": 100}
    for k, v in (quick if args.quick else full).items():
        if getattr(args, k) is None:
            setattr(args, k, v)
    args.world = args.world.resolve()
    if not args.world.is_file():
        ap.error(f"--world {args.world}: no such file")
    tag = ("paper" if is_default_world(args.world) else f"paper_{args.world.stem}") + (
        "_quick" if args.quick else ""
    )
    runs = Path(args.runs or REPO / "runs" / tag).resolve()
    out = Path(args.out or REPO / "results" / tag).resolve()
    runs.mkdir(parents=True, exist_ok=True)

    from hybridnav.records.atomic_write import write_json_atomic
    from hybridnav.records.provenance import measurement_context, repo_relative

    jobs = campaign(args, runs)
    record_path = runs / "campaign.json"
    record = json.loads(record_path.read_text()) if record_path.exists() else {"jobs": {}}
    if args.report:
        done = sum(j.finished() for j in jobs)
        print(f"reproduce: {len(jobs)} jobs, {done} finished; tables from those", flush=True)
        write_outputs(args, runs, out, record)
        print(f"reproduce: tables and figures in {out}")
        return 0
    record.update({"context": measurement_context(), "world": repo_relative(args.world),
                   "seeds": args.seeds, "steps": args.steps,
                   "transfer_steps": args.transfer_steps, "scenarios": args.scenarios,
                   "preset": args.preset, "jobs_side_by_side": args.jobs,
                   "backend": f"ray {args.ray}" if args.ray else "process pool"})  # fmt: skip

    signal.signal(signal.SIGTERM, stop)
    t0 = time.monotonic()
    try:
        failed = run_jobs(jobs, args, record, record_path)
    except KeyboardInterrupt:
        sys.stderr.write("reproduce.py: stopped: the runs saved; rerun to resume\n")
        return 130
    finally:
        record.setdefault("wall_s_by_call", []).append(round(time.monotonic() - t0, 1))
        write_json_atomic(record_path, record)
    if failed:
        sys.stderr.write(f"reproduce.py: {len(failed)} job(s) did not finish: {failed}; their "
                         f"logs are in {runs / 'logs'}; rerun to resume\n")  # fmt: skip
    write_outputs(args, runs, out, record)
    print(f"reproduce: tables and figures in {out}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
