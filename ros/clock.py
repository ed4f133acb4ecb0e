"""A :class:`core.clock.Clock` that follows another node's time, as ROS's ``use_sim_time`` does.

Why: a simulator node publishes its time (``/clock``, and signed on ``/clarify/robot/clock``, the
one the agent follows: :mod:`ros.auth`) and runs as fast as its CPU
allows; the agent's 0.4 Hz ticks, 1 Hz perception and listening timeouts must count *those*
seconds, or a run would mean different things on a fast and a slow machine. ``now()`` is the last
time heard, less the first (so a run starts at 0 like every other Clock); ``sleep`` and
``wait_for`` wake when a later time arrives. Time stands still when the publisher goes silent — a
watchdog on the wall clock, not this clock, notices that (:mod:`agent.ros.robot`).

Bounds: a robot node sends its time every physics chunk (1/60 s simulated), so a step of more than
``max_step_s`` forward, or any step backwards, is no clock to follow — one such time would wake
every sleeper at once (a jump of 2e9 s), or stop time for ever. :meth:`FollowedClock.advance_to`
refuses it with :class:`ClockJumpError`, and the agent ends its run with the reason.

Tasks need no bookkeeping (unlike :class:`~core.clock.SimClock`): time is decided elsewhere.
"""

from __future__ import annotations

import asyncio
import heapq
import itertools
from collections.abc import Awaitable, Coroutine
from typing import Any, TypeVar

from core.errors import TaskFailedError

T = TypeVar("T")

#: The largest forward step between two times heard (seconds of the followed clock).
MAX_STEP_S = 2.0
#: Backwards steps up to this are rounding, not time running back (seconds).
BACKWARD_TOLERANCE_S = 1e-6


class ClockJumpError(TaskFailedError):
    """The followed clock jumped forward or ran backwards beyond its bounds."""


class FollowedClock:
    """Time set from outside with :meth:`advance_to` (each of the robot's clock messages); see the module doc."""

    def __init__(self, max_step_s: float = MAX_STEP_S) -> None:
        if not max_step_s > 0:
            raise ValueError(f"max_step_s must be positive, got {max_step_s}")
        self.max_step_s = max_step_s
        self._origin: float | None = None
        self._now = 0.0
        self._wakeups: list[tuple[float, int, asyncio.Future[None]]] = []
        self._counter = itertools.count()
        self.updates = 0

    @property
    def started(self) -> bool:
        return self._origin is not None

    def advance_to(self, stamp_s: float) -> None:
        """A time heard from the publisher (seconds of its clock); call it on the loop's thread.

        :class:`ClockJumpError` (the time is not taken) for a step beyond the bounds.
        """
        if self._origin is None:
            self._origin = stamp_s
        t = stamp_s - self._origin
        if t < self._now - BACKWARD_TOLERANCE_S:
            raise ClockJumpError(f"the robot's clock ran backwards from {self._now + self._origin:.3f} s to "
                                 f"{stamp_s:.3f} s")
        if t - self._now > self.max_step_s:
            raise ClockJumpError(f"the robot's clock jumped {t - self._now:.3g} s forward at once (at most "
                                 f"{self.max_step_s:g} s between two of its times)")
        if t <= self._now:
            return
        self._now = t
        self.updates += 1
        while self._wakeups and self._wakeups[0][0] <= t:
            _, _, fut = heapq.heappop(self._wakeups)
            if not fut.done():
                fut.set_result(None)

    def now(self) -> float:
        return self._now

    def _wakeup_at(self, at_s: float) -> asyncio.Future[None]:
        fut: asyncio.Future[None] = asyncio.get_running_loop().create_future()
        if at_s <= self._now:
            fut.set_result(None)
        else:
            heapq.heappush(self._wakeups, (at_s, next(self._counter), fut))
        return fut

    async def sleep(self, duration_s: float) -> None:
        wake = self._wakeup_at(self._now + max(0.0, duration_s))
        try:
            await wake
        finally:
            wake.cancel()

    async def wait_for(self, awaitable: Awaitable[T], timeout_s: float | None) -> T:
        inner: asyncio.Future[T] = asyncio.ensure_future(awaitable)
        if timeout_s is None:
            return await inner
        wake = self._wakeup_at(self._now + max(0.0, timeout_s))
        either: set[asyncio.Future[Any]] = {inner, wake}
        try:
            await asyncio.wait(either, return_when=asyncio.FIRST_COMPLETED)
        except asyncio.CancelledError:
            inner.cancel()
            raise
        finally:
            wake.cancel()
        if inner.done():
            return inner.result()
        inner.cancel()
        raise TimeoutError(f"no result within {timeout_s:.2f} s of the followed clock")

    def create_task(self, coro: Coroutine[Any, Any, T], name: str) -> asyncio.Task[T]:
        return asyncio.get_running_loop().create_task(coro, name=name)
