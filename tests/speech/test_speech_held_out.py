"""The recognisers on voices no setting was tuned on: the held-out part of :mod:`speech.corpora`.

Real people of the Speech Commands sets whose speaker is in the held-out half (and the sample's
other people), and the festival voices (a synthesiser family held out whole). Each clip is decoded
against the grammar of "Is the banana to the left of the bowl?", as the dialogue decodes an
answer; figures: ``bench/bench_speech.py`` (both parts, and the untuned free decoding beside them).
The floors sit a clip or two under what was measured; the festival clips are committed, so their
figures do not vary run to run.
"""

from __future__ import annotations

import asyncio

import pytest

from agent.disambiguation.channel import Question
from agent.disambiguation.intents import expected_phrases, understand
from speech import corpora
from speech.recognizers import make_recognizer
from speech.wav import read_wav
from tests.conftest import REPO, SHARED, VOSK_MODEL

pytestmark = pytest.mark.slow

DATASETS = SHARED / "datasets"
Q = Question("Is the banana to the left of the bowl?", "banana", ("banana_1",), ("banana_1", "banana_2"),
             "left_of", "bowl")
ANSWERS = ("yes", "no", "other", "left", "right")
needs_people = pytest.mark.skipif(not (DATASETS / corpora.DEV_SET).is_dir(),
                                  reason=f"Speech Commands dev set not at {DATASETS / corpora.DEV_SET}")
needs_vosk = pytest.mark.skipif(not VOSK_MODEL.is_dir(), reason=f"vosk model not at {VOSK_MODEL}")


def _held_out(family: str) -> list[corpora.Clip]:
    if family == "people":
        clips = corpora.people_clips(DATASETS)
    else:
        clips = corpora.recorded_clips(REPO / "recordings")
    return [c for c in clips if c.family == family and c.part == corpora.HELD_OUT]


def _figures(engine: str, clips: list[corpora.Clip]) -> tuple[int, int, list, list]:
    """(answers right, answers, misses, non-answers taken as yes/no)."""
    async def run() -> list[str]:
        stt = make_recognizer(engine, VOSK_MODEL if engine == "vosk" else None)
        try:
            return [understand((await stt.transcribe(read_wav(c.path), expected_phrases(Q))).text, Q).intent
                    for c in clips]
        finally:
            await stt.close()

    intents = asyncio.run(run())
    answers = [(c, i) for c, i in zip(clips, intents) if c.is_answer]
    misses = [(c.path.name, c.text, i) for c, i in answers if i not in c.expected]
    false = [(c.path.name, c.text, i) for c, i in zip(clips, intents) if not c.is_answer and i in ("yes", "no")]
    return len(answers) - len(misses), len(answers), misses, false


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
def test_vosk_on_real_people_it_was_not_tuned_on() -> None:
    ok, n, misses, false = _figures("vosk", _held_out("people"))
    # Measured 133/138 (96.4%; untuned free decoding 117/138): the 97% goal is NOT reached.
    assert ok / n >= 0.95, misses
    # Measured 4/216 non-answers taken as yes/no (two "down" and a "learn" as "no", "sheila" as
    # "sure"): the 0.5% goal is NOT reached. The floor stops it getting worse.
    assert len(false) <= 5, false


@needs_vosk
def test_vosk_on_synthetic_voices_it_was_not_tuned_on() -> None:
    ok, n, misses, _ = _figures("vosk", _held_out("festival"))
    assert ok / n >= 0.98, misses  # measured 54/54 (untuned free decoding 54/54 too)


@needs_people
def test_pocketsphinx_on_real_people_at_least_its_untuned_free_decoding() -> None:
    ok, n, misses, false = _figures("pocketsphinx", _held_out("people"))
    assert ok / n >= 0.60, misses  # measured 86/138 (62%); its untuned free decoding 75/138 (54%)
    assert len(false) <= 4, false  # measured 3/216 (free decoding 8/216): the 0.5% goal is NOT reached


def test_pocketsphinx_on_synthetic_voices_it_was_not_tuned_on() -> None:
    ok, n, misses, _ = _figures("pocketsphinx", _held_out("festival"))
    assert ok / n >= 0.96, misses  # measured 53/54; its untuned free decoding 46/54
