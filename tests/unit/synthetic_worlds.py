"""Small synthetic worlds for unit tests."""

from __future__ import annotations

from pathlib import Path

import yaml

from hybridnav.world.world_file import World, parse_world

REPO = Path(__file__).resolve().parents[2]


def box_world(static=(), moving=(), random=(), size=(4.0, 4.0), walls=()) -> World:
    r = {
        "type": "rect",
        "x": [-size[0] / 2 + 0.3, size[0] / 2 - 0.3],
        "y": [-size[1] / 2 + 0.3, size[1] / 2 - 0.3],
    }
    return parse_world(
        {
            "format": "hybridnav-world/1",
            "name": "test",
            "arena": {"size": list(size), "wall_thickness": 0.1, "wall_height": 0.5},
            "walls": list(walls),
            "static_obstacles": list(static),
            "moving_obstacles": list(moving),
            "random_obstacles": list(random),
            "spawn": {
                "robot": {"regions": [r], "clearance": 0.3},
                "goal": {"regions": [r], "clearance": 0.3, "min_start_distance": 0.5},
            },
        }
    )


def crowded_world(directory, count: tuple[int, int] = (6, 6)) -> Path:
    """static_4x4 with six 0.5 m boxes to place in a 0.1 m square, 1 m apart: a world whose
    random obstacles can never be placed (with `count` (0, 6): only in episodes that draw at
    most one). Written to DIRECTORY/crowded.yaml."""
    world = yaml.safe_load((REPO / "worlds" / "static_4x4.yaml").read_text())
    world["random_obstacles"] = [{
        "id": "crate", "shape": {"type": "box", "size": [0.5, 0.5], "height": 0.5},
        "count": list(count), "regions": [{"type": "rect", "x": [0.0, 0.1], "y": [0.0, 0.1]}],
        "clearance": 1.0, "appear": {"mode": "episode_start"},
    }]  # fmt: skip
    path = Path(directory) / "crowded.yaml"
    path.write_text(yaml.safe_dump(world))
    return path
