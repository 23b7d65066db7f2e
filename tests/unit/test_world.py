"""World files: the shipped ones load; each kind of mistake names the file and the key."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from hybridnav.world.world_file import WorldError, load_world

REPO = Path(__file__).resolve().parents[2]
STATIC = REPO / "worlds" / "static_4x4.yaml"


def write(tmp_path: Path, data: object) -> Path:
    p = tmp_path / "w.yaml"
    p.write_text(yaml.safe_dump(data) if not isinstance(data, str) else data)
    return p


def base() -> dict:
    return yaml.safe_load(STATIC.read_text())


@pytest.mark.parametrize("name", ["static_4x4", "dynamic_8x8"])
def test_shipped_worlds_load(name: str) -> None:
    w = load_world(REPO / "worlds" / f"{name}.yaml")
    assert w.name == name


def test_dynamic_world_has_the_papers_elements() -> None:
    w = load_world(REPO / "worlds" / "dynamic_8x8.yaml")
    s = load_world(STATIC)
    assert w.arena.size == (8.0, 8.0) and s.arena.size == (4.0, 4.0)
    assert w.static_obstacles == s.static_obstacles
    assert len(w.moving_obstacles) == 4
    assert w.random_obstacles[0].appear.mode == "during_episode"
    assert len(w.walls) >= 4


def expect_error(tmp_path: Path, data: object, key: str, text: str) -> None:
    p = write(tmp_path, data)
    with pytest.raises(WorldError) as err:
        load_world(p)
    assert str(p) in str(err.value)
    assert err.value.key == key, str(err.value)
    assert text in str(err.value)


def test_unknown_key(tmp_path: Path) -> None:
    d = base()
    d["static_obstacles"][1]["colour"] = "red"
    expect_error(tmp_path, d, "static_obstacles[1].colour", "Extra inputs")


def test_wrong_type(tmp_path: Path) -> None:
    d = base()
    d["arena"]["wall_height"] = "tall"
    expect_error(tmp_path, d, "arena.wall_height", "valid number")


def test_non_positive_size(tmp_path: Path) -> None:
    d = base()
    d["arena"]["size"] = [4.0, 0.0]
    expect_error(tmp_path, d, "arena.size[1]", "greater than 0")


def test_spawn_region_outside_arena(tmp_path: Path) -> None:
    d = base()
    d["spawn"]["goal"]["regions"][0]["x"] = [-1.0, 2.5]
    expect_error(tmp_path, d, "spawn.goal.regions[0]", "outside the arena")


def test_missing_key(tmp_path: Path) -> None:
    d = base()
    del d["spawn"]
    expect_error(tmp_path, d, "spawn", "Field required")


def test_wrong_format_and_bad_yaml_and_missing_file(tmp_path: Path) -> None:
    d = base()
    d["format"] = "hybridnav-world/0"
    expect_error(tmp_path, d, "format", "hybridnav-world/1")
    expect_error(tmp_path, "arena: [unclosed", "<yaml>", "not valid YAML")
    with pytest.raises(WorldError, match="cannot read"):
        load_world(tmp_path / "nope.yaml")


def test_unknown_shape_type_and_duplicate_id(tmp_path: Path) -> None:
    d = base()
    d["static_obstacles"][0]["type"] = "sphere"
    expect_error(tmp_path, d, "static_obstacles[0]", "sphere")
    d = base()
    d["static_obstacles"][1]["id"] = "c1"
    expect_error(tmp_path, d, "obstacle id 'c1'", "duplicate")


def test_degenerate_region_and_wall(tmp_path: Path) -> None:
    d = base()
    d["spawn"]["robot"]["regions"][0]["x"] = [1.0, -1.0]
    expect_error(tmp_path, d, "spawn.robot.regions[0]", "x[0] < x[1]")
    d = base()
    d["walls"] = [{"from": [0, 0], "to": [0, 0]}]
    expect_error(tmp_path, d, "walls[0]", "distinct")
