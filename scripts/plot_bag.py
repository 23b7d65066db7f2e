#!/usr/bin/env python3
"""Draw a recorded run: the map, every planned path, the driven trajectories, the goals,
the moving obstacles' tracks and the boxes that appeared (from /sim/obstacles), and each
collision with what was hit (from the failure analysis in /navigation/result).

    python scripts/plot_bag.py BAG -o out.png [--per-episode]

With `--per-episode` it also writes one PNG per episode beside the overview
(`out_ep0.png`, ...), each with its obstacles' tracks over that episode only.
"""

from __future__ import annotations

import argparse
import sys
from collections import defaultdict
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "src"))
# the goal: /navigation/goal (bags before it: /goal_pose)
GOALS = ("/navigation/goal", "/goal_pose")
TOPICS = ("/map", "/odom", "/global_plan", *GOALS, "/navigation/result", "/sim/obstacles")


def seconds(stamp) -> float:
    return stamp.sec + stamp.nanosec * 1e-9


def read_bag(path: Path) -> dict:
    """Map, odometry, plans, goals, obstacle markers and the episode results, in sim time."""
    from rosbags.highlevel import AnyReader

    from hybridnav_ros.bag import typestore

    out: dict = {"map": None, "odom": [], "plans": [], "goals": [], "results": [],
                 "moving": defaultdict(list), "boxes": {}}  # fmt: skip
    with AnyReader([path], default_typestore=typestore()) as reader:
        cons = [c for c in reader.connections if c.topic in TOPICS]
        for con, _t, raw in reader.messages(connections=cons):
            msg = reader.deserialize(raw, con.msgtype)
            if con.topic == "/map":
                out["map"] = msg
            elif con.topic == "/odom":
                p = msg.pose.pose.position
                out["odom"].append((seconds(msg.header.stamp), p.x, p.y))
            elif con.topic == "/global_plan":
                out["plans"].append([(q.pose.position.x, q.pose.position.y) for q in msg.poses])
            elif con.topic in GOALS:
                out["goals"].append((msg.pose.position.x, msg.pose.position.y))
            elif con.topic == "/sim/obstacles":
                read_markers(msg, out)
            else:
                f = msg.failure
                hit = f"{f.hit_kind} {f.hit_id} ({f.sector})" if f.hit_kind else ""
                out["results"].append((seconds(msg.header.stamp), int(msg.outcome), hit))
    return out


def read_markers(msg, out: dict) -> None:
    """Moving obstacles: (t, x, y, radius) per id, and their names (`names`, when `out` has
    it); boxes: where, how big, the label."""
    for m in msg.markers:
        t = seconds(m.header.stamp)
        if m.ns == "moving":
            out["moving"][m.id].append((t, m.pose.position.x, m.pose.position.y, m.scale.x / 2))
        elif m.ns == "moving_label" and "names" in out:
            out["names"][m.id] = m.text
        elif m.ns == "appeared_box":
            box = out["boxes"].setdefault((m.id, round(m.pose.position.x, 3)), {"label": ""})
            box.update(x=m.pose.position.x, y=m.pose.position.y, sx=m.scale.x, sy=m.scale.y, t=t)
        elif m.ns == "appeared_box_label":
            for (ident, _), box in out["boxes"].items():
                if ident == m.id and abs(box.get("x", 1e9) - m.pose.position.x) < 1e-3:
                    box["label"] = m.text


def episodes(data: dict) -> list[dict]:
    """Each episode's time span, trajectory, outcome and what it hit."""
    out, t0, start = [], -1.0, 0
    odom = data["odom"]
    for t_end, outcome, hit in data["results"]:
        seg = [(t, x, y) for t, x, y in odom[start:] if t <= t_end]
        start += len(seg)
        out.append({"t0": seg[0][0] if seg else t0, "t1": t_end, "path": seg,
                    "outcome": outcome, "hit": hit})  # fmt: skip
        t0 = t_end
    return out


def plot(data: dict, eps: list[dict], png: Path, title: str, first_index: int = 0) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    from matplotlib.patches import Circle, Rectangle

    fig, ax = plt.subplots(figsize=(7, 7))
    m = data["map"]
    if m is not None:
        grid = np.asarray(m.data, np.int8).reshape(m.info.height, m.info.width)
        x0, y0, res = m.info.origin.position.x, m.info.origin.position.y, m.info.resolution
        extent = (x0, x0 + m.info.width * res, y0, y0 + m.info.height * res)
        ax.imshow(grid == 100, origin="lower", extent=extent, cmap="Greys", vmin=0, vmax=1.4)
    if len(eps) > 1 or first_index == 0:
        for plan in data["plans"]:
            if len(plan) > 1:
                xs, ys = zip(*plan, strict=True)
                ax.plot(xs, ys, "--", color="tab:blue", lw=1, alpha=0.6)
    colors = plt.cm.tab10.colors
    spans = [(e["t0"], e["t1"]) for e in eps]

    def inside(t: float) -> bool:
        return any(a <= t <= b for a, b in spans)

    for track in data["moving"].values():  # each moving obstacle's track, these episodes only
        pts = [(x, y) for t, x, y, _ in track if inside(t)]
        if pts:
            xs, ys = zip(*pts, strict=True)
            ax.plot(xs, ys, ".", color="tab:purple", ms=1, alpha=0.4)
    for box in data["boxes"].values():
        if "x" in box and inside(box["t"]):
            ax.add_patch(Rectangle((box["x"] - box["sx"] / 2, box["y"] - box["sy"] / 2),
                                   box["sx"], box["sy"], color="tab:blue", alpha=0.8))  # fmt: skip
            ax.annotate(box["label"], (box["x"], box["y"]), fontsize=7, color="tab:blue",
                        xytext=(4, 4), textcoords="offset points")  # fmt: skip
    for k, e in enumerate(eps):
        seg = e["path"]
        if not seg:
            continue
        _, xs, ys = zip(*seg, strict=True)
        c = colors[(first_index + k) % 10]
        ax.plot(xs, ys, color=c, lw=2, label=f"episode {first_index + k}")
        ax.plot(xs[0], ys[0], "o", color=c)
        if e["outcome"] == 1:  # COLLISION: the cross, what was hit, and every mover then
            ax.plot(xs[-1], ys[-1], "x", color="red", ms=14, mew=3)
            ax.annotate(e["hit"] or "collision", (xs[-1], ys[-1]), fontsize=8, color="red",
                        xytext=(6, -10), textcoords="offset points")  # fmt: skip
            for track in data["moving"].values():
                at = min(track, key=lambda s: abs(s[0] - e["t1"]), default=None)
                if at is not None and abs(at[0] - e["t1"]) < 0.15:
                    ax.add_patch(Circle((at[1], at[2]), at[3], fill=False, color="red", lw=1.5))
    for gx, gy in data["goals"] if len(eps) > 1 else []:
        ax.plot(gx, gy, "*", color="gold", ms=14, mec="k")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(title + "\n(dashed: plans; purple: moving obstacles; blue: boxes that "
                 "appeared; x: collision, red circles: movers then)", fontsize=9)  # fmt: skip
    if eps:
        ax.legend(loc="upper right", fontsize=8)
    png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=120, bbox_inches="tight")
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bag", type=Path)
    ap.add_argument("-o", "--output", type=Path, required=True)
    ap.add_argument("--per-episode", action="store_true", help="also one PNG per episode")
    args = ap.parse_args(argv)
    if not (args.bag / "metadata.yaml").is_file():
        sys.stderr.write(f"plot_bag.py: {args.bag}: not a rosbag2 directory (no metadata.yaml)\n")
        return 2
    data = read_bag(args.bag)
    eps = episodes(data)
    plot(data, eps, args.output, args.bag.name)
    written = [args.output]
    if args.per_episode:
        for k, e in enumerate(eps):
            png = args.output.with_name(f"{args.output.stem}_ep{k}{args.output.suffix}")
            plot(data, [e], png, f"{args.bag.name}, episode {k}", first_index=k)
            written.append(png)
    print(f"{args.output}: {len(eps)} episode(s), {len(data['plans'])} plan(s), "
          f"{len(data['moving'])} moving obstacle(s), {len(data['boxes'])} box(es); "
          f"{len(written)} PNG(s)")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
