"""The JSON Schemas in docs/ are generated from the pydantic models and agree with the loaders."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

REPO = Path(__file__).resolve().parent.parent


def test_the_schemas_in_docs_are_up_to_date() -> None:
    proc = subprocess.run([sys.executable, str(REPO / "scripts" / "export_schemas.py"), "--check"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr


@pytest.mark.parametrize("name", ["scene.schema.json", "tree.schema.json", "report.schema.json"])
def test_the_schemas_are_json_schema_with_only_standard_bounds(name: str) -> None:
    schema = json.loads((REPO / "docs" / name).read_text())
    assert schema["$schema"].startswith("https://json-schema.org/")
    text = json.dumps(schema)
    assert '"ge":' not in text and '"le":' not in text and "additionalProperties" in text


def test_a_valid_scene_and_tree_pass_the_exported_schema_too() -> None:
    import jsonschema  # a test dependency (pyproject: test extra)
    for schema_name, document in (("scene.schema.json", "tests/data/two_bananas_right.yaml"),
                                  ("tree.schema.json", "tests/bad_inputs/files/tree.yaml")):
        schema = json.loads((REPO / "docs" / schema_name).read_text())
        jsonschema.validate(yaml.safe_load((REPO / document).read_text()), schema)
        bad = yaml.safe_load((REPO / document).read_text())
        bad["colour"] = "red"
        with pytest.raises(jsonschema.ValidationError):
            jsonschema.validate(bad, schema)


def test_a_saved_report_loads_back_and_a_bad_one_is_one_line(tmp_path: Path) -> None:
    from agent.report import ObjectEntry, QuestionEntry, ReportError, RunReport, load_report

    report = RunReport(success=True, error=None, questions=[QuestionEntry("Is it the left one?", ["banana_1"], "yes", "yes")],
                       resolved={"banana": "banana_1"}, picked="objects[0] (banana)", placed_in="objects[1] (bowl)",
                       objects=[ObjectEntry("banana", [0.4, 0.1, 0.02], [0.5, 0.2, 0.05])], ticks=3, sim_time_s=7.5)
    report.save(tmp_path / "r.json")
    assert load_report(tmp_path / "r.json").resolved == {"banana": "banana_1"}
    body = json.loads((tmp_path / "r.json").read_text())
    body["ticks"] = -1
    (tmp_path / "bad.json").write_text(json.dumps(body))
    with pytest.raises(ReportError, match=r"bad.json: ticks: expected greater than or equal to 0"):
        load_report(tmp_path / "bad.json")


def test_the_tree_schema_has_every_node_kind_with_exactly_its_parameters() -> None:
    from typing import get_args

    from bt.node_kinds import NODE_KINDS
    from bt.tree_schema import Node

    union = get_args(Node)[0]
    by_kind = {get_args(m.model_fields["type"].annotation)[0]: m for m in get_args(union)}
    assert set(by_kind) == {k.value for k in NODE_KINDS}
    for kind, info in NODE_KINDS.items():
        fields = [f for f in by_kind[kind.value].model_fields if f not in ("type", "children")]
        assert fields == list(info.params), kind


def test_the_report_schema_has_every_field_the_run_report_writes() -> None:
    from dataclasses import fields

    from agent.report import ReportFile, RunReport

    from agent.report import ObjectEntry, ObjectRecord, QuestionEntry, QuestionRecord

    for dataclass_, model in ((RunReport, ReportFile), (QuestionEntry, QuestionRecord), (ObjectEntry, ObjectRecord)):
        assert [f.name for f in fields(dataclass_)] == list(model.model_fields), model


def test_the_scene_schema_knows_the_moments_the_scenario_knows() -> None:
    from agent.scenario import WHEN_KEYS
    from sim import scene_schema

    assert scene_schema.WHEN_KEYS == WHEN_KEYS
