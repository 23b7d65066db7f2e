"""`scripts/reproduce.py`: with tiny budgets it trains every configuration, evaluates, and writes
every table and figure; a second call runs nothing again, nor does `--report`; the Ray path
(when ray is installed) runs jobs to the same files as the process pool."""

from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from tests.script_module import load_script

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.integration
FILES = ["tables.md", "fig5_reward.png", "fig6_collision.png", "fig7_value.png",
         "fig8_transfer.png", "fig9_trajectories.png", "campaign.json"]  # fmt: skip


def row_names(table: str, header: str) -> list[str]:
    rows = [r for r in table.splitlines() if r.startswith("| ")]
    return [r.split("|")[1].strip() for r in rows if not r.startswith((header, "| ---"))]


def test_tiny_campaign_writes_every_table_and_figure_and_resumes(tmp_path: Path) -> None:
    cmd = [sys.executable, str(REPO / "scripts/reproduce.py"), "--quick", "--steps", "600",
           "--transfer-steps", "300", "--seeds", "1", "--scenarios", "1", "--jobs", "2",
           "--runs", str(tmp_path / "runs"), "--out", str(tmp_path / "out")]  # fmt: skip
    first = subprocess.run(cmd, capture_output=True, text=True, timeout=1200)
    assert first.returncode == 0, first.stderr[-3000:]
    assert "14 jobs, 0 finished before, 14 to run" in first.stdout
    for name in FILES:
        assert (tmp_path / "out" / name).stat().st_size > 1000 or name.endswith(".json"), name
    tables = (tmp_path / "out" / "tables.md").read_text()
    for table in ("## Table 1", "## Table 2", "## Table 3"):
        assert table in tables
    for block in tables.split("\n\n"):  # every row of a table has its header's columns
        rows = [r for r in block.splitlines() if r.startswith("| ")]
        assert len({r.count(" | ") for r in rows}) <= 1, block
    t1 = tables.split("## Table 1")[1].split("## Table 2")[0]
    assert row_names(t1, "| algorithm") == ["TD3+RRT", "TD3", "DDPG", "SAC"]
    t2, dwa = tables.split("## Table 2")[1].split("## Table 3")[0].split("## A classical")
    assert "| metric | TD3+RRT | TD3 | DDPG | SAC |" in t2
    assert_dwa_rows(dwa)
    assert re.search(r"\| success rate \(%\) \| \d+ \(1 seed\)", t2)
    assert "| paper: success rate (%) | 92 ± 3 | 81 ± 5 | 68 ± 4 | 49 ± 6 | 0.008 |" in t2
    t3 = tables.split("## Table 3")[1].split("## Extra rows")[0]
    assert row_names(t3, "| planner") == ["A*", "RRT", "PRM"]
    extra, rest = tables.split("## Extra rows")[1].split("## How the episodes ended")
    outcomes, cost = rest.split("## What the campaign cost")
    assert row_names(outcomes, "| configuration") == [
        "TD3+RRT", "TD3", "DDPG", "SAC", "TD3+RRT, no transfer", "DWA+RRT", "DWA"]  # fmt: skip
    for row in [r for r in outcomes.splitlines() if r.startswith("| ")][2:]:
        assert sum(float(c) for c in row.split("|")[3:-1]) == 100.0, row  # every episode once
    trained = ["ddpg_seed0", "sac_seed0", "td3_rrt_scratch_seed0", "td3_rrt_seed0", "td3_seed0"]
    assert row_names(cost, "| run") == [*trained, "all"]
    names = row_names(extra, "| configuration")
    assert len(names) == 4 and names[-1] == "paper: TD3+RRT"
    for name in names[:3]:  # each row has its seed's evaluation: one seed, a success rate
        row = next(r for r in extra.splitlines() if r.startswith(f"| {name} |"))
        assert re.match(rf"\| {re.escape(name)} \| 1 \| \d+ \(1 seed\)", row), row
    record = json.loads((tmp_path / "out" / "campaign.json").read_text())
    assert all(j["exit_code"] == 0 for j in record["jobs"].values()) and len(record["jobs"]) == 14
    checkpoint = tmp_path / "runs" / "td3_seed0" / "checkpoint.pt"
    before = checkpoint.stat().st_mtime_ns
    again = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert again.returncode == 0, again.stderr[-3000:]
    assert "14 jobs, 14 finished before, 0 to run" in again.stdout
    assert checkpoint.stat().st_mtime_ns == before  # nothing retrained

    def results(text: str) -> str:  # the tables; the cost section counts this command's calls
        return text.split("## Table 1")[1].split("## What the campaign cost")[0]

    assert results((tmp_path / "out" / "tables.md").read_text()) == results(tables)
    report = [*cmd[:-1], str(tmp_path / "report"), "--report"]  # runs nothing, writes the same
    third = subprocess.run(report, capture_output=True, text=True, timeout=600)
    assert third.returncode == 0, third.stderr[-3000:]
    assert "14 jobs, 14 finished; tables from those" in third.stdout
    again_tables = (tmp_path / "report" / "tables.md").read_text()
    assert results(again_tables) == results(tables)


def assert_dwa_rows(table: str) -> None:
    """The DWA table: the campaign's TD3+RRT and TD3 beside DWA on sub-goals and alone, each
    with its one evaluation (DWA has no seed)."""
    names = row_names(table, "| configuration")
    assert [n.split(":")[0].split(",")[0].split(" (")[0] for n in names] == [
        "TD3+RRT", "DWA+RRT", "TD3 alone", "DWA alone"]  # fmt: skip
    for row in [r for r in table.splitlines() if r.startswith("| ")][2:]:
        assert re.search(r" \| 1 \| \d+ \(1 seed\) \|", row), row


def tiny_jobs(mod, where: Path) -> list:
    write = "import sys, pathlib; pathlib.Path(sys.argv[1]).write_text(sys.argv[2])"
    return [mod.Job(f"j{k}", [sys.executable, "-c", write, str(where / f"j{k}.txt"), f"job {k}"],
                    where / f"j{k}.txt", where / f"j{k}.log") for k in range(2)]  # fmt: skip


def test_ray_local_runs_jobs_to_the_same_files_as_the_process_pool(tmp_path: Path) -> None:
    pytest.importorskip("ray", reason="ray is optional: pip install -e '.[cluster]'")
    mod = load_script("reproduce")
    outputs = {}
    for backend in (None, "local"):
        where = tmp_path / str(backend)
        where.mkdir()
        args = argparse.Namespace(ray=backend, jobs=2, cpus_per_job=1)
        record: dict = {"jobs": {}}
        assert mod.run_jobs(tiny_jobs(mod, where), args, record) == []
        assert sorted(record["jobs"]) == ["j0", "j1"]
        outputs[backend] = {p.name: p.read_text() for p in where.glob("*.txt")}
    assert outputs[None] == outputs["local"] == {"j0.txt": "job 0", "j1.txt": "job 1"}


def test_ctrl_c_starts_no_queued_job(tmp_path: Path) -> None:
    """Ctrl-C while the process pool runs: the running job ends (it got the signal too, or, as
    here, finishes), and none of the queued ones starts."""
    script = f"""
import argparse, os, signal, sys, threading
sys.path.insert(0, {str(REPO)!r})
from pathlib import Path
from tests.script_module import load_script
mod = load_script("reproduce")
where = Path({str(tmp_path)!r})
write = "import sys, time, pathlib; time.sleep(1.5); pathlib.Path(sys.argv[1]).write_text('x')"
jobs = [mod.Job(f"j{{k}}", [sys.executable, "-c", write, str(where / f"j{{k}}.txt")],
                where / f"j{{k}}.txt", where / f"j{{k}}.log") for k in range(3)]
signal.signal(signal.SIGINT, signal.default_int_handler)  # also when run in the background
threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT)).start()
try:
    mod.run_jobs(jobs, argparse.Namespace(ray=None, jobs=1), {{"jobs": {{}}}})
except KeyboardInterrupt:
    sys.exit(130)
"""
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                         timeout=60, cwd=REPO)  # fmt: skip
    assert run.returncode == 130, run.stderr[-2000:]
    assert sorted(p.name for p in tmp_path.glob("*.txt")) == ["j0.txt"]


def test_sigterm_saves_the_running_job_and_starts_no_queued_one(tmp_path: Path) -> None:
    """`kill -TERM` on the campaign (it runs in the background, where no Ctrl-C reaches its
    jobs): the running job gets SIGINT, as a training saving on Ctrl-C, and none queued starts;
    the record of the jobs that ended is on disk."""
    script = f"""
import argparse, os, signal, sys, threading, time
sys.path.insert(0, {str(REPO)!r})
from pathlib import Path
from tests.script_module import load_script
mod = load_script("reproduce")
where = Path({str(tmp_path)!r})
job = (
    "import signal, sys, time, pathlib\\n"
    "def saved(*_):\\n"
    "    pathlib.Path(sys.argv[1] + '.saved').write_text('x'); sys.exit(130)\\n"
    "signal.signal(signal.SIGINT, saved)\\n"
    "pathlib.Path(sys.argv[1] + '.started').write_text('x'); time.sleep(30)\\n"
    "pathlib.Path(sys.argv[1]).write_text('x')"
)
jobs = [mod.Job(f"j{{k}}", [sys.executable, "-c", job, str(where / f"j{{k}}")],
                where / f"j{{k}}", where / f"j{{k}}.log") for k in range(2)]
signal.signal(signal.SIGTERM, mod.stop)
def term_once_started():  # once the job runs and the pool has it (not a busy wait: the GIL)
    while not (where / "j0.started").exists():
        time.sleep(0.01)
    time.sleep(0.5)
    os.kill(os.getpid(), signal.SIGTERM)
threading.Thread(target=term_once_started, daemon=True).start()
try:
    mod.run_jobs(jobs, argparse.Namespace(ray=None, jobs=1), {{"jobs": {{}}}}, where / "rec.json")
except KeyboardInterrupt:
    sys.exit(130)
"""
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                         timeout=60, cwd=REPO)  # fmt: skip
    assert run.returncode == 130, run.stderr[-2000:]
    assert "stopping 1 running job(s)" in run.stderr
    assert sorted(p.name for p in tmp_path.glob("j*") if p.suffix != ".log") == [
        "j0.saved", "j0.started"]  # fmt: skip
    record = json.loads((tmp_path / "rec.json").read_text())
    assert record["jobs"]["j0"]["exit_code"] == 130


def test_a_running_training_shows_its_step_from_train_csv(tmp_path: Path) -> None:
    """The campaign's bar names each running training's step: the transfer stage's while
    only that has rows, then the dynamic stage's against its budget; evaluations nothing."""
    mod = load_script("reproduce")
    run = tmp_path / "td3_rrt_seed0"
    job = mod.Job(run.name, ["true"], run / "final_eval.json", tmp_path / "log", steps=300_000)
    assert job.progress() == "starting"
    (run / "source").mkdir(parents=True)
    (run / "source" / "train.csv").write_text("global_step,return\n")
    assert job.progress() == "starting"  # a header, no row yet
    (run / "source" / "train.csv").write_text("global_step,return\n1000,2.0\n31000,5.5\n")
    assert job.progress() == "source 31k"
    rows = "".join(f"{k * 1000},1.0\n" for k in range(1, 2001))  # longer than the tail read
    (run / "train.csv").write_text("global_step,return\n" + rows)
    assert job.progress() == "2000k/300k"
    evaluation = mod.Job("table3_prm_seed0", ["true"], tmp_path / "summary.json", tmp_path / "l")
    assert evaluation.progress() == ""


def test_a_resumed_job_adds_up_the_wall_of_every_call_and_has_a_rate_once_finished(
    tmp_path: Path,
) -> None:
    """A job stopped in one call and finished in the next: campaign.json's wall is the sum of
    both calls, and its steps per wall second is given only once it has finished."""
    mod = load_script("reproduce")
    script = ("import sys, time, pathlib; p = pathlib.Path(sys.argv[1]); time.sleep(0.3)\n"
              "if not p.with_suffix('.once').exists():\n"
              "    p.with_suffix('.once').write_text('x'); sys.exit(130)\n"
              "p.write_text('x')")  # fmt: skip
    job = mod.Job("j", [sys.executable, "-c", script, str(tmp_path / "j.txt")],
                  tmp_path / "j.txt", tmp_path / "j.log", steps=1000)  # fmt: skip
    record: dict = {"jobs": {}}
    args = argparse.Namespace(ray=None, jobs=1)
    assert mod.run_jobs([job], args, record) == ["j"]
    first = dict(record["jobs"]["j"])
    assert first["exit_code"] == 130 and first["calls"] == 1
    assert first["steps_per_wall_s"] is None
    assert mod.run_jobs([job], args, record) == []
    second = record["jobs"]["j"]
    assert second["exit_code"] == 0 and second["calls"] == 2
    assert second["wall_s"] > first["wall_s"] >= 0.3
    assert second["steps_per_wall_s"] == pytest.approx(1000 / second["wall_s"], rel=0.15)


def test_the_extra_rows_have_every_shipped_policy_when_seeds_outnumber_them(
    tmp_path: Path,
) -> None:
    """With more seeds than shipped `default` policies, each extra row still gets one
    evaluation per shipped policy (a `break` once cut the second row out at --seeds 3)."""
    mod = load_script("reproduce")
    args = argparse.Namespace(
        preset="paper",
        steps=600,
        transfer_steps=300,
        scenarios=1,
        seeds=3,
        fig9_episode=0,
        in_process=False,
        world=mod.DEFAULT_WORLD,
    )
    names = {j.name for j in mod.campaign(args, tmp_path)}
    shipped = len(mod.DEFAULT_POLICIES)
    for row in mod.DEFAULT_FLAGS:
        assert {n for n in names if n.startswith(row)} == {f"{row}_seed{k}" for k in range(shipped)}


def test_in_process_trains_every_run_in_process_and_evaluates_through_ros(tmp_path: Path) -> None:
    mod = load_script("reproduce")
    args = argparse.Namespace(preset="paper", steps=600, transfer_steps=300, scenarios=1, seeds=1,
                              fig9_episode=0, in_process=True, world=mod.DEFAULT_WORLD)  # fmt: skip
    jobs = mod.campaign(args, tmp_path)
    assert sum(j.cmd[2] == "train" for j in jobs) == 5  # TD3+RRT, TD3, DDPG, SAC, from scratch
    for job in jobs:
        assert ("--in-process" in job.cmd) == (job.cmd[2] == "train"), job.name


def test_a_job_starts_once_its_needs_are_done_not_after_every_training(tmp_path: Path) -> None:
    """Two slots: a long training and a short one; the evaluation that needs the short one
    runs while the long one still trains. An evaluation whose training failed never runs."""
    mod = load_script("reproduce")
    stamp = (  # when it ended; a training's record says it is at its budget (0 steps here)
        "import json, sys, time, pathlib; time.sleep(float(sys.argv[2])); pathlib.Path("
        "sys.argv[1]).write_text(json.dumps({'global_step': 0, 'ended': time.time()})); "
        "sys.exit(int(sys.argv[3]))"
    )

    def job(name: str, seconds: float, rc: int = 0, needs: tuple[str, ...] = ()):
        done = tmp_path / name / ("final_eval.json" if name.startswith("train") else "x.json")
        done.parent.mkdir()
        return mod.Job(name, [sys.executable, "-c", stamp, str(done), str(seconds), str(rc)],
                       done, tmp_path / f"{name}.log", needs=list(needs))  # fmt: skip

    jobs = [job("train_long", 6.0), job("train_short", 0.1), job("train_bad", 0.1, rc=1),
            job("eval_short", 0.1, needs=("train_short",)),
            job("eval_bad", 0.1, needs=("train_bad",))]  # fmt: skip
    record: dict = {"jobs": {}}
    failed = mod.run_jobs(jobs, argparse.Namespace(ray=None, jobs=2), record)
    assert sorted(failed) == ["eval_bad", "train_bad"]
    assert not (tmp_path / "eval_bad" / "x.json").exists()
    ended = {j.name: json.loads(j.done.read_text())["ended"] for j in jobs if j.done.exists()}
    assert ended["eval_short"] < ended["train_long"], ended
    assert sorted(record["jobs"]) == ["eval_short", "train_bad", "train_long", "train_short"]


def test_another_world_runs_table_2s_four_configurations_and_writes_their_tables(
    tmp_path: Path,
) -> None:
    """`--world worlds/paper_8x8.yaml` (issue 27): TD3+RRT with transfer, TD3, DDPG and SAC,
    trained and evaluated in that world; Tables 1-2, the outcomes, the cost and Figures 5-7,
    and nothing that needs dynamic_8x8's extra jobs (Table 3, the default rows, Figure 9)."""
    cmd = [sys.executable, str(REPO / "scripts/reproduce.py"), "--quick", "--steps", "400",
           "--transfer-steps", "200", "--seeds", "1", "--scenarios", "1", "--jobs", "2",
           "--world", str(REPO / "worlds/paper_8x8.yaml"),
           "--runs", str(tmp_path / "runs"), "--out", str(tmp_path / "out")]  # fmt: skip
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=1200)
    assert run.returncode == 0, run.stderr[-3000:]
    assert "6 jobs, 0 finished before, 6 to run" in run.stdout
    out = tmp_path / "out"
    assert sorted(p.name for p in out.iterdir()) == sorted(
        ["tables.md", "fig5_reward.png", "fig6_collision.png", "fig7_value.png", "campaign.json"]
    )
    tables = (out / "tables.md").read_text()
    assert "400 paper_8x8 steps" in tables and "fixed scenarios of paper_8x8" in tables
    assert "## Table 3" not in tables and "## Extra rows" not in tables
    t2, dwa = tables.split("## Table 2")[1].split("## How the episodes ended")[0].split("## A cl")
    assert "| metric | TD3+RRT | TD3 | DDPG | SAC |" in t2
    assert_dwa_rows(dwa)
    assert re.search(r"\| success rate \(%\) \| \d+ \(1 seed\)", t2)
    outcomes = tables.split("## How the episodes ended")[1].split("## What the campaign cost")[0]
    assert row_names(outcomes, "| configuration") == ["TD3+RRT", "TD3", "DDPG", "SAC", "DWA+RRT",
                                                      "DWA"]  # fmt: skip
    # beside the committed dynamic_8x8 campaign's seed 0 (the default --compare-runs)
    both = tables.split("## Table 2 in both worlds")[1].split("## How the episodes ended")[0]
    assert "models/in_training/paper" in both and "TD3+RRT 1 / 1" in both
    assert "| configuration | metric | dynamic_8x8 (ours) | paper_8x8 (ours) | paper |" in both
    assert re.search(
        r"\| TD3 \| success \(%\) \| 3 \(1 seed\) \| \d+ \(1 seed\) \| 81 ± 5 \|", both
    )
    assert row_names(both, "| configuration") == [
        n for n in ("TD3+RRT", "TD3", "DDPG", "SAC", "DWA+RRT", "DWA") for _ in range(4)
    ]
    summary = json.loads((tmp_path / "runs/td3_seed0/final_eval/summary.json").read_text())
    assert summary["world"].endswith("paper_8x8.yaml")
    record = json.loads((out / "campaign.json").read_text())
    assert record["world"] == "worlds/paper_8x8.yaml" and len(record["jobs"]) == 6
    dwa_run = json.loads((tmp_path / "runs/dwa/summary.json").read_text())
    assert dwa_run["world"].endswith("paper_8x8.yaml")
