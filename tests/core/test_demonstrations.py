"""The demonstration files' plain-code checks: one line naming the file, the field and what was expected."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from core.demonstrations import DemonstrationError, load_action

FRAMES = ("banana", "bowl")
GOOD = {"type": "pick", "vec_pos": {"banana": [0.0, 0.0, 0.01], "bowl": [0.1, 0.2, 0.0]},
        "vec_quat": {"banana": [1.0, 0.0, 0.0, 0.0], "bowl": [1.0, 0.0, 0.0, 0.0]}}


def _message(tmp_path: Path, text: str) -> str:
    path = tmp_path / "data_1.yaml"
    path.write_text(text)
    with pytest.raises(DemonstrationError) as info:
        load_action(path, FRAMES)
    message = str(info.value)
    assert message.startswith(f"{path}: ") and "\n" not in message
    return message[len(f"{path}: "):]


def test_a_good_action_loads(tmp_path: Path) -> None:
    path = tmp_path / "data_1.yaml"
    path.write_text(yaml.safe_dump(GOOD))
    action = load_action(path, FRAMES)
    assert action.type == "pick" and list(action.position("bowl")) == [0.1, 0.2, 0.0]


@pytest.mark.parametrize(("text", "expected"), [
    ("", "the document is empty; expected a mapping"),
    ("[1, 2]", "top level: expected a mapping, got [1, 2]"),
    ("type: grab", "type: expected 'pick', 'place' or 'drop', got 'grab'"),
    ("type: pick\nvec_poss: {}", "unknown key 'vec_poss'; did you mean 'vec_pos'? (known: type, vec_pos, vec_quat)"),
    ("type: pick\nvec_pos: {banana: [0, 0]}", "vec_pos.banana: too few items (item [2] is missing)"),
    ("type: pick\nvec_pos: {banana: [0, 0, 0, 0]}", "vec_pos.banana: tuple should have at most 3 items, not 4, got [0, 0, 0, 0]"),
    ("type: pick\nvec_pos: {banana: [0, .nan, 0]}", "vec_pos.banana[1]: expected a finite number, got nan"),
    ("type: pick\nvec_pos: {banana: [0, true, 0]}", "vec_pos.banana[1]: expected a number, got True"),
    ("type: pick\nvec_pos: {banana: zero}", "vec_pos.banana: expected a list, got 'zero'"),
    ("type: pick\nvec_pos: {5: [0, 0, 0]}", "vec_pos: 5 is not a frame name (expected text of 1 to 64 characters, no line break)"),
    ("type: pick\nvec_pos: {}", "top level: missing key 'vec_quat'"),
])
def test_each_problem_is_one_line_with_its_path(tmp_path: Path, text: str, expected: str) -> None:
    assert _message(tmp_path, text) == expected


def test_the_first_problem_in_the_file_is_reported_and_missing_keys_come_last(tmp_path: Path) -> None:
    assert _message(tmp_path, "vec_pos: {banana: x}\ntype: grab") == "vec_pos.banana: expected a list, got 'x'"
    assert _message(tmp_path, "type: grab\nvec_pos: {banana: x}").startswith("type: expected")
    assert _message(tmp_path, "vec_quat: {banana: [1, 0, 0, 0]}") == "top level: missing key 'type'"
