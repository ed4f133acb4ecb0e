"""Every numeric option's range, in one place, checked while the command line is parsed.

Why here: ``--tick-hz nan`` used to hang the tick loop, ``--seed -1`` crashed numpy after the
simulator had started, ``learn --eps nan`` clustered nothing. Each option now names its type
below (``type=options.tick_hz``), so argparse refuses a bad value before any work starts, with
one line (:class:`OneLineParser`) and exit status 2.

Ranges:

=====================  =========================================================
``--tick-hz``          [0.01, 50] ticks per second (50 Hz is plenty for pure logic; below
                       0.01 Hz one tick period, 100 s, outlasts a run: 1e-9 Hz simulated for ever)
timeouts (seconds)     finite, in (0, 3600]; a run's ``--duration`` in (0, 86400]
sensor rates (hertz)   finite, in (0, 100] (``ros sim --camera-hz``)
``--seed``             an integer in [0, 2**32)
probabilities          finite, in [0, 1) (``--user-noise``: [0, 0.5))
counts                 integers >= 1 with a per-option ceiling
``--eps`` (metres)     finite, in (0, 1]
``--rate`` (wpm)       integers in [40, 600]
=====================  =========================================================
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Callable
from typing import NoReturn

from core.inputs import excerpt

MIN_TICK_HZ = 0.01
MAX_TICK_HZ = 50.0
MAX_TIMEOUT_S = 3600.0
MAX_SEED = 2**32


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


def tick_hz(text: str) -> float:
    value = _float(text)
    if not MIN_TICK_HZ <= value <= MAX_TICK_HZ:
        raise argparse.ArgumentTypeError(
            f"expected ticks per second in [{MIN_TICK_HZ:g}, {MAX_TICK_HZ:g}], got {excerpt(text)}")
    return value


def seconds(text: str) -> float:
    value = _float(text)
    if not 0.0 < value <= MAX_TIMEOUT_S:
        raise argparse.ArgumentTypeError(f"expected seconds in (0, {MAX_TIMEOUT_S:g}], got {excerpt(text)}")
    return value


def rate_hz(text: str) -> float:
    """A rate of a sensor or a loop, in (0, 100] hertz."""
    value = _float(text)
    if not 0.0 < value <= 100.0:
        raise argparse.ArgumentTypeError(f"expected a rate in (0, 100] Hz, got {excerpt(text)}")
    return value


def duration_s(text: str) -> float:
    """A run's length, in (0, 1 day] seconds."""
    value = _float(text)
    if not 0.0 < value <= 86400.0:
        raise argparse.ArgumentTypeError(f"expected seconds in (0, 86400], got {excerpt(text)}")
    return value


def seed(text: str) -> int:
    value = _int(text)
    if not 0 <= value < MAX_SEED:
        raise argparse.ArgumentTypeError(f"expected a seed in [0, 2**32), got {excerpt(text)}")
    return value


def probability_below(limit: float) -> Callable[[str], float]:
    """A probability in [0, limit)."""

    def parse(text: str) -> float:
        value = _float(text)
        if not 0.0 <= value < limit:
            raise argparse.ArgumentTypeError(f"expected a probability in [0, {limit:g}), got {excerpt(text)}")
        return value

    parse.__name__ = "probability"
    return parse


def count(maximum: int) -> Callable[[str], int]:
    """An integer in [1, maximum]."""

    def parse(text: str) -> int:
        value = _int(text)
        if not 1 <= value <= maximum:
            raise argparse.ArgumentTypeError(f"expected a count in [1, {maximum}], got {excerpt(text)}")
        return value

    parse.__name__ = "count"
    return parse


def fraction(text: str) -> float:
    """A number in [0, 1]."""
    value = _float(text)
    if not 0.0 <= value <= 1.0:
        raise argparse.ArgumentTypeError(f"expected a number in [0, 1], got {excerpt(text)}")
    return value


def eps_m(text: str) -> float:
    value = _float(text)
    if not 0.0 < value <= 1.0:
        raise argparse.ArgumentTypeError(f"expected metres in (0, 1], got {excerpt(text)}")
    return value


def rate_wpm(text: str) -> int:
    value = _int(text)
    if not 40 <= value <= 600:
        raise argparse.ArgumentTypeError(f"expected words per minute in [40, 600], got {excerpt(text)}")
    return value
