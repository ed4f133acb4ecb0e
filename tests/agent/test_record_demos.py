"""``record-demos -o D`` writes a whole new set or nothing; ``learn`` refuses a mixed folder.

Why: otherwise ``record-demos -n 5 -o D`` then ``-n 3 -o D`` says "recorded 3" while D holds five, and
``learn D`` uses all of them; a kill during recording leaves old and new demonstrations mixed.
"""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from agent.cli import main
from agent.commands.record_demos import staged_folder
from core.demonstrations import load_demonstrations


def test_a_staged_folder_replaces_the_old_one_whole(tmp_path: Path) -> None:
    final = tmp_path / "D"
    (final / "demo9").mkdir(parents=True)
    with staged_folder(final) as staging:
        (staging / "new.txt").write_text("new")
    assert sorted(p.name for p in final.iterdir()) == ["new.txt"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["D"]  # nothing hidden left behind


def test_a_failure_while_staging_leaves_the_old_folder_as_it_was(tmp_path: Path) -> None:
    final = tmp_path / "D"
    final.mkdir()
    (final / "old.txt").write_text("old")
    with pytest.raises(RuntimeError), staged_folder(final) as staging:
        (staging / "half.txt").write_text("half")
        raise RuntimeError("the demonstrator crashed")
    assert [p.name for p in final.iterdir()] == ["old.txt"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["D"]


def test_a_staging_folder_left_by_a_killed_run_is_cleaned_by_the_next(tmp_path: Path) -> None:
    (tmp_path / ".D.abc123.part").mkdir()
    with staged_folder(tmp_path / "D") as staging:
        (staging / "x").write_text("x")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["D"]


def test_recording_again_is_refused_then_replaces_whole_with_force(tmp_path: Path,
                                                                   capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "D"
    assert main(["record-demos", "-n", "2", "-o", str(out), "--seed", "1"]) == 0
    assert main(["record-demos", "-n", "1", "-o", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "is not empty" in err[0] and "--force" in err[0]
    assert len(load_demonstrations(out).demonstrations) == 2  # untouched
    assert main(["record-demos", "-n", "1", "-o", str(out), "--force", "--seed", "2"]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["demo1", "info.yaml"]
    assert yaml.safe_load((out / "info.yaml").read_text())["demonstrations"] == 1
    assert "recorded 1 demonstrations" in capsys.readouterr().out
