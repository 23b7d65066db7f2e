#!/usr/bin/env python3
"""Generate a family of seeded worlds, each checked before it is kept.

    python scripts/generate_worlds.py --family cluttered --count 20 --seed 0 \\
        --difficulty 0.5 -o worlds/generated/cluttered

Each world is drawn by `hybridnav.world.generator` and written as a `hybridnav-world/1`
file only once it passes what `check_world.py` checks: it loads, the first `--episodes`
scenarios of scenario seed 0 can be placed, and an A* path at the robot's collision
distance (0.2 m, the simulator's collision rule) joins start and goal in each. A world
that fails is drawn again from the next seed (the reason goes to the index). DIR/index.json
lists every world kept with its family, seed, difficulty, detour share and the draws it
took; rerunning the command writes the same files.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "src"))
sys.path.insert(0, str(REPO / "scripts"))

from hybridnav.evaluation.time_score import ROBOT_INFLATION  # noqa: E402
from ship_model import DETOUR_RATIO, detour_ratios  # noqa: E402

ATTEMPTS = 20  # draws per world before giving up


def check(path: Path, episodes: int) -> tuple[str | None, float | None]:
    """Why the world at `path` cannot be used (None: it can), and its detour share."""
    from hybridnav.world.scenario import episode_seed, unplaceable_episodes
    from hybridnav.world.scene import Scene
    from hybridnav.world.world_file import WorldError, load_world

    try:
        world = load_world(path)
    except WorldError as exc:
        return f"invalid: {exc}", None
    failed = unplaceable_episodes(world, Scene.of(world), 0, episodes, first_only=True)
    if failed:
        return f"episode {failed[0].episode} cannot be placed: {failed[0].error}", None
    seeds = [episode_seed(0, k) for k in range(episodes)]
    ratios = detour_ratios(str(path), seeds, ROBOT_INFLATION)
    if None in ratios:
        return f"episode {ratios.index(None)}: no A* path at {ROBOT_INFLATION} m", None
    return None, sum(r >= DETOUR_RATIO for r in ratios) / len(ratios)


def main(argv: list[str] | None = None) -> int:
    import yaml

    from hybridnav.world.generator import FAMILIES, generate

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--family", choices=FAMILIES, required=True)
    ap.add_argument("--count", type=int, default=10)
    ap.add_argument("--seed", type=int, default=0, help="the first world's seed")
    ap.add_argument("--difficulty", type=float, default=0.5, help="0 (easy) .. 1 (hard)")
    ap.add_argument("--episodes", type=int, default=20, help="scenarios checked per world")
    ap.add_argument("-o", "--out", type=Path, required=True, help="directory to write into")
    args = ap.parse_args(argv)
    if not 0.0 <= args.difficulty <= 1.0:
        ap.error(f"--difficulty {args.difficulty}: expected a number in [0, 1]")
    args.out.mkdir(parents=True, exist_ok=True)
    kept, rejected = [], []
    for i in range(args.count):
        for attempt in range(ATTEMPTS):
            seed = (args.seed + i) * ATTEMPTS + attempt  # world i's draws never meet world j's
            doc = generate(args.family, seed, args.difficulty)
            path = args.out / f"{doc['name']}.yaml"
            path.write_text(yaml.safe_dump(doc, sort_keys=False))
            why, detours = check(path, args.episodes)
            if why is None:
                kept.append({"file": path.name, "family": args.family, "seed": seed,
                             "difficulty": args.difficulty, "draws": attempt + 1,
                             "detour_share": detours})  # fmt: skip
                print(f"{path}: ok ({attempt + 1} draw(s), detour share {detours:.0%})")
                break
            rejected.append({"family": args.family, "seed": seed, "reason": why})
            path.unlink()
        else:
            sys.stderr.write(
                f"generate_worlds.py: world {i}: no usable draw in {ATTEMPTS} "
                f"(last: {rejected[-1]['reason']})\n"
            )
            return 1
    index = {"family": args.family, "difficulty": args.difficulty, "first_seed": args.seed,
             "episodes_checked": args.episodes, "robot_inflation": ROBOT_INFLATION,
             "worlds": kept, "rejected": rejected}  # fmt: skip
    (args.out / "index.json").write_text(json.dumps(index, indent=1) + "\n")
    print(f"{len(kept)} world(s) in {args.out}; {len(rejected)} draw(s) rejected")
    return 0


if __name__ == "__main__":
    sys.exit(main())
