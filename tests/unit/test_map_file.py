"""A user's own map: map_server YAML + image read and written, made into a world that keeps
the map's frame, with clear errors for a bad file."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from hybridnav.world.map_file import (
    MapError,
    load_map,
    occupied_rectangles,
    save_map,
    world_from_map,
)
from hybridnav.world.occupancy import Grid, rasterize
from hybridnav.world.scene import Scene, static_shapes
from hybridnav.world.world_file import load_world, parse_world

REPO = Path(__file__).resolve().parents[2]


def test_a_worlds_map_saved_as_pgm_and_yaml_loads_back_the_same(tmp_path: Path) -> None:
    world = load_world(REPO / "worlds/dynamic_8x8.yaml")
    grid = rasterize(world, static_shapes(world), 0.05)
    grid.data[:10, :10] = -1  # unknown, as SLAM leaves it
    path = save_map(grid, tmp_path / "map.yaml")
    assert (tmp_path / "map.pgm").exists()
    meta = yaml.safe_load(path.read_text())
    assert meta["image"] == "map.pgm" and meta["mode"] == "trinary" and meta["negate"] == 0
    back = load_map(path).grid
    assert back.resolution == grid.resolution and back.origin == pytest.approx(grid.origin)
    assert np.array_equal(back.data, grid.data)


def test_occupied_rectangles_cover_exactly_the_occupied_cells() -> None:
    rng = np.random.default_rng(3)
    for _ in range(20):
        occ = rng.random((17, 23)) < 0.3
        cover = np.zeros_like(occ, int)
        for r0, r1, c0, c1 in occupied_rectangles(occ):
            cover[r0:r1, c0:c1] += 1
        assert np.array_equal(cover, occ.astype(int))  # every cell once, nothing else


def test_the_world_of_a_map_keeps_its_frame_and_its_walls() -> None:
    data = np.zeros((60, 80), np.int8)  # 4 x 3 m at 0.05 m, origin (10, -5): off-centre
    data[20:40, 30:32] = 100  # a wall 1 m long, 0.1 m thick
    data[:, 0] = data[:, -1] = data[0, :] = data[-1, :] = 100  # the map's own border
    grid = Grid(data, 0.05, (10.0, -5.0))
    world = parse_world(world_from_map(grid, "offset"))
    assert world.bounds == pytest.approx((10.0, 14.0, -5.0, -2.0))
    back = rasterize(world, Scene.of(world).fixed, 0.05)
    # the same cells, in the same frame (the arena's walls add a border of cells around it)
    k = round((10.0 - back.origin[0]) / 0.05), round((-5.0 - back.origin[1]) / 0.05)
    inner = back.data[k[1] : k[1] + 60, k[0] : k[0] + 80]
    assert np.all(inner[data == 100] == 100)
    grown = np.zeros_like(data, bool)  # a rasterized box also marks the cells it touches
    for dr in (-1, 0, 1):
        for dc in (-1, 0, 1):
            grown |= np.roll(np.roll(data == 100, dr, 0), dc, 1)
    assert not np.any((inner == 100) & ~grown)
    assert len(world.static_obstacles) <= 5  # merged: the wall and the border's strips


def write(tmp_path: Path, meta: dict, image: bool = True) -> Path:
    from PIL import Image

    if image:
        Image.fromarray(np.full((10, 10), 254, np.uint8)).save(tmp_path / "m.pgm")
    path = tmp_path / "m.yaml"
    path.write_text(yaml.safe_dump(meta))
    return path


GOOD = {"image": "m.pgm", "resolution": 0.05, "origin": [0.0, 0.0, 0.0], "negate": 0,
        "occupied_thresh": 0.65, "free_thresh": 0.25, "mode": "trinary"}  # fmt: skip


@pytest.mark.parametrize(
    ("change", "key", "words"),
    [
        ({"resolution": None}, "resolution", "missing"),
        ({"resolution": -1}, "resolution", "positive"),
        ({"origin": [0.0]}, "origin", "expected [x, y, yaw]"),
        ({"origin": [0.0, 0.0, 0.5]}, "origin", "rotated"),
        ({"mode": "fancy"}, "mode", "expected one of"),
        ({"free_thresh": 0.9}, "free_thresh", "<="),
        ({"image": "none.png"}, "image", "cannot read"),
    ],
)
def test_a_bad_map_file_names_the_file_and_the_key(tmp_path, change, key, words) -> None:
    meta = {k: v for k, v in {**GOOD, **change}.items() if v is not None}
    path = write(tmp_path, meta)
    with pytest.raises(MapError, match=rf"m\.yaml: {key}: .*{words}".replace("[", r"\[")):
        load_map(path)


def test_the_trinary_thresholds_and_negate_read_as_map_server_does(tmp_path: Path) -> None:
    from PIL import Image

    pixels = np.array([[0, 100, 205, 254]], np.uint8)  # occupancy 1.0, 0.61, 0.2, 0.004
    Image.fromarray(pixels).save(tmp_path / "m.pgm")
    (tmp_path / "m.yaml").write_text(yaml.safe_dump(GOOD))
    assert load_map(tmp_path / "m.yaml").grid.data.tolist() == [[100, -1, 0, 0]]
    (tmp_path / "m.yaml").write_text(yaml.safe_dump({**GOOD, "negate": 1}))
    assert load_map(tmp_path / "m.yaml").grid.data.tolist() == [[0, -1, 100, 100]]
