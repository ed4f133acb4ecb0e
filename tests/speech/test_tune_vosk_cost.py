"""The vosk tuning rule's cost (:mod:`agent.tuning.vosk`): per population, its error rate against its goal.

Why a test: the cost decides every shipped vosk setting, and it is meant to weigh a population by
the goal the speech goals set it, not by how many clips it has; a population counted twice or by
clip count would silently choose other settings. The rows are vosk results as JSON, replayed
through the engine's own :func:`~speech.recognizers.vosk_decision.decide`.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any

from agent.tuning import vosk as tune_vosk
from speech.recognizers.vosk_decision import Grammar, VoskDecision

GRAMMAR = Grammar(entries=("yes", "no", "[unk]"), phrases=frozenset({"yes", "no"}), fillers=frozenset())


def _row(family: str, heard: str, expected: tuple[str, ...]) -> dict[str, Any]:
    """One clip as the tuning cache holds it: the grammar pass sure of ``heard``, no free pass."""
    return {"path": f"/{family}/{heard}-{expected}", "family": family, "expected": list(expected),
            "grammar": [{"alternatives": [{"text": heard, "confidence": 100.0}]}], "free": []}


def test_each_population_weighs_its_error_rate_against_its_goal() -> None:
    rows = [_row("people", "yes", ("yes",)), _row("people", "[unk]", ("no",)),  # one of two people's answers missed
            _row("flite", "no", ()), _row("flite", "[unk]", ()),  # one of two non-answers taken as "no"
            _row("espeak-ng", "yes", ("no",))]  # the one synthetic answer taken as another answer
    got = tune_vosk.figures(rows, GRAMMAR, VoskDecision())
    assert got["real people's answers"] == 2 and got["people answers"] == 2  # each counted once
    assert tune_vosk.cost(got) == (Fraction(1, 2) / Fraction(3, 100) + Fraction(1, 2) / Fraction(5, 1000)
                                   + Fraction(1, 1) / Fraction(5, 1000))


def test_a_population_does_not_weigh_more_for_having_more_clips() -> None:
    people = [_row("people", "yes", ("yes",)), _row("people", "[unk]", ("no",))]
    non_answers = [_row("flite", "no", ()), _row("flite", "[unk]", ())]
    once = tune_vosk.cost(tune_vosk.figures(people + non_answers, GRAMMAR, VoskDecision()))
    tenfold = tune_vosk.cost(tune_vosk.figures(people + 10 * non_answers, GRAMMAR, VoskDecision()))
    assert once == tenfold
    # ... and a missed real answer costs less than a non-answer taken at the same rate (3 % against 0.5 %)
    missed = tune_vosk.cost(tune_vosk.figures([_row("people", "[unk]", ("no",)), _row("people", "yes", ("yes",))],
                                              GRAMMAR, VoskDecision()))
    taken = tune_vosk.cost(tune_vosk.figures(non_answers, GRAMMAR, VoskDecision()))
    assert missed < taken
