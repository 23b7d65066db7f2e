"""Domain leases are exclusive across processes; children always end by PID."""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

from hybridnav_ros.process_group import ProcessGroup, lease_domain_id, process_group, ros_args


def test_domain_lease_is_exclusive_across_processes() -> None:
    lease = lease_domain_id(preferred=50)
    try:
        code = (
            "from hybridnav_ros.process_group import lease_domain_id;"
            "l = lease_domain_id(preferred=50); print(l.domain_id)"
        )
        other = int(subprocess.check_output([sys.executable, "-c", code], text=True))
        assert other != lease.domain_id
    finally:
        lease.release()
    again = lease_domain_id(preferred=lease.domain_id)
    assert again.domain_id == lease.domain_id
    again.release()


def test_children_are_stopped_and_env_is_private(tmp_path: Path) -> None:
    script = tmp_path / "sleeper.py"
    script.write_text(
        "import os, time\n"
        "print(os.environ['ROS_DOMAIN_ID'], os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'],"
        " flush=True)\n"
        "time.sleep(60)\n"
    )
    with process_group(tmp_path / "logs") as group:
        child = group.start("sleeper", script)
        domain = group.domain_id
        deadline = time.monotonic() + 10
        while not child.log_tail() and time.monotonic() < deadline:
            time.sleep(0.05)
        assert child.poll() is None
    assert child.poll() is not None, "the context manager must end its children"
    assert child.log_tail().splitlines()[0].split() == [str(domain), "LOCALHOST"]


def test_stop_escalates_when_sigint_is_ignored(tmp_path: Path) -> None:
    script = tmp_path / "stubborn.py"
    script.write_text(
        "import signal, time\nsignal.signal(signal.SIGINT, signal.SIG_IGN)\n"
        "print('up', flush=True)\ntime.sleep(60)\n"
    )
    group = ProcessGroup(domain_id=77, log_dir=tmp_path)
    child = group.start("stubborn", script)
    while "up" not in child.log_tail():
        time.sleep(0.05)
    t0 = time.monotonic()
    code = child.stop(timeout=1.0)
    assert code != 0
    assert time.monotonic() - t0 < 5.0


def test_ros_args_formats_parameters() -> None:
    args = ros_args({"world": "w.yaml", "seed": 3, "realtime": False}, node_name="sim")
    assert args == [
        "--ros-args",
        "-r",
        "__node:=sim",
        "-p",
        "world:=w.yaml",
        "-p",
        "seed:=3",
        "-p",
        "realtime:=false",
    ]


def test_atomic_json_write_replaces_whole_file(tmp_path: Path) -> None:
    import json

    from hybridnav.records.atomic_write import write_json_atomic

    out = tmp_path / "sub" / "r.json"
    write_json_atomic(out, {"a": 1})
    write_json_atomic(out, {"b": [1, 2]})
    assert json.loads(out.read_text()) == {"b": [1, 2]}
    assert sorted(p.name for p in out.parent.iterdir()) == ["r.json"]  # no temp left behind
