#!/usr/bin/env python3
"""Draw a recorded run: the map, every planned path, the driven trajectories, the goals,
and where collisions happened.

    python scripts/plot_bag.py BAG -o out.png
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "src"))


def read_bag(path: Path) -> dict:
    """Map, per-episode odometry, plans and goals, and the episode results, in sim time."""
    from rosbags.highlevel import AnyReader

    from hybridnav_ros.bag import typestore

    out: dict = {"map": None, "odom": [], "plans": [], "goals": [], "results": []}
    with AnyReader([path], default_typestore=typestore()) as reader:
        for con, _t, raw in reader.messages():
            if con.topic not in (
                "/map",
                "/odom",
                "/global_plan",
                "/goal_pose",
                "/navigation/result",
            ):
                continue
            msg = reader.deserialize(raw, con.msgtype)
            if con.topic == "/map":
                out["map"] = msg
            elif con.topic == "/odom":
                p = msg.pose.pose.position
                stamp = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
                out["odom"].append((stamp, p.x, p.y))
            elif con.topic == "/global_plan":
                out["plans"].append([(q.pose.position.x, q.pose.position.y) for q in msg.poses])
            elif con.topic == "/goal_pose":
                out["goals"].append((msg.pose.position.x, msg.pose.position.y))
            else:
                stamp = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
                out["results"].append((stamp, int(msg.outcome)))
    return out


def plot(data: dict, png: Path, title: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    fig, ax = plt.subplots(figsize=(7, 7))
    m = data["map"]
    if m is not None:
        grid = np.asarray(m.data, np.int8).reshape(m.info.height, m.info.width)
        x0, y0, res = m.info.origin.position.x, m.info.origin.position.y, m.info.resolution
        extent = (x0, x0 + m.info.width * res, y0, y0 + m.info.height * res)
        ax.imshow(grid == 100, origin="lower", extent=extent, cmap="Greys", vmin=0, vmax=1.4)
    for plan in data["plans"]:
        if len(plan) > 1:
            xs, ys = zip(*plan, strict=True)
            ax.plot(xs, ys, "--", color="tab:blue", lw=1, alpha=0.6)
    # split the trajectory at each episode's end
    odom = data["odom"]
    colors = plt.cm.tab10.colors
    start = 0
    for k, (t_end, outcome) in enumerate(data["results"]):
        seg = [(x, y) for t, x, y in odom[start:] if t <= t_end]
        start += len(seg)
        if seg:
            xs, ys = zip(*seg, strict=True)
            ax.plot(xs, ys, color=colors[k % 10], lw=2, label=f"episode {k}")
            ax.plot(xs[0], ys[0], "o", color=colors[k % 10])
            if outcome == 1:  # COLLISION
                ax.plot(xs[-1], ys[-1], "x", color="red", ms=14, mew=3)
    for gx, gy in data["goals"]:
        ax.plot(gx, gy, "*", color="gold", ms=14, mec="k")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(title + "  (dashed: plans, x: collision, star: goal)")
    if data["results"]:
        ax.legend(loc="upper right", fontsize=8)
    png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=120, bbox_inches="tight")
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bag", type=Path)
    ap.add_argument("-o", "--output", type=Path, required=True)
    args = ap.parse_args(argv)
    if not (args.bag / "metadata.yaml").is_file():
        sys.stderr.write(f"plot_bag.py: {args.bag}: not a rosbag2 directory (no metadata.yaml)\n")
        return 2
    data = read_bag(args.bag)
    plot(data, args.output, args.bag.name)
    print(f"{args.output}: {len(data['results'])} episode(s), {len(data['plans'])} plan(s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
