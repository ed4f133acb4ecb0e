"""The ``clarify-bt`` command line: parses options, configures logging, maps errors to exit codes.

Only this module prints tracebacks-free one-line errors and calls ``sys.exit``; libraries log to
``logging.getLogger(__name__)`` and raise typed errors.
"""

from __future__ import annotations

import argparse
import asyncio
import importlib
import logging
import os
import signal
import sys
import threading
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from types import FrameType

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


#: Signals that end a command as Ctrl-C does: ``kill`` (SIGTERM), a closed terminal (SIGHUP).
ENDING_SIGNALS = (signal.SIGTERM, signal.SIGHUP)


@contextmanager
def _ending_signals_as_interrupt(received: list[int]) -> Iterator[None]:
    """While the command runs, SIGTERM and SIGHUP act as SIGINT, so the cleanup Ctrl-C gets runs for them too.

    Why SIGINT itself: every command already ends well on it (asyncio cancels its tasks, the ``finally``
    blocks remove staging and temporary folders, atomic writes keep the earlier file), while the default
    action of SIGTERM and SIGHUP kills the process where it stands. ``received`` gets the signal's number,
    for the exit status (128 + N).
    """
    if threading.current_thread() is not threading.main_thread():  # signal handlers belong to the main thread
        yield
        return

    def forward(signum: int, frame: FrameType | None) -> None:
        received.append(signum)
        on_interrupt = signal.getsignal(signal.SIGINT)
        if callable(on_interrupt):  # Python's default_int_handler, or asyncio's (it cancels the main task)
            on_interrupt(signal.SIGINT, frame)
            return
        # SIGINT ignored (a background job): end all the same. Inside a running event loop the interrupt is
        # raised from a callback of the loop, between its steps: raised here, at whatever bytecode the loop's
        # own machinery was running, it can leave the loop's state half changed and its shutdown waiting.
        try:
            loop = asyncio.get_running_loop()
        except RuntimeError:
            raise KeyboardInterrupt from None
        loop.call_soon_threadsafe(_interrupt)

    previous: dict[signal.Signals, Callable[[int, FrameType | None], object] | int | None] = {}
    for ending in ENDING_SIGNALS:
        previous[ending] = signal.signal(ending, forward)
    try:
        yield
    finally:
        for ending, handler in previous.items():
            signal.signal(ending, handler if handler is not None else signal.SIG_DFL)


def _interrupt() -> None:
    raise KeyboardInterrupt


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
    received: list[int] = []
    try:
        with _ending_signals_as_interrupt(received):
            status = int(args.handler(args) or 0)
    except KeyboardInterrupt:
        number = received[0] if received else int(signal.SIGINT)
        how = "interrupted" if number == signal.SIGINT else f"ended by {signal.Signals(number).name}"
        try:
            print(f"clarify-bt {args.command}: {how}", file=sys.stderr)
        except OSError:  # SIGHUP: the terminal may be gone
            pass
        status = 128 + number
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
