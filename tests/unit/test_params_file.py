"""config/hybridnav.yaml is what scripts/make_params_file.py writes from the nodes' tables:
every parameter of every node, with its default, under a `/**/NODE` key."""

from __future__ import annotations

from pathlib import Path

import yaml

from tests.script_module import load_script

REPO = Path(__file__).resolve().parents[2]


def test_the_committed_params_file_is_the_generated_one() -> None:
    make = load_script("make_params_file")
    text = (REPO / "config/hybridnav.yaml").read_text()
    assert text == make.params_text(), "rerun scripts/make_params_file.py"
    data = yaml.safe_load(text)
    for node, table in make.node_tables().items():
        values = data[f"/**/{node}"]["ros__parameters"]
        assert values == {name: entry[0] for name, entry in table.items()}, node
        for name, entry in table.items():  # rcl types them as the node declares them
            assert type(values[name]) is type(entry[0]), (node, name)


def test_values_are_written_as_their_types() -> None:
    make = load_script("make_params_file")
    assert [make.yaml_value(v) for v in (True, 3, 0.5, 1e-6, "", ["a"])] == [
        "true", "3", "0.5", "1.0e-06", '""', '["a"]'
    ]  # fmt: skip
    assert yaml.safe_load(f"x: {make.yaml_value(1e-6)}")["x"] == 1e-6
