"""Tick-by-tick driving of py_trees behaviours inside an asyncio loop, for the behaviour tests.

Why: behaviours start skills and the dialogue as asyncio tasks in ``initialise`` and only poll in
``update``, so a test ticks once, lets the loop run the started tasks (:func:`settle`), changes the
world (a skill ends, a frame arrives), and ticks again — each tick's status is then exact.
"""

from __future__ import annotations

import asyncio
import functools
from collections.abc import Callable, Coroutine
from typing import Any

import py_trees
from py_trees.common import Status

from bt.behaviours.context import RunContext, RunServices
from core.clock import SimClock
from tests.fakes import ManualDialogue, ManualRobot
from vision.registry import FrameRegistry


def async_test(fn: Callable[..., Coroutine[Any, Any, None]]) -> Callable[..., None]:
    """Run an ``async def`` test in a fresh event loop (no pytest-asyncio needed)."""

    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> None:
        asyncio.run(fn(*args, **kwargs))

    return wrapper


async def settle() -> None:
    """Let the tasks the last tick started (or the last change ended) run to their next wait."""
    for _ in range(5):
        await asyncio.sleep(0)


def context(robot: ManualRobot | None = None, registry: FrameRegistry | None = None,
            dialogue: ManualDialogue | None = None, max_attempts: int = 3) -> RunContext:
    """A fresh run context (its own blackboard namespace) on manual fakes; the dialogue resolves
    its choices in ``registry``, as the runtime's does."""
    registry = registry if registry is not None else FrameRegistry()
    dialogue = dialogue if dialogue is not None else ManualDialogue(registry)
    return RunContext(RunServices(robot or ManualRobot(), registry, SimClock(), dialogue, max_attempts=max_attempts))


async def tick(behaviour: py_trees.behaviour.Behaviour, ctx: RunContext) -> Status:
    """One tick as the runtime's tick loop does it, then let started work run."""
    ctx.state.begin_tick()
    behaviour.tick_once()
    await settle()
    return behaviour.status
