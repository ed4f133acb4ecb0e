"""Simulated users answer from what they mean: truthfully, noisily (seeded), or late."""

from __future__ import annotations

import asyncio

import numpy as np
import pytest

from agent.disambiguation.channel import ChannelClosedError, Question
from core.clock import SimClock
from agent.disambiguation.intents import understand
from agent.users.simulated import SimulatedUser, truthful_user

Q1 = Question("Is the banana to the left of the bowl?", "banana", ("banana_1",), ("banana_1", "banana_2"), "left_of", "bowl")
Q2 = Question("Is it one of the two bananas on your right?", "banana", ("banana_2", "banana_3"), ("banana_1", "banana_2", "banana_3"))


def ask(user: SimulatedUser, q: Question, timeout_s: float = 8.0) -> str:
    return asyncio.run(user.ask(q, timeout_s)).text


def test_truthful_user_answers_from_the_question_about_field() -> None:
    user = truthful_user("banana_2")
    assert ask(user, Q1) == "no"
    assert ask(user, Q2) == "yes"
    assert user.asked == [Q1, Q2]


def test_varied_phrasing_is_understood_as_the_true_answer() -> None:
    rng = np.random.default_rng(0)
    user = SimulatedUser(lambda n: n == "banana_1", rng=rng, phrasing="varied")
    heard = {ask(user, Q1) for _ in range(60)} | {ask(user, Q2) for _ in range(60)}
    assert len(heard) >= 6
    for _ in range(40):
        assert understand(ask(user, Q1), Q1).intent == "yes"
        assert understand(ask(user, Q2), Q2).intent in ("no", "other")


def test_noisy_user_flips_at_the_given_rate_reproducibly() -> None:
    def answers(seed: int) -> list[str]:
        user = SimulatedUser(lambda n: n == "banana_1", flip_p=0.2, unknown_p=0.05, rng=np.random.default_rng(seed))
        return [ask(user, Q1) for _ in range(2000)]

    a = answers(7)
    assert a == answers(7)
    assert 0.15 < a.count("no") / len(a) < 0.25
    assert 0.02 < sum(x in ("I don't know", "I'm not sure") for x in a) / len(a) < 0.08


def test_noise_needs_a_seeded_generator_and_valid_probabilities() -> None:
    with pytest.raises(ValueError, match="Generator"):
        SimulatedUser(lambda n: True, flip_p=0.1)
    with pytest.raises(ValueError, match="probabilities"):
        SimulatedUser(lambda n: True, flip_p=1.5, rng=np.random.default_rng(0))


def test_delay_uses_the_clock_and_a_late_answer_is_silence() -> None:
    clock = SimClock()

    async def main(delay_s: float) -> tuple[str, float]:
        user = SimulatedUser(lambda n: n == "banana_1", clock=clock, delay_s=delay_s)
        start = clock.now()
        heard = await clock.create_task(user.ask(Q1, 8.0), "user")
        return heard.text, clock.now() - start

    assert asyncio.run(main(2.5)) == ("yes", pytest.approx(2.5))
    assert asyncio.run(main(20.0)) == ("", pytest.approx(8.0))


def test_closed_user_raises() -> None:
    user = truthful_user("banana_1")
    asyncio.run(user.close())
    with pytest.raises(ChannelClosedError):
        ask(user, Q1)


def test_noise_p_sets_the_flip_rate_with_occasional_dont_know() -> None:
    user = SimulatedUser(lambda n: n == "banana_1", noise_p=0.1, rng=np.random.default_rng(1))
    a = [ask(user, Q1) for _ in range(2000)]
    assert 0.06 < a.count("no") / len(a) < 0.14
    assert 0.02 < a.count("I don't know") / len(a) < 0.08


def test_the_person_answers_about_what_the_question_described_when_it_was_asked() -> None:
    """The truth is taken when the question is heard: the oracle is asked then, not after thinking."""
    clock = SimClock()
    meant = {"banana_1"}
    user = SimulatedUser(lambda name: name in meant, clock=clock, delay_s=3.0)
    question = Question("Is it the banana on your left?", "banana", ("banana_1",), ("banana_1", "banana_2"))

    async def blink() -> None:
        await clock.sleep(1.0)
        meant.clear()  # what the name stands for changes while they think (the robot's view blinked)

    async def main() -> str:
        answer = clock.create_task(user.ask(question, 8.0), "person")
        await clock.create_task(blink(), "blink")
        return (await answer).text

    assert asyncio.run(main()) == "yes"
