#!/usr/bin/env python3
"""Print a recorded run step by step: what the robot did, was told and had near it.

One line per /odom in the window: sim time, the robot's pose and speed, the sub-goal it was
given (`W`: told to wait; index / waypoints), the collision monitor's decision on the
command (`/safety/state`: PASS, SLOWED, STEERED, STOPPED; the twist as it came and as it
was sent; the time to collision; the movers it tracked) and the nearest true moving
obstacles (`/sim/obstacles`) with their distance. Why: a collision in a summary says what
was hit; this says what each piece did in the seconds before, which is where a change to
the yield rule or the monitor is chosen (results/validation/README.md, session 33).

    python scripts/trace_bag.py BAG [--last 5] [--start T --end T] [--movers 2]
"""

from __future__ import annotations

import argparse
import math
import sys
from collections import defaultdict
from pathlib import Path

from plot_bag import read_markers, seconds

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "src"))

from hybridnav.safety.collision_monitor import Decision  # noqa: E402

TOPICS = ("/odom", "/subgoal", "/safety/state", "/sim/obstacles")


def read(path: Path) -> dict:
    """Per stamp (sim s, rounded to 1 ms): odometry, sub-goal, monitor state, movers."""
    from rosbags.highlevel import AnyReader

    from hybridnav_ros.bag import typestore
    from hybridnav_ros.conversions import odom_pose

    out: dict = {"odom": {}, "subgoal": {}, "safety": {}, "movers": defaultdict(dict)}
    markers: dict = {"moving": defaultdict(list), "boxes": {}, "names": {}}
    with AnyReader([path], default_typestore=typestore()) as reader:
        cons = [c for c in reader.connections if c.topic in TOPICS]
        for con, _t, raw in reader.messages(connections=cons):
            msg = reader.deserialize(raw, con.msgtype)
            if con.topic == "/sim/obstacles":
                read_markers(msg, markers)
                continue
            t = round(seconds(msg.header.stamp), 3)
            if con.topic == "/odom":
                out["odom"][t] = (*odom_pose(msg), msg.twist.twist.linear.x)
            elif con.topic == "/subgoal":
                out["subgoal"][t] = msg
            else:
                out["safety"][t] = msg
    for ident, track in markers["moving"].items():
        for t, x, y, _radius in track:
            out["movers"][round(t, 3)][ident] = (x, y)
    out["names"] = markers["names"]
    return out


def line(t: float, data: dict, movers: int) -> str:
    x, y, yaw, v = data["odom"][t]
    text = f"{t:7.1f}  ({x:6.2f}, {y:6.2f}) {math.degrees(yaw):4.0f} deg  v {v:+.2f}"
    sg = data["subgoal"].get(t)
    if sg is None:
        text += "  sub-goal -"
    else:
        wait = "W" if sg.wait else " "
        text += f"  sub-goal ({sg.target.x:5.2f}, {sg.target.y:5.2f}){wait} {sg.index}/{sg.count}"
    s = data["safety"].get(t)
    if s is not None:
        text += (
            f"  {Decision(s.decision).name:7s} {s.v_in:+.2f},{s.w_in:+.2f} -> {s.v_out:+.2f},"
            f"{s.w_out:+.2f} ttc {s.ttc_in:.1f} tracks {s.tracks}"
        )
    near = sorted(
        (math.dist((x, y), p), ident, p) for ident, p in data["movers"].get(t, {}).items()
    )
    for d, ident, p in near[:movers]:
        name = data["names"].get(ident, ident)
        text += f"  {name} ({p[0]:.2f}, {p[1]:.2f}) at {d:.2f} m"
    return text


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bag", type=Path)
    ap.add_argument("--last", type=float, default=5.0, help="[s] the window ends the bag")
    ap.add_argument("--start", type=float, help="[s sim] the window's start (instead)")
    ap.add_argument("--end", type=float, help="[s sim] the window's end")
    ap.add_argument("--movers", type=int, default=2, help="the nearest movers shown")
    args = ap.parse_args(argv)
    if not args.bag.exists():
        print(f"trace_bag: no bag at {args.bag}", file=sys.stderr)
        return 2
    data = read(args.bag)
    stamps = sorted(data["odom"])
    if not stamps:
        print(f"trace_bag: {args.bag} has no /odom", file=sys.stderr)
        return 2
    end = stamps[-1] if args.end is None else args.end
    start = end - args.last if args.start is None else args.start
    for t in stamps:
        if start <= t <= end:
            print(line(t, data, args.movers))
    return 0


if __name__ == "__main__":
    sys.exit(main())
