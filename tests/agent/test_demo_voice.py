"""The front door: ``clarify-bt demo`` speaks and listens on the embedded defaults, and keeps the
conversation as one WAV; ``--user voice`` without a microphone says so at once."""

from __future__ import annotations

import importlib.metadata
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from packaging.utils import canonicalize_name

from speech.wav import SAMPLE_RATE_HZ, read_wav
from tests.conftest import REPO


#: Runs the command line as ``python -m agent`` does, and at exit writes the modules it imported to a file.
_RECORDING_IMPORTS = ("import atexit, json, runpy, sys; out = sys.argv.pop(1); "
                      "atexit.register(lambda: open(out, 'w').write(json.dumps(sorted(sys.modules)))); "
                      "runpy.run_module('agent', run_name='__main__', alter_sys=True)")


def clarify_in(cwd: Path, *args: str, timeout: float = 400,
               imports_to: Path | None = None) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "HF_HUB_OFFLINE": "1", "PYTHONPATH": str(REPO)}
    env.pop("CLARIFY_BT_VOSK_MODEL", None)  # the embedded defaults: no model beside the package
    command = ["-m", "agent"] if imports_to is None else ["-c", _RECORDING_IMPORTS, str(imports_to)]
    return subprocess.run([sys.executable, *command, *args], cwd=cwd, env=env, text=True,
                          capture_output=True, timeout=timeout)


def distributions_of(modules: list[str]) -> set[str]:
    """The installed distributions (canonical names) that provide ``modules``, our own packages left out."""
    providers = importlib.metadata.packages_distributions()
    ours = {"agent", "bt", "core", "ros", "sim", "speech", "vision", "tests"}
    found = set()
    for top in {module.split(".")[0] for module in modules} - ours - set(sys.stdlib_module_names):
        found |= {canonicalize_name(d) for d in providers.get(top, ())}
    return found


#: Imported here only because the test environment has them, and tolerated missing by their importers: the
#: ROS wheels' start-up hook (a .pth file), and scikit-learn's optional progress display.
TAKEN_WHEN_PRESENT = {"ros-wheels-bootstrapper", "rich"}


def demo_lock_packages() -> set[str]:
    text = (REPO / "requirements" / "demo.txt").read_text()
    return {canonicalize_name(name) for name in re.findall(r"^([A-Za-z0-9][\w.-]*)==", text, flags=re.MULTILINE)}


def speech_stretches(audio: np.ndarray, frame_s: float = 0.05, quiet_s: float = 0.3) -> int:
    """How many stretches of sound, separated by at least ``quiet_s`` of silence, a track holds."""
    frame = int(frame_s * SAMPLE_RATE_HZ)
    rms = np.sqrt(np.mean(audio[: len(audio) // frame * frame].reshape(-1, frame).astype(float) ** 2, axis=1))
    loud = rms > 300
    stretches, quiet = 0, quiet_s / frame_s + 1
    for is_loud in loud:
        if is_loud and quiet >= quiet_s / frame_s:
            stretches += 1
        quiet = 0 if is_loud else quiet + 1
    return stretches


@pytest.mark.slow
def test_the_default_demo_goes_through_voice_and_saves_the_conversation(tmp_path: Path) -> None:
    """The demo as a fresh clone runs it: from an empty folder, no ../shared, every default (the YuMi too)."""
    report, imported = tmp_path / "demo.json", tmp_path / "imported.json"
    result = clarify_in(tmp_path, "demo", "--report", str(report), imports_to=imported)
    assert result.returncode == 0, result.stdout + result.stderr
    # the demo's own environment (requirements/demo.txt, what the quickstart installs for it) is enough
    outside = distributions_of(json.loads(imported.read_text())) - demo_lock_packages() - TAKEN_WHEN_PRESENT
    assert not outside, f"the demo imports packages that requirements/demo.in leaves out: {sorted(outside)}"
    body = json.loads(report.read_text())
    assert body["success"] and body["questions"] and "Is " in result.stdout
    heard = [line for line in result.stdout.splitlines() if "user:" in line]
    assert heard and all("[heard by pocketsphinx (en-us, bundled with the wheel), grammar pass, confidence" in line
                         for line in heard), result.stdout
    wav = tmp_path / "clarify-bt-demo.wav"
    assert f"the conversation, as spoken and heard: {wav}" in result.stdout
    audio = read_wav(wav)
    # the question, the answer in the person's voice, the robot's thanks
    assert speech_stretches(audio) >= 3
    assert 2.0 < len(audio) / SAMPLE_RATE_HZ < 30.0


def _has_audio_devices() -> bool:
    import sounddevice as sd

    try:
        sd.query_devices(kind="input")
        sd.query_devices(kind="output")
    except Exception:  # noqa: BLE001 - PortAudioError or ValueError: no such device
        return False
    return True


def test_demo_with_a_microphone_that_is_not_there_says_so_before_teaching(tmp_path: Path) -> None:
    if _has_audio_devices():
        pytest.skip("this machine has a microphone and a speaker; the test needs a machine without")
    result = clarify_in(tmp_path, "demo", "--user", "voice", timeout=120)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "--user text" in lines[0] and ("microphone" in lines[0] or "audio" in lines[0])
    assert "teaching" not in result.stdout  # nothing was started


def test_save_audio_is_refused_for_a_user_that_does_not_speak(tmp_path: Path) -> None:
    result = clarify_in(tmp_path, "demo", "--user", "sim", "--save-audio", "x.wav", timeout=120)
    assert result.returncode == 2
    assert result.stderr.strip().splitlines() == [
        "clarify-bt demo: --save-audio records the sim-voice conversation; --user sim has none to save"]
