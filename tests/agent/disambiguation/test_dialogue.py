"""The dialogue manager: right answers in few questions, safe failure, clean cancellation."""

from __future__ import annotations

import asyncio
import math

import numpy as np
import pytest

from agent.disambiguation.channel import ChannelClosedError, Heard, Question, Transcript
from core.clock import RealtimeClock, SimClock
from agent.disambiguation.dialogue import DialogueManager, DisambiguationFailedError, SceneObject
from agent.users.simulated import SimulatedUser, truthful_user

USER = (1.2, 0.0)


def obj(name: str, x: float, y: float) -> SceneObject:
    return SceneObject(name, name.split("_")[0], np.array([x, y, 0.0]))


CANDS = [obj("banana_1", 0.40, -0.10), obj("banana_2", 0.45, 0.12)]
OTHERS = [obj("bowl", 0.50, 0.25), obj("apple", 0.35, 0.02)]


def random_scene(rng: np.random.Generator, n: int) -> tuple[list[SceneObject], list[SceneObject]]:
    while True:
        pts = rng.uniform([0.25, -0.4], [0.7, 0.4], (n + 3, 2))
        d = np.hypot(*(pts[:, None, :] - pts[None, :, :]).transpose(2, 0, 1))
        if np.all(d[np.triu_indices(n + 3, 1)] > 0.07):  # objects do not overlap
            break
    cands = [obj(f"banana_{i + 1}", *pts[i]) for i in range(n)]
    others = [obj(c, *pts[n + k]) for k, c in enumerate(("bowl", "cup", "apple"))]
    return cands, others


def run(coro_factory, clock=None):
    """Run a dialogue coroutine as a participant of a SimClock."""
    clock = clock or SimClock()

    async def main():
        return await clock.create_task(coro_factory(clock), "dialogue")

    return asyncio.run(main())


class ScriptedUser:
    """Answers from a fixed list of texts (then raises ChannelClosedError), recording the questions."""

    def __init__(self, answers: list[str]) -> None:
        self.answers = list(answers)
        self.asked: list[Question] = []
        self.said: list[str] = []

    async def say(self, text: str) -> None:
        self.said.append(text)

    async def ask(self, question: Question, listen_timeout_s: float) -> Heard:
        self.asked.append(question)
        if not self.answers:
            raise ChannelClosedError("no more answers")
        return Heard(self.answers.pop(0))

    async def close(self) -> None:
        pass


@pytest.mark.parametrize("policy", ["paper", "split"])
def test_truthful_user_always_gets_the_intended_candidate_without_repeats(policy: str) -> None:
    rng = np.random.default_rng(11)
    for _ in range(60):
        n = int(rng.integers(2, 7))
        cands, others = random_scene(rng, n)
        intended = cands[int(rng.integers(n))].name
        user = truthful_user(intended, phrasing="varied")
        dm = DialogueManager(user, SimClock(), policy=policy)
        got = run(lambda c, dm=dm: dm.disambiguate("banana", cands, others, USER), dm.clock)
        assert got == intended
        texts = [r.text for r in dm.records]
        assert len(texts) == len(set(texts)), texts
        assert len(texts) <= n - 1


def test_paper_policy_stops_at_the_first_yes_and_infers_the_last() -> None:
    first = DialogueManager(truthful_user("banana_1"), SimClock())
    assert run(lambda c: first.disambiguate("banana", CANDS, OTHERS, USER), first.clock) == "banana_1"
    assert [r.intent for r in first.records] == ["yes"]
    # banana_1 is 12 cm left of the apple but 5 cm nearer: with each 3 cm off it might be "in front
    # of" it, so the robot describes it by a side it surely is on
    assert first.records[0].text == "Is it the banana more to your left?"

    last = DialogueManager(truthful_user("banana_2"), SimClock())
    assert run(lambda c: last.disambiguate("banana", CANDS, OTHERS, USER), last.clock) == "banana_2"
    assert [(r.text, r.candidates, r.heard, r.intent) for r in last.records] == [
        ("Is it the banana more to your left?", ("banana_1", "banana_2"), "no", "no")
    ]


def test_split_policy_needs_about_log2_n_questions_with_a_truthful_user() -> None:
    rng = np.random.default_rng(5)
    for n in (4, 6):
        counts = []
        for _ in range(25):
            cands, others = random_scene(rng, n)
            intended = cands[int(rng.integers(n))].name
            dm = DialogueManager(truthful_user(intended), SimClock(), policy="split")
            assert run(lambda c, dm=dm, cands=cands, others=others: dm.disambiguate("banana", cands, others, USER), dm.clock) == intended
            counts.append(len(dm.records))
        # a cut between two candidates too close to tell apart is not asked: now and then one more
        assert np.mean([c <= math.ceil(math.log2(n)) for c in counts]) >= 0.9, counts
        assert max(counts) <= math.ceil(math.log2(n)) + 1, counts


def test_unclear_answers_are_asked_again_then_the_round_fails_safely() -> None:
    user = ScriptedUser(["blorp", "I don't know", "blah blah"])
    transcript = Transcript()
    dm = DialogueManager(user, SimClock(), max_unclear=2, transcript=transcript)
    with pytest.raises(DisambiguationFailedError, match="no clear answer") as err:
        run(lambda c: dm.disambiguate("banana", CANDS, OTHERS, USER), dm.clock)
    assert "\n" not in str(err.value)
    assert len({q.text for q in user.asked}) == 1 and len(user.asked) == 3
    assert "will not move" in user.said[-1]
    assert any(speaker == "system" and "failed" in text for _, speaker, text in transcript.lines)


def test_repeat_request_reasks_the_same_question() -> None:
    user = ScriptedUser(["pardon?", "yeah"])
    dm = DialogueManager(user, SimClock())
    assert run(lambda c: dm.disambiguate("banana", CANDS, OTHERS, USER), dm.clock) == "banana_1"
    assert [r.intent for r in dm.records] == ["repeat", "yes"]
    assert user.asked[0].text == user.asked[1].text


def test_direct_picks_resolve_by_side_and_landmark() -> None:
    dm = DialogueManager(ScriptedUser(["the right one"]), SimClock())
    assert run(lambda c: dm.disambiguate("banana", CANDS, OTHERS, USER), dm.clock) == "banana_2"
    dm = DialogueManager(ScriptedUser(["no, the one near the bowl"]), SimClock())
    assert run(lambda c: dm.disambiguate("banana", CANDS, OTHERS, USER), dm.clock) == "banana_2"


def test_answers_that_keep_contradicting_never_lead_to_a_pick() -> None:
    user = ScriptedUser(["no"] * 40)
    dm = DialogueManager(user, SimClock(), answer_error_rate=0.1, max_questions=8)
    with pytest.raises(DisambiguationFailedError, match="still unsure|no questions left"):
        run(lambda c: dm.disambiguate("banana", CANDS, OTHERS, USER), dm.clock)
    assert len({q.text for q in user.asked}) == len(user.asked)  # never the same question twice


def test_with_assumed_noise_a_single_yes_is_confirmed() -> None:
    user = truthful_user("banana_1")
    dm = DialogueManager(user, SimClock(), answer_error_rate=0.1)
    assert run(lambda c: dm.disambiguate("banana", CANDS, OTHERS, USER), dm.clock) == "banana_1"
    assert len(dm.records) >= 2 and all(r.about == ("banana_1",) for r in dm.records)


def test_silence_times_out_in_clock_time() -> None:
    clock = SimClock()
    user = SimulatedUser(lambda n: n == "banana_1", clock=clock, delay_s=30.0)
    dm = DialogueManager(user, clock, listen_timeout_s=8.0, max_unclear=1)
    with pytest.raises(DisambiguationFailedError, match="no answer"):
        run(lambda c: dm.disambiguate("banana", CANDS, OTHERS, USER), clock)
    assert clock.now() == pytest.approx(16.0)
    assert [r.intent for r in dm.records] == ["none", "none"]


def test_a_slow_answer_within_the_timeout_is_heard() -> None:
    clock = SimClock()
    user = SimulatedUser(lambda n: n == "banana_2", clock=clock, delay_s=3.0)
    dm = DialogueManager(user, clock)
    assert run(lambda c: dm.disambiguate("banana", CANDS, OTHERS, USER), clock) == "banana_2"
    assert clock.now() == pytest.approx(3.0)


def test_cancelling_mid_dialogue_cleans_up() -> None:
    clock = SimClock()
    transcript = Transcript()
    user = SimulatedUser(lambda n: n == "banana_2", clock=clock, delay_s=5.0)
    dm = DialogueManager(user, clock, transcript=transcript)

    async def main() -> set[asyncio.Task]:
        task = clock.create_task(dm.disambiguate("banana", CANDS, OTHERS, USER), "dialogue")

        async def canceller() -> None:
            await clock.sleep(2.0)  # the scene became unambiguous
            task.cancel()

        await clock.create_task(canceller(), "canceller")
        with pytest.raises(asyncio.CancelledError):
            await task
        await asyncio.sleep(0)
        return {t for t in asyncio.all_tasks() if t is not asyncio.current_task()}

    leftover = asyncio.run(main())
    assert leftover == set()
    assert transcript.lines[-1][1:] == ("system", "dialogue cancelled")
    assert clock.now() == pytest.approx(2.0)


def test_closed_channel_fails_with_a_reason() -> None:
    dm = DialogueManager(ScriptedUser([]), SimClock())
    with pytest.raises(DisambiguationFailedError, match="closed"):
        run(lambda c: dm.disambiguate("banana", CANDS, OTHERS, USER), dm.clock)


def test_works_on_the_realtime_clock() -> None:
    async def main() -> str:
        dm = DialogueManager(truthful_user("banana_2"), RealtimeClock())
        return await dm.disambiguate("banana", CANDS, OTHERS, USER)

    assert asyncio.run(main()) == "banana_2"


def test_single_candidate_and_bad_inputs() -> None:
    dm = DialogueManager(ScriptedUser([]), SimClock())
    assert run(lambda c: dm.disambiguate("banana", CANDS[:1], OTHERS, USER), dm.clock) == "banana_1"
    with pytest.raises(DisambiguationFailedError, match="no banana"):
        run(lambda c: dm.disambiguate("banana", [], OTHERS, USER), dm.clock)
    with pytest.raises(DisambiguationFailedError, match="user position"):
        run(lambda c: dm.disambiguate("banana", CANDS, OTHERS, (float("nan"), 0.0)), dm.clock)
    with pytest.raises(ValueError, match="unknown policy"):
        DialogueManager(ScriptedUser([]), SimClock(), policy="random")


def test_cancelling_on_the_realtime_clock_leaves_nothing_running() -> None:
    async def main() -> set[asyncio.Task]:
        clock = RealtimeClock()
        user = SimulatedUser(lambda n: n == "banana_2", clock=clock, delay_s=5.0)
        dm = DialogueManager(user, clock)
        task = asyncio.get_running_loop().create_task(dm.disambiguate("banana", CANDS, OTHERS, USER))
        await asyncio.sleep(0.05)
        task.cancel()
        with pytest.raises(asyncio.CancelledError):
            await task
        await asyncio.sleep(0)
        return {t for t in asyncio.all_tasks() if t is not asyncio.current_task()}

    assert asyncio.run(main()) == set()
