"""The Disambiguate action (bt/behaviours/disambiguate.py), ticked one by one against a dialogue
the test answers.

RUNNING while the dialogue runs; SUCCESS once the chosen instance has taken the plain name (or the
scene cleared itself, and the dialogue was cancelled); FAILURE with ``abort_reason`` set when the
dialogue cannot say which instance is meant — the run stops rather than guess.
"""

from __future__ import annotations

import asyncio

import py_trees
import pytest
from py_trees.common import Status

from agent.disambiguation.dialogue import DisambiguationFailedError
from bt.behaviours.conditions import ObjectRoughlyAt, SceneClear
from bt.behaviours.context import EventKind, RunContext, UnresolvedChoiceError
from bt.behaviours.disambiguate import Disambiguate
from core.errors import BadInputError
from tests.bt.ticking import async_test, context, settle, tick
from tests.fakes import ManualDialogue, ManualRobot, see, sighting
from vision.registry import FrameRegistry

LEFT, RIGHT, BOWL = sighting("banana", 0.40, -0.20), sighting("banana", 0.45, 0.10), sighting("bowl", 0.55, 0.25)


def two_bananas() -> FrameRegistry:
    registry = FrameRegistry()
    see(registry, [LEFT, RIGHT, BOWL])
    return registry


def asked_about_bananas(registry: FrameRegistry) -> tuple[RunContext, ManualDialogue, Disambiguate]:
    dialogue = ManualDialogue(registry)
    ctx = context(ManualRobot(), registry, dialogue)
    ctx.state.report_ambiguity("banana")
    return ctx, dialogue, Disambiguate("disambiguate", ctx)


@async_test
async def test_disambiguate_is_running_while_the_dialogue_runs() -> None:
    ctx, dialogue, action = asked_about_bananas(two_bananas())
    assert await tick(action, ctx) == Status.RUNNING
    assert dialogue.asked == ["banana"]
    assert await tick(action, ctx) == Status.RUNNING
    assert dialogue.asked == ["banana"]  # one dialogue, polled
    assert ctx.state.events[0].kind == EventKind.DISAMBIGUATION_STARTED
    assert ctx.state.events[0].detail == {"category": "banana", "candidates": ["banana_1", "banana_2"]}


@async_test
async def test_the_chosen_banana_takes_the_plain_name_and_the_scene_is_clear_again() -> None:
    registry = two_bananas()
    ctx, dialogue, action = asked_about_bananas(registry)
    right = registry.lookup("banana_2").instance_id
    await tick(action, ctx)
    dialogue.answer("banana_2")
    await settle()
    assert await tick(action, ctx) == Status.SUCCESS
    assert registry.lookup("banana").instance_id == right
    assert ctx.state.blackboard.scene_clear is True and ctx.state.blackboard.target is None
    assert ctx.state.events[-1].kind == EventKind.RESOLVED
    assert ctx.state.events[-1].detail == {"category": "banana", "instance_name": "banana_2", "instance": right}
    assert ctx.state.abort_reason is None


@async_test
async def test_a_failed_dialogue_fails_and_aborts_the_run_without_a_guess() -> None:
    registry = two_bananas()
    ctx, dialogue, action = asked_about_bananas(registry)
    await tick(action, ctx)
    dialogue.fail(DisambiguationFailedError("no clear answer after 2 tries"))
    await settle()
    assert await tick(action, ctx) == Status.FAILURE
    assert ctx.state.abort_reason == "could not tell which banana is meant: no clear answer after 2 tries"
    assert ctx.state.events[-1].kind == EventKind.DISAMBIGUATION_FAILED
    assert registry.is_ambiguous("banana") and ctx.state.blackboard.scene_clear is False


@async_test
async def test_a_channel_error_or_a_timeout_fails_the_run_with_its_reason() -> None:
    for error, reason in ((BadInputError("answers.wav: not a WAV file"), "answers.wav: not a WAV file"),
                          (TimeoutError("no answer in time"), "no answer in time")):
        ctx, dialogue, action = asked_about_bananas(two_bananas())
        await tick(action, ctx)
        dialogue.fail(error)
        await settle()
        assert await tick(action, ctx) == Status.FAILURE
        assert ctx.state.abort_reason == f"could not tell which banana is meant: {reason}"


@async_test
async def test_a_bug_in_the_dialogue_is_raised_from_the_tick_not_blamed_on_the_answers() -> None:
    ctx, dialogue, action = asked_about_bananas(two_bananas())
    await tick(action, ctx)
    dialogue.fail(KeyError("belief"))
    await settle()
    ctx.state.begin_tick()
    with pytest.raises(KeyError, match="belief"):
        action.tick_once()
    assert ctx.state.abort_reason is None
    assert all(e.kind != EventKind.DISAMBIGUATION_FAILED for e in ctx.state.events)


@async_test
async def test_an_answer_naming_a_banana_that_is_gone_aborts_the_run() -> None:
    registry = two_bananas()
    ctx, dialogue, action = asked_about_bananas(registry)
    await tick(action, ctx)
    dialogue.answer("banana_7")
    await settle()
    assert await tick(action, ctx) == Status.FAILURE
    assert (ctx.state.abort_reason or "").startswith("could not tell which banana is meant: the chosen banana cannot")
    assert registry.is_ambiguous("banana")


class ForgetfulDialogue(ManualDialogue):
    """A disambiguator that breaks the contract: it returns a choice without resolving it."""

    def resolve(self, category: str, chosen: str) -> None:
        pass


@async_test
async def test_a_choice_returned_without_being_resolved_is_a_bug_not_a_guess() -> None:
    registry = two_bananas()
    dialogue = ForgetfulDialogue(registry)
    ctx = context(ManualRobot(), registry, dialogue)
    ctx.state.report_ambiguity("banana")
    action = Disambiguate("disambiguate", ctx)
    await tick(action, ctx)
    dialogue.answer("banana_2")
    await settle()
    ctx.state.begin_tick()
    with pytest.raises(UnresolvedChoiceError, match="without resolving"):
        action.tick_once()
    assert registry.resolved() == {} and ctx.state.abort_reason is None


@async_test
async def test_a_dialogue_cancelled_from_outside_aborts_the_run() -> None:
    ctx, dialogue, action = asked_about_bananas(two_bananas())
    await tick(action, ctx)
    dialogue.cancel()
    await settle()
    assert await tick(action, ctx) == Status.FAILURE
    assert ctx.state.abort_reason == "the dialogue was cancelled"


@async_test
async def test_the_dialogue_is_cancelled_when_the_person_takes_a_banana_away() -> None:
    registry = two_bananas()
    ctx, dialogue, action = asked_about_bananas(registry)
    await tick(action, ctx)
    see(registry, [LEFT, BOWL], frames=8)  # the right banana is gone: one banana, no question
    assert await tick(action, ctx) == Status.SUCCESS
    await settle()
    assert dialogue.cancelled == ["banana"]
    assert ctx.state.events[-1].kind == EventKind.DISAMBIGUATION_CANCELLED
    assert ctx.state.blackboard.scene_clear is True and ctx.state.abort_reason is None
    assert registry.resolved() == {}  # nobody chose: the remaining banana is the only one


@async_test
async def test_with_nothing_ambiguous_disambiguate_asks_nothing_and_clears_the_scene() -> None:
    registry = FrameRegistry()
    see(registry, [LEFT, BOWL])
    dialogue = ManualDialogue(registry)
    ctx = context(ManualRobot(), registry, dialogue)
    ctx.state.report_ambiguity("banana")  # stale: the second banana is no longer there
    action = Disambiguate("disambiguate", ctx)
    assert await tick(action, ctx) == Status.SUCCESS
    assert dialogue.asked == [] and ctx.state.blackboard.scene_clear is True


@async_test
async def test_terminate_cancels_the_running_dialogue() -> None:
    ctx, dialogue, action = asked_about_bananas(two_bananas())
    await tick(action, ctx)
    action.stop(Status.INVALID)
    await settle()
    assert dialogue.cancelled == ["banana"] and action.status == Status.INVALID
    assert ctx.state.abort_reason is None  # preempted, not failed


@async_test
async def test_in_the_paper_tree_the_fallback_asks_then_goes_on_with_the_chosen_banana() -> None:
    registry = two_bananas()
    dialogue = ManualDialogue(registry)
    ctx = context(ManualRobot(), registry, dialogue)
    left = registry.lookup("banana_1").instance_id
    ask = py_trees.composites.Selector("clear", memory=False,
                                       children=[SceneClear("scene clear?", ctx), Disambiguate("disambiguate", ctx)])
    check = ObjectRoughlyAt("banana in bowl?", ctx, "banana", "bowl", [0.0, 0.0, 0.05], 0.1, "cylinder")
    root = py_trees.composites.Sequence("task", memory=False, children=[ask, check])
    assert await tick(root, ctx) == Status.FAILURE  # scene clear, then the banana is ambiguous
    assert ctx.state.blackboard.target == "banana" and dialogue.asked == []
    assert await tick(root, ctx) == Status.RUNNING  # now the fallback asks
    assert dialogue.asked == ["banana"]
    dialogue.answer("banana_1")
    await settle()
    assert await tick(root, ctx) == Status.FAILURE  # resolved; the banana is not in the bowl yet
    assert ctx.state.blackboard.scene_clear is True and ctx.state.blackboard.target is None
    assert registry.lookup("banana").instance_id == left


class ThankingDialogue(ManualDialogue):
    """Like the runtime's disambiguator: once it resolved the choice it takes a while to thank the
    person before its task ends."""

    def __init__(self, registry: FrameRegistry) -> None:
        super().__init__(registry)
        self.thanked: asyncio.Future[None] | None = None

    async def __call__(self, category: str) -> str:
        chosen = await super().__call__(category)
        self.thanked = asyncio.get_running_loop().create_future()
        await self.thanked
        return chosen


@async_test
async def test_a_choice_the_dialogue_resolved_itself_is_recorded_even_if_the_other_banana_is_gone_by_the_tick() -> None:
    """No tick acts between the dialogue's last look and the resolution; the behaviour records it,
    waits while the dialogue thanks the person, and never cancels a round that already chose."""
    registry = two_bananas()
    dialogue = ThankingDialogue(registry)
    ctx = context(ManualRobot(), registry, dialogue)
    ctx.state.report_ambiguity("banana")
    action = Disambiguate("disambiguate", ctx)
    right = registry.lookup("banana_2").instance_id
    await tick(action, ctx)
    dialogue.answer("banana_2")
    await settle()
    see(registry, [RIGHT, BOWL], frames=3)  # the other banana is taken away meanwhile
    assert await tick(action, ctx) == Status.RUNNING  # resolved, still thanking: not cancelled
    assert dialogue.cancelled == []
    assert dialogue.thanked is not None
    dialogue.thanked.set_result(None)
    await settle()
    assert await tick(action, ctx) == Status.SUCCESS
    assert ctx.state.events[-1].kind == EventKind.RESOLVED
    assert ctx.state.events[-1].detail == {"category": "banana", "instance_name": "banana_2", "instance": right}
    assert registry.lookup("banana").instance_id == right


@async_test
async def test_a_failed_round_about_a_banana_that_is_no_longer_ambiguous_clears_the_scene() -> None:
    registry = two_bananas()
    ctx, dialogue, action = asked_about_bananas(registry)
    await tick(action, ctx)
    dialogue.fail(DisambiguationFailedError("only 1 banana in view for 10 s: nothing to ask about"))
    await settle()
    see(registry, [LEFT, BOWL], frames=8)
    assert await tick(action, ctx) == Status.SUCCESS
    assert ctx.state.abort_reason is None and registry.resolved() == {}
