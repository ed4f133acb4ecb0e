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

from bt.behaviours.context import ExecutionContext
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
            dialogue: ManualDialogue | None = None) -> ExecutionContext:
    """A fresh execution context (its own blackboard namespace) on manual fakes."""
    return ExecutionContext(robot or ManualRobot(), registry or FrameRegistry(), SimClock(), dialogue or ManualDialogue())


async def tick(behaviour: py_trees.behaviour.Behaviour, ctx: ExecutionContext) -> Status:
    """One tick as the runtime's tick loop does it, then let started work run."""
    ctx.begin_tick()
    behaviour.tick_once()
    await settle()
    return behaviour.status
