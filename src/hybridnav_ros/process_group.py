"""Start ROS node processes on a private DDS domain and always end them by PID.

Used by the launcher and by the integration tests, so both isolate runs the same
way: each run leases its own `ROS_DOMAIN_ID` (a lock file held for the run's
lifetime, so two runs at the same time never share one) and keeps discovery on
loopback. Pure subprocess code: no rclpy here.
"""

from __future__ import annotations

import fcntl
import os
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator, Sequence
from contextlib import contextmanager, suppress
from dataclasses import dataclass, field
from pathlib import Path

# Domain ids 0..101 are valid with Fast DDS's default port mapping on Linux;
# leave 0 (everyone's default) alone.
DOMAIN_IDS = range(1, 102)
LOCK_DIR = Path(tempfile.gettempdir()) / "hybridnav-domains"


class DomainInUseError(RuntimeError):
    """The domain id asked for is held by another run."""


@dataclass
class DomainLease:
    """A `ROS_DOMAIN_ID` held (across processes) until released: exclusively, or shared with
    runs in other namespaces (each namespace of it then held exclusively)."""

    domain_id: int
    _fd: int
    _namespace_fd: int = -1

    def release(self) -> None:
        for fd in (self._namespace_fd, self._fd):
            if fd >= 0:
                os.utime(fd)  # when it was last let go: see `_least_recently_used`
                fcntl.flock(fd, fcntl.LOCK_UN)
                os.close(fd)
        self._fd = self._namespace_fd = -1


def _lock(path: Path, mode: int) -> int | None:
    fd = os.open(path, os.O_CREAT | os.O_RDWR, 0o644)
    try:
        fcntl.flock(fd, mode | fcntl.LOCK_NB)
    except BlockingIOError:
        os.close(fd)
        return None
    return fd


def _least_recently_used(ids: list[int]) -> list[int]:
    """`ids`, those let go longest ago first (never used: first of all). A participant
    killed without saying goodbye stays in Fast DDS's graph for its lease duration (20 s),
    so a domain let go a moment ago may still show the last run's topics to the next."""

    def released(domain_id: int) -> float:
        try:
            return (LOCK_DIR / f"{domain_id}.lock").stat().st_mtime
        except FileNotFoundError:
            return 0.0

    return sorted(ids, key=released)  # stable: ties keep the PID-based order


def lease_domain_id(
    preferred: int | None = None, exact: bool = False, namespace: str = ""
) -> DomainLease:
    """Take the first free domain id (starting at `preferred` or a PID-based offset); with
    `exact`, `preferred` itself or an error that says who holds it. With `exact` and a
    `namespace`, the domain is shared with runs in other namespaces (stacks under their own
    names, e.g. two robots), and only that namespace of it is held alone."""
    LOCK_DIR.mkdir(parents=True, exist_ok=True)
    ids = list(DOMAIN_IDS)
    ns = namespace.strip("/")
    if exact and ns:
        if preferred not in ids:
            raise ValueError(f"ROS_DOMAIN_ID {preferred}: use 1..{ids[-1]} with a namespace")
        fd = _lock(LOCK_DIR / f"{preferred}.lock", fcntl.LOCK_SH)
        own = _lock(LOCK_DIR / f"{preferred}-{ns.replace('/', '.')}.lock", fcntl.LOCK_EX)
        if fd is None or own is None:
            for f in (fd, own):
                if f is not None:
                    os.close(f)
            raise DomainInUseError(
                f"ROS_DOMAIN_ID {preferred} is in use by a hybridnav run "
                f"{'outside any namespace' if fd is None else f'in namespace /{ns}'}; "
                "choose another --domain-id or --namespace"
            )
        return DomainLease(preferred, fd, own)
    if exact:
        if preferred not in ids and preferred != 0:
            raise ValueError(
                f"ROS_DOMAIN_ID {preferred}: use 0..{ids[-1]} (Fast DDS's port mapping on Linux)"
            )
        ids = [preferred]
    start = ids.index(preferred) if preferred in ids else os.getpid() % len(ids)
    order = ids[start:] + ids[:start]
    for domain_id in order if exact or preferred in ids else _least_recently_used(order):
        fd = os.open(LOCK_DIR / f"{domain_id}.lock", os.O_CREAT | os.O_RDWR, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            continue
        return DomainLease(domain_id, fd)
    if exact:
        raise DomainInUseError(
            f"ROS_DOMAIN_ID {preferred} is in use by another hybridnav run "
            f"(lock {LOCK_DIR / f'{preferred}.lock'}); choose another --domain-id"
        )
    raise RuntimeError(f"no free ROS_DOMAIN_ID in {DOMAIN_IDS} (locks in {LOCK_DIR})")


DISCOVERY_RANGES = ("LOCALHOST", "SUBNET")  # SUBNET only when asked: a robot on the network


def ros_env(
    domain_id: int, base: dict[str, str] | None = None, discovery: str = "LOCALHOST"
) -> dict[str, str]:
    """The environment of a child node: private domain, loopback discovery (unless
    `discovery` says SUBNET, to reach a robot's drivers), unbuffered."""
    if discovery not in DISCOVERY_RANGES:
        raise ValueError(f"discovery range {discovery!r}: use one of {DISCOVERY_RANGES}")
    env = dict(os.environ if base is None else base)
    env["ROS_DOMAIN_ID"] = str(domain_id)
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = discovery
    env.pop("ROS_STATIC_PEERS", None)
    env["RMW_IMPLEMENTATION"] = "rmw_fastrtps_cpp"
    env["PYTHONUNBUFFERED"] = "1"
    return env


@dataclass
class NodeProcess:
    """One child process running `python SCRIPT --ros-args ...`."""

    name: str
    popen: subprocess.Popen[bytes]
    log_path: Path | None = None

    @property
    def pid(self) -> int:
        return self.popen.pid

    def poll(self) -> int | None:
        return self.popen.poll()

    def log_tail(self, lines: int = 40) -> str:
        if self.log_path is None or not self.log_path.exists():
            return ""
        text = self.log_path.read_text(errors="replace").splitlines()
        return "\n".join(text[-lines:])

    def stop(self, timeout: float = 5.0) -> int:
        """SIGINT (rclpy shuts down cleanly), then SIGTERM, then SIGKILL; this PID only."""
        if self.popen.poll() is None:
            for sig, wait in ((signal.SIGINT, timeout * 0.6), (signal.SIGTERM, timeout * 0.4)):
                try:
                    self.popen.send_signal(sig)
                except ProcessLookupError:
                    break
                try:
                    self.popen.wait(wait)
                    break
                except subprocess.TimeoutExpired:
                    continue
            if self.popen.poll() is None:
                self.popen.kill()
        return self.popen.wait()


def ros_args(
    params: dict[str, object] | None = None,
    params_file: str | Path | Sequence[str | Path] | None = None,
    node_name: str | None = None,
    remaps: Sequence[str] = (),
    log_level: str | None = None,
) -> list[str]:
    """`--ros-args` for a node: `-r FROM:=TO` for each remap, the params files (a later one
    wins), `-p NAME:=VALUE` for each parameter (over the files), a log level."""
    args = ["--ros-args"]
    if node_name:
        args += ["-r", f"__node:={node_name}"]
    for remap in remaps:
        args += ["-r", remap]
    files = [params_file] if isinstance(params_file, str | Path) else list(params_file or [])
    for f in files:
        args += ["--params-file", str(f)]
    if log_level:
        args += ["--log-level", log_level]
    for key, value in (params or {}).items():
        text = ("true" if value else "false") if isinstance(value, bool) else str(value)
        args += ["-p", f"{key}:={text}"]
    return args


def namespace_remaps(namespace: str, own_clock: bool = True) -> list[str]:
    """A node's remaps to run under `namespace` ("" or "/": none), as Nav2's bring-up writes
    them: its relative names move under the namespace with the node, and /tf and /tf_static,
    absolute in every TF publisher and listener, become the namespace's tf and tf_static.
    With `own_clock` (the stack has its own simulator) /clock becomes the namespace's clock
    too, so that two simulators on one domain do not mix their times."""
    ns = namespace.strip("/")
    if not ns:
        return []
    return [f"__ns:=/{ns}", "/tf:=tf", "/tf_static:=tf_static"] + ["/clock:=clock"] * own_clock


@dataclass
class ProcessGroup:
    """Children that share one domain; stops all of them, always, by PID."""

    domain_id: int
    log_dir: Path
    python: str = sys.executable
    children: list[NodeProcess] = field(default_factory=list)
    discovery: str = "LOCALHOST"  # ROS_AUTOMATIC_DISCOVERY_RANGE of every child

    def start(
        self,
        name: str,
        script: str | Path,
        args: Sequence[str] = (),
        env: dict[str, str] | None = None,
        to_terminal: bool = False,
    ) -> NodeProcess:
        """Start `script` with `args`; its output goes to LOG_DIR/NAME.log, or to our terminal
        with `to_terminal` (a progress bar the user should see)."""
        log_path = None if to_terminal else self.log_dir / f"{name}.log"  # robot1/planner: a folder
        (self.log_dir if log_path is None else log_path.parent).mkdir(parents=True, exist_ok=True)
        log = None if log_path is None else open(log_path, "wb")  # noqa: SIM115
        popen = subprocess.Popen(
            [self.python, str(script), *args],
            stdout=log,
            stderr=None if log is None else subprocess.STDOUT,
            env=ros_env(self.domain_id, env, self.discovery),
            start_new_session=True,  # our Ctrl-C reaches children only through stop()
        )
        if log is not None:
            log.close()  # the child owns it until it exits
        child = NodeProcess(name, popen, log_path)
        self.children.append(child)
        return child

    def first_dead(self, ignore: NodeProcess | None = None) -> NodeProcess | None:
        """The first child (other than `ignore`) that has exited, if any."""
        for child in self.children:
            if child is not ignore and child.poll() is not None:
                return child
        return None

    def stop_all(self, timeout: float = 5.0) -> dict[str, int]:
        """Stop every child, in reverse start order, within about `timeout` seconds."""
        deadline = time.monotonic() + timeout
        codes: dict[str, int] = {}
        for child in reversed(self.children):
            if child.poll() is None:
                with suppress(ProcessLookupError):
                    child.popen.send_signal(signal.SIGINT)
        for child in reversed(self.children):
            remaining = max(0.2, deadline - time.monotonic())
            codes[child.name] = child.stop(timeout=remaining)
        return codes


@contextmanager
def process_group(
    log_dir: Path,
    domain_id: int | None = None,
    exact: bool = False,
    namespace: str = "",
    discovery: str = "LOCALHOST",
) -> Iterator[ProcessGroup]:
    """A `ProcessGroup` on a leased domain (exactly `domain_id` with `exact`, shared with
    other namespaces with a `namespace`); on exit every child is stopped, even on error."""
    ros_env(0, {}, discovery)  # a bad range fails before a domain is taken
    lease = lease_domain_id(domain_id, exact, namespace)
    group = ProcessGroup(lease.domain_id, log_dir, discovery=discovery)
    try:
        yield group
    finally:
        try:
            group.stop_all()
        finally:
            lease.release()
