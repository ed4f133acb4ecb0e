"""Slow sweep: every answer phrase in every espeak-ng voice, per engine (figures: bench/bench_speech.py)."""

from __future__ import annotations

import asyncio
from pathlib import Path

import pytest

from agent.disambiguation.channel import Question
from agent.disambiguation.intents import expected_phrases, understand
from speech import recordings
from speech.recognizers import make_recognizer
from speech.tts import Pyttsx3Speaker

ROOT = Path(__file__).resolve().parents[2]
VOSK_MODEL = ROOT.parent / "shared" / "models" / "vosk-model-small-en-us-0.15"
Q = Question("Is the banana to the left of the bowl?", "banana", ("banana_1",), ("banana_1", "banana_2"),
             "left_of", "bowl")


def _per_voice(engine: str) -> dict[str, tuple[int, int, list[tuple[str, str]]]]:
    async def run() -> dict[str, tuple[int, int, list[tuple[str, str]]]]:
        stt = make_recognizer(engine, VOSK_MODEL if engine == "vosk" else None)
        out = {}
        try:
            for voice, rate in recordings.VOICES:
                speaker = Pyttsx3Speaker(voice, rate)
                ok, wrong = 0, []
                try:
                    for text, intent in recordings.PHRASES:
                        audio = recordings.pad((await speaker.synthesize(text)).audio)
                        heard = (await stt.transcribe(audio, expected_phrases(Q))).text
                        if understand(heard, Q).intent == intent:
                            ok += 1
                        else:
                            wrong.append((text, heard))
                finally:
                    await speaker.close()
                out[voice] = (ok, len(recordings.PHRASES), wrong)
        finally:
            await stt.close()
        return out
    return asyncio.run(run())


@pytest.mark.slow
@pytest.mark.skipif(not VOSK_MODEL.is_dir(), reason=f"vosk model not at {VOSK_MODEL}")
def test_vosk_understands_every_voice() -> None:
    result = _per_voice("vosk")
    total = sum(ok for ok, _, _ in result.values()) / sum(n for _, n, _ in result.values())
    # espeak-ng's output differs slightly run to run (the same phrase, a few samples longer or
    # shorter, other bytes), so each run hears a few short words differently: on five runs
    # 135-141/144 (94-98%), worst voice en-029 with 14-16/18. The floors keep a margin below those.
    assert total >= 0.92, result
    assert all(ok / n >= 0.72 for ok, n, _ in result.values()), result


@pytest.mark.slow
def test_pocketsphinx_per_voice_at_the_level_reached() -> None:
    # Goal 95% NOT reached: measured 129/144 (90%; what each setting added: docs/speech-tuning.md).
    # Tuned (CMN_PRIOR, PHONE_INSERTION) on six voices: 102/108; held out, en-029 12/18 and
    # en-gb-x-rp 15/18 (short "yeah"/"no"/"nope" lost to fillers, "correct" heard "repeat").
    result = _per_voice("pocketsphinx")
    total = sum(ok for ok, _, _ in result.values()) / sum(n for _, n, _ in result.values())
    # Measured 128-129/144 (0.89-0.90) on five runs: the clips are synthesised afresh each run and
    # espeak-ng's output varies slightly, so the floors keep a few clips of margin (worst voice
    # en-029: 11-13/18).
    assert total >= 0.86, result
    assert all(ok / n >= 0.55 for ok, n, _ in result.values()), result
