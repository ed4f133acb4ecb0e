"""RunFigures: the question latency counts from the tick that found an ambiguity to the first
question handed to the person, once per ambiguity."""

from __future__ import annotations

import pytest

from agent.runtime import RunFigures


def test_only_the_first_question_after_an_ambiguity_is_timed() -> None:
    figures = RunFigures()
    figures.question_handed(1.0)  # no ambiguity found yet: nothing to time
    figures.ambiguity_found(10.0)
    figures.question_handed(10.25)
    figures.question_handed(11.0)  # a follow-up question of the same round
    assert figures.question_ready_ms == pytest.approx([250.0])
    figures.ambiguity_found(20.0)
    figures.question_handed(20.5)
    assert figures.question_ready_ms == pytest.approx([250.0, 500.0])
