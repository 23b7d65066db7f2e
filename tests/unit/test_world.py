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


@pytest.mark.parametrize("name", ["static_4x4", "dynamic_8x8", "warehouse_10x10"])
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


# -- property: randomly mutated worlds --------------------------------------------------------
JUNK = [None, "x", "", -1, 0, -0.5, 1e9, float("nan"), float("inf"), [], {}, [1], [1, 2, 3],
        True, {"type": "ellipse"}, [[0, 0]], "1.5"]  # fmt: skip


def paths_of(node, prefix=()):
    """Every (path, value) below `node`: dict keys and list indices."""
    yield prefix, node
    items = (
        node.items()
        if isinstance(node, dict)
        else enumerate(node)
        if isinstance(node, list)
        else ()
    )
    for k, v in items:
        yield from paths_of(v, (*prefix, k))


def mutate(data, rng) -> object:
    import copy

    d = copy.deepcopy(data)
    for _ in range(rng.integers(1, 4)):
        spots = [p for p, _ in paths_of(d) if p]
        path = spots[rng.integers(len(spots))]
        parent = d
        for k in path[:-1]:
            parent = parent[k]
        key, op = path[-1], rng.integers(4)
        if op == 0:  # drop it
            del parent[key]
        elif op == 1:  # junk in its place
            parent[key] = copy.deepcopy(JUNK[rng.integers(len(JUNK))])
        elif op == 2 and isinstance(parent, dict):  # an unknown key beside it
            parent[f"{key}_typo"] = parent[key]
        elif (
            op == 3 and isinstance(parent[key], (int, float)) and not isinstance(parent[key], bool)
        ):
            parent[key] = parent[key] * float(rng.choice([-1.0, 0.0, 100.0, 1e-9]))
        if not d:
            break
    return d


@pytest.mark.parametrize("name", ["static_4x4", "dynamic_8x8", "warehouse_10x10"])
def test_randomly_mutated_worlds_load_or_name_the_file_and_key(tmp_path: Path, name: str) -> None:
    import numpy as np

    data = yaml.safe_load((REPO / "worlds" / f"{name}.yaml").read_text())
    rng = np.random.default_rng(12345)
    failed = 0
    for i in range(200):
        p = tmp_path / f"m{i}.yaml"
        p.write_text(yaml.safe_dump(mutate(data, rng)))
        try:
            load_world(p)
        except WorldError as e:  # anything else is a traceback a user would see
            failed += 1
            assert str(p) in str(e) and e.key, f"{p}: {e} (key {e.key!r})"
    assert failed > 100  # most mutations break something: the test really probes the loader


def test_timed_keyframes_start_headings_and_episode_time(tmp_path: Path) -> None:
    """The format's additions (design section 12): a walker on timed keyframes that waits
    and comes back or starts over, a start heading range, a per-world time limit."""
    import math

    from hybridnav.sim.episode import EpisodeEngine
    from hybridnav.world.scenario import sample_scenario
    from hybridnav.world.scene import Scene, moving_position

    d = base()
    walk = [[1.0, -1.5, 1.6], [3.0, 0.5, 1.6], [5.0, 0.5, 1.6], [6.0, 1.5, 1.6]]
    for loop in ("reverse", "restart"):
        d["moving_obstacles"] = [{"id": "w", "shape": {"type": "cylinder", "radius": 0.15},
                                  "motion": {"type": "keyframes", "points": walk,
                                             "loop": loop}}]  # fmt: skip
        ob = load_world(write(tmp_path, d)).moving_obstacles[0]
        at = {t: tuple(round(v, 6) for v in moving_position(ob, t)) for t in (0, 2, 4, 5.5, 7)}
        assert at[0] == (-1.5, 1.6)  # before the first keyframe: at the first point
        assert at[2] == (-0.5, 1.6) and at[4] == (0.5, 1.6)  # half way; waiting
        assert at[5.5] == (1.0, 1.6)  # faster on the last leg
        # a second after the end: back on the last leg, or a second into the first one
        assert at[7] == ((0.5, 1.6) if loop == "reverse" else (-0.5, 1.6)), loop
    d["moving_obstacles"][0]["motion"]["points"][2][0] = 2.0
    expect_error(tmp_path, d, "moving_obstacles[0].motion.points", "times must increase")
    d["moving_obstacles"] = []
    d["spawn"]["robot"]["yaw"] = [0.5, 0.7]
    d["max_episode_time"] = 12.5
    world = load_world(write(tmp_path, d))
    yaws = [sample_scenario(world, Scene.of(world), s).start[2] for s in range(20)]
    assert all(0.5 <= y <= 0.7 for y in yaws) and len(set(yaws)) == 20
    assert EpisodeEngine(world).max_steps == 125
    assert EpisodeEngine(load_world(STATIC)).max_steps == 600  # 60 s, as ever
    defaults = load_world(STATIC)
    assert defaults.spawn.robot.yaw == (-math.pi, math.pi) and defaults.max_episode_time == 60
    d["spawn"]["robot"]["yaw"] = [1.0, 0.0]
    expect_error(tmp_path, d, "spawn.robot.yaw", "yaw[0] <= yaw[1]")


def test_the_held_out_suites_worlds_load_and_place_their_scenarios() -> None:
    from hybridnav.world.scenario import unplaceable_episodes
    from hybridnav.world.scene import Scene

    suite = yaml.safe_load((REPO / "suites/heldout.yaml").read_text())
    assert suite["format"] == "hybridnav-suite/1" and len(suite["worlds"]) >= 13
    for entry in suite["worlds"]:
        world = load_world(REPO / entry["world"])
        assert not unplaceable_episodes(world, Scene.of(world), suite["scenario_seed"], 3)
