"""The simulated person judges questions with their own eyes and answers in people's words."""

from __future__ import annotations

import asyncio
from pathlib import Path

import numpy as np
import pytest

from agent.disambiguation.channel import Question
from agent.users.answer_corpus import AnswerPhrasing, CorpusError, load_corpus
from agent.users.person import SimulatedPerson

CORPUS = Path(__file__).resolve().parents[2] / "data" / "answers_corpus"
YES = {"yeah, that's it"}
NO = {"nope", "no, i want the left one", "not the left apple"}
UNSURE = {"hmm, hard to say"}


class Table:
    """The table as the person sees it: named candidates and single landmarks, base-frame xy."""

    def __init__(self, user: tuple[float, float], objects: dict[str, tuple[float, float]]) -> None:
        self.user_xy_m = user
        self.table_centre_xy_m = (0.30, 0.0)
        self.objects = objects

    def locate(self, name: str) -> tuple[float, float] | None:
        return self.objects.get(name)

    def landmarks(self) -> dict[str, tuple[float, float]]:
        return {n: xy for n, xy in self.objects.items() if not n[-1].isdigit()}


def person(table: Table, meant: str, seed: int = 0) -> SimulatedPerson:
    rng = np.random.default_rng(seed)
    return SimulatedPerson(lambda name: name == meant, table, AnswerPhrasing(load_corpus(CORPUS), rng), rng)


def answers(p: SimulatedPerson, question: Question, n: int) -> list[str]:
    return [asyncio.run(p.ask(question, 8.0)).text.lower() for _ in range(n)]


def test_the_corpus_keeps_answers_whose_words_fit_any_table_and_drops_the_rest() -> None:
    corpus = load_corpus(CORPUS)
    texts = {a.text for a in corpus}
    # a landmark pick, a name said and a "repeat" say nothing a person could reuse here
    assert texts == {"yeah, that's it", "nope", "not the left banana", "no, I want the left one", "hmm, hard to say"}
    assert {a.text for a in corpus if a.positional} == {"not the left banana", "no, I want the left one"}
    with pytest.raises(CorpusError, match="no answer corpus"):
        load_corpus(CORPUS / "nowhere")
    with pytest.raises(CorpusError, match="no usable answers"):
        load_corpus(CORPUS.parent)  # the scenes there are YAML, but no answers


def test_a_negated_side_is_said_only_where_it_is_true() -> None:
    phrasing = AnswerPhrasing(load_corpus(CORPUS), np.random.default_rng(1))
    # asked about the left one of two, meaning the right one
    said = {phrasing.phrase(2, frozenset({0}), frozenset({1}), "apple") for _ in range(60)}
    assert said == {"nope", "not the left apple"}
    # asked about the right one, meaning the left one: never "not the left ..."
    said = {phrasing.phrase(2, frozenset({1}), frozenset({0}), "apple") for _ in range(60)}
    assert said == {"nope", "no, I want the left one"}
    # a plain no fits any number of candidates; "not the left one" only two
    assert {phrasing.phrase(4, frozenset({0}), frozenset({1, 2, 3}), "cup") for _ in range(30)} == {"nope"}
    assert phrasing.phrase(2, frozenset({0}), None, "cup") == "hmm, hard to say"


def test_the_person_says_yes_to_a_question_true_of_the_one_they_mean_whatever_the_robot_meant() -> None:
    # the person at the table's side, the cup straight ahead, the apples 10 cm to either side and
    # 22 cm nearer: both are in front of the cup, so the person who means apple_2 says yes to a
    # question the robot asked about apple_1
    table = Table((0.45, -1.0), {"apple_1": (0.35, -0.22), "apple_2": (0.55, -0.22), "cup": (0.45, 0.0)})
    q = Question("Is the apple in front of the cup?", "apple", ("apple_1",), ("apple_1", "apple_2"), "in_front_of", "cup")
    said = answers(person(table, "apple_2"), q, 20)
    assert set(said) <= YES | UNSURE and YES & set(said)


def test_the_person_hesitates_and_errs_near_a_boundary_and_never_far_from_it() -> None:
    q = Question("Is the apple to the left of the cup?", "apple", ("apple_1",), ("apple_1", "apple_2"), "left_of", "cup")
    # the person at (1.2, 0) has their left on the robot's -y side; apple_1 is meant
    far = Table((1.2, 0.0), {"apple_1": (0.45, -0.25), "apple_2": (0.45, 0.25), "cup": (0.45, 0.0)})
    said = answers(person(far, "apple_1"), q, 200)
    assert set(said) <= YES
    near = Table((1.2, 0.0), {"apple_1": (0.45, -0.0255), "apple_2": (0.45, 0.25), "cup": (0.45, 0.0)})
    said = answers(person(near, "apple_1"), q, 400)
    assert set(said) <= YES | NO | UNSURE
    unsure, wrong = sum(s in UNSURE for s in said), sum(s in NO for s in said)
    assert 20 <= unsure <= 120 and 5 <= wrong <= 60, (unsure, wrong)
    assert sum(s in YES for s in said) > 250


def test_the_person_kind_needs_a_corpus_and_a_table() -> None:
    from agent.users import UserSettings, channel_factory
    from core.clock import SimClock
    from core.errors import BadInputError

    make = channel_factory(UserSettings(kind="person", answer_corpus=str(CORPUS)))
    table = Table((1.2, 0.0), {"apple_1": (0.45, -0.25), "apple_2": (0.45, 0.25)})
    assert isinstance(make(lambda name: False, SimClock(), table), SimulatedPerson)
    with pytest.raises(BadInputError, match="simulated table"):
        make(lambda name: False, SimClock())
    with pytest.raises(BadInputError, match="no answer corpus"):
        channel_factory(UserSettings(kind="person", answer_corpus=str(CORPUS / "nowhere")))


def test_the_person_reads_the_robot_s_confirmations_too() -> None:
    from agent.users.person_view import Meaning, read_question

    left = Meaning("direction", side="left", landmark="bowl")
    assert read_question("So it is the banana to the left of the bowl, right?") == left
    assert read_question("I will use the banana to the left of the bowl. Is that right?") == left
    assert read_question("Let me check once more: the banana second from your left?") == Meaning("ordinal", rank=2)
