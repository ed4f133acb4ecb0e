#!/usr/bin/env python3
"""Speech benchmark: speed, latency, event-loop lag and accuracy per engine and per espeak-ng voice.

Prints tables (markdown):

1. per engine over the committed clean recordings: real-time factor (decode seconds / audio
   seconds, whole clips), end-of-speech → intent latency (the clip streamed in 0.1 s chunks as a
   microphone delivers them; timed from the last chunk to the understood intent: last feed, finish,
   ``understand``; goal under 0.3 s), and the event loop's worst lag while recognising (a ticker
   coroutine sleeping 5 ms, its worst overshoot during the decoding of a 10 s answer);
2. intent accuracy per engine and condition (clean, noisy, silence/noise) on ``recordings/``;
3. intent accuracy per engine and voice on the committed recordings (espeak-ng, flite and
   festival voices; clean and noisy);
4. the human Speech Commands words (``../shared/datasets/speech-commands-sample``, when present):
   answers understood (yes/no/left/right; "right" may be a yes) and non-answers heard as yes/no;
5. intent accuracy per engine and voice: every answer phrase of :mod:`speech.recordings`
   synthesised now in every espeak-ng voice (``--no-voices`` skips it);
6. the tuning and the held-out parts (:mod:`speech.corpora`), per engine and per voice family:
   real people split by speaker (Speech Commands dev and sample), synthetic voices by family
   (espeak-ng and flite tuned on, festival held out), each also decoded by the engine's untuned
   free-vocabulary pass for comparison (``--no-baseline`` skips that): answers understood, and
   non-answers taken as yes/no and as any answer.

Latency excludes the listener's end-of-utterance wait (``end_silence_s``, 0.7 s by default): that
is a policy, not computation. Every clip is decoded against the grammar of the question it answers.

    .venv/bin/python bench/bench_speech.py [--vosk-model DIR] [--engines vosk,pocketsphinx] [--no-voices]
"""

from __future__ import annotations

import argparse
import asyncio
import csv
import statistics
import sys
import time
from pathlib import Path

import numpy as np

from agent.disambiguation.channel import Question
from agent.disambiguation.intents import expected_phrases, understand
from speech import corpora, recordings
from speech.recognizers import make_recognizer
from speech.recognizers.base import CHUNK_SAMPLES, SpeechToText
from speech.wav import SAMPLE_RATE_HZ, read_wav

ROOT = Path(__file__).resolve().parents[1]

DEFAULT_VOSK = ROOT.parent / "shared" / "models" / "vosk-model-small-en-us-0.15"
DATASETS = ROOT.parent / "shared" / "datasets"
COMMANDS = DATASETS / "speech-commands-sample"
ANSWER_INTENTS = ("yes", "no", "other", "left", "right")
ANSWER_WORDS = ("yes", "no", "left", "right")
NON_ANSWER_WORDS = ("go", "on", "off", "up", "down", "stop", "bed", "bird", "wow", "tree")
Q = Question("Is the banana to the left of the bowl?", "banana", ("banana_1",), ("banana_1", "banana_2"),
             "left_of", "bowl")
LATENCY_GOAL_S = 0.3
#: espeak-ng voices left out when pocketsphinx's front-end settings were tuned (held-out figures).
POCKETSPHINX_HELD_OUT = ("en-029", "en-gb-x-rp")
TICK_S = 0.005


def manifest() -> list[dict[str, str]]:
    with open(ROOT / "recordings" / "manifest.csv", encoding="utf-8") as handle:
        return list(csv.DictReader(handle))


def make(engine: str, vosk_model: Path) -> SpeechToText:
    return make_recognizer(engine, vosk_model if engine == "vosk" else None)


def make_free(engine: str, vosk_model: Path) -> SpeechToText:
    """The engine decoding with its whole vocabulary and nothing tuned (the comparison)."""
    if engine == "vosk":
        from speech.recognizers.vosk_engine import VoskRecognizer

        return VoskRecognizer(vosk_model, free_vocabulary=True)
    from speech.recognizers.pocketsphinx_engine import PocketSphinxRecognizer

    return PocketSphinxRecognizer(free_vocabulary=True)


def part_clips() -> list[corpora.Clip]:
    """Real people (both data sets) and the committed clean synthetic clips, each in its part."""
    return corpora.people_clips(DATASETS) + [c for c in corpora.recorded_clips(ROOT / "recordings")
                                             if c.family != "noise"]


async def part_figures(stt: SpeechToText, clips: list[corpora.Clip]) -> dict[tuple[str, str], list[int]]:
    """(family, part) → [answers right, answers, non-answers as yes/no, as any answer, non-answers]."""
    out: dict[tuple[str, str], list[int]] = {}
    for clip in clips:
        intent = understand((await stt.transcribe(read_wav(clip.path), expected_phrases(Q))).text, Q).intent
        row = out.setdefault((clip.family, clip.part), [0, 0, 0, 0, 0])
        if clip.is_answer:
            row[0] += intent in clip.expected
            row[1] += 1
        else:
            row[2] += intent in ("yes", "no")
            row[3] += intent in ANSWER_INTENTS
            row[4] += 1
    return out


def part_rows(label: str, figures: dict[tuple[str, str], list[int]]) -> list[list[str]]:
    rows = []
    for (family, part), (ok, n, yes_no, any_answer, non) in sorted(figures.items(), key=lambda kv: (kv[0][1], kv[0][0])):
        rows.append([label, family, part, f"{ok}/{n} ({ok / n:.1%})" if n else "-",
                     f"{yes_no}/{non} ({yes_no / non:.1%})" if non else "-", f"{any_answer}/{non}" if non else "-"])
    return rows


async def rtf(stt: SpeechToText, clips: list[np.ndarray]) -> float:
    audio_s = sum(len(c) for c in clips) / SAMPLE_RATE_HZ
    began = time.perf_counter()
    for clip in clips:
        await stt.transcribe(clip, expected_phrases(Q))
    return (time.perf_counter() - began) / audio_s


async def latency(stt: SpeechToText, clip: np.ndarray) -> float:
    """Seconds from the last chunk of a streamed clip to its understood intent."""
    stream = await stt.open_stream(expected_phrases(Q))
    last = (len(clip) - 1) // CHUNK_SAMPLES * CHUNK_SAMPLES
    for start in range(0, last, CHUNK_SAMPLES):
        await stream.feed(clip[start:start + CHUNK_SAMPLES])
    began = time.perf_counter()
    await stream.feed(clip[last:])
    understand((await stream.finish()).text, Q)
    return time.perf_counter() - began


async def loop_lag(stt: SpeechToText, clip: np.ndarray) -> tuple[float, int]:
    """Worst overshoot of a 5 ms sleep while ``clip`` is decoded, and the ticks that ran."""
    worst, ticks = 0.0, 0
    loop = asyncio.get_running_loop()

    async def ticker() -> None:
        nonlocal worst, ticks
        while True:
            before = loop.time()
            await asyncio.sleep(TICK_S)
            worst = max(worst, loop.time() - before - TICK_S)
            ticks += 1

    task = asyncio.create_task(ticker(), name="ticker")
    await asyncio.sleep(0)
    await stt.transcribe(clip, expected_phrases(Q))
    task.cancel()
    return worst, ticks


async def intents_of(stt: SpeechToText, clips: list[np.ndarray]) -> list[str]:
    return [understand((await stt.transcribe(c, expected_phrases(Q))).text, Q).intent for c in clips]


async def voice_clips() -> list[tuple[str, str, str, np.ndarray]]:
    """(voice, text, intent, audio) for every phrase in every voice of the recordings script."""
    from speech.tts import Pyttsx3Speaker

    out = []
    for voice, rate in recordings.VOICES:
        speaker = Pyttsx3Speaker(voice, rate)
        try:
            for text, intent in recordings.PHRASES:
                out.append((f"{voice} {rate}", text, intent, recordings.pad((await speaker.synthesize(text)).audio)))
        finally:
            await speaker.close()
    return out


def table(header: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines)


async def main_async(args: argparse.Namespace) -> int:
    engines = [e for e in args.engines.split(",") if e]
    rows = manifest()
    rec = {r["file"]: read_wav(ROOT / "recordings" / r["file"]) for r in rows}
    clean = [r for r in rows if r["condition"] == "clean"]
    long_clip = np.concatenate([rec[r["file"]] for r in clean[:6]])
    long_clip = long_clip[: int(10 * SAMPLE_RATE_HZ)]
    voices = await voice_clips() if args.voices else []
    human = [(w, read_wav(f)) for w in (*ANSWER_WORDS, *NON_ANSWER_WORDS)
             for f in sorted((COMMANDS / w).glob("*.wav"))] if COMMANDS.is_dir() else []

    speed_rows, acc_rows, voice_acc, split_rows = [], [], {}, []
    split = part_clips() if args.parts else []
    rec_voice: dict[tuple[str, str], dict[str, list[int]]] = {}
    human_rows = []
    people_lat: list[list[str]] = []
    for engine in engines:
        stt = make(engine, args.vosk_model)
        try:
            await stt.load()  # type: ignore[attr-defined]
            await stt.transcribe(rec[clean[0]["file"]], expected_phrases(Q))  # warm up
            factor = await rtf(stt, [rec[r["file"]] for r in clean])
            lat = [await latency(stt, rec[r["file"]]) for r in clean]
            worst, ticks = await loop_lag(stt, long_clip)
            speed_rows.append([engine, f"{factor:.3f}", f"{statistics.median(lat) * 1000:.0f}",
                               f"{max(lat) * 1000:.0f}", "yes" if max(lat) < LATENCY_GOAL_S else "NO",
                               f"{worst * 1000:.1f}", str(ticks)])
            for label, conds in (("clean", ("clean",)), ("noisy", ("noisy",)), ("silence+noise", ("silence", "noise"))):
                sel = [r for r in rows if r["condition"] in conds]
                got = await intents_of(stt, [rec[r["file"]] for r in sel])
                ok = sum(g == r["intent"] for g, r in zip(got, sel))
                acc_rows.append([engine, label, f"{ok}/{len(sel)}", f"{ok / len(sel):.0%}"])
                if label != "silence+noise":
                    for r, g in zip(sel, got):
                        hit = rec_voice.setdefault((r["voice"], label), {}).setdefault(engine, [0, 0])
                        hit[0] += g == r["intent"]
                        hit[1] += 1
            if human:
                got = await intents_of(stt, [a for _, a in human])
                answers = [(w, g) for (w, _), g in zip(human, got) if w in ANSWER_WORDS]
                ok = sum(g == w or (w == "right" and g == "yes") for w, g in answers)
                false = [w for (w, _), g in zip(human, got) if w in NON_ANSWER_WORDS and g in ("yes", "no")]
                human_rows.append([engine, f"{ok}/{len(answers)}", f"{len(false)}/{len(human) - len(answers)}",
                                   ", ".join(false) or "-"])
            if split:
                split_rows += part_rows(f"{engine}, as shipped", await part_figures(stt, split))
                people = [read_wav(c.path) for c in split if c.family == "people" and c.part == corpora.HELD_OUT
                          and c.is_answer]
                if people:
                    lat = sorted([await latency(stt, a) for a in people])
                    people_lat.append([engine, str(len(lat)), f"{statistics.median(lat) * 1000:.0f}",
                                       f"{lat[int(0.9 * (len(lat) - 1))] * 1000:.0f}", f"{lat[-1] * 1000:.0f}"])
            if voices:
                got = await intents_of(stt, [v[3] for v in voices])
                for (voice, _, intent, _), g in zip(voices, got):
                    hit = voice_acc.setdefault(voice, {}).setdefault(engine, [0, 0])
                    hit[0] += g == intent
                    hit[1] += 1
        finally:
            await stt.close()
        if split and engine == "vosk":  # the second opinion's share of the figures
            alone = make_recognizer("vosk", args.vosk_model, second_opinion=False)
            try:
                split_rows += part_rows("vosk, without the second opinion", await part_figures(alone, split))
            finally:
                await alone.close()
        if split and args.baseline:
            free = make_free(engine, args.vosk_model)
            try:
                split_rows += part_rows(f"{engine}, untuned free decoding", await part_figures(free, split))
            finally:
                await free.close()

    print("## Speed (committed clean recordings, grammar of a left_of question)\n")
    print(table(["engine", "real-time factor", "end-of-speech → intent median ms", "max ms",
                 f"under {LATENCY_GOAL_S} s", "worst loop lag ms (5 ms ticker, 10 s clip)", "ticks"], speed_rows))
    if people_lat:
        print("\n## End of speech → intent on real people's held-out answers (streamed in 0.1 s chunks)\n")
        print(table(["engine", "answers", "median ms", "p90 ms", "max ms"], people_lat))
    print("\n## Intent accuracy on recordings/\n")
    print(table(["engine", "condition", "correct", "accuracy"], acc_rows))
    print("\n## Intent accuracy per voice on recordings/ (committed clips)\n")
    body = []
    for (voice, label), per in sorted(rec_voice.items(), key=lambda kv: (kv[0][1], kv[0][0])):
        body.append([voice, label, *(f"{per[e][0]}/{per[e][1]}" for e in engines)])
    print(table(["voice", "condition", *engines], body))
    if human_rows:
        print("\n## Human words (Speech Commands sample)\n")
        print(table(["engine", "yes/no/left/right understood", "non-answers heard as yes/no", "which"], human_rows))
    if voices:
        print(f"\n## Intent accuracy per espeak-ng voice ({len(voices) // len(voice_acc)} phrases each, "
              "synthesised now)\n")
        body = []
        totals = {e: [0, 0] for e in engines}
        for voice, per in voice_acc.items():
            cells = []
            for e in engines:
                ok, n = per[e]
                totals[e][0] += ok
                totals[e][1] += n
                cells.append(f"{ok}/{n} ({ok / n:.0%})")
            body.append([voice, *cells])
        body.append(["all", *(f"{ok}/{n} ({ok / n:.0%})" for ok, n in totals.values())])
        print(table(["voice", *engines], body))
        print(f"\npocketsphinx's CMN_PRIOR and PHONE_INSERTION were tuned on the other voices; "
              f"{' and '.join(POCKETSPHINX_HELD_OUT)} are held out.")
    if split_rows:
        print("\n## Tuning and held-out parts (speech.corpora: people split by speaker, festival held out)\n")
        print(table(["engine", "voices", "part", "answers understood", "non-answers taken as yes/no",
                     "as any answer"], split_rows))
        print("\nEvery threshold, grammar, word list and front-end setting was chosen on the tuning part; "
              "the held-out figures are the ones to quote.")
    return 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--vosk-model", type=Path, default=DEFAULT_VOSK)
    parser.add_argument("--engines", default="vosk,pocketsphinx")
    parser.add_argument("--no-voices", dest="voices", action="store_false", help="skip the per-voice sweep")
    parser.add_argument("--no-parts", dest="parts", action="store_false",
                        help="skip the tuning/held-out figures (people and synthetic families)")
    parser.add_argument("--no-baseline", dest="baseline", action="store_false",
                        help="skip decoding the parts with the untuned free-vocabulary pass")
    args = parser.parse_args()
    if "vosk" in args.engines and not args.vosk_model.is_dir():
        print(f"bench_speech: no vosk model at {args.vosk_model} (use --vosk-model or --engines pocketsphinx)",
              file=sys.stderr)
        return 2
    return asyncio.run(main_async(args))


if __name__ == "__main__":
    sys.exit(main())
