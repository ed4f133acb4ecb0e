"""The ``clarify-bt`` command line: parses options, configures logging, maps errors to exit codes.

Only this module prints tracebacks-free one-line errors and calls ``sys.exit``; libraries log to
``logging.getLogger(__name__)`` and raise typed errors.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import os
import sys
from collections.abc import Sequence

from agent.commands import COMMAND_MODULES
from agent.commands.options import OneLineParser
from core.errors import EXIT_INTERNAL_ERROR, exit_status_of

log = logging.getLogger("clarify_bt")


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineParser(
        prog="clarify-bt",
        description="Learn a pick-and-place Behavior Tree from demonstrations and, when the scene is "
        "ambiguous, ask the person short yes/no questions instead of guessing.",
    )
    parser.add_argument("-v", "--verbose", action="count", default=0, help="more log output (-vv for debug)")
    parser.add_argument("--debug", action="store_true", help="show tracebacks of unexpected errors")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMAND_MODULES:
        try:
            module = importlib.import_module(f"agent.commands.{name}")
        except ModuleNotFoundError as exc:
            if exc.name == f"agent.commands.{name}":
                continue  # a command not built yet
            raise
        module.register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    os.environ.setdefault("HF_HUB_OFFLINE", "1")
    os.environ.setdefault("TRANSFORMERS_OFFLINE", "1")
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # a bad option (one line already printed, OneLineParser) or --help
        return exc.code if isinstance(exc.code, int) else 2
    level = logging.WARNING - 10 * min(args.verbose, 2)
    logging.basicConfig(level=level, format="%(levelname)s %(name)s: %(message)s", stream=sys.stderr)
    if not getattr(args, "handler", None):
        parser.print_help()
        return 2
    try:
        status = int(args.handler(args) or 0)
    except KeyboardInterrupt:
        print(f"clarify-bt {args.command}: interrupted", file=sys.stderr)
        status = 130
    except Exception as exc:  # noqa: BLE001 - the last line of defence: one line, not a traceback
        status = exit_status_of(exc)
        if status != EXIT_INTERNAL_ERROR:  # the contract: one line, however the message was made
            line = " ".join(str(exc).replace("\r", " ").split("\n"))
            print(f"clarify-bt {args.command}: {line[:600]}", file=sys.stderr)
        elif args.debug:
            raise
        else:
            print(f"clarify-bt {args.command}: internal error: {exc.__class__.__name__}: {exc} (rerun with --debug)",
                  file=sys.stderr)
    return status


if __name__ == "__main__":
    sys.exit(main())
