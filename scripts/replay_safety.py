#!/usr/bin/env python3
"""Replay a recorded run's scans and commands through the safety layer, off-line.

Each `/scan` with its `/odom` is fed to `hybridnav.safety.SafetyLayer`, and the command the
controller sent for it (`v_in`, `w_in` of `/safety/state`) is checked again: it prints the
time of each part and the decisions, and with `--save FILE` / `--compare FILE` keeps or
checks every decision, so a change to the monitor can be shown to decide the same.

    python scripts/replay_safety.py BAG [--save decisions.json | --compare decisions.json]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "src"))


def stamp_of(msg) -> int:
    return msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec


def main(argv: list[str] | None = None) -> int:
    import numpy as np
    from rosbags.highlevel import AnyReader

    from hybridnav.safety.collision_monitor import Decision
    from hybridnav.safety.safety_layer import SafetyLayer
    from hybridnav_ros.bag import typestore
    from hybridnav_ros.conversions import odom_pose

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bag", type=Path)
    ap.add_argument("--save", type=Path, help="write every decision (v, w, decision) here")
    ap.add_argument("--compare", type=Path, help="check every decision against this file")
    args = ap.parse_args(argv)
    if not (args.bag / "metadata.yaml").is_file():
        sys.stderr.write(f"replay_safety.py: {args.bag}: not a rosbag2 directory\n")
        return 2
    msgs = []
    topics = ("/odom", "/scan", "/safety/state", "/navigation/result")
    with AnyReader([args.bag], default_typestore=typestore()) as reader:
        cons = [c for c in reader.connections if c.topic in topics]
        for con, _t, raw in reader.messages(connections=cons):
            msgs.append((con.topic, reader.deserialize(raw, con.msgtype)))
    odom = {stamp_of(m): m for t, m in msgs if t == "/odom"}
    sent = {stamp_of(m): m for t, m in msgs if t == "/safety/state"}
    if not sent:
        sys.stderr.write(f"replay_safety.py: {args.bag} has no /safety/state (--safety off?)\n")
        return 2
    layer = SafetyLayer()
    t_obs, t_check, out = [], [], []
    for topic, msg in msgs:
        if topic == "/navigation/result":
            layer.reset()
            continue
        if topic != "/scan":
            continue
        k = stamp_of(msg)
        o, cmd = odom.get(k), sent.get(k)
        if o is None or cmd is None:
            continue
        t0 = time.perf_counter()
        layer.observe(k * 1e-9, odom_pose(o), np.asarray(msg.ranges, float), msg.angle_increment)
        t1 = time.perf_counter()
        v = layer.check(cmd.v_in, cmd.w_in)
        t_check.append(time.perf_counter() - t1)
        t_obs.append(t1 - t0)
        out.append([v.v, v.w, int(v.decision)])
    ms = 1e3 * np.asarray(t_check)
    p95 = np.percentile(ms, 95)
    print(f"{len(out)} commands: observe median {1e3 * np.median(t_obs):.2f} ms; check median "
          f"{np.median(ms):.2f} ms, mean {ms.mean():.2f}, p95 {p95:.2f}")  # fmt: skip
    counts = Counter(Decision(d).name for *_, d in out)
    print("decisions: " + ", ".join(f"{k} {n}" for k, n in sorted(counts.items())))
    if args.save:
        args.save.write_text(json.dumps(out))
    if args.compare:
        ref = json.loads(args.compare.read_text())
        same = sum(a == b for a, b in zip(ref, out, strict=False))
        print(f"identical to {args.compare}: {same} of {len(out)} (reference {len(ref)})")
        return 0 if same == len(out) == len(ref) else 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
