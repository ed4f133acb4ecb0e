"""``clarify-bt say TEXT [-o out.wav] [--voice V] [--rate R]``: speak a sentence, or save it as a WAV."""

from __future__ import annotations

import argparse
import asyncio

from agent.commands import options
from core.errors import BadInputError
from core.inputs import check_output_file
from speech.errors import AudioError


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser("say", help="speak TEXT with espeak-ng (or write it to a WAV with -o)")
    parser.add_argument("text", metavar="TEXT")
    parser.add_argument("-o", "--output", metavar="WAV", help="write 16 kHz mono WAV here instead of playing")
    parser.add_argument("--voice", default=None, help="espeak-ng voice, e.g. en-us, en-gb-x-rp, en-us+f3")
    parser.add_argument("--rate", type=options.rate_wpm, default=None, help="words per minute (40..600, default 160)")
    parser.set_defaults(handler=run)


async def _say(args: argparse.Namespace) -> float:
    from speech.tts import Pyttsx3Speaker

    speaker = Pyttsx3Speaker(args.voice, args.rate)
    try:
        if args.output:
            return (await speaker.save(args.text, args.output)).duration_s
        return await speaker.speak(args.text)
    finally:
        await speaker.close()


def run(args: argparse.Namespace) -> int:
    if not args.text.strip():
        raise BadInputError("nothing to say: TEXT is empty")
    if len(args.text) > 2000:
        raise BadInputError(f"TEXT has {len(args.text)} characters; say at most 2000 at a time")
    if args.output is not None:
        check_output_file(args.output, "WAV")
    try:
        seconds = asyncio.run(_say(args))
    except AudioError as exc:
        raise BadInputError(f"{exc} (use -o out.wav to write a file instead)") from exc
    if args.output:
        print(f"wrote {args.output} ({seconds:.2f} s)")
    return 0
