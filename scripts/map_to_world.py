#!/usr/bin/env python3
"""Write the world file of a map_server map, to add moving obstacles and spawn regions by hand.

    python scripts/map_to_world.py MAP.yaml -o worlds/my_map.yaml

The map's occupied cells become boxes (merged rectangles), its extent the arena, in the
map's own frame (`arena.center`); spawns anywhere free. `launch.py bringup --map MAP.yaml`
does the same in the simulator without a file; the world file is for adding what a map
cannot say (movers, random boxes, where episodes start).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "src"))


def main(argv: list[str] | None = None) -> int:
    import yaml

    from hybridnav.world.map_file import MapError, load_map, world_from_map
    from hybridnav.world.world_file import WorldError, parse_world

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("map", help="map_server YAML (image, resolution, origin, ...)")
    ap.add_argument("-o", "--out", required=True, help="the world file to write")
    ap.add_argument("--name", help="the world's name (default: the map file's stem)")
    args = ap.parse_args(argv)
    try:
        grid = load_map(args.map).grid
        doc = world_from_map(grid, args.name or Path(args.map).stem)
        world = parse_world(doc, args.out)  # what the file will hold is a valid world
    except (MapError, WorldError) as exc:
        sys.stderr.write(f"map_to_world: {exc}\n")
        return 2
    out = Path(args.out)
    header = (f"# Made by scripts/map_to_world.py from {args.map}: {len(world.static_obstacles)} "
              "boxes from its occupied cells, the arena in the map's frame.\n")  # fmt: skip
    out.write_text(header + yaml.safe_dump(doc, sort_keys=False))
    print(f"map_to_world: {out} ({grid.width} x {grid.height} cells at {grid.resolution} m, "
          f"{len(world.static_obstacles)} boxes)")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
