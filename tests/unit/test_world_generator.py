"""The world generator: every family valid at every difficulty, the same seed the same
world, passages never narrower than the difficulty says; scripts/generate_worlds.py keeps
only worlds whose scenarios can be placed and reached."""

from __future__ import annotations

import json
import math

import pytest
import yaml

from hybridnav.world.generator import FAMILIES, generate, passage_width
from hybridnav.world.world_file import load_world, parse_world
from tests.script_module import load_script


@pytest.mark.parametrize("family", FAMILIES)
def test_every_family_is_a_valid_world_and_a_seed_gives_one_world(family: str) -> None:
    for difficulty in (0.0, 0.5, 1.0):
        docs = [generate(family, seed, difficulty) for seed in (0, 1)]
        for doc in docs:
            parse_world(doc, doc["name"])  # raises WorldError naming the key
        assert generate(family, 0, difficulty) == docs[0]
        assert docs[0] != docs[1] and docs[0]["name"] != docs[1]["name"]
    easy, hard = generate(family, 3, 0.0), generate(family, 3, 1.0)
    assert len(hard["moving_obstacles"]) >= len(easy["moving_obstacles"])


def test_a_cluttered_field_leaves_the_passage_width_between_obstacles() -> None:
    for difficulty in (0.0, 1.0):
        doc = generate("cluttered", 5, difficulty)
        circles = []
        for o in doc["static_obstacles"]:
            r = o["radius"] if o["type"] == "cylinder" else math.hypot(*o["size"]) / 2
            circles.append((*o["center"], r))
        assert len(circles) >= 5
        gaps = [math.dist(a[:2], b[:2]) - a[2] - b[2]
                for i, a in enumerate(circles) for b in circles[i + 1:]]  # fmt: skip
        assert min(gaps) >= passage_width(difficulty) - 0.01  # rounding to mm


def test_bad_family_or_difficulty_is_refused_by_name() -> None:
    with pytest.raises(ValueError, match="'forest'"):
        generate("forest", 0, 0.5)
    with pytest.raises(ValueError, match=r"1\.5"):
        generate("rooms", 0, 1.5)


def test_the_script_writes_checked_worlds_and_an_index(tmp_path) -> None:
    script = load_script("generate_worlds")
    out = tmp_path / "rooms"
    args = ["--family", "rooms", "--count", "2", "--seed", "4", "--difficulty", "0.8",
            "--episodes", "5", "-o", str(out)]  # fmt: skip
    assert script.main(args) == 0
    index = json.loads((out / "index.json").read_text())
    assert [w["family"] for w in index["worlds"]] == ["rooms", "rooms"]
    for entry in index["worlds"]:
        path = out / entry["file"]
        assert script.check(path, 5)[0] is None
        world = load_world(path)
        assert yaml.safe_load(path.read_text()) == generate("rooms", entry["seed"], 0.8)
        assert world.name == path.stem
    assert script.main([*args[:-1], str(tmp_path / "again")]) == 0  # the same files again
    assert sorted(p.name for p in (tmp_path / "again").iterdir()) == sorted(
        p.name for p in out.iterdir()
    )
