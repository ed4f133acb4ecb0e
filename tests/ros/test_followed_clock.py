"""FollowedClock: the agent's time is the /clock it hears, starting at zero, never backwards."""

from __future__ import annotations

import asyncio

import pytest

from ros.clock import FollowedClock


def test_time_starts_at_the_first_stamp_and_never_runs_backwards():
    clock = FollowedClock()
    assert not clock.started and clock.now() == 0.0
    clock.advance_to(100.0)
    clock.advance_to(101.5)
    clock.advance_to(100.7)  # an older stamp (reordered) is ignored
    assert clock.started and clock.now() == pytest.approx(1.5)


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
