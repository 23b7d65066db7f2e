#!/usr/bin/env python3
"""Generate a family of seeded worlds, each checked before it is kept.

    python scripts/generate_worlds.py --family cluttered --count 20 --seed 0 \\
        --difficulty 0.5 -o worlds/generated/cluttered
    python scripts/generate_worlds.py --family all --count 4 --seed 0 \\
        --difficulty 0.1:0.9 --levels 5 -o runs/training_worlds

The second form writes DIR/FAMILY/dLEVEL/ for every family and each of `--levels`
difficulties spread over the range (world seeds apart between directories), the tree
`launch.py train --in-process --worlds DIR` draws its episodes from.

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


def write_family(
    family: str, count: int, first_seed: int, difficulty: float, episodes: int, out: Path
) -> int:
    """`count` checked worlds of `family` into `out` with its index.json; 1 if one failed."""
    import yaml

    from hybridnav.world.generator import generate

    out.mkdir(parents=True, exist_ok=True)
    kept, rejected = [], []
    for i in range(count):
        for attempt in range(ATTEMPTS):
            seed = (first_seed + i) * ATTEMPTS + attempt  # world i's draws never meet world j's
            doc = generate(family, seed, difficulty)
            path = out / f"{doc['name']}.yaml"
            path.write_text(yaml.safe_dump(doc, sort_keys=False))
            why, detours = check(path, episodes)
            if why is None:
                kept.append({"file": path.name, "family": family, "seed": seed,
                             "difficulty": difficulty, "draws": attempt + 1,
                             "detour_share": detours})  # fmt: skip
                print(f"{path}: ok ({attempt + 1} draw(s), detour share {detours:.0%})")
                break
            rejected.append({"family": family, "seed": seed, "reason": why})
            path.unlink()
        else:
            sys.stderr.write(
                f"generate_worlds.py: {family} world {i}: no usable draw in {ATTEMPTS} "
                f"(last: {rejected[-1]['reason']})\n"
            )
            return 1
    index = {"family": family, "difficulty": difficulty, "first_seed": first_seed,
             "episodes_checked": episodes, "robot_inflation": ROBOT_INFLATION,
             "worlds": kept, "rejected": rejected}  # fmt: skip
    (out / "index.json").write_text(json.dumps(index, indent=1) + "\n")
    print(f"{len(kept)} world(s) in {out}; {len(rejected)} draw(s) rejected")
    return 0


def difficulties(spec: str, levels: int) -> list[float]:
    """`0.5` -> [0.5]; `LO:HI` with `levels` -> that many spread evenly from LO to HI."""
    lo, _, hi = spec.partition(":")
    a, b = float(lo), float(hi or lo)
    if not (0.0 <= a <= 1.0 and 0.0 <= b <= 1.0 and a <= b):
        raise ValueError(f"--difficulty {spec}: expected D or LO:HI within [0, 1]")
    if not hi or levels <= 1:
        return [a]
    return [round(a + (b - a) * k / (levels - 1), 2) for k in range(levels)]


def main(argv: list[str] | None = None) -> int:
    from hybridnav.world.generator import FAMILIES

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--family", choices=[*FAMILIES, "all"], required=True)
    ap.add_argument("--count", type=int, default=10, help="worlds per family and difficulty")
    ap.add_argument("--seed", type=int, default=0, help="the first world's seed")
    ap.add_argument("--difficulty", default="0.5", help="0 (easy) .. 1 (hard), or LO:HI")
    ap.add_argument("--levels", type=int, default=1, help="difficulties in LO:HI (default 1)")
    ap.add_argument("--episodes", type=int, default=20, help="scenarios checked per world")
    ap.add_argument("-o", "--out", type=Path, required=True, help="directory to write into")
    args = ap.parse_args(argv)
    try:
        levels = difficulties(args.difficulty, args.levels)
    except ValueError as exc:
        ap.error(str(exc))
    families = FAMILIES if args.family == "all" else (args.family,)
    if len(families) == 1 and len(levels) == 1:
        return write_family(families[0], args.count, args.seed, levels[0], args.episodes,
                            args.out)  # fmt: skip
    for j, (family, d) in enumerate((f, d) for f in families for d in levels):
        first = args.seed + j * args.count  # no two directories share a world seed
        out = args.out / family / f"d{round(d * 100):03d}"
        if write_family(family, args.count, first, d, args.episodes, out) != 0:
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
