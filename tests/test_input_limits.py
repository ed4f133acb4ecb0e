"""No input and no full disk gives exit 3; nothing is written that the next command refuses.

- Integers Python cannot convert (over 4300 digits) anywhere in a scene, a tree or a demonstration,
  a mapping key included, and quaternions whose components overflow their length: exit 2, one line.
- Demonstrations and trees share one limit per field (core.validation): a drop 100 m from its frame,
  a frame name with a line break or of 65 characters is refused when the demonstrations are read, so
  ``learn`` never writes a tree that ``run`` and ``export`` refuse; and ``save_tree`` checks the tree
  against the schema before it writes.
- A full disk (a real 64 KiB tmpfs where this process may mount one, else an ``fsync`` that fails
  with ENOSPC, as the kernel would): one line, exit 2, the earlier file kept, no temporary left.
"""

from __future__ import annotations

import errno
import os
import re
import shutil
import subprocess
import sys
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import yaml

from agent.cli import main
from bt.learning import learn_tree
from bt.learning.synthetic import BANANA_IN_BOWL, generate
from bt.node_kinds import NodeKind
from bt.tree_spec import NodeSpec, TreeFileError, load_tree, save_tree
from core.demonstrations import write_demonstrations

REPO = Path(__file__).resolve().parent.parent
CORPUS = REPO / "tests" / "bad_inputs" / "files"
REAL_FSYNC = os.fsync
HUGE = "9" * 5000


def _one_line(argv: list[str], status: int, pattern: str, capsys: pytest.CaptureFixture[str]) -> str:
    got = main(argv)
    err = [line for line in capsys.readouterr().err.splitlines() if line.strip()]
    assert got == status, (got, err)
    assert len(err) == 1 and "internal error" not in err[0] and "Traceback" not in err[0], err
    assert re.search(pattern, err[0]), err[0]
    return err[0]


def _demos(folder: Path) -> Path:
    write_demonstrations(generate(np.random.default_rng(0), BANANA_IN_BOWL, 3), folder)
    return folder


# -- huge integers and overflowing numbers --------------------------------------------------------

SCENE_HUGE = {
    "a yaw": f"objects:\n  - {{category: banana, position: [0.4, 0.0], yaw: {HUGE}}}\n",
    "a position": f"objects:\n  - {{category: banana, position: [{HUGE}, 0.0]}}\n",
    "an event's remove": "objects:\n  - {category: banana, position: [0.4, 0.0]}\n"
                         f"events:\n  - {{remove: {HUGE}, at_s: 1.0}}\n",
    "a mapping key": f"objects:\n  - {{category: banana, position: [0.4, 0.0]}}\n? {HUGE}\n: 1\n",
}


@pytest.mark.parametrize("where", list(SCENE_HUGE))
def test_a_huge_integer_in_a_scene_is_one_line(where: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "scene.yaml").write_text(SCENE_HUGE[where])
    _one_line(["run", "--tree", str(CORPUS / "tree.yaml"), "--scene", str(tmp_path / "scene.yaml")], 2,
              r"scene.yaml: line \d+: an integer of 5000 characters; at most 4000 are accepted", capsys)


def test_a_huge_integer_in_a_tree_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    text = (CORPUS / "tree.yaml").read_text().replace("position: [0.023, 0.003, 0.056]", f"position: [{HUGE}, 0, 0]", 1)
    (tmp_path / "tree.yaml").write_text(text)
    _one_line(["export", str(tmp_path / "tree.yaml"), "--format", "paper"], 2, r"an integer of 5000 characters", capsys)


def test_a_large_integer_python_can_convert_is_named_by_its_field(tmp_path: Path,
                                                                  capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "scene.yaml").write_text(f"objects:\n  - {{category: banana, position: [{'9' * 3000}, 0.0]}}\n")
    _one_line(["run", "--tree", str(CORPUS / "tree.yaml"), "--scene", str(tmp_path / "scene.yaml")], 2,
              r"objects\[0\]\.position\[0\]: expected a number in range, got an integer of 3000 digits", capsys)


def test_a_hex_integer_short_to_write_but_too_long_to_print_is_named_by_its_field(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """3990 hex digits pass the loader's length limit but are 4805 decimal digits, more than str() writes."""
    (tmp_path / "scene.yaml").write_text(f"objects:\n  - {{category: banana, position: [0x{'f' * 3990}, 0.0]}}\n")
    _one_line(["run", "--tree", str(CORPUS / "tree.yaml"), "--scene", str(tmp_path / "scene.yaml")], 2,
              r"objects\[0\]\.position\[0\]: expected a number in range, got an integer of 4805 digits", capsys)


@pytest.mark.parametrize("edit, pattern", [
    ({"vec_pos": {"banana": ["HUGE", 0, 0]}}, r"an integer of 5000 characters"),
    ({"vec_quat": {"banana": [1e308, 1e308, 1e308, 1e308], "bowl": [0, 0, 0, 1],
                   "abb_yumi_base_link": [0, 0, 0, 1]}}, r"vec_quat\.banana: expected a unit quaternion"),
], ids=["a huge integer", "an overflowing quaternion"])
def test_a_bad_number_in_a_demonstration_is_one_line(edit: dict[str, object], pattern: str, tmp_path: Path,
                                                     capsys: pytest.CaptureFixture[str]) -> None:
    demos = _demos(tmp_path / "demos")
    path = demos / "demo1" / "data_1.yaml"
    body = yaml.safe_load(path.read_text())
    for key, frames in edit.items():
        body[key].update(frames)  # type: ignore[attr-defined]
    path.write_text(yaml.safe_dump(body, width=10**6).replace("HUGE", HUGE))
    _one_line(["learn", str(demos), "-o", str(tmp_path / "tree.yaml")], 2, pattern, capsys)
    assert not (tmp_path / "tree.yaml").exists()


# -- one limit per field: what learn reads, run and export read back ------------------------------

def _rename_frame(folder: Path, old: str, new: str) -> None:
    for path in [folder / "info.yaml", *folder.glob("demo*/data_*.yaml")]:
        body = yaml.safe_load(path.read_text())
        if "frames" in body:
            body["frames"] = [new if f == old else f for f in body["frames"]]
        for key in ("vec_pos", "vec_quat"):
            if key in body:
                body[key] = {new if f == old else f: v for f, v in body[key].items()}
        path.write_text(yaml.safe_dump(body, sort_keys=False))


@pytest.mark.parametrize("new_name", ["bo\nwl", "b" * 65], ids=["a line break", "65 characters"])
def test_a_frame_name_a_tree_could_not_hold_is_refused_by_learn(new_name: str, tmp_path: Path,
                                                               capsys: pytest.CaptureFixture[str]) -> None:
    demos = _demos(tmp_path / "demos")
    _rename_frame(demos, "bowl", new_name)
    _one_line(["learn", str(demos), "-o", str(tmp_path / "tree.yaml")], 2, r"info.yaml: frames\[1\]", capsys)
    assert not (tmp_path / "tree.yaml").exists()


def test_a_drop_100_m_from_its_frame_is_refused_by_learn(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    demos = _demos(tmp_path / "demos")
    for path in demos.glob("demo*/data_*.yaml"):
        body = yaml.safe_load(path.read_text())
        if body["type"] == "drop":
            body["vec_pos"]["bowl"] = [100.0, 0.0, 0.05]
            path.write_text(yaml.safe_dump(body, sort_keys=False))
    _one_line(["learn", str(demos), "-o", str(tmp_path / "tree.yaml")], 2,
              r"vec_pos\.bowl\[0\]: expected metres in \[-5, 5\], got 100\.0", capsys)
    assert not (tmp_path / "tree.yaml").exists()


def test_a_frame_name_of_64_characters_goes_through_learn_run_and_export(tmp_path: Path,
                                                                        capsys: pytest.CaptureFixture[str]) -> None:
    demos = _demos(tmp_path / "demos")
    _rename_frame(demos, "bowl", "b" * 64)
    assert main(["learn", str(demos), "-o", str(tmp_path / "tree.yaml")]) == 0
    assert main(["export", str(tmp_path / "tree.yaml"), "--format", "btcpp", "-o", str(tmp_path / "tree.xml")]) == 0
    capsys.readouterr()


def _with_tolerance(node: NodeSpec, tolerance_m: float) -> NodeSpec:
    if node.kind is NodeKind.OBJECT_ROUGHLY_AT:
        return replace(node, params={**node.params, "tolerance_m": tolerance_m})
    return replace(node, children=tuple(_with_tolerance(c, tolerance_m) for c in node.children))


def test_save_tree_refuses_a_tree_the_schema_refuses_and_keeps_the_earlier_file(tmp_path: Path) -> None:
    tree = learn_tree(generate(np.random.default_rng(0), BANANA_IN_BOWL, 3)).tree
    target = tmp_path / "tree.yaml"
    save_tree(tree, target)
    earlier = target.read_bytes()
    with pytest.raises(TreeFileError, match=r"the tree for .*tree.yaml: .*tolerance_m: expected less than or equal to 1"):
        save_tree(_with_tolerance(tree, 2.0), target)
    assert target.read_bytes() == earlier
    load_tree(target)


# -- a full or read-only disk ---------------------------------------------------------------------

def _mount_tmpfs(folder: Path, options: str) -> bool:
    if os.geteuid() != 0 or shutil.which("mount") is None:
        return False
    done = subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", str(folder)], capture_output=True)
    return done.returncode == 0


@pytest.fixture
def full_disk(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Path]:
    """A folder on a full file system, holding ``earlier.txt``: a real tiny tmpfs, else ENOSPC at fsync."""
    folder = tmp_path / "full"
    folder.mkdir()
    mounted = _mount_tmpfs(folder, "size=64k")
    try:
        (folder / "earlier.txt").write_text("earlier\n")
        if mounted:
            _fill(folder / "filler")
        else:
            def no_space(fd: int) -> None:  # full only for files in ``folder``
                if Path(os.readlink(f"/proc/self/fd/{fd}")).parent == folder.resolve():
                    raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
                REAL_FSYNC(fd)

            monkeypatch.setattr(os, "fsync", no_space)
        yield folder
    finally:
        if mounted:
            subprocess.run(["umount", str(folder)], check=True)


def _fill(path: Path) -> None:
    filler = os.open(path, os.O_WRONLY | os.O_CREAT)
    try:
        while True:
            os.write(filler, b"\0" * 4096)
    except OSError as exc:
        assert exc.errno == errno.ENOSPC
    finally:
        os.close(filler)


def _kept(folder: Path) -> None:
    assert (folder / "earlier.txt").read_text() == "earlier\n"
    assert not [p.name for p in folder.iterdir() if p.name.startswith(".")], "a temporary file was left"


FULL = r"cannot write .*earlier.txt: No space left on device; the earlier file, if any, is kept"


def test_learn_onto_a_full_disk(full_disk: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    demos = _demos(tmp_path / "demos")
    _one_line(["learn", str(demos), "-o", str(full_disk / "earlier.txt")], 2, FULL, capsys)
    _kept(full_disk)


def test_learn_render_onto_a_full_disk(full_disk: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    demos = _demos(tmp_path / "demos")
    (full_disk / "earlier.txt").rename(full_disk / "earlier.dot")
    line = _one_line(["learn", str(demos), "-o", str(tmp_path / "tree.yaml"), "--render", str(full_disk / "earlier.dot")],
                     2, r"cannot write .*earlier.dot: No space left on device", capsys)
    assert "earlier" in line
    (full_disk / "earlier.dot").rename(full_disk / "earlier.txt")
    _kept(full_disk)


def test_export_onto_a_full_disk(full_disk: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _one_line(["export", str(CORPUS / "tree.yaml"), "--format", "paper", "-o", str(full_disk / "earlier.txt")], 2,
              FULL, capsys)
    _kept(full_disk)


def test_say_onto_a_full_disk(full_disk: Path, capsys: pytest.CaptureFixture[str]) -> None:
    if shutil.which("espeak-ng") is None:
        pytest.skip("espeak-ng is not installed")
    (full_disk / "earlier.txt").rename(full_disk / "earlier.wav")
    _one_line(["say", "hello", "-o", str(full_disk / "earlier.wav")], 2,
              r"cannot write .*earlier.wav: No space left on device", capsys)
    (full_disk / "earlier.wav").rename(full_disk / "earlier.txt")
    _kept(full_disk)


def test_run_report_onto_a_full_disk_after_the_run(full_disk: Path) -> None:
    """The real command in its own process (the disk must be really full: an injected fsync would not reach it)."""
    if os.fsync is not REAL_FSYNC:
        pytest.skip("no tmpfs here to fill")
    done = subprocess.run([sys.executable, "-m", "agent.cli", "run", "--tree", str(CORPUS / "tree.yaml"), "--scene",
                           str(CORPUS / "scene_ok.yaml"), "--robot-model", "primitive", "--report",
                           str(full_disk / "earlier.txt")], capture_output=True, text=True, timeout=300,
                          env={**os.environ, "PYTHONPATH": str(REPO)}, cwd=full_disk.parent)
    err = [line for line in done.stderr.splitlines() if line.strip()]
    assert done.returncode == 2 and len(err) == 1, (done.returncode, err)
    assert re.search(FULL, err[0]), err[0]
    assert "success: picked" in done.stdout  # the robot finished; only the report could not be written
    _kept(full_disk)


def test_an_output_on_a_read_only_disk_is_refused_before_the_work(tmp_path: Path,
                                                                 capsys: pytest.CaptureFixture[str]) -> None:
    folder = tmp_path / "ro"
    folder.mkdir()
    if not _mount_tmpfs(folder, "size=64k,ro"):
        pytest.skip("cannot mount a read-only tmpfs here")
    try:
        _one_line(["export", str(CORPUS / "tree.yaml"), "--format", "paper", "-o", str(folder / "t.txt")], 2,
                  r"t.txt: cannot write in .*ro", capsys)
    finally:
        subprocess.run(["umount", str(folder)], check=True)
