"""Full runs whose answers are spoken: recorded WAVs replayed and TTS → WAV → recogniser."""

from __future__ import annotations

import json
import os

import pytest

from tests.conftest import REPO, VOSK_MODEL, require
from tests.agent.test_end_to_end import DATA, clarify

RECORDINGS = REPO / "recordings" / "clean"


@pytest.fixture(scope="module")
def tree(tmp_path_factory):
    from tests.conftest import PAPER_DEMOS

    out = tmp_path_factory.mktemp("spoken") / "tree.yaml"
    assert clarify("learn", str(PAPER_DEMOS / "banana_in_bowl_hri"), "-o", str(out)).returncode == 0
    return out


def _run_with(tree, tmp_path, *args: str, env_model: bool = True) -> tuple[int, dict, str]:
    report = tmp_path / "report.json"
    if env_model:
        os.environ["CLARIFY_BT_VOSK_MODEL"] = str(require(VOSK_MODEL))
    try:
        result = clarify("run", "--tree", str(tree), "--scene", str(DATA / "two_bananas_left.yaml"),
                         "--report", str(report), *args)
    finally:
        os.environ.pop("CLARIFY_BT_VOSK_MODEL", None)
    body = json.loads(report.read_text()) if report.exists() else {}
    return result.returncode, body, result.stdout + result.stderr


@pytest.mark.parametrize("engine, answers, picked", [
    ("vosk", ["yes__en-gb-175.wav", "yeah__en-us-f3-190.wav", "yes__gmw-en-us-160.wav", "correct__en-us-f5-130.wav"], 0),
    ("pocketsphinx", ["no__gmw-en-us-160.wav", "yes__gmw-en-us-160.wav", "yes__en-gb-175.wav"], 1),
])
def test_replayed_spoken_answers_decide_which_banana_is_picked(tree, tmp_path, engine, answers, picked):
    """The first question is about banana_1 (objects[0], left of the apple as the person sees it); a spoken
    answer is not fully trusted, so the robot confirms about the candidate it now believes in: yes, yes…
    must pick banana_1; no, yes… banana_2.

    Each engine runs one of the two answer sequences: how each engine hears every one of these WAVs is
    tested in tests/speech (test_speech_recognition.py, every recording); this test is the run around it."""
    path = tmp_path / "answers.txt"
    path.write_text("".join(f"{RECORDINGS / name}\n" for name in answers))
    status, report, output = _run_with(tree, tmp_path, "--answers", str(path), "--engine", engine)
    assert status == 0, output
    intents = [q["intent"] for q in report["questions"]]
    assert report["questions"][0]["about"] == ["banana_1"], report["questions"][0]
    assert intents[0] == ("yes" if picked == 0 else "no") and set(intents[1:]) <= {"yes"}, report["questions"]
    assert report["picked"] == f"objects[{picked}] (banana)"


def test_answers_file_running_out_fails_safely_without_moving(tree, tmp_path):
    answers = tmp_path / "answers.txt"
    answers.write_text("I don't know\n")
    status, report, output = _run_with(tree, tmp_path, "--answers", str(answers), env_model=False)
    assert status == 1, output
    assert report["success"] is False and report["picked"] is None
    assert all(o["start"] == o["end"] for o in report["objects"])


@pytest.mark.parametrize("tries, asked", [((), 3), (("--tries", "2"), 2)])
def test_unclear_answers_are_asked_again_tries_times_then_the_robot_gives_up(tree, tmp_path, tries, asked):
    answers = tmp_path / "answers.txt"
    answers.write_text("I don't know\nsorry, what?\nhmm\n")
    status, report, output = _run_with(tree, tmp_path, "--answers", str(answers), *tries, env_model=False)
    assert status == 1, output
    assert f"after {asked} tries" in output, output
    assert len(report["questions"]) == asked and len({q["text"] for q in report["questions"]}) == 1, report["questions"]
    assert report["picked"] is None and all(o["start"] == o["end"] for o in report["objects"])


@pytest.mark.slow
def test_sim_voice_run_succeeds_with_vosk(tree, tmp_path):
    """The synthesised person heard by vosk (pocketsphinx: the default demo's test, tests/agent/test_demo_voice.py)."""
    status, report, output = _run_with(tree, tmp_path, "--user", "sim-voice", "--engine", "vosk")
    assert status == 0, output
    assert report["success"] and report["picked"] == "objects[0] (banana)"
    assert any(q["heard"] for q in report["questions"])


def test_voice_without_audio_devices_is_exit_2_suggesting_text(tree, tmp_path):
    from speech.audio import require_audio_devices
    from speech.errors import AudioDeviceError

    try:
        require_audio_devices()
    except AudioDeviceError:
        pass
    else:
        pytest.skip("this machine has a microphone and a speaker")
    status, report, output = _run_with(tree, tmp_path, "--user", "voice", env_model=False)
    assert status == 2
    assert "--user text" in output and "Traceback" not in output
