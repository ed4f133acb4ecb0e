"""Every numeric option's range, in one place, checked while the command line is parsed.

Why here: a bad number found late costs a run or hangs it (``--tick-hz nan`` would hang the tick
loop, ``--seed -1`` crash numpy after the simulator has started, ``learn --eps nan`` cluster
nothing). Each option names its type below (``type=options.tick_hz``), so argparse refuses a bad
value before any work starts, with one line (:class:`OneLineParser`) and exit status 2; no command
checks a range again.

Ranges:

=====================  =========================================================
``--tick-hz``          [0.01, 50] ticks per second (50 Hz is plenty for pure logic; below
                       0.01 Hz one tick period, 100 s, outlasts a run: 1e-9 Hz simulated for ever)
timeouts (seconds)     finite, in (0, 3600]; a run's ``--duration`` in (0, 86400]
sensor rates (hertz)   finite, in (0, 100] (``ros sim --camera-hz``)
``--seed``             an integer in [0, 2**32)
probabilities          finite, in [0, 1) (``--user-noise``: [0, 0.5))
counts                 integers >= 1 with a per-option ceiling (``ros sim --camera-frames``: >= 0)
``--eps`` (metres)     finite, in (0, 1]
``--rate`` (wpm)       integers in [40, 600]
``--window-size``      ``WIDTHxHEIGHT``, each in [160, 4096] pixels
=====================  =========================================================
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Callable
from typing import Any, NoReturn, TypeVar

from agent.disambiguation.models import RELATION_KINDS
from core.inputs import excerpt

MIN_TICK_HZ = 0.01
MAX_TICK_HZ = 50.0
MAX_TIMEOUT_S = 3600.0
MAX_SEED = 2**32

N = TypeVar("N", int, float)


class OneLineParser(argparse.ArgumentParser):
    """argparse, but a bad option is one line on stderr (``clarify-bt run: argument --seed: …``), exit 2."""

    def error(self, message: str) -> NoReturn:
        first = " ".join(message.split())
        sys.stderr.write(f"{self.prog}: {first} (see {self.prog} --help)\n")
        sys.exit(2)


def _float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {excerpt(text)}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {excerpt(text)}")
    return value


def _int(text: str) -> int:
    try:
        return int(text, 10)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer, got {excerpt(text)}") from None


def _number_text(value: float) -> str:
    return str(value) if isinstance(value, int) else f"{value:g}"


def _in_range(number: Callable[[str], N], what: str, low: N, high: N, *, name: str, open_low: bool = False,
              open_high: bool = False, unit: str = "", high_text: str = "") -> Callable[[str], N]:
    """The parser of an option whose value is a ``number`` in an interval (written as in the table above).

    Why one factory: each option differs only in its interval and its words, so the check and the
    message are written once (``expected seconds in (0, 3600], got '0'``).
    """
    interval = (f"{'(' if open_low else '['}{_number_text(low)}, {high_text or _number_text(high)}"
                f"{')' if open_high else ']'}{unit}")

    def parse(text: str) -> N:
        value = number(text)
        above = value > low if open_low else value >= low
        below = value < high if open_high else value <= high
        if not (above and below):
            raise argparse.ArgumentTypeError(f"expected {what} in {interval}, got {excerpt(text)}")
        return value

    parse.__name__ = name
    parse.__doc__ = f"{what} in {interval}"
    return parse


tick_hz = _in_range(_float, "ticks per second", MIN_TICK_HZ, MAX_TICK_HZ, name="tick_hz")
seconds = _in_range(_float, "seconds", 0.0, MAX_TIMEOUT_S, name="seconds", open_low=True)
#: A rate of a sensor or a loop, in hertz.
rate_hz = _in_range(_float, "a rate", 0.0, 100.0, name="rate_hz", open_low=True, unit=" Hz")
#: A run's length: up to a day.
duration_s = _in_range(_float, "seconds", 0.0, 86400.0, name="duration_s", open_low=True)
seed = _in_range(_int, "a seed", 0, MAX_SEED, name="seed", open_high=True, high_text="2**32")
fraction = _in_range(_float, "a number", 0.0, 1.0, name="fraction")
eps_m = _in_range(_float, "metres", 0.0, 1.0, name="eps_m", open_low=True)
rate_wpm = _in_range(_int, "words per minute", 40, 600, name="rate_wpm")


def probability_below(limit: float) -> Callable[[str], float]:
    """A probability in [0, limit)."""
    return _in_range(_float, "a probability", 0.0, limit, name="probability", open_high=True)


def count(maximum: int, minimum: int = 1) -> Callable[[str], int]:
    """An integer in [minimum, maximum] (by default at least 1)."""
    return _in_range(_int, "a count", minimum, maximum, name="count")


MIN_WINDOW_PX, MAX_WINDOW_PX = 160, 4096


def window_size(text: str) -> tuple[int, int]:
    """``WIDTHxHEIGHT`` in pixels, each in [160, 4096] (``640x480``)."""
    parts = text.lower().split("x")
    side = _in_range(_int, "pixels", MIN_WINDOW_PX, MAX_WINDOW_PX, name="pixels")
    if len(parts) != 2:
        raise argparse.ArgumentTypeError(f"expected WIDTHxHEIGHT in pixels (640x480), got {excerpt(text)}")
    width, height = side(parts[0].strip()), side(parts[1].strip())
    return width, height


# -- the dialogue's options, shared by every command that runs a tree ------------------------------

#: The most times one question may be asked (``--tries``).
MAX_TRIES = 10
#: The parsers of those options, made once so every command shares them.
user_noise = probability_below(0.5)
risk = probability_below(0.5)
tries = count(MAX_TRIES)


def add_dialogue_options(parser: argparse.ArgumentParser) -> None:
    """``--relations``, ``--risk``, ``--tries`` and ``--user-noise``: how the dialogue asks and when it acts.

    Why one definition: ``run``, ``demo`` and ``ros agent`` run the same dialogue, so they take the
    same options with the same ranges and words (:func:`dialogue_settings` reads them back).
    """
    parser.add_argument("--user-noise", type=user_noise, default=None, metavar="P",
                        help="answer noise, both sides: the simulated person (sim, sim-voice) flips each answer "
                             "with probability P and the dialogue assumes max(P, 0.1) wrong; for a person "
                             "(text, voice, ros, --answers) the dialogue assumes P wrong instead of the channel's "
                             "assumed figure (3%% typed, 6%% spoken; README, Answers as people give them)")
    parser.add_argument("--tries", type=tries, default=3, metavar="N",
                        help="times one question is asked while the answers stay unclear (silence, \"I don't "
                             "know\", words that are no answer) before the robot gives up without moving (default 3)")
    parser.add_argument("--relations", choices=RELATION_KINDS, default="analytic",
                        help="relation models for the questions: analytic, or learned (the shipped networks, the paper's RPN and RIN)")
    parser.add_argument("--risk", type=risk, default=0.001, metavar="P",
                        help="the dialogue acts once the chance it has the wrong one is at most P (default 0.001)")


def dialogue_settings(args: argparse.Namespace, *, channel: str, spoken: bool = False) -> dict[str, Any]:
    """The :class:`agent.runtime.RuntimeSettings` fields the dialogue options set (keyword arguments).

    ``channel`` is the user kind (``"answers"`` for a replayed file, ``spoken`` when it holds WAVs): the
    answer error rate the dialogue assumes for it is :func:`agent.users.factory.assumed_error_rate`'s.
    """
    from agent.users.factory import assumed_error_rate

    error_rate = assumed_error_rate(channel, args.user_noise, spoken=spoken)
    return {"answer_error_rate": error_rate, "risk": args.risk, "relations": args.relations,
            "max_unclear": args.tries - 1}
