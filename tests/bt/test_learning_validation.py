"""Bad demonstrations: one clear error naming the file and the field, exit 2 at the command line."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from agent.cli import main
from core.demonstrations import DemonstrationError, load_demonstrations, write_demonstrations
from bt.learning import learn_tree
from bt.learning.synthetic import BANANA_IN_BOWL, generate


@pytest.fixture
def demos(tmp_path: Path) -> Path:
    root = tmp_path / "demos"
    write_demonstrations(generate(np.random.default_rng(0), BANANA_IN_BOWL, 3), root)
    return root


def _edit(path: Path, **changes: object) -> None:
    data = yaml.safe_load(path.read_text())
    data.update(changes)
    path.write_text(yaml.safe_dump(data))


def _error(root: Path) -> str:
    with pytest.raises(DemonstrationError) as info:
        learn_tree(load_demonstrations(root))
    return str(info.value)


def test_written_demonstrations_load_and_learn(demos: Path) -> None:
    learned = learn_tree(load_demonstrations(demos))
    assert {a.frame for a in learned.actions} == {"banana", "bowl"}


def test_malformed_yaml_names_the_file_and_line(demos: Path) -> None:
    (demos / "demo2" / "data_1.yaml").write_text("type: pick\nvec_pos: {banana: [0, 0\n")
    message = _error(demos)
    assert "demo2/data_1.yaml" in message and "malformed YAML" in message and "line" in message


def test_frame_missing_from_vec_pos(demos: Path) -> None:
    path = demos / "demo1" / "data_2.yaml"
    data = yaml.safe_load(path.read_text())
    del data["vec_pos"]["bowl"]
    path.write_text(yaml.safe_dump(data))
    message = _error(demos)
    assert "demo1/data_2.yaml" in message and "'bowl'" in message and "vec_pos" in message


def test_unknown_action_type(demos: Path) -> None:
    _edit(demos / "demo3" / "data_1.yaml", type="grab")
    message = _error(demos)
    assert "demo3/data_1.yaml" in message and "type" in message and "'grab'" in message


def test_pick_with_no_later_place_or_drop(demos: Path) -> None:
    (demos / "demo2" / "data_2.yaml").unlink()
    message = _error(demos)
    assert "demo2" in message and "no later place or drop" in message


def test_gap_in_action_numbering(demos: Path) -> None:
    (demos / "demo1" / "data_2.yaml").rename(demos / "demo1" / "data_3.yaml")
    assert "data_2.yaml is missing" in _error(demos)


def test_too_few_demonstrations_says_how_many(demos: Path) -> None:
    shutil.rmtree(demos / "demo3")
    _edit(demos / "info.yaml", demonstrations=2)
    message = _error(demos)
    assert "2 demonstration(s)" in message and "at least 3" in message


def test_a_folder_that_does_not_match_its_info_is_refused(demos: Path) -> None:
    shutil.rmtree(demos / "demo3")
    assert "info.yaml says 3 demonstrations, the folder holds 2" in _error(demos)
    _edit(demos / "info.yaml", demonstrations=3)
    shutil.copytree(demos / "demo2", demos / "demo4")
    assert "demo3 is missing" in _error(demos)


def test_a_frame_info_does_not_list_is_refused(demos: Path) -> None:
    path = demos / "demo1" / "data_1.yaml"
    data = yaml.safe_load(path.read_text())
    data["vec_pos"]["cup"] = [0.0, 0.0, 0.0]
    path.write_text(yaml.safe_dump(data))
    assert "vec_pos: 'cup' is a frame info.yaml does not list" in _error(demos)


def test_stale_temporary_files_are_ignored(demos: Path) -> None:
    (demos / "demo1" / ".data_3.yaml.abc.tmp").write_text("half a fi")
    (demos / ".demos.xyz.part").mkdir()
    assert len(load_demonstrations(demos).demonstrations) == 3


def test_learn_command_exits_2_with_one_line(demos: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _edit(demos / "demo3" / "data_1.yaml", type="grab")
    status = main(["learn", str(demos), "-o", str(tmp_path / "tree.yaml")])
    err = capsys.readouterr().err
    assert status == 2 and len(err.strip().splitlines()) == 1 and "grab" in err
    assert not (tmp_path / "tree.yaml").exists()


def test_learn_command_saves_prints_and_renders(demos: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out_tree, out_svg = tmp_path / "t.yaml", tmp_path / "t.svg"
    status = main(["learn", str(demos), "-o", str(out_tree), "--render", str(out_svg)])
    out = capsys.readouterr().out
    assert status == 0 and out_tree.exists() and out_svg.read_text().lstrip().startswith("<?xml")
    assert "Scene Clear?" in out and "drop  banana     in bowl" in out
    status = main(["learn", str(demos), "-o", str(out_tree), "--no-disambiguation"])
    assert status == 0 and "disambiguate" not in out_tree.read_text()
