"""The recognisers on voices no setting was tuned on: the held-out part of :mod:`speech.corpora`.

Real people of the Speech Commands sets whose speaker is in the held-out half (and the sample's
other people), and the festival voices (a synthesiser family held out whole). Each clip is decoded
against the grammar of "Is the banana to the left of the bowl?", as the dialogue decodes an
answer. Every clip is decoded once per engine for the whole module, and the tests assert on that
one pass. The module is one xdist group (``--dist loadgroup``): both engines consult Whisper on the
same clips, and Whisper's reading of one audio is the same whichever engine asks, so the second
engine's pass takes most of its readings from the first's (:func:`_sharing_readings`) instead of
decoding them again. Figures: ``bench/bench_speech.py``
(both parts, and the untuned free decoding beside them). Decoding is deterministic (vosk's dither
and pocketsphinx's noise floor from fixed seeds, Whisper's beam search), so the floors are the
figures measured.
"""

from __future__ import annotations

import asyncio
import hashlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from agent.disambiguation.channel import Question
from agent.disambiguation.intents import expected_phrases, understand
from speech import corpora
from speech.recognizers import make_recognizer
from speech.recognizers.base import SpeechToText
from speech.recognizers.second_opinion import WhisperListener, WhisperReading
from speech.wav import read_wav
from tests.conftest import REPO, SHARED, VOSK_MODEL

#: One worker for the module (``--dist loadgroup``): each engine's pass is made once, and the
#: second takes Whisper's readings from the first.
pytestmark = [pytest.mark.slow, pytest.mark.xdist_group("speech_held_out")]

DATASETS = SHARED / "datasets"
Q = Question("Is the banana to the left of the bowl?", "banana", ("banana_1",), ("banana_1", "banana_2"),
             "left_of", "bowl")
HAS_PEOPLE = (DATASETS / corpora.DEV_SET / "manifest.csv").is_file()
HAS_VOSK = VOSK_MODEL.is_dir()
needs_people = pytest.mark.skipif(not HAS_PEOPLE, reason=f"Speech Commands dev set not at {DATASETS / corpora.DEV_SET}")
needs_vosk = pytest.mark.skipif(not HAS_VOSK, reason=f"vosk model not at {VOSK_MODEL}")

# The held-out figures measured with the shipped settings (chosen on the tuning part; ``bench/tune_vosk.py``),
# 138 answers and 216 non-answers of real people, 54 festival answers.
#: vosk 131/138 (94.9%; the goal is 97%, NOT reached), with Whisper's second opinion
#: (speech.recognizers.second_opinion: asked when vosk heard speech but took no answer, and to check
#: a one-word answer vosk took; its three thresholds chosen on the tuning part by
#: ``bench/tune_second_opinion.py``, this figure looked at once after they were fixed). vosk alone:
#: 125/138, 10 of its 13 misses a "no" the grammar reads as its filler "now"; Whisper wins back 7 of
#: those "no"s. Its veto drops one real "left" that Whisper hears as "last" (margin -5.6; 132
#: without the veto).
#: Of the other 6 misses, 4 are "nothing heard" (vosk heard no speech, so Whisper is not asked)
#: and 2 are rejections Whisper mishears too ("gina", "now"); none is another answer. vosk alone's honest estimate,
#: its 2-fold cross-validation by speaker (``bench/tune_vosk.py --cross-validate``): 191/209
#: answers, 4/256 non-answers as yes/no; with
#: Whisper (``bench/tune_second_opinion.py --cross-validate``) 199/209 and 2/256. Untuned free
#: decoding: 117/138.
VOSK_PEOPLE_RIGHT = 131
#: vosk 3/216 (1.4%) non-answers as yes/no: the 0.5% goal (at most 1 of 216) is NOT reached. Alone it
#: takes 3 too: two "down"s of one speaker as "no" by the grammar, sure, and a "learn" as "no" by the
#: free pass. With the locked packages (requirements/test.txt) Whisper's veto drops neither "down":
#: its readings ("Don.") lead its forced " No." by less than the 5 nats the veto needs. The "learn" sits on
#: the free pass's threshold (0.5); with vosk's dither seeded (speech.recognizers.vosk_model) it is
#: taken in every run.
VOSK_PEOPLE_AS_YES_NO = 3
#: pocketsphinx 113/138 (81.9%) with Whisper's second opinion (its rule chosen on pocketsphinx's
#: tuning-part results by ``bench/tune_second_opinion.py --engine pocketsphinx``; looked at once,
#: after). pocketsphinx alone 86/138; its untuned free decoding 78/138 (bench_speech.py).
POCKETSPHINX_PEOPLE_RIGHT = 113
#: pocketsphinx 4/216 (1.9%; "tree" and "happy" as yes by pocketsphinx itself, "off" and "down" as
#: yes by Whisper's rescue): the 0.5% goal is NOT reached. Alone: 3/216. The veto dropped one
#: ("stop"); the rescue's rule made its trade on the tuning part too (2 more non-answers for 22 more
#: real answers, 14 -> 16/357; the veto then 16 -> 12/357).
POCKETSPHINX_PEOPLE_AS_YES_NO = 4
#: pocketsphinx 53/54 festival answers, with the second opinion or without; its untuned free decoding 46/54.
POCKETSPHINX_FESTIVAL_RIGHT = 53


@dataclass(frozen=True)
class Figures:
    """One engine on one held-out family."""

    right: int
    answers: int
    misses: tuple[tuple[str, str, str], ...]  #: (file, said, understood as)
    as_yes_no: tuple[tuple[str, str, str], ...]  #: non-answers understood as yes or no
    non_answers: int


def _held_out() -> dict[str, list[corpora.Clip]]:
    clips = corpora.recorded_clips(REPO / "recordings") + (corpora.people_clips(DATASETS) if HAS_PEOPLE else [])
    out: dict[str, list[corpora.Clip]] = {}
    for clip in clips:
        if clip.part == corpora.HELD_OUT and clip.family in ("people", *corpora.HELD_OUT_FAMILIES):
            out.setdefault(clip.family, []).append(clip)
    return out


#: Whisper's readings by (the audio's digest, the engine's one-word answer it checks), for the module.
_WHISPER_READINGS: dict[tuple[bytes, str], WhisperReading] = {}


def _sharing_readings(stt: SpeechToText) -> None:
    """Let ``stt``'s Whisper listener (when it has one) take a reading another pass already made.

    Exact, not an approximation: the reading is a function of the audio and the checked word
    (Whisper's beam search and forced scoring are deterministic), so the figures are those of a
    pass that asked Whisper every time; only the second engine's repeats are not computed again.
    """
    listener = getattr(stt, "listener", None)
    if not isinstance(listener, WhisperListener):
        return
    hear = listener.hear_blocking

    def remembered(audio: np.ndarray, check: str = "") -> WhisperReading:
        key = (hashlib.sha256(np.ascontiguousarray(audio).tobytes()).digest(), check)
        if key not in _WHISPER_READINGS:
            _WHISPER_READINGS[key] = hear(audio, check)
        return _WHISPER_READINGS[key]

    listener.hear_blocking = remembered  # type: ignore[method-assign]


async def _intents(engine: str, clips: list[corpora.Clip]) -> dict[Path, str]:
    stt = make_recognizer(engine, VOSK_MODEL if engine == "vosk" else None)
    _sharing_readings(stt)
    try:
        return {c.path: understand((await stt.transcribe(read_wav(c.path), expected_phrases(Q))).text, Q).intent
                for c in clips}
    finally:
        await stt.close()


def _figures(engine: str) -> dict[str, Figures]:
    """family → figures, from one decoding pass of every held-out clip by ``engine``."""
    families = _held_out()
    clips = [c for group in families.values() for c in group]
    intents = asyncio.run(_intents(engine, clips))
    out = {}
    for family, group in families.items():
        answers = [c for c in group if c.is_answer]
        misses = tuple((c.path.name, c.text, intents[c.path]) for c in answers if intents[c.path] not in c.expected)
        false = tuple((f"{c.source}/{c.path.parent.name}/{c.path.name}", c.text, intents[c.path]) for c in group
                      if not c.is_answer and intents[c.path] in ("yes", "no"))
        out[family] = Figures(len(answers) - len(misses), len(answers), misses, false, len(group) - len(answers))
    return out


@pytest.fixture(scope="module")
def vosk_figures() -> dict[str, Figures]:
    return _figures("vosk")


@pytest.fixture(scope="module")
def pocketsphinx_figures() -> dict[str, Figures]:
    return _figures("pocketsphinx")


def test_the_held_out_part_is_split_by_speaker() -> None:
    people = corpora.people_clips(DATASETS)
    if not people:
        pytest.skip(f"no Speech Commands sets under {DATASETS}")
    parts: dict[str, set[str]] = {}
    for clip in people:
        if clip.voice:
            parts.setdefault(clip.voice, set()).add(clip.part)
    assert all(len(p) == 1 for p in parts.values())  # nobody is in both parts
    assert {corpora.speaker_part(s) for s in parts} == {corpora.TUNING, corpora.HELD_OUT}
    assert all(c.part == corpora.HELD_OUT for c in corpora.recorded_clips(REPO / "recordings") if c.family == "festival")


@needs_vosk
@needs_people
def test_vosk_on_real_people_it_was_not_tuned_on(vosk_figures: dict[str, Figures]) -> None:
    got = vosk_figures["people"]
    assert got.answers == 138 and got.non_answers == 216  # the held-out part as speech.corpora splits it
    assert got.right >= VOSK_PEOPLE_RIGHT, got.misses
    assert len(got.as_yes_no) <= VOSK_PEOPLE_AS_YES_NO, got.as_yes_no
    # The Speech Commands sample's other people: not one non-answer taken as yes or no (the fast part
    # checks 3 clips a word of it, tests/speech/test_speech_recognition.py).
    assert not [f for f in got.as_yes_no if f[0].startswith(corpora.SAMPLE_SET)], got.as_yes_no


@needs_vosk
def test_vosk_on_synthetic_voices_it_was_not_tuned_on(vosk_figures: dict[str, Figures]) -> None:
    got = vosk_figures["festival"]
    assert got.right == got.answers == 54, got.misses  # the goal is 98%; untuned free decoding 54/54 too


@needs_people
def test_pocketsphinx_on_real_people_at_least_its_untuned_free_decoding(pocketsphinx_figures: dict[str, Figures]) -> None:
    got = pocketsphinx_figures["people"]
    assert got.right >= POCKETSPHINX_PEOPLE_RIGHT, got.misses
    assert len(got.as_yes_no) <= POCKETSPHINX_PEOPLE_AS_YES_NO, got.as_yes_no


def test_pocketsphinx_on_synthetic_voices_it_was_not_tuned_on(pocketsphinx_figures: dict[str, Figures]) -> None:
    got = pocketsphinx_figures["festival"]
    assert got.right >= POCKETSPHINX_FESTIVAL_RIGHT, got.misses

