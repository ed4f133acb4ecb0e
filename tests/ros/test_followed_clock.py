"""FollowedClock: the agent's time is the /clock it hears, starting at zero, never backwards."""

from __future__ import annotations

import asyncio

import pytest

from ros.clock import ClockJumpError, FollowedClock


def test_time_starts_at_the_first_stamp_and_a_clock_that_runs_backwards_is_refused():
    clock = FollowedClock()
    assert not clock.started and clock.now() == 0.0
    clock.advance_to(100.0)
    clock.advance_to(101.5)
    clock.advance_to(101.5)  # the same time again moves nothing
    with pytest.raises(ClockJumpError, match="ran backwards from 101.500 s to 100.700 s"):
        clock.advance_to(100.7)
    assert clock.started and clock.now() == pytest.approx(1.5)


def test_a_jump_beyond_the_bound_is_refused_and_wakes_no_sleeper():
    async def main() -> tuple[bool, float]:
        clock = FollowedClock(max_step_s=2.0)
        clock.advance_to(10.0)
        sleeper = asyncio.get_running_loop().create_task(clock.sleep(5.0))
        await asyncio.sleep(0)
        with pytest.raises(ClockJumpError, match="jumped 2e\\+09 s forward"):
            clock.advance_to(2e9)
        await asyncio.sleep(0)
        done = sleeper.done()
        sleeper.cancel()
        return done, clock.now()

    done, now = asyncio.run(main())
    assert not done and now == 0.0


def test_sleep_wakes_when_the_followed_time_passes_its_deadline_not_before():
    async def main() -> list[float]:
        clock = FollowedClock()
        clock.advance_to(10.0)
        woke: list[float] = []

        async def sleeper() -> None:
            await clock.sleep(2.0)
            woke.append(clock.now())

        task = asyncio.get_running_loop().create_task(sleeper())
        await asyncio.sleep(0)  # the sleeper starts at 0 s: its deadline is 2 s
        for t in (10.5, 11.0, 11.9):
            clock.advance_to(t)
            await asyncio.sleep(0)
        assert woke == []
        clock.advance_to(12.25)
        await asyncio.wait_for(task, 5.0)
        return woke

    assert asyncio.run(main()) == [pytest.approx(2.25)]


def test_wait_for_times_out_on_followed_time_and_returns_a_result_in_time():
    async def main() -> None:
        clock = FollowedClock()
        clock.advance_to(0.0)
        never: asyncio.Future[int] = asyncio.get_running_loop().create_future()
        waiting = asyncio.ensure_future(clock.wait_for(never, 1.0))
        await asyncio.sleep(0)
        clock.advance_to(1.01)
        with pytest.raises(TimeoutError):
            await waiting
        assert never.cancelled()
        soon: asyncio.Future[int] = asyncio.get_running_loop().create_future()
        asyncio.get_running_loop().call_soon(soon.set_result, 7)
        assert await clock.wait_for(soon, 1.0) == 7

    asyncio.run(main())
