#!/usr/bin/env python3
"""Check a world file before training or evaluating on it.

    python scripts/check_world.py worlds/dynamic_8x8.yaml [--episodes 200] [-o world.png]

Validates the file (an error names the file and the key; exit 2), samples `--episodes`
seeded scenarios and reports any that cannot be placed (exit 1), the share of episodes
that need a detour (A* path at least 1.3x the straight line, design section 5), the
free-space share of the arena, and draws the world with its spawn regions, random-box
regions and moving-obstacle tracks to a PNG.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "src"))
sys.path.insert(0, str(REPO / "scripts"))

from ship_model import DETOUR_RATIO, detour_ratios  # noqa: E402


def check(path: Path, episodes: int, scenario_seed: int) -> dict:
    import numpy as np

    from hybridnav.planning.costmap import Costmap, CostmapConfig
    from hybridnav.world.occupancy import rasterize
    from hybridnav.world.scenario import episode_seed, unplaceable_episodes
    from hybridnav.world.scene import Scene
    from hybridnav.world.world_file import load_world

    world = load_world(path)
    scene = Scene.of(world)
    failed = [vars(u) for u in unplaceable_episodes(world, scene, scenario_seed, episodes)]
    bad = {u["episode"] for u in failed}
    placed = [episode_seed(scenario_seed, k) for k in range(episodes) if k not in bad]
    ratios = detour_ratios(str(path), placed)
    planned = [r for r in ratios if r is not None]
    grid = rasterize(world, scene.fixed, 0.05)
    cm = Costmap(grid, CostmapConfig(inflation_radius=0.35))
    return {
        "world": world.name,
        "file": str(path),
        "episodes": episodes,
        "scenario_seed": scenario_seed,
        "unplaceable": failed,
        "planned": len(planned),
        "no_path": len(ratios) - len(planned),
        "detour_share": (
            sum(r >= DETOUR_RATIO for r in planned) / len(planned) if planned else None
        ),
        "median_path_over_straight": float(np.median(planned)) if planned else None,
        "free_share": float((grid.data != 100).mean()),
        "free_share_outside_inflation": float((~cm.blocked()).mean()),
    }


def draw(path: Path, out: Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    from matplotlib.patches import Circle, Rectangle

    from hybridnav.world.occupancy import rasterize
    from hybridnav.world.scene import Scene, moving_position
    from hybridnav.world.world_file import KeyframeMotion, OrbitMotion, load_world

    world = load_world(path)
    grid = rasterize(world, Scene.of(world).fixed, 0.05)
    h, w = grid.data.shape
    ox, oy = grid.origin
    ext = (ox, ox + w * grid.resolution, oy, oy + h * grid.resolution)
    fig, ax = plt.subplots(figsize=(6.5, 6.5))
    ax.imshow(grid.data == 100, origin="lower", extent=ext, cmap="Greys", vmin=0, vmax=1.6)

    def regions(regs, colour: str, label: str | None, hatch: str | None = None) -> None:
        for i, r in enumerate(regs):
            ax.add_patch(Rectangle((r.x[0], r.y[0]), r.x[1] - r.x[0], r.y[1] - r.y[0],
                                   fill=hatch is None, alpha=0.2 if hatch is None else 0.8,
                                   color=colour, hatch=hatch, lw=1.0,
                                   label=label if i == 0 else None))  # fmt: skip

    for j, ro in enumerate(world.random_obstacles):
        regions(ro.regions, "tab:orange", "random boxes" if j == 0 else None)
    regions(world.spawn.robot.regions, "tab:blue", "robot spawn", "//")
    regions(world.spawn.goal.regions, "tab:green", "goal spawn", "\\\\")
    for ob in world.moving_obstacles:
        if isinstance(ob.motion, OrbitMotion):
            m = ob.motion
            ax.add_patch(Circle(m.center, m.radius, fill=False, ls="--", color="tab:red"))
        elif isinstance(ob.motion, KeyframeMotion):
            pts = np.array([(x, y) for _, x, y in ob.motion.points])
            ax.plot(pts[:, 0], pts[:, 1], "--", color="tab:red")
        else:
            pts = np.array(ob.motion.points + ([ob.motion.points[0]] if ob.motion.loop else []))
            ax.plot(pts[:, 0], pts[:, 1], "--", color="tab:red")
        ax.add_patch(Circle(moving_position(ob, 0.0), 0.15, color="tab:red", alpha=0.6))
    ax.plot([], [], "--", color="tab:red", label="moving obstacles (at t = 0, and their tracks)")
    ax.set_xlim(ext[0], ext[1])
    ax.set_ylim(ext[2], ext[3])
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"{world.name} ({path.name})")
    ax.legend(fontsize=7, loc="upper right")
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("world", type=Path)
    ap.add_argument("--episodes", type=int, default=200)
    ap.add_argument("--scenario-seed", type=int, default=0)
    ap.add_argument("-o", "--out", type=Path, help="PNG (default runs/check_world/NAME.png)")
    ap.add_argument("--json", type=Path, help="also write the report here")
    args = ap.parse_args(argv)
    from hybridnav.world.world_file import WorldError

    try:
        report = check(args.world, args.episodes, args.scenario_seed)
    except WorldError as exc:
        sys.stderr.write(f"check_world.py: {exc}\n")
        return 2
    png = draw(args.world, args.out or REPO / "runs" / "check_world" / f"{args.world.stem}.png")
    report["png"] = str(png)
    n = args.episodes
    print(f"world '{report['world']}' ({args.world}): {n - len(report['unplaceable'])} of {n} "
          f"scenarios placed")  # fmt: skip
    for f in report["unplaceable"][:5]:
        print(f"  episode {f['episode']} (seed {f['seed']}): {f['error']}")
    if report["detour_share"] is not None:
        print(f"need a detour (A* >= {DETOUR_RATIO}x the straight line): "
              f"{report['detour_share']:.0%} of {report['planned']} planned "
              f"({report['no_path']} without an A* path); median path / straight line "
              f"{report['median_path_over_straight']:.2f}")  # fmt: skip
    print(f"free space: {report['free_share']:.0%} of the map, "
          f"{report['free_share_outside_inflation']:.0%} outside the 0.35 m inflation")  # fmt: skip
    print(f"drawing: {png}")
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(report, indent=2) + "\n")
    return 1 if report["unplaceable"] else 0


if __name__ == "__main__":
    sys.exit(main())
