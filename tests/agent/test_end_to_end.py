"""The whole task through the command line: learn from the real demonstrations, run, ask, finish."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tests.conftest import REPO

DATA = Path(__file__).resolve().parents[1] / "data"
BOWL_RADIUS_M = 0.09


def clarify(*args: str, cwd: Path | None = None, timeout: float = 240,
            stdin: str | None = None) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "HF_HUB_OFFLINE": "1", "PYTHONUNBUFFERED": "1"}
    return subprocess.run([sys.executable, "-m", "agent", *args], cwd=cwd or REPO, env=env, text=True,
                          capture_output=True, timeout=timeout, input=stdin)


@pytest.fixture(scope="module")
def real_tree(tmp_path_factory, request) -> Path:
    from tests.conftest import PAPER_DEMOS

    demos = PAPER_DEMOS / "banana_in_bowl_hri"
    out = tmp_path_factory.mktemp("tree") / "tree.yaml"
    result = clarify("learn", str(demos), "-o", str(out))
    assert result.returncode == 0, result.stderr
    return out


def test_learn_real_demonstrations_prints_and_saves_the_tree(real_tree: Path):
    text = real_tree.read_text()
    assert "type: disambiguate" in text
    assert "frame: bowl" in text and "object: banana" in text
    from bt.tree_spec import load_tree

    drop = next(n for n in load_tree(real_tree).walk() if n.kind == "drop")
    assert np.allclose(drop.params["position"], [0.023, 0.003, 0.056], atol=0.0015)


def _run(tree: Path, scene: Path, tmp_path: Path, *extra: str) -> tuple[subprocess.CompletedProcess[str], dict]:
    report = tmp_path / "report.json"
    result = clarify("run", "--tree", str(tree), "--scene", str(scene), "--user", "sim",
                     "--report", str(report), *extra)
    return result, json.loads(report.read_text()) if report.exists() else {}


@pytest.mark.parametrize("side, intended, other", [("left", 0, 1), ("right", 1, 0)])
def test_the_intended_banana_ends_in_the_bowl_and_the_other_does_not_move(real_tree, tmp_path, side, intended, other):
    result, report = _run(real_tree, DATA / f"two_bananas_{side}.yaml", tmp_path)
    assert result.returncode == 0, result.stdout + result.stderr
    assert report["success"] is True and report["error"] is None
    assert report["questions"], "an ambiguous scene must lead to at least one question"
    first = report["questions"][0]
    assert first["text"].startswith("Is ") and "banana" in first["text"]
    assert sorted(first["candidates"]) == ["banana_1", "banana_2"]
    objects = report["objects"]
    bowl = np.array(objects[2]["start"][:2])
    assert np.linalg.norm(np.array(objects[intended]["end"][:2]) - bowl) < BOWL_RADIUS_M
    assert np.allclose(objects[other]["end"], objects[other]["start"], atol=0.01)
    assert report["picked"] == f"objects[{intended}] (banana)"
    assert report["placed_in"] == "objects[2] (bowl)"
    assert report["ticks"] > 0 and report["sim_time_s"] > 0
    # The tree ticks at 0.4 Hz of simulated time: ticks * 2.5 s spans the run.
    assert report["sim_time_s"] == pytest.approx((report["ticks"] - 1) * 2.5, abs=2.5)


def test_missing_scene_file_is_exit_2_with_one_line(real_tree, tmp_path):
    result, _ = _run(real_tree, tmp_path / "nope.yaml", tmp_path)
    assert result.returncode == 2
    lines = [ln for ln in result.stderr.splitlines() if ln.strip() and not ln.startswith(("pybullet", "b3"))]
    assert len(lines) == 1 and "nope.yaml" in lines[0]
    assert "Traceback" not in result.stderr


@pytest.mark.parametrize("body, words", [
    ("objects: [ {category: banana, position: [0.4, -0.1]\n", "yaml"),
    ("objects:\n  - {category: unicorn, position: [0.4, 0.0]}\n", "unicorn"),
    ("objects:\n  - {category: banana, position: [0.4]}\n", "position"),
])
def test_malformed_scene_is_exit_2_with_one_line(real_tree, tmp_path, body, words):
    scene = tmp_path / "bad.yaml"
    scene.write_text(body)
    result, _ = _run(real_tree, scene, tmp_path)
    assert result.returncode == 2, result.stderr
    lines = [ln for ln in result.stderr.splitlines() if ln.strip() and not ln.startswith(("pybullet", "b3"))]
    assert len(lines) == 1 and words in lines[0].lower(), lines
    assert "Traceback" not in result.stderr


def test_malformed_tree_is_exit_2(tmp_path):
    tree = tmp_path / "tree.yaml"
    tree.write_text("format: clarify-bt-tree/1\nroot: {type: teleport}\n")
    result = clarify("run", "--tree", str(tree), "--scene", str(DATA / "two_bananas_left.yaml"))
    assert result.returncode == 2 and "teleport" in result.stderr


def test_a_tree_for_objects_the_scene_lacks_is_exit_2(tmp_path):
    from tests.conftest import PAPER_DEMOS

    tree = tmp_path / "cube.yaml"
    assert clarify("learn", str(PAPER_DEMOS / "cube_in_box"), "-o", str(tree)).returncode == 0
    result = clarify("run", "--tree", str(tree), "--scene", str(DATA / "two_bananas_left.yaml"))
    assert result.returncode == 2
    assert "A, marker_61" in result.stderr and "Traceback" not in result.stderr


def test_keyboard_answers_are_the_headless_fallback(real_tree, tmp_path):
    """--user text prints each question and reads the answer from standard input."""
    report = tmp_path / "report.json"
    result = clarify("run", "--tree", str(real_tree), "--scene", str(DATA / "two_bananas_left.yaml"),
                     "--user", "text", "--robot-model", "primitive", "--tick-hz", "2", "--report", str(report),
                     # a person types in wall-clock time: ticks 5 times as often as the paper. The person
                     # means the banana on their left, whatever the question, then confirms.
                     stdin="the one on the left\nyes\nyes\n")
    assert result.returncode == 0, result.stdout + result.stderr
    body = json.loads(report.read_text())
    assert body["questions"][0]["heard"] == "the one on the left" and body["questions"][0]["intent"] == "left"
    assert "Is that right?" in body["questions"][1]["text"]  # one answer never decides: a confirmation
    assert body["picked"] == "objects[0] (banana)"
    assert "Is the banana" in result.stdout


def test_a_person_at_the_keyboard_gets_the_listening_timeout_in_wall_seconds(real_tree, tmp_path):
    """Nobody types (the keyboard stays open): each question waits --listen-timeout seconds of the wall clock,
    as a typist needs, not of simulated time, which runs at the physics' pace while the robot listens."""
    import time

    env = {**os.environ, "HF_HUB_OFFLINE": "1", "PYTHONUNBUFFERED": "1"}
    proc = subprocess.Popen([sys.executable, "-m", "agent", "run", "--tree", str(real_tree), "--scene",
                             str(DATA / "two_bananas_left.yaml"), "--user", "text", "--robot-model", "primitive",
                             "--listen-timeout", "2.5", "--tries", "2"], cwd=REPO, env=env, text=True,
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    try:  # stdin stays open and silent until the run ends (closing it would end the keyboard's input)
        assert proc.stdout is not None
        output, asked_at = "", None
        for line in proc.stdout:
            output += line
            if asked_at is None and "Is the banana" in line:
                asked_at = time.monotonic()
        proc.wait(timeout=120)
        ended_at = time.monotonic()
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 1 and asked_at is not None, output
    assert "after 2 tries" in output, output
    waited = ended_at - asked_at
    assert waited >= 2 * 2.5, waited  # two questions, each listened to for 2.5 wall seconds


def test_a_repeated_category_without_an_intended_mark_is_exit_2_for_the_simulated_user(real_tree, tmp_path):
    scene = tmp_path / "unmarked.yaml"
    scene.write_text((DATA / "two_bananas_left.yaml").read_text().replace(", intended: true", ""))
    result, _ = _run(real_tree, scene, tmp_path)
    assert result.returncode == 2 and "banana appears 2 times" in result.stderr


@pytest.mark.slow
def test_a_slipped_banana_is_picked_again_by_the_tree(real_tree, tmp_path):
    """Fault injection: the banana falls out of the gripper on the way; the reactive tree notices
    (not in the bowl, not in the gripper), finds it again and picks it again."""
    # Seed 3 slips once, on the way to the bowl, and the banana is picked again where it fell. Which seed does
    # depends on the whole pick (arm, route, timing): a seed whose fall puts the banana out of the camera's view
    # or both arms' reach ends the run with exit 1, as it should (a fall decides where it lands).
    result, report = _run(real_tree, DATA / "two_bananas_left.yaml", tmp_path, "--slip-probability", "0.5",
                          "--seed", "3")
    slips = [e for e in report["events"] if e["kind"] == "skill_failed" and "lost" in e["reason"]]
    assert slips, "seed 3 slips at least once; if the simulator changed, pick another seed"
    assert result.returncode == 0, result.stdout + result.stderr
    picks = [e for e in report["events"] if e["kind"] == "pick_started"]
    assert len(picks) >= 2  # picked again after the first slip
    bowl = np.array(report["objects"][2]["start"][:2])
    assert np.linalg.norm(np.array(report["objects"][0]["end"][:2]) - bowl) < BOWL_RADIUS_M
    assert np.allclose(report["objects"][1]["end"], report["objects"][1]["start"], atol=0.01)
