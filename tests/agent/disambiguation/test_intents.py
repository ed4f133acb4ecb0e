"""Answer understanding: the forms people and recognisers produce map to the right intent."""

from __future__ import annotations

import pytest

from agent.disambiguation.channel import Question
from agent.disambiguation.intents import INTENTS, understand

Q = Question("Is the banana to the left of the bowl?", "banana", ("banana_1",), ("banana_1", "banana_2"), "left_of", "bowl")
CLOSE_Q = Question("Is the banana close to the cup?", "banana", ("banana_1",), ("banana_1", "banana_2"), "close_to", "cup")


@pytest.mark.parametrize(
    "text, intent",
    [
        ("yes", "yes"), ("Yes.", "yes"), ("yeah", "yes"), ("yep", "yes"), ("correct", "yes"),
        ("that's right", "yes"), ("That’s right!", "yes"), ("right", "yes"), ("yes, that one", "yes"),
        ("no", "no"), ("nope", "no"), ("wrong", "no"), ("know", "no"), ("no, it isn't", "no"),
        ("no, the other one", "other"), ("the other one", "other"), ("no it's the other one", "other"),
        ("the left one", "left"), ("the one on the left", "left"), ("the one on the right", "right"),
        ("the right one", "right"), ("no, the left one", "left"),
        ("I don't know", "unknown"), ("i dont know", "unknown"), ("not sure", "unknown"),
        ("can you repeat", "repeat"), ("say that again", "repeat"), ("pardon?", "repeat"),
        ("", "none"), ("   ", "none"), ("blorp fnord", "unknown"), ("yes no", "unknown"),
    ],
)
def test_answers_after_a_question(text: str, intent: str) -> None:
    assert understand(text, Q).intent == intent


def test_bare_right_is_a_side_without_a_question_and_agreement_after_one() -> None:
    assert understand("right").intent == "right"
    assert understand("right", Q).intent == "yes"
    assert understand("that's right").intent == "yes"


def test_landmark_pick_carries_the_landmark() -> None:
    u = understand("the one near the cup", Q)
    assert u.choice.landmark == "cup"
    assert u.is_answer
    assert understand("no, the one next to the cup", Q).intent == "other"
    assert understand("the one near the cup", CLOSE_Q).intent == "yes"


def test_side_pick_carries_the_side_and_distance_hints() -> None:
    assert understand("the left one", Q).choice.side == "left"
    assert understand("the one closer to me", Q).choice.distance == "near"
    assert understand("yes the left one", Q).intent == "yes"


def test_i_dont_know_is_not_no_although_it_contains_know() -> None:
    assert understand("I don't know").intent == "unknown"
    assert understand("know").intent == "no"


def test_every_intent_is_in_the_contract_vocabulary() -> None:
    for text in ("yes", "no", "the other one", "left", "the right one", "hm", "repeat", "", "the one near the cup"):
        assert understand(text, Q).intent in INTENTS


@pytest.mark.parametrize("text", ["not that one", "that's not right", "no, not correct", "not this one"])
def test_negated_agreement_is_no(text: str) -> None:
    assert understand(text, Q).intent == "no"


@pytest.mark.parametrize("text, intent", [
    ("that one on the left", "left"), ("that one on the right", "right"), ("this one on the left", "left"),
    ("yes that one on the left", "yes"), ("that one", "yes"),
    ("the not that one", "other"), ("not that one", "no"),
])
def test_recognisers_recombinations_keep_their_meaning(text: str, intent: str) -> None:
    # vosk compiles a grammar into a word bigram: "the one on the left" comes out "that one on the
    # left", "the other one" as "the not that one". A named side outweighs a bare "that one".
    assert understand(text, Q).intent == intent


def test_the_question_grammar_is_small_and_every_phrase_means_its_intent() -> None:
    from agent.disambiguation.intents import expected_phrases

    phrases = expected_phrases(Q)
    assert len(phrases) <= 30 and len(set(phrases)) == len(phrases)
    assert all(p == p.lower() and p.strip() == p for p in phrases)
    by_intent = {p: understand(p, Q).intent for p in phrases}
    for intent in ("yes", "no", "other", "left", "right", "unknown", "repeat"):
        assert intent in by_intent.values(), intent
    assert by_intent["i don't know"] == "unknown" and by_intent["no the other one"] == "other"
    assert "the one near the cup" in expected_phrases(CLOSE_Q)
    assert understand("the one near the cup", CLOSE_Q).intent == "yes"
    assert not any("cup" in p for p in expected_phrases(Q))
