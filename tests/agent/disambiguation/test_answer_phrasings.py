"""Answers as people give them, in a scene laid out in the base frame: what each answer leaves
possible, and that the dialogue asks again rather than act on an answer that contradicts itself.

The scene is not the corpus's row: the candidates are scattered, the person stands at the side of
the table, and the phrasings are not the corpus's own.
"""

from __future__ import annotations

import asyncio

import numpy as np
import pytest

from agent.disambiguation.channel import Question
from agent.disambiguation.dialogue import DialogueManager, DisambiguationFailedError
from agent.disambiguation.evidence import Outcome, weigh
from agent.disambiguation.intents import understand
from agent.disambiguation.relations import SceneObject
from agent.users import simulated
from core.clock import SimClock

#: The person stands at the side of the table, looking along +y (base frame): their right is +x.
USER = (0.45, -1.0)


def obj(name: str, x: float, y: float) -> SceneObject:
    return SceneObject(name, name.rsplit("_", 1)[0], np.array([x, y, 0.0]))


def as_seen(objects: list[SceneObject]) -> list[str]:
    """Names from the person's left to their right: by x, as the person looks along +y."""
    return [o.name for o in sorted(objects, key=lambda o: float(o.position_m[0]))]


# Three cups, a little apart in depth, 15 cm apart across the person's view (so the order holds
# whether the person is taken to look at the table or at the robot).
CUPS = [obj("cup_1", 0.60, 0.0), obj("cup_2", 0.30, 0.05), obj("cup_3", 0.45, -0.05)]
LEFT, MIDDLE, RIGHT = as_seen(CUPS)
PAIR = [obj("pear_1", 0.55, 0.05), obj("pear_2", 0.35, -0.10)]
P_LEFT, P_RIGHT = as_seen(PAIR)


def ask(about: list[str], candidates: list[SceneObject], text: str = "Is it the cup nearest the box?",
        names_said: bool = False) -> Question:
    return Question(text, candidates[0].category, tuple(about), tuple(c.name for c in candidates), "close_to",
                    "box", names_said)


def outcome(answer: str, question: Question, candidates: list[SceneObject]) -> set[str] | str:
    ev = weigh(understand(answer, question), question, candidates, USER)
    return set(ev.possible) if ev.outcome is Outcome.POSSIBLE else ev.outcome.value


def test_the_layout_is_what_the_tests_assume() -> None:
    assert len({LEFT, MIDDLE, RIGHT}) == 3 and P_LEFT != P_RIGHT


@pytest.mark.parametrize("answer", [
    "definitely not the leftmost", "any of them except the left one",
    "I don't want the left one", "the cup that isn't on the left", "no. not the left one!",
])
def test_a_negated_side_excludes_that_side_only(answer: str) -> None:
    assert outcome(answer, ask([LEFT], CUPS), CUPS) == {MIDDLE, RIGHT}
    assert outcome(answer.replace("left", "right"), ask([RIGHT], CUPS), CUPS) == {LEFT, MIDDLE}


@pytest.mark.parametrize("answer", ["not the left one", "anything but the left one", "the one that is not on the left",
                                    "left? nope"])
def test_negation_scope_in_a_persons_own_words_on_another_scene(answer: str) -> None:
    assert outcome(answer, ask([P_LEFT], PAIR), PAIR) == {P_RIGHT}
    assert outcome(answer, ask([LEFT], CUPS), CUPS) == {MIDDLE, RIGHT}


@pytest.mark.parametrize("answer", ["yeah, the one on the right", "sure, the rightmost", "nope, the left one",
                                    "no it's the one on the left", "yes. no.", "correct, the other one"])
def test_an_answer_that_contradicts_itself_is_asked_again(answer: str) -> None:
    assert outcome(answer, ask([P_LEFT], PAIR), PAIR) == "ask_again"


@pytest.mark.parametrize("answer, meant", [
    ("the right one - wait, no, the left one", "left"), ("yes... hang on, no", "other"),
    ("no, oops, yes", "about"), ("the left one, or rather the one on the right", "right"),
])
def test_after_a_self_correction_the_last_word_stands(answer: str, meant: str) -> None:
    want = {"left": {P_LEFT}, "right": {P_RIGHT}, "about": {P_LEFT}, "other": {P_RIGHT}}[meant]
    assert outcome(answer, ask([P_LEFT], PAIR), PAIR) == want


@pytest.mark.parametrize("answer, yes", [
    ("I reckon so", True), ("looks like it", True), ("you bet", True), ("that would be it", True),
    ("I doubt it", False), ("I don't believe so", False), ("certainly not", False), ("not likely", False),
    ("doesn't look like it", False), ("I'd say so", True),
])
def test_hedges_and_indirect_answers_count_as_yes_or_no(answer: str, yes: bool) -> None:
    assert outcome(answer, ask([P_LEFT], PAIR), PAIR) == ({P_LEFT} if yes else {P_RIGHT})


@pytest.mark.parametrize("answer, pick", [
    ("the one in the middle please", "middle"), ("the second from my left", "middle"),
    ("third from the left", "right"), ("the first one on the right", "right"), ("the last one on the left", "left"),
    ("the centre one", "middle"),
])
def test_ordinal_picks_count_from_the_side_said(answer: str, pick: str) -> None:
    want = {"left": LEFT, "middle": MIDDLE, "right": RIGHT}[pick]
    assert outcome(answer, ask([LEFT], CUPS), CUPS) == {want}


def test_a_middle_of_an_even_row_or_a_side_of_two_side_by_side_names_no_one() -> None:
    four = [*CUPS, obj("cup_4", 0.20, -0.15)]
    assert outcome("the middle one", ask(["cup_1"], four), four) == "ask_again"
    close = [obj("pear_1", 0.45, 0.0), obj("pear_2", 0.46, 0.0)]  # 1 cm apart across the person's view
    assert outcome("the left one", ask(["pear_1"], close), close) == "ask_again"


def test_a_name_is_a_pick_only_once_the_robot_has_said_the_names() -> None:
    said = ask([LEFT], CUPS, names_said=True)
    assert outcome("cup number three", said, CUPS) == {"cup_3"}
    assert outcome("not cup two", said, CUPS) == {"cup_1", "cup_3"}
    assert outcome("cup three", ask([LEFT], CUPS), CUPS) == "ask_again"
    assert outcome("cup seven", said, CUPS) == "ask_again"


def test_a_landmark_pick_names_the_candidate_nearest_that_landmark() -> None:
    box = obj("box", 0.62, 0.06)  # 6 cm from cup_1, 20 cm and more from the others
    q = Question("Is the cup to the left of the bowl?", "cup", (LEFT,), tuple(c.name for c in CUPS), "left_of", "bowl")
    ev = weigh(understand("no, the one by the box", q), q, CUPS, USER, others=[box])
    assert ev.outcome is Outcome.POSSIBLE and ev.possible == {"cup_1"}
    assert weigh(understand("the one by the lamp", q), q, CUPS, USER, others=[box]).outcome is Outcome.ASK_AGAIN


@pytest.mark.parametrize("phrase", simulated.YES_PHRASES)
def test_every_yes_the_simulated_person_says_is_a_yes(phrase: str) -> None:
    assert outcome(phrase, ask([P_LEFT], PAIR), PAIR) == {P_LEFT}
    assert outcome(phrase, ask([P_RIGHT], PAIR), PAIR) == {P_RIGHT}


@pytest.mark.parametrize("phrase", simulated.NO_PHRASES)
def test_every_no_the_simulated_person_says_is_a_no(phrase: str) -> None:
    assert outcome(phrase, ask([P_LEFT], PAIR), PAIR) == {P_RIGHT}
    assert outcome(phrase, ask([LEFT], CUPS), CUPS) == {MIDDLE, RIGHT}


class Scripted:
    def __init__(self, answers: list[str]) -> None:
        self.answers, self.asked, self.said = list(answers), [], []

    async def say(self, text: str) -> None:
        self.said.append(text)

    async def ask(self, question, listen_timeout_s):  # type: ignore[no-untyped-def]
        from agent.disambiguation.channel import ChannelClosedError, Heard

        self.asked.append(question)
        if not self.answers:
            raise ChannelClosedError("no more answers")
        return Heard(self.answers.pop(0))

    async def close(self) -> None:
        pass


def _round(answers: list[str]) -> tuple[DialogueManager, Scripted, str | None]:
    user = Scripted(answers)
    clock = SimClock()
    dm = DialogueManager(user, clock)

    async def main() -> str | None:
        try:
            return await clock.create_task(dm.disambiguate("pear", PAIR, [], USER), "dialogue")
        except DisambiguationFailedError:
            return None

    return dm, user, asyncio.run(main())


def test_the_dialogue_never_acts_on_a_contradiction_and_asks_again() -> None:
    first = _round(["yes"])[1].asked[0]
    about = first.about[0]
    contradiction = "yes, the one on the right" if about == P_LEFT else "yes, the one on the left"
    dm, user, chosen = _round([contradiction, contradiction, contradiction])
    assert chosen is None and len(user.asked) == 3  # asked again each time, then gave up without moving
    assert any("could not tell which one" in s for s in user.said)
    dm, user, chosen = _round([contradiction, "no"])
    assert chosen == ({P_LEFT, P_RIGHT} - {about}).pop()


def test_the_dialogue_acts_on_a_negated_pick_and_on_the_last_word_of_a_correction() -> None:
    assert _round(["not the left one"])[2] == P_RIGHT
    assert _round(["the right one, no wait, the left one"])[2] == P_LEFT
