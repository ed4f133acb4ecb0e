"""``clarify-bt fetch-model [NAME] [--url URL] [--dest DIR] [--force] [--sha256 HEX]``.

Downloads the official vosk model zip (default ``vosk-model-small-en-us-0.15``, 41 MB), checks it
and unpacks it into ``~/.cache/vosk/`` where ``transcribe`` and ``run`` look for it. The address can
be replaced by ``--url`` or ``$CLARIFY_BT_VOSK_MODEL_URL`` (a mirror, or a test server). A bad
download or zip stops with one line and exit status 2; nothing half-unpacked is left behind.
"""

from __future__ import annotations

import argparse
import sys

from speech.recognizers.factory import VOSK_MODEL_NAME


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser("fetch-model", help="download the vosk speech model into ~/.cache/vosk")
    parser.add_argument("name", nargs="?", default=VOSK_MODEL_NAME, metavar="NAME",
                        help=f"model name (default {VOSK_MODEL_NAME})")
    parser.add_argument("--url", default=None,
                        help="download from here instead (else $CLARIFY_BT_VOSK_MODEL_URL, else alphacephei.com)")
    parser.add_argument("--dest", metavar="DIR", default=None, help="unpack under DIR (default ~/.cache/vosk)")
    parser.add_argument("--force", action="store_true", help="download again even when the model is there")
    parser.add_argument("--sha256", metavar="HEX", default=None, help="expected SHA-256 of the zip")
    parser.set_defaults(handler=run)


class _Progress:
    """Whole-percent progress on stderr, only when it is a terminal."""

    def __init__(self) -> None:
        self._shown = -1
        self._tty = sys.stderr.isatty()

    def __call__(self, received: int, total: int | None) -> None:
        if not self._tty or not total:
            return
        percent = min(100, received * 100 // total)
        if percent != self._shown:
            self._shown = percent
            print(f"\r{received / 1e6:6.1f} of {total / 1e6:.1f} MB ({percent}%)", end="", file=sys.stderr,
                  flush=True)
            if percent == 100:
                print("", file=sys.stderr)


def run(args: argparse.Namespace) -> int:
    from speech.model_fetch import fetch_model

    result = fetch_model(args.name, dest=args.dest, url=args.url, force=args.force, sha256=args.sha256,
                         progress=_Progress())
    if result.downloaded:
        print(f"{result.path} ({result.size_bytes / 1e6:.1f} MB zip, sha256 {result.sha256})")
    else:
        print(f"{result.path} (already there; --force downloads it again)")
    return 0
