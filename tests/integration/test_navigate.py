"""`launch.py navigate`: the whole system as processes, recorded, summarised, and torn down."""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
POLICY = REPO / "models" / "td3_rrt_default.pt"
pytestmark = pytest.mark.integration

METRICS = {
    "outcome", "steps", "path_length", "planning_time_total", "planning_time_per_call",
    "computation_time", "replans", "smoothness", "min_clearance", "cumulative_reward",
}  # fmt: skip


def navigate(tmp: Path, episodes: int, *extra: str) -> list[str]:
    return [
        sys.executable, str(REPO / "scripts/launch.py"), "navigate",
        "--world", str(REPO / "worlds/static_4x4.yaml"), "--episodes", str(episodes),
        "--seed", "5", "--policy", str(POLICY), "--planner", "rrt",
        "--record", str(tmp / "bag"), "--summary", str(tmp / "summary.json"), *extra,
    ]  # fmt: skip


def read_bag(path: Path) -> Counter:
    from rosbags.highlevel import AnyReader

    from hybridnav_ros.bag import typestore

    with AnyReader([path], default_typestore=typestore()) as reader:
        return Counter(con.topic for con, _, _ in reader.messages())


def test_navigate_records_every_topic_and_summarises(tmp_path: Path) -> None:
    run = subprocess.run(navigate(tmp_path, 2), capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-3000:]
    assert len(re.findall(r"^episode \d: ", run.stdout, re.M)) == 2
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert {"command", "versions", "seed", "episodes"} <= set(summary)
    assert len(summary["episodes"]) == 2
    for rec in summary["episodes"]:
        assert set(rec) >= METRICS, METRICS - set(rec)
        assert rec["outcome"] in ("SUCCESS", "COLLISION", "TIMEOUT")
        assert rec["planning_calls"] >= 1 and rec["planning_time_total"] > 0
        if rec["outcome"] == "SUCCESS":
            assert rec["failure"] is None
        else:  # the simulator's failure analysis, and the time since the last plan call
            assert rec["failure"]["outcome"] == rec["outcome"]
            assert rec["failure"]["since_last_plan_s"] is not None
            assert bool(rec["failure"]["hit_kind"]) == (rec["outcome"] == "COLLISION")
    assert set(summary["summary"]["failures"]) == {"collisions", "timeouts"}
    assert summary["summary"]["goal_checker"] == {"episodes": 2, "disagree": []}
    counts = read_bag(tmp_path / "bag")
    steps = sum(r["steps"] for r in summary["episodes"])
    for topic in ("/scan", "/odom", "/tf", "/tf_static", "/clock", "/map", "/cmd_vel",
                  "/navigation/goal", "/global_costmap", "/global_plan", "/subgoal",
                  "/navigation/result", "/sim/obstacles", "/cmd_vel_nav",
                  "/safety/state", "/safety/stats"):  # fmt: skip
        assert counts[topic] > 0, f"{topic} missing from the bag"
    assert counts["/navigation/result"] == 2
    assert counts["/cmd_vel"] >= steps  # one command per step (plus any watchdog stop)
    assert counts["/odom"] >= steps + 2  # each step, plus each episode's first observation
    assert abs(counts["/scan"] - counts["/odom"]) <= 1  # the recorder may stop between the two
    assert counts["/sim/obstacles"] >= 2  # static_4x4: nothing moves, one array per episode
    png = tmp_path / "run.png"
    script = str(REPO / "scripts/plot_bag.py")
    plot = subprocess.run([sys.executable, script, str(tmp_path / "bag"), "-o", str(png),
                           "--per-episode"], capture_output=True, text=True)  # fmt: skip
    assert plot.returncode == 0, plot.stderr
    assert png.stat().st_size > 0 and (tmp_path / "run_ep1.png").stat().st_size > 0
    trace = subprocess.run([sys.executable, str(REPO / "scripts/trace_bag.py"),
                            str(tmp_path / "bag"), "--last", "1.0"],
                           capture_output=True, text=True)  # fmt: skip
    assert trace.returncode == 0, trace.stderr
    rows = trace.stdout.splitlines()
    assert 5 <= len(rows) <= 12  # one a control period (0.1 s) of the bag's last second
    assert all(" deg  v " in r for r in rows) and any("PASS" in r or "STEERED" in r for r in rows)


def start_until_first_episode(tmp: Path) -> tuple[subprocess.Popen, dict[str, int]]:
    """A long navigate run, once its first episode is over; the PIDs of its nodes by name."""
    proc = subprocess.Popen(
        navigate(tmp, 50), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    pids: dict[str, int] = {}
    for line in proc.stdout:
        if line.startswith("nodes: "):
            pids = {m[0]: int(m[1]) for m in re.findall(r"(\w+) \(pid (\d+)\)", line)}
        if line.startswith("episode 0:"):
            break
    return proc, pids


def test_a_dead_child_stops_the_run_and_the_bag_is_readable(tmp_path: Path) -> None:
    proc, pids = start_until_first_episode(tmp_path)
    assert "replanning_monitor" in pids, pids
    os.kill(pids["replanning_monitor"], signal.SIGKILL)
    t0 = time.monotonic()
    _, err = proc.communicate(timeout=60)
    assert time.monotonic() - t0 < 15
    assert proc.returncode != 0
    assert "node 'replanning_monitor' died with exit code -9" in err
    for pid in pids.values():  # every other node was stopped
        with pytest.raises(ProcessLookupError):
            os.kill(pid, 0)
    assert read_bag(tmp_path / "bag")["/scan"] > 0


def test_ctrl_c_while_recording_closes_the_bag_and_keeps_the_finished_episodes(
    tmp_path: Path,
) -> None:
    proc, pids = start_until_first_episode(tmp_path)
    time.sleep(1.0)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=90)
    assert proc.returncode == 130, err[-2000:]
    assert "Ctrl-C: stopping every node" in err
    for pid in pids.values():
        with pytest.raises(ProcessLookupError):
            os.kill(pid, 0)
    assert f"bag: {tmp_path / 'bag'} (recorder exit code 0)" in out, out[-2000:]
    assert (tmp_path / "bag" / "metadata.yaml").is_file() and not (
        tmp_path / "bag.partial"
    ).exists()
    counts = read_bag(tmp_path / "bag")
    done = json.loads((tmp_path / "summary.json").read_text())["episodes"]
    assert len(done) >= 1 and counts["/navigation/result"] >= len(done)
    assert counts["/map"] == 1 and counts["/scan"] > done[0]["steps"]


def test_an_existing_record_directory_is_refused_before_anything_starts(tmp_path: Path) -> None:
    (tmp_path / "bag").mkdir()
    (tmp_path / "bag" / "keep.txt").write_text("an earlier run")
    run = subprocess.run(navigate(tmp_path, 1), capture_output=True, text=True, timeout=60)
    assert run.returncode == 2
    assert f"{tmp_path / 'bag'} exists; choose another --record" in run.stderr
    assert "nodes: " not in run.stdout  # nothing was started
    assert [p.name for p in (tmp_path / "bag").iterdir()] == ["keep.txt"]
    assert (tmp_path / "bag" / "keep.txt").read_text() == "an earlier run"


def test_a_recorder_killed_outright_leaves_a_bag_that_is_recovered(tmp_path: Path) -> None:
    """SIGKILL gives the recorder no chance to close its bag: the launcher stops the rest and
    recovers every complete chunk (written at least once a second) into a bag rosbags reads."""
    proc, pids = start_until_first_episode(tmp_path)
    time.sleep(2.0)  # chunks on disk, and one open
    os.kill(pids["recorder"], signal.SIGKILL)
    out, err = proc.communicate(timeout=60)
    assert proc.returncode != 0
    assert "node 'recorder' died with exit code -9" in err
    m = re.search(r"bag: (\S+) recovered from \S+ \((\d+) messages", out)
    assert m, out[-2000:] + err[-2000:]
    assert Path(m[1]) == tmp_path / "bag" and not (tmp_path / "bag.partial").exists()
    counts = read_bag(tmp_path / "bag")
    assert sum(counts.values()) == int(m[2]) > 0
    assert counts["/scan"] > 10 and counts["/map"] == 1 and counts["/navigation/result"] >= 1


def test_recover_bag_refuses_what_is_not_a_partial_bag(tmp_path: Path) -> None:
    script = [sys.executable, str(REPO / "scripts/recover_bag.py")]
    run = subprocess.run([*script, str(tmp_path / "nothing")], capture_output=True, text=True)
    assert run.returncode == 2 and "nothing.partial: no partial bag to recover" in run.stderr


def test_a_missing_policy_says_how_to_train_one(tmp_path: Path) -> None:
    cmd = navigate(tmp_path, 1)
    cmd[cmd.index(str(POLICY))] = str(tmp_path / "none.pt")
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    assert run.returncode == 2
    assert "none.pt: no such policy file" in run.stderr and "launch.py train" in run.stderr


def test_two_runs_at_once_do_not_interfere(tmp_path: Path) -> None:
    """TD3 alone in lockstep is deterministic: two simultaneous runs of the same episode, each
    on its own domain, must agree step for step (a shared domain would cross their topics)."""
    runs = []
    for k in range(2):
        d = tmp_path / f"run{k}"
        cmd = navigate(d, 1)
        cmd[cmd.index("rrt")] = "none"
        cmd = [*cmd[: cmd.index("--record")], "--summary", str(d / "summary.json")]
        runs.append(subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE))
    for p in runs:
        _, err = p.communicate(timeout=300)
        assert p.returncode == 0, err.decode()[-2000:]
    a, b = (json.loads((tmp_path / f"run{k}" / "summary.json").read_text()) for k in range(2))
    keys = ("outcome", "steps", "path_length", "cumulative_reward")
    assert [a["episodes"][0][k] for k in keys] == [b["episodes"][0][k] for k in keys]


def test_a_child_that_dies_at_start_up_is_reported_at_once_with_its_log(tmp_path: Path) -> None:
    """A world whose random boxes cannot be placed: the simulator exits with code 2 and a
    clear line; the launcher says so with that line, without waiting out its 60 s."""
    from tests.unit.synthetic_worlds import crowded_world

    bad = crowded_world(tmp_path)
    cmd = navigate(tmp_path, 1)
    cmd[cmd.index(str(REPO / "worlds/static_4x4.yaml"))] = str(bad)
    t0 = time.monotonic()
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert run.returncode == 1, run.stderr[-2000:]
    assert "node 'simulator' died with exit code 2" in run.stderr
    assert "no valid random obstacle" in run.stderr  # the child's own words, from its log
    assert "cannot be placed (episode 0:" in run.stderr  # found at load time
    assert time.monotonic() - t0 < 40, "the launcher waited for its connection timeout"


def test_domain_id_is_chosen_and_printed(tmp_path: Path) -> None:
    from hybridnav_ros.process_group import lease_domain_id

    lease = lease_domain_id()  # a free id, held while we pick it and then let go
    domain = lease.domain_id
    lease.release()
    cmd = navigate(tmp_path, 1, "--domain-id", str(domain))
    cmd[cmd.index("rrt")] = "none"
    cmd[cmd.index(str(POLICY))] = str(REPO / "models/td3_default.pt")
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr[-2000:]
    assert f"ROS_DOMAIN_ID={domain} " in run.stdout
    bad = subprocess.run(navigate(tmp_path / "x", 1, "--domain-id", "500"), capture_output=True,
                         text=True, timeout=60)  # fmt: skip
    assert bad.returncode == 2 and "--domain-id 500" in bad.stderr


def test_only_the_recorder_reads_the_ground_truth_obstacles(tmp_path: Path) -> None:
    """/sim/obstacles is for bags and views: no navigation node may subscribe to it."""
    import rclpy
    from rclpy.context import Context

    from hybridnav_ros.process_group import lease_domain_id
    from hybridnav_ros.waiting import spin_until

    lease = lease_domain_id()
    domain = lease.domain_id
    lease.release()
    cmd = navigate(tmp_path, 50, "--domain-id", str(domain))
    cmd[cmd.index(str(REPO / "worlds/static_4x4.yaml"))] = str(REPO / "worlds/dynamic_8x8.yaml")
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    ctx = Context()
    rclpy.init(context=ctx, domain_id=domain)
    node = rclpy.create_node("graph_check", context=ctx)
    names = {"simulator", "planner", "subgoal_manager", "replanning_monitor", "td3_controller",
             "collision_monitor", "recorder"}  # fmt: skip
    try:
        spin_until(node, lambda: names <= set(node.get_node_names()), 60, what=str(names))

        def readers() -> set[str]:
            return {i.node_name for i in node.get_subscriptions_info_by_topic("/sim/obstacles")}

        spin_until(node, lambda: "recorder" in readers(), 20, what="the recorder's subscription")
        writers = {i.node_name for i in node.get_publishers_info_by_topic("/sim/obstacles")}
        assert readers() == {"recorder"} and writers == {"simulator"}
    finally:
        node.destroy_node()
        ctx.try_shutdown()
        proc.send_signal(signal.SIGINT)
        proc.communicate(timeout=60)
