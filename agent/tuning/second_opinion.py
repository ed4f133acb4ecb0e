"""The second opinion's tuning rule: Whisper's rescue and veto thresholds chosen on the TUNING part only.

Why a rule in code: :class:`speech.recognizers.second_opinion.SecondOpinionRule` holds
thresholds, and a threshold is only honest if chosen on voices it is not then reported on. This
reads the same tuning part as :mod:`agent.tuning.vosk` (people of the tuning half, espeak-ng and
flite clean and noisy, and the synthesised non-answers), never a held-out clip. Each clip is
decoded once by the shipped engine *without* the second opinion; where it heard speech but took no
answer (:func:`~speech.recognizers.second_opinion.needs_second_opinion`), Whisper hears the audio
:class:`~speech.recognizers.second_opinion.SecondOpinionRecognizer` would give it
(:func:`~speech.recognizers.second_opinion.as_heard`: the clip and the end-of-utterance quiet).
Both are cached, and every grid point is replayed through
:func:`~speech.recognizers.second_opinion.with_second_opinion`, the engine's very rule. The cost
is :func:`agent.tuning.vosk.cost` (each population's error rate over the rate its goal allows,
summed); among the cheapest points the rule takes the strictest (the highest score floor, then the
lowest no-speech ceiling).

The veto (:func:`~speech.recognizers.second_opinion.vetoed`) is chosen the same way, on the clips
where the engine took a one-word answer (Whisper hears them with that word checked). Those clips
are not the rescue's, so the two choices do not interact: the veto's margin is chosen with the
rescue's chosen thresholds. A margin trades non-answers taken against answers dropped in both
directions, so among the cheapest margins (one run of the grid) it takes the middle one, the
furthest from both kinds of error. ``bench/tune_second_opinion.py`` is the command line.
"""

from __future__ import annotations

import asyncio
import itertools
from collections import Counter
from dataclasses import replace
from fractions import Fraction
from typing import Any

from agent.tuning.vosk import cost, tally, understood
from speech import corpora
from speech.recognizers.base import Recognition, SpeechToText
from speech.recognizers.second_opinion import (
    SecondOpinionRule,
    WhisperListener,
    WhisperReading,
    as_heard,
    needs_second_opinion,
    one_word_answer,
    with_second_opinion,
)
from speech.wav import read_wav

#: The rescue's grid: :attr:`SecondOpinionRule.min_score` by :attr:`SecondOpinionRule.max_no_speech`.
SCORE_GRID = (-3.0, -2.5, -2.0, -1.5, -1.3, -1.1, -0.9, -0.7, -0.5, -0.3)
NO_SPEECH_GRID = (0.1, 0.2, 0.3, 0.4, 0.5, 0.7, 1.0)
#: The veto's margins (:attr:`SecondOpinionRule.veto_margin`), None (no veto) first.
VETO_GRID: tuple[float | None, ...] = (None, -12.0, -10.0, -9.0, -8.0, -7.0, -6.5, -6.0, -5.5, -5.0, -4.5, -4.0,
                                       -3.5, -3.0, -2.5, -2.0)
#: The cache's format: a cache of another version was decoded otherwise (vosk's dither unseeded)
#: and is decoded again.
CACHE_VERSION = 4


def decode(engine: SpeechToText, listener: WhisperListener, phrases: list[str],
           clips: list[tuple[corpora.Clip, str]]) -> list[dict[str, Any]]:
    """Each clip's result from the engine alone and, where it is asked for, Whisper's reading."""
    async def run() -> list[dict[str, Any]]:
        rows = []
        for clip, condition in clips:
            audio = read_wav(clip.path)
            result = await engine.transcribe(audio, phrases)
            row: dict[str, Any] = {"path": str(clip.path), "family": clip.family if condition == "clean" else
                                   f"{clip.family} {condition}", "expected": list(clip.expected),
                                   "text": result.text, "rejected": result.rejected, "reading": None}
            rescue = needs_second_opinion(result, phrases)
            check = "" if rescue else one_word_answer(result, phrases)  # as SecondOpinionRecognizer.second_opinion
            if rescue or check:
                reading = listener.hear_blocking(as_heard(audio), check)
                row["reading"] = {"texts": list(reading.texts), "scores": list(reading.scores),
                                  "no_speech": reading.no_speech, "seconds": reading.seconds,
                                  "totals": list(reading.totals), "checked": reading.checked,
                                  "checked_total": reading.checked_total}
            rows.append(row)
        await engine.close()
        return rows
    return asyncio.run(run())


def figures(rows: list[dict[str, Any]], phrases: list[str], rule: SecondOpinionRule) -> Counter[str]:
    """The vosk rule's per-population counts (:func:`agent.tuning.vosk.tally`), with the second opinion of ``rule``."""
    out: Counter[str] = Counter()
    for row in rows:
        result = Recognition(text=row["text"], confidence=0.0, rejected=row["rejected"])
        if row["reading"]:
            r = row["reading"]
            reading = WhisperReading(tuple(r["texts"]), tuple(r["scores"]), r["no_speech"], totals=tuple(r["totals"]),
                                     checked=r["checked"], checked_total=r["checked_total"])
            result = with_second_opinion(result, reading, phrases, rule, "whisper")
        tally(out, row, understood(result.text))
    return out


def choose(rows: list[dict[str, Any]], phrases: list[str]) -> tuple[SecondOpinionRule, list[tuple[Fraction, SecondOpinionRule]]]:
    """The cheapest rescue point, the strictest among ties, then the cheapest veto margin, the
    middle one of the cheapest run; and every point (rescue points without a veto) with its cost."""
    points = [SecondOpinionRule(s, n) for s, n in itertools.product(SCORE_GRID, NO_SPEECH_GRID)]
    costed = [(cost(figures(rows, phrases, p)), p) for p in points]
    least = min(c for c, _ in costed)
    rescue = max((p for c, p in costed if c == least), key=lambda p: (p.min_score, -p.max_no_speech))
    return replace(rescue, veto_margin=choose_veto(rows, phrases, rescue)[0]), costed


def choose_veto(rows: list[dict[str, Any]], phrases: list[str],
                rescue: SecondOpinionRule) -> tuple[float | None, list[tuple[Fraction, float | None]]]:
    """The veto margin of :data:`VETO_GRID` that costs least with ``rescue``: the middle of the
    first run of cheapest margins (None, no veto, when that costs least); and each margin's cost."""
    costed = [(cost(figures(rows, phrases, replace(rescue, veto_margin=m))), m) for m in VETO_GRID]
    least = min(c for c, _ in costed)
    if costed[0][0] == least:
        return None, costed
    first = next(i for i, (c, _) in enumerate(costed) if c == least)
    last = first
    while last + 1 < len(costed) and costed[last + 1][0] == least:
        last += 1
    return costed[(first + last) // 2][1], costed
