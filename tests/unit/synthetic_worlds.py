"""Small synthetic worlds for unit tests."""

from __future__ import annotations

from hybridnav.world.world_file import World, parse_world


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
