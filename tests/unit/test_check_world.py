"""`scripts/check_world.py`: the world report, a world that cannot be placed, a bad file."""

from __future__ import annotations

import json
from pathlib import Path

import yaml

from tests.script_module import load_script
from tests.unit.synthetic_worlds import crowded_world

REPO = Path(__file__).resolve().parents[2]


def test_the_dynamic_world_places_every_scenario_and_needs_detours(tmp_path: Path) -> None:
    out, report = tmp_path / "w.png", tmp_path / "w.json"
    rc = load_script("check_world").main([str(REPO / "worlds/dynamic_8x8.yaml"), "--episodes", "20",
                             "-o", str(out), "--json", str(report)])  # fmt: skip
    assert rc == 0 and out.stat().st_size > 20_000
    data = json.loads(report.read_text())
    assert data["unplaceable"] == [] and data["planned"] == 20
    assert data["detour_share"] >= 1 / 3  # design section 5: a planner must have work to do
    assert 0.3 < data["free_share_outside_inflation"] < data["free_share"] < 1.0


def test_a_world_that_cannot_be_placed_is_reported(tmp_path: Path, capsys) -> None:
    bad = crowded_world(tmp_path)
    rc = load_script("check_world").main(
        [str(bad), "--episodes", "5", "-o", str(tmp_path / "c.png")]
    )
    assert rc == 1
    out = capsys.readouterr().out
    assert "0 of 5 scenarios placed" in out and "no valid random obstacle crate#0" in out


def test_a_malformed_world_names_file_and_key(tmp_path: Path, capsys) -> None:
    world = yaml.safe_load((REPO / "worlds/static_4x4.yaml").read_text())
    world["arena"]["colour"] = "red"
    bad = tmp_path / "typo.yaml"
    bad.write_text(yaml.safe_dump(world))
    assert load_script("check_world").main([str(bad)]) == 2
    err = capsys.readouterr().err
    assert "typo.yaml" in err and "arena" in err and "colour" in err


def test_unplaceable_episodes_are_exactly_those_whose_draw_fails(tmp_path: Path) -> None:
    import pytest

    from hybridnav.world.scenario import (
        SpawnError,
        episode_seed,
        sample_scenario,
        unplaceable_episodes,
    )
    from hybridnav.world.scene import Scene
    from hybridnav.world.world_file import load_world

    world = load_world(crowded_world(tmp_path, count=(0, 6)))
    scene = Scene.of(world)
    bad = unplaceable_episodes(world, scene, 3, 30)
    assert 0 < len(bad) < 30  # count 0 or 1 places, more does not
    for k in range(30):
        seed = episode_seed(3, k)
        if k in {u.episode for u in bad}:
            with pytest.raises(SpawnError):
                sample_scenario(world, scene, seed)
        else:
            sample_scenario(world, scene, seed)
