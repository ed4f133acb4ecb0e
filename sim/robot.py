"""SimRobot: the :class:`core.robot.Robot` interface on the simulated YuMi.

A skill (:mod:`sim.skills`) is planned on the kinematics worker (:mod:`sim.skill_planner`), then
streamed as joint targets to the physics client at ``control_hz`` (:mod:`sim.motion`), sleeping on
the injected Clock between control steps; the physics task (:func:`sim.physics.run_physics`) moves
the arm in between. Under a SimClock a pick-and-drop takes about ten simulated seconds and about a
second of wall time.

This facade adds what a caller of the protocol needs beyond the skills: instantaneous queries of
cached state, a check that physics runs, and parking: a skill cancelled (the tree was
preempted) or failed (a slip, a missed grasp) mid-way leaves its empty arm over the table, so the
arm is taken home in the background, the next skill waits for it, and :meth:`SimRobot.occludes_camera` says perception should wait too.

Fault injection: ``slip_probability`` (per transport, from the world's seeded generator) or
:meth:`SimRobot.force_slip` (in the pick, the carry or over the target) lets the next transport drop the object, which the skill reports as
:class:`~core.robot.ObjectSlippedError`.
"""

from __future__ import annotations

import asyncio
import logging

import numpy as np

from core.clock import Clock
from core.pose import Pose
from sim.motion import MotionSettings
from core.robot import SLIP_PHASES, SkillError
from sim.skills import PhysicsNotRunningError, Skills, require_physics
from sim.world import SimWorld

log = logging.getLogger(__name__)


class SimRobot:
    """The YuMi in :class:`SimWorld` behind the :class:`core.robot.Robot` protocol."""

    def __init__(self, world: SimWorld, clock: Clock, settings: MotionSettings | None = None) -> None:
        self.world = world
        self.clock = clock
        self.settings = settings or MotionSettings()
        self._skills = Skills(world, clock, self.settings, planner_seed=int(world.rng.integers(1 << 31)))
        self._parking: asyncio.Task[None] | None = None

    @property
    def last_arm(self) -> str | None:
        """The arm the latest pick chose (for tests and reports)."""
        return self._skills.last_arm

    @property
    def last_release_m(self) -> np.ndarray | None:
        """The release point of the latest drop/place, after the rim adjustment (for tests, reports)."""
        return self._skills.last_release_m

    # -- instantaneous queries (cached state only) -----------------------------------------------

    def gripper_is_open(self) -> bool:
        return self.world.arms[self._acting_arm()].gripper_open

    def is_holding(self) -> bool:
        return any(state.held is not None for state in self.world.arms.values())

    def held_object(self) -> str | None:
        """Scene id of the held object, or None (ground truth, for tests and reports)."""
        return self.world.held_object()

    def force_slip(self, phase: str = "pick") -> None:
        """Make the next transport of a held object in ``phase`` lose it (fault injection).

        Phases (:data:`core.robot.SLIP_PHASES`): ``pick`` the lift, ``carry`` on the way to the
        target, ``drop`` over it, on the last descent of a drop or place.
        """
        if phase not in SLIP_PHASES:
            raise ValueError(f"unknown slip phase {phase!r} (choose from {', '.join(SLIP_PHASES)})")
        self._skills.slip_next = phase

    def _acting_arm(self) -> str:
        for arm, state in self.world.arms.items():
            if state.held is not None:
                return arm
        return self._skills.next_arm

    # -- skills ------------------------------------------------------------------------------------

    async def open_gripper(self) -> None:
        """Open every gripper that holds nothing."""
        require_physics(self.world)
        await self._skills.open_gripper()

    async def pick(self, grasp_in_base: Pose, release_hint: Pose | None = None) -> None:
        """Approach from above, close on the object at ``grasp_in_base``, lift and verify the hold.

        ``release_hint``: where the object will be dropped or placed next (tool pose), if known;
        the arm must reach it too, else :class:`~core.robot.UnreachableError` before anything moves.
        """
        require_physics(self.world)
        await self._await_parking()
        try:
            await self._skills.pick(grasp_in_base, release_hint)
        except (asyncio.CancelledError, SkillError):
            self._park_after_stop()
            raise

    async def drop(self, release_in_base: Pose) -> None:
        """Carry the held object over ``release_in_base`` (tool pose), let go and retreat."""
        await self._release_at(release_in_base, lower=False)

    async def place(self, place_in_base: Pose) -> None:
        """Lower the held object until the tool reaches ``place_in_base``, release and retreat."""
        await self._release_at(place_in_base, lower=True)

    async def home(self) -> None:
        """Move every empty arm back to its home pose (out of the camera's way), up first."""
        require_physics(self.world)
        await self._skills.home_idle(except_arm=None)

    async def _release_at(self, pose: Pose, lower: bool) -> None:
        require_physics(self.world)
        await self._await_parking()
        try:
            await self._skills.release(pose, lower)
        except (asyncio.CancelledError, SkillError):
            self._park_after_stop()
            raise

    # -- parking after a cancelled skill ------------------------------------------------------------

    def occludes_camera(self) -> bool:
        """An arm is still on its way home (core.robot.Robot): it hides part of the table."""
        return self.is_parking()

    def is_parking(self) -> bool:
        """True while an arm left mid-way by a cancelled skill is still on its way home."""
        return self._parking is not None and not self._parking.done()

    async def wait_parked(self, timeout_s: float = 30.0) -> None:
        """Wait until a cancelled skill's arm is home again (perception may look then)."""
        await self._await_parking(timeout_s)

    def _park_after_stop(self) -> None:
        """A skill was cancelled or failed mid-way: take its empty arm home in the background.

        Why: an arm left hovering over the table occludes the objects from the camera and is in
        the other arm's way. After a slip in the lift it hovers right over the fallen object: the
        camera would miss it long enough to forget it, and the tree could not pick it up again. An arm holding an object keeps it (the next drop carries it on).
        The next skill waits for the parking first.
        """
        if self.is_parking() or not self.world.physics_running:
            return
        self._parking = self.clock.create_task(self._park(), "sim-robot-park")

    async def _park(self) -> None:
        try:
            await self._skills.park()
        except Exception as exc:  # noqa: BLE001 - parking is best effort; the next skill plans from where it is
            log.warning("parking after a cancelled skill failed: %s", exc)

    async def _await_parking(self, timeout_s: float = 30.0) -> None:
        task = self._parking
        if task is None:
            return
        if not task.done():
            try:
                await self.clock.wait_for(asyncio.shield(task), timeout_s)
            except TimeoutError:
                log.warning("an arm is still parking after %.0f s; planning from where it is", timeout_s)
        self._parking = None


__all__ = ["SimRobot", "MotionSettings", "PhysicsNotRunningError"]
