"""``clarify-bt run --user voice`` as a person uses it: sounddevice → PortAudio → ALSA, no sound card.

The room (:mod:`tests.agent.users.alsa_room`) gives the run ALSA devices whose capture is a scripted person and
whose playback is an ear that keeps what the robot said, with wall-clock timing. The scene is
the two-banana scene of the paper's ambiguous pick. The person listens to each question (vosk transcribes the
robot's voice from the playback device, as a person's ear would), and answers it truthfully with a
recording of a real person ("yes"/"no" from the Speech Commands sample, people no setting was tuned
on). Checked: the question was spoken, the right banana ends up in the bowl (the run's report),
end of the answer → the robot's next words; a person who talks over the question, one who stays
silent (the robot asks again, then gives up without moving, exit 1), and background noise only.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest
import yaml

from speech.recognizers.base import END_SILENCE_S  # VoiceChannel's end of an answer: in every answer → action time
from speech.recognizers.vosk_model import LoadedVoskModel, SeededDither, load_without_dither
from tests.agent.users.alsa_room import Room, Utterance
from tests.conftest import PAPER_DEMOS, REPO, SHARED, VOSK_MODEL, require

pytestmark = pytest.mark.slow

SAMPLE = SHARED / "datasets" / "speech-commands-sample"
DEV = SHARED / "datasets" / "speech-commands-dev"
#: Real people's answers (Speech Commands sample, CC BY 4.0, Pete Warden): held-out speakers.
ANSWER_CLIPS = {"yes": "yes/6a27a9bf_nohash_0.wav", "no": "no/6a27a9bf_nohash_0.wav"}
LISTEN_TIMEOUT_S = 4.0
#: Words of the robot's other sentences, the competitors of a question's own words when the ear checks it.
ROBOT_WORDS = {"is", "it", "the", "banana", "bowl", "more", "to", "your", "left", "right", "of", "behind", "in",
               "front", "thank", "you", "i", "will", "use", "that"}


def _sounddevice_works() -> None:
    try:
        import sounddevice  # noqa: F401
    except OSError as exc:
        pytest.skip(f"PortAudio is missing ({exc}): apt-get install libportaudio2")


@pytest.fixture(scope="module")
def tree(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("mic") / "tree.yaml"
    result = subprocess.run([sys.executable, "-m", "agent", "learn", str(require(PAPER_DEMOS / "banana_in_bowl_hri")),
                             "-o", str(out)], cwd=REPO, capture_output=True, text=True, timeout=240)
    assert result.returncode == 0, result.stderr
    return out


@pytest.fixture(scope="module")
def ear() -> LoadedVoskModel:
    """The person's ear: vosk, with its dither seeded as the robot's recogniser has it, so it hears alike every run."""
    import vosk

    vosk.SetLogLevel(-1)
    return load_without_dither(require(VOSK_MODEL))


#: Two bananas on the person's left (objects[0]) and right (objects[1]) and a bowl: an ambiguous pick
#: whose questions are about left and right (experiment c's scene asks "behind the bowl?", which this
#: scripted person, who only tells left from right, cannot answer).
SCENE = {"objects": [{"category": "banana", "position": [0.40, -0.18], "yaw": 30},
                     {"category": "banana", "position": [0.45, 0.05], "yaw": -20},
                     {"category": "bowl", "position": [0.52, 0.25]}],
         "user": {"position": [1.2, 0.0]}}


def scene_two_bananas(path: Path, meant: int) -> Path:
    scene = json.loads(json.dumps(SCENE))
    for k, obj in enumerate(scene["objects"]):
        obj.pop("intended", None)
        if k == meant:
            obj["intended"] = True
    path.write_text(yaml.safe_dump(scene))
    return path


def transcribe(ear: LoadedVoskModel, audio: np.ndarray, vocabulary: set[str] | None = None) -> str:
    """What vosk hears in ``audio``: freely, or as words of ``vocabulary`` (anything else is [unk])."""
    import vosk

    if vocabulary:
        rec = vosk.KaldiRecognizer(ear.model, 16000.0, json.dumps([*sorted(vocabulary), "[unk]"]))
    else:
        rec = vosk.KaldiRecognizer(ear.model, 16000.0)
    rec.AcceptWaveform(SeededDither(ear.dither)(np.asarray(audio, dtype=np.int16)))
    return str(json.loads(rec.FinalResult()).get("text", ""))


def voiced_end_s(audio: np.ndarray) -> float:
    """Seconds from the clip's start to the end of its last loud 10 ms frame (the end of the word)."""
    frames = np.asarray(audio, dtype=np.float64)[: len(audio) // 160 * 160].reshape(-1, 160)
    level = 20 * np.log10(np.maximum(np.sqrt((frames**2).mean(axis=1)), 1e-3) / 32768)
    loud = np.nonzero(level > level.max() - 30)[0]
    return float((loud[-1] + 1) * 0.01) if len(loud) else 0.0


@dataclass
class Person:
    """Means the banana on their ``side``; answers each question about a side 0.3 s after it ends.

    The person follows the robot's words as they come (a small vosk grammar, "left", "right" or
    anything else), as a listener does, so the answer does not wait for a transcription of the
    whole question; what the robot said is transcribed in full after the run.
    """

    side: str  #: "left" or "right" (the person's view)
    ear: LoadedVoskModel
    answers: dict[str, np.ndarray]
    eager: bool = False  #: says "yes" while the first question is still being spoken
    silent: bool = False
    heard: list[str] = field(default_factory=list)  #: the sides heard in each utterance
    answered: list[tuple[str, float]] = field(default_factory=list)  #: (answer, end of its word)
    _listening: object = None  #: this utterance's vosk recogniser
    _dither: SeededDither | None = None

    def on_robot_starts(self, room: Room, t: float) -> None:
        import vosk

        self._listening = vosk.KaldiRecognizer(self.ear.model, 16000.0, json.dumps(["left", "right", "[unk]"]))
        self._dither = SeededDither(self.ear.dither)
        if self.eager and not self.answered:
            self._say(room, "yes" if self.side == "left" else "no", t + 0.4)

    def on_robot_sound(self, room: Room, samples: np.ndarray) -> None:
        assert self._dither is not None
        self._listening.AcceptWaveform(self._dither(np.asarray(samples, dtype=np.int16)))  # type: ignore[attr-defined]

    def on_robot_quiet(self, room: Room, utterance: Utterance) -> None:
        words = str(json.loads(self._listening.FinalResult()).get("text", "")).split()  # type: ignore[attr-defined]
        self.heard.append(" ".join(w for w in words if w in ("left", "right")))
        if self.silent or not ({"left", "right"} & set(words)):
            return  # not a question about a side ("thank you …"): nothing to say
        self._say(room, "yes" if self.side in words else "no", time.monotonic() + 0.3)

    def _say(self, room: Room, word: str, at: float) -> None:
        audio = self.answers[word]
        room.say_at(at, audio)
        self.answered.append((word, at + voiced_end_s(audio)))


@dataclass
class Run:
    status: int
    report: dict
    output: str
    room: Room
    person: Person


def run_voice(tree: Path, tmp_path: Path, person: Person, background=None, *extra: str) -> Run:
    _sounddevice_works()
    room = Room(tmp_path / "home", background=background, on_robot_quiet=person.on_robot_quiet,
                on_robot_starts=person.on_robot_starts, on_robot_sound=person.on_robot_sound).open()
    report = tmp_path / "report.json"
    env = room.env({**os.environ, "PYTHONUNBUFFERED": "1", "HF_HUB_OFFLINE": "1"})
    try:
        result = subprocess.run(
            [sys.executable, "-m", "agent", "run", "--tree", str(tree),
             "--scene", str(scene_two_bananas(tmp_path / "scene.yaml", 0 if person.side == "left" else 1)),
             "--user", "voice", "--engine", "vosk", "--vosk-model", str(VOSK_MODEL), "--robot-model", "primitive",
             "--listen-timeout", str(LISTEN_TIMEOUT_S), "--report", str(report), *extra],
            cwd=REPO, env=env, capture_output=True, text=True, timeout=420)
        time.sleep(room.quiet_s + 0.2)  # let the ear close the robot's last utterance
    finally:
        room.close()
    body = json.loads(report.read_text()) if report.exists() else {}
    return Run(result.returncode, body, result.stdout + result.stderr, room, person)


def _answers() -> dict[str, np.ndarray]:
    from speech.wav import read_wav

    return {word: read_wav(require(SAMPLE / name)) for word, name in ANSWER_CLIPS.items()}


def _moved_m(entry: dict) -> float:
    """How far a report's object ended from where it started (metres)."""
    return float(np.linalg.norm(np.subtract(entry["end"], entry["start"])))


def _words(text: str) -> set[str]:
    return set(text.lower().replace("?", " ").replace(".", " ").split())


def _latencies(run: Run) -> list[float]:
    """Seconds from the end of each answered word to the start of the robot's next utterance."""
    out = []
    for _, word_end in run.person.answered:
        after = [u.start_t for u in run.room.utterances if u.start_t > word_end]
        if after:
            out.append(after[0] - word_end)
    return out


@pytest.mark.parametrize("side, picked", [("left", 0), ("right", 1)])
def test_a_person_answers_through_the_microphone_and_the_right_banana_ends_in_the_bowl(
        tree: Path, tmp_path: Path, ear, side: str, picked: int) -> None:
    run = run_voice(tree, tmp_path, Person(side, ear, _answers()))
    assert run.status == 0, run.output
    assert run.report["picked"] == f"objects[{picked}] (banana)", run.report
    assert run.report["placed_in"] == "objects[2] (bowl)"
    assert _moved_m(run.report["objects"][picked]) > 0.1 and _moved_m(run.report["objects"][1 - picked]) < 0.01
    # The question was spoken: the robot's first utterance, heard as words the robot might say, is the
    # report's first question, its side included. (Heard freely, vosk turns espeak-ng's voice into "they it
    # to the not anymore to your left" or "an immortal little your left", and espeak-ng's samples differ
    # from one synthesis to the next: neither a free transcription nor the samples compare reliably.)
    asked = _words(run.report["questions"][0]["text"])
    said = _words(transcribe(ear, run.room.utterances[0].audio, vocabulary=asked | ROBOT_WORDS))
    assert len(asked & said) >= 0.6 * len(asked) and "left" in said and "right" not in said, (said, asked)
    assert run.report["questions"][-1]["heard_by"].startswith("vosk (vosk-model-small-en-us-0.15)")
    latencies = _latencies(run)
    assert latencies, run.output
    print(f"end of answer -> robot's next words: {', '.join(f'{s:.2f} s' for s in latencies)}")
    # Includes the 0.7 s of quiet that ends an utterance, decoding, and synthesising the reply
    # (and, for the first answer, loading the model while the question is said).
    assert float(np.median(latencies)) <= END_SILENCE_S + 2.5, latencies  # loose: a busy 2-core machine


def test_a_person_who_talks_over_the_question_is_asked_again(tree: Path, tmp_path: Path, ear) -> None:
    run = run_voice(tree, tmp_path, Person("left", ear, _answers(), eager=True))
    assert run.status == 0, run.output
    assert run.report["picked"] == "objects[0] (banana)", run.report
    first = run.report["questions"][0]
    # The microphone opens when the question has been said: words said over it are not taken.
    assert first["intent"] in ("none", "yes"), run.report["questions"]
    assert len(run.person.answered) >= 2 or first["intent"] == "yes"


@pytest.mark.parametrize("background", ["silence", "noise"])
def test_nobody_answers_so_the_robot_asks_again_then_gives_up_without_moving(
        tree: Path, tmp_path: Path, ear, background: str) -> None:
    noise = None
    if background == "noise":
        from speech.wav import read_wav

        loop = np.concatenate([read_wav(f) for f in sorted(require(DEV / "silence").glob("*.wav"))[:6]])
        position = [0]

        def noise(frames: int) -> np.ndarray:
            start = position[0] % (len(loop) - frames)
            position[0] += frames
            return loop[start:start + frames]

    # Asked twice (--tries 2; the default, 3, is checked with replayed answers in tests/agent/test_spoken_runs.py).
    run = run_voice(tree, tmp_path, Person("left", ear, _answers(), silent=True), noise, "--tries", "2")
    assert run.status == 1, run.output
    assert "after 2 tries" in run.output, run.output
    assert run.report["success"] is False and run.report["picked"] is None
    assert all(_moved_m(o) < 0.01 for o in run.report["objects"]), run.report["objects"]  # settling only
    questions = run.report["questions"]
    assert len(questions) == 2, questions  # asked again before giving up
    assert all(q["intent"] not in ("yes", "no", "other", "left", "right") for q in questions), questions
    spoken = [transcribe(ear, u.audio) for u in run.room.utterances]
    # Each question was said (the robot's voice, transcribed freely, keeps "left" but not always "banana").
    assert sum(text.split().count("left") for text in spoken) >= len(questions), spoken
