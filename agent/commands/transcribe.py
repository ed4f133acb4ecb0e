"""``clarify-bt transcribe WAV... [--engine vosk|pocketsphinx] [--vosk-model DIR] [--whisper-model DIR]
[--no-second-opinion] [--json]``.

Loads the recogniser once, decodes each file against the answer grammar (and, where the engine has
one, a free-vocabulary pass), and understands it with :func:`agent.disambiguation.intents.understand` (the one
place answers are understood). ``--json`` prints one object per file per line:
``{"file", "text", "intent", "confidence"}`` plus ``engine`` and ``model`` (who decided),
``decided_by`` (the pass whose reading was taken: ``grammar``, ``free``, ``whisper`` (the engine's second
opinion, :mod:`speech.recognizers.second_opinion`), ``whisper-veto`` when that second opinion dropped the
engine's one-word answer, or null when nothing was taken), ``rejected`` (speech was heard but no answer in it) and ``alternatives`` (every pass's
n-best: ``{"text", "confidence", "pass", "answer"}``), so a user can see why an answer was not
taken. A bad WAV, or one longer than :data:`MAX_TRANSCRIBE_S`, stops with one line and exit status 2
before anything is decoded (its header says so).
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os

from speech.recognizers.factory import ENGINES

#: The longest file transcribed (seconds): a file is decoded whole, and ten minutes of 16 kHz audio
#: already take a recogniser minutes.
MAX_TRANSCRIBE_S = 600.0


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser("transcribe", help="recognise spoken answers in WAV files")
    parser.add_argument("wavs", metavar="WAV", nargs="+")
    parser.add_argument("--engine", choices=ENGINES, default="auto",
                        help="auto: vosk when its model is found, else pocketsphinx")
    parser.add_argument("--vosk-model", metavar="DIR", default=None,
                        help="vosk model folder (else $CLARIFY_BT_VOSK_MODEL, else ~/.cache/vosk/)")
    parser.add_argument("--whisper-model", metavar="DIR", default=None,
                        help="CTranslate2 Whisper folder for vosk's second opinion (else $CLARIFY_BT_WHISPER_MODEL, "
                             "else the installed Whisper base)")
    parser.add_argument("--no-second-opinion", dest="second_opinion", action="store_false",
                        help="vosk decides alone: Whisper is not asked when vosk takes no answer")
    parser.add_argument("--json", action="store_true", help="one JSON object per file per line")
    parser.set_defaults(handler=run)


async def _transcribe(args: argparse.Namespace, audios: list) -> list[dict]:
    from agent.disambiguation.intents import understand
    from agent.users.decoding import expected_phrases_default
    from speech.recognizers import make_recognizer

    stt = make_recognizer(args.engine, args.vosk_model, args.whisper_model, args.second_opinion)
    rows = []
    try:
        for path, audio in audios:
            recognition = await stt.transcribe(audio, expected_phrases_default())
            rows.append({"file": path, "text": recognition.text, "intent": understand(recognition.text).intent,
                         "confidence": round(recognition.confidence, 3),
                         "engine": recognition.engine, "model": recognition.model,
                         "decided_by": recognition.decided_by or None, "rejected": recognition.rejected,
                         "alternatives": [{"text": h.text, "confidence": round(h.confidence, 3), "pass": h.source,
                                           "answer": h.answer} for h in recognition.alternatives]})
    finally:
        await stt.close()
    return rows


def run(args: argparse.Namespace) -> int:
    from speech.recognizers.base import how_decided
    from speech.wav import read_wav, read_wav_info

    for path in args.wavs:  # every header first: a bad or long last file costs no decoding of the others
        read_wav_info(os.fspath(path), header_only=True, max_duration_s=MAX_TRANSCRIBE_S)
    audios = [(path, read_wav(os.fspath(path), MAX_TRANSCRIBE_S)) for path in args.wavs]
    rows = asyncio.run(_transcribe(args, audios))
    for row in rows:
        if args.json:
            print(json.dumps(row), flush=True)
        else:
            how = f"{row['engine']} {row['model']}" + how_decided(row["decided_by"] or "")
            print(f"{row['file']}: {row['text']!r} -> {row['intent']} ({row['confidence']:.2f}; {how})", flush=True)
    return 0
