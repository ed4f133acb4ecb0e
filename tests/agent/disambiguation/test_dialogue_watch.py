"""A round that watches its candidates: it never acts on evidence about a set that changed.

The dialogue is given ``watch`` (what the candidates are now, as a frame registry's tracks) and
``commit`` (act on the choice). Its belief is about track identities; it never resolves — on a
"yes" or by elimination — while a candidate is unseen, and when the candidates change for real
(a new one, one gone for good, a rename) it asks again from the current ones.
"""

from __future__ import annotations

import asyncio

import numpy as np
import pytest

from agent.disambiguation.channel import Heard, Question, Transcript
from agent.disambiguation.dialogue import DialogueManager, DisambiguationFailedError, SceneObject
from core.clock import SimClock

USER = (1.2, 0.0)
OTHERS = [SceneObject("bowl", "bowl", np.array([0.58, 0.28, 0.0]), instance_id=9)]


def banana(k: int, x: float, y: float, name: str | None = None) -> SceneObject:
    return SceneObject(name or f"banana_{k}", "banana", np.array([x, y, 0.0]), instance_id=k)


A, B, C = banana(1, 0.35, -0.25), banana(2, 0.50, -0.02), banana(3, 0.40, 0.20)


class Table:
    """The candidates in view (a registry's present tracks), changed by the test as the round goes."""

    def __init__(self, *candidates: SceneObject) -> None:
        self.in_view = list(candidates)
        self.committed: list[tuple[float, int | None]] = []

    def watch(self) -> tuple[list[SceneObject], list[SceneObject]]:
        return list(self.in_view), list(OTHERS)


class Person:
    """Answers truthfully about the track it means (by identity), after ``think_s``; ``on_ask``
    lets the test change the table at the worst moment: while the person thinks."""

    def __init__(self, clock: SimClock, meant: int, names: dict[str, int], on_ask=None, think_s: float = 3.0) -> None:
        self.clock = clock
        self.meant = meant
        self.names = names  # every name the robot may use -> the track it stands for
        self.on_ask = on_ask
        self.think_s = think_s
        self.asked: list[Question] = []

    async def say(self, text: str) -> None:
        pass

    async def ask(self, question: Question, listen_timeout_s: float) -> Heard:
        self.asked.append(question)
        if self.on_ask is not None:
            self.on_ask(len(self.asked), question)
        truth = any(self.names[n] == self.meant for n in question.about)
        await self.clock.sleep(self.think_s)
        return Heard("yes" if truth else "no")

    async def close(self) -> None:
        pass


def round_about(table: Table, person: Person, clock: SimClock, **settings) -> tuple[str, DialogueManager]:
    transcript = Transcript()
    dm = DialogueManager(person, clock, transcript=transcript, announce=False, **settings)

    def commit(chosen: SceneObject) -> None:
        in_view = {c.name for c in table.in_view}
        assert chosen.name in in_view, "committed a candidate that is not in view"
        assert in_view == set(dm.records[-1].candidates), "committed on a set other than the one asked about"
        table.committed.append((clock.now(), chosen.instance_id))

    async def main() -> str:
        candidates, others = table.watch()
        task = clock.create_task(dm.disambiguate("banana", candidates, others, USER, watch=table.watch,
                                                 commit=commit), "dialogue")
        return await task

    return asyncio.run(main()), dm


NAMES = {"banana_1": 1, "banana_2": 2, "banana_3": 3}


def test_a_no_answered_while_a_new_banana_appears_eliminates_nothing_and_the_new_one_is_asked_about() -> None:
    clock = SimClock()
    table = Table(A, B)

    def put_down(n: int, question: Question) -> None:
        if n == 1:
            table.in_view.append(C)  # the banana the person means, put down while they think

    person = Person(clock, meant=3, names=NAMES, on_ask=put_down)
    chosen, dm = round_about(table, person, clock)
    assert chosen == "banana_3" and [i for _, i in table.committed] == [3]
    assert set(person.asked[0].candidates) == {"banana_1", "banana_2"}
    assert set(person.asked[-1].candidates) == {"banana_1", "banana_2", "banana_3"}
    assert any("asking again" in text for _, who, text in dm.transcript.lines if who == "system")


def test_without_a_watch_the_same_answers_would_have_eliminated_the_wrong_banana() -> None:
    """The check above can fail: the old round, blind to the table, infers banana_2."""
    clock = SimClock()
    table = Table(A, B)
    person = Person(clock, meant=3, names=NAMES, on_ask=lambda n, q: table.in_view.append(C) if n == 1 else None)
    dm = DialogueManager(person, clock, announce=False)

    async def main() -> str:
        return await clock.create_task(dm.disambiguate("banana", [A, B], OTHERS, USER), "dialogue")

    assert asyncio.run(main()) in ("banana_1", "banana_2")  # a banana nobody confirmed


def test_a_yes_about_a_banana_unseen_right_now_is_acted_on_only_once_it_is_seen_again() -> None:
    clock = SimClock()
    table = Table(A, B, C)
    back_at: list[float] = []

    def blink(n: int, question: Question) -> None:
        if "banana_1" in question.about:
            table.in_view.remove(A)  # the detector misses it while the person thinks

            async def comes_back() -> None:
                await clock.sleep(5.0)
                table.in_view.insert(0, A)
                back_at.append(clock.now())

            clock.create_task(comes_back(), "blink")

    person = Person(clock, meant=1, names=NAMES, on_ask=blink)
    chosen, dm = round_about(table, person, clock)
    assert chosen == "banana_1"
    assert back_at and table.committed == [(pytest.approx(back_at[0], abs=0.6), 1)]
    assert table.committed[0][0] >= back_at[0]
    assert any("waiting before acting" in text for _, _, text in dm.transcript.lines)


def test_a_no_about_one_while_another_is_unseen_infers_nothing_until_it_is_back() -> None:
    """Two bananas: "no" about banana_2 while banana_1 blinks; banana_1 is acted on only in view."""
    clock = SimClock()
    table = Table(A, B)

    def blink(n: int, question: Question) -> None:
        if n == 1:
            table.in_view.remove(A)

            async def comes_back() -> None:
                await clock.sleep(6.0)
                table.in_view.insert(0, A)

            clock.create_task(comes_back(), "blink")

    person = Person(clock, meant=1, names=NAMES, on_ask=blink)
    chosen, _ = round_about(table, person, clock)
    assert chosen == "banana_1" and [i for _, i in table.committed] == [1]
    assert table.committed[0][0] >= 6.0


def test_a_banana_that_stays_unseen_is_never_inferred_the_round_asks_again_or_fails() -> None:
    clock = SimClock()
    table = Table(A, B)

    def taken_away(n: int, question: Question) -> None:
        if n == 1 and A in table.in_view:
            table.in_view.remove(A)  # gone for good: only banana_2 is left in view

    person = Person(clock, meant=1, names=NAMES, on_ask=taken_away)
    with pytest.raises(DisambiguationFailedError, match="only 1 banana in view"):
        round_about(table, person, clock, blink_wait_s=4.0)
    assert table.committed == []


def test_a_renamed_candidate_is_a_change_the_round_asks_again() -> None:
    clock = SimClock()
    table = Table(A, B, C)

    def rename(n: int, question: Question) -> None:
        if n == 1:
            table.in_view[1] = banana(2, 0.50, -0.02, name="banana_4")  # same track, another name

    names = dict(NAMES, banana_4=2)
    person = Person(clock, meant=2, names=names, on_ask=rename)
    dm = DialogueManager(person, clock, announce=False)

    async def main() -> str:
        return await clock.create_task(dm.disambiguate("banana", [A, B, C], OTHERS, USER, watch=table.watch),
                                       "dialogue")

    assert asyncio.run(main()) == "banana_4"
    assert any("banana_2 -> banana_4" in text for _, _, text in dm.transcript.lines)
