"""No output replaces an input, and every output is checked before any work.

Each command is run through the real command line (:func:`agent.cli.main`) on copies of the corpus'
files in a temporary folder, so a regression overwrites a copy, never the repository. A refusal is
exit 2 with one line; the input is byte for byte what it was; and where the work would be long (a
run) it never starts: the simulator's entry point is replaced by one that fails the test.
"""

from __future__ import annotations

import os
import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from agent.cli import main
from bt.learning.synthetic import BANANA_IN_BOWL, generate
from core.demonstrations import write_demonstrations

CORPUS = Path(__file__).resolve().parent / "bad_inputs" / "files"


@pytest.fixture
def work(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """Copies of a tree, a scene, an answers file and a demonstration folder; the run may not start."""
    shutil.copy(CORPUS / "tree.yaml", tmp_path / "tree.yaml")
    shutil.copy(CORPUS / "scene_ok.yaml", tmp_path / "scene.yaml")
    (tmp_path / "answers.txt").write_text("yes\n")
    write_demonstrations(generate(np.random.default_rng(0), BANANA_IN_BOWL, 3), tmp_path / "demos")

    def no_run(*args: object, **kwargs: object) -> None:
        raise AssertionError("the run started before its outputs were checked")

    monkeypatch.setattr("agent.simulation.run_task", no_run)
    monkeypatch.chdir(tmp_path)
    return tmp_path


def _refused(argv: list[str], pattern: str, capsys: pytest.CaptureFixture[str], kept: list[Path]) -> None:
    before = {p: p.read_bytes() for p in kept}
    status = main(argv)
    err = [line for line in capsys.readouterr().err.splitlines() if line.strip()]
    assert status == 2, (status, err)
    assert len(err) == 1 and "internal error" not in err[0], err
    assert re.search(pattern, err[0]), err[0]
    for path, data in before.items():
        assert path.read_bytes() == data, f"{path} was changed"


RUN = ["run", "--tree", "tree.yaml", "--scene", "scene.yaml"]


@pytest.mark.parametrize("victim", ["tree.yaml", "scene.yaml", "answers.txt"])
def test_run_report_onto_an_input_is_refused(work: Path, victim: str, capsys: pytest.CaptureFixture[str]) -> None:
    _refused([*RUN, "--answers", "answers.txt", "--report", victim],
             r"--report .*: is the --(tree|scene|answers) file this command reads", capsys, [work / victim])


def test_the_same_file_by_another_name_is_refused(work: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """A hard link and a path through a symlinked folder name the tree too (samefile, resolved paths)."""
    os.link(work / "tree.yaml", work / "linked.yaml")
    (work / "via").symlink_to(work)
    _refused([*RUN, "--report", "linked.yaml"], r"is the --tree file", capsys, [work / "tree.yaml"])
    _refused([*RUN, "--report", "via/scene.yaml"], r"is the --scene file", capsys, [work / "scene.yaml"])


def test_render_onto_the_report_is_refused(work: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _refused([*RUN, "--report", "out.dot", "--render", "out.dot"], r"--render out.dot: is also the --report output",
             capsys, [])


def test_run_render_with_a_bad_extension_is_refused_before_the_run(work: Path,
                                                                   capsys: pytest.CaptureFixture[str]) -> None:
    _refused([*RUN, "--render", "x.exe"], r"x.exe: cannot render to '.exe'", capsys, [])


def test_export_onto_its_own_input_is_refused(work: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _refused(["export", "tree.yaml", "--format", "paper", "-o", "tree.yaml"], r"-o tree.yaml: is the TREE file",
             capsys, [work / "tree.yaml"])


def test_learn_onto_its_own_info_yaml_is_refused(work: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _refused(["learn", "demos", "-o", "demos/info.yaml"], r"lies in demos, the DEMOS_DIR folder this command reads",
             capsys, [work / "demos" / "info.yaml"])


def test_learn_with_a_bad_render_extension_keeps_the_earlier_tree(work: Path,
                                                                  capsys: pytest.CaptureFixture[str]) -> None:
    _refused(["learn", "demos", "-o", "tree.yaml", "--render", "x.exe"], r"cannot render to '.exe'", capsys,
             [work / "tree.yaml"])


def test_record_demos_into_a_folder_holding_its_scene_is_refused(work: Path,
                                                                 capsys: pytest.CaptureFixture[str]) -> None:
    (work / "out").mkdir()
    shutil.copy(work / "scene.yaml", work / "out" / "scene.yaml")
    _refused(["record-demos", "--scene", "out/scene.yaml", "-o", "out", "--force"],
             r"-o out: holds out/scene.yaml, the --scene this command reads", capsys, [work / "out" / "scene.yaml"])


def test_outputs_apart_from_inputs_still_work(work: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """The check refuses only what it should: export next to its input, learn beside its folder."""
    assert main(["export", "tree.yaml", "--format", "paper", "-o", "tree.txt"]) == 0
    assert "disambiguate" in (work / "tree.txt").read_text()
    assert main(["learn", "demos", "-o", "learned.yaml", "--render", "learned.dot"]) == 0
    assert (work / "learned.yaml").is_file() and (work / "learned.dot").is_file()
    capsys.readouterr()
