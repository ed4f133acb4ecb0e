"""A person may be wrong: one answer never decides, the robot confirms with another description of
the object it chose, and the run's options give a person's channel a non-zero answer error rate."""

from __future__ import annotations

import asyncio

import numpy as np
import pytest

from agent.disambiguation.channel import ChannelClosedError, Heard, Question
from agent.disambiguation.dialogue import DEFAULT_RISK, DialogueManager, DisambiguationFailedError
from agent.disambiguation.relations import SceneObject
from agent.users.factory import SPOKEN_ERROR_RATE, TYPED_ERROR_RATE
from core.clock import SimClock

USER = (1.2, 0.0)


def obj(name: str, x: float, y: float) -> SceneObject:
    return SceneObject(name, name.split("_")[0], np.array([x, y, 0.0]))


BANANAS = [obj("banana_1", 0.40, -0.10), obj("banana_2", 0.45, 0.12)]
OTHERS = [obj("bowl", 0.50, 0.25), obj("apple", 0.35, 0.02)]


class Scripted:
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


def _round(answers: list[str], error_rate: float) -> tuple[DialogueManager, Scripted, str | None]:
    user = Scripted(answers)
    clock = SimClock()
    dm = DialogueManager(user, clock, answer_error_rate=error_rate)

    async def main() -> str | None:
        try:
            return await clock.create_task(dm.disambiguate("banana", BANANAS, OTHERS, USER), "dialogue")
        except DisambiguationFailedError:
            return None

    return dm, user, asyncio.run(main())


@pytest.mark.parametrize("error_rate", [TYPED_ERROR_RATE, SPOKEN_ERROR_RATE])
def test_one_yes_from_a_person_is_not_enough_and_the_robot_does_not_move_on_it(error_rate: float) -> None:
    dm, user, chosen = _round(["yes"], error_rate)
    assert chosen is None and not dm.resolutions
    assert len(user.asked) == 2  # it asked to confirm before acting


def test_the_confirmation_describes_the_chosen_one_in_other_words() -> None:
    dm, user, chosen = _round(["yes", "yes"], TYPED_ERROR_RATE)
    first, confirm = user.asked
    assert confirm.text.startswith("I will use the banana ") and confirm.text.endswith("Is that right?")
    assert confirm.about == first.about and chosen == first.about[0]
    # another landmark (or relation) than the first question's: a misheard description is caught
    assert (confirm.landmark, confirm.relation) != (first.landmark, first.relation)
    assert confirm.text.removeprefix("I will use the banana ").removesuffix(". Is that right?") not in first.text
    belief = dm.resolutions[0].belief
    assert 1 - DEFAULT_RISK <= belief < 1.0


def test_after_a_no_the_robot_confirms_the_other_one_and_a_no_to_that_keeps_it_asking() -> None:
    dm, user, chosen = _round(["no", "yes"], TYPED_ERROR_RATE)
    first, confirm = user.asked
    assert confirm.about != first.about and chosen == confirm.about[0]
    dm, user, chosen = _round(["no", "no", "yes", "yes", "yes"], TYPED_ERROR_RATE)
    assert len(user.asked) > 3 and not any(q.text.startswith("I will use") for q in user.asked[2:])


def test_a_trusted_simulated_person_needs_no_confirmation() -> None:
    dm, user, chosen = _round(["yes"], 0.0)
    assert len(user.asked) == 1 and dm.resolutions[0].belief == 1.0


def _settings(*argv: str):  # type: ignore[no-untyped-def]
    from agent.cli import build_parser
    from agent.commands.run import settings_from

    args = build_parser().parse_args(["run", "--tree", "t.yaml", "--scene", "s.yaml", *argv])
    return settings_from(args)


def test_a_persons_channel_assumes_errors_and_user_noise_sets_both_sides(tmp_path) -> None:  # type: ignore[no-untyped-def]
    typed = tmp_path / "answers.txt"
    typed.write_text("yes\nno\n")
    rates = {
        "sim": _settings("--user", "sim")[0].runtime.answer_error_rate,
        "text": _settings("--user", "text")[0].runtime.answer_error_rate,
        "answers": _settings("--answers", str(typed))[0].runtime.answer_error_rate,
    }
    assert rates["sim"] == 0.0 and rates["text"] > 0 and rates["answers"] > 0
    run, user = _settings("--user", "sim", "--user-noise", "0.2")
    assert run.runtime.answer_error_rate == 0.2 and user.noise_p == 0.2  # flips and the dialogue's doubt
    run, user = _settings("--user", "text", "--user-noise", "0.01")
    assert run.runtime.answer_error_rate == 0.01
