"""One run of a learned tree against the world it is given: every part in one asyncio event loop.

Why "given": the same runtime drives the PyBullet YuMi, a real robot or a ROS 2 system. The caller
builds a :class:`World` — a :class:`~core.robot.Robot`, a :class:`Perception` (a camera with a
detector, or any stream of detections), a :class:`~core.clock.Clock` and the person's
:class:`~agent.disambiguation.channel.UserChannel` — and :func:`run_tree` runs the tree in it.
The simulator is one such world (:mod:`agent.simulation` builds it); tests build fake ones.

Tasks (all participants of the world's Clock):

* ``perception`` :func:`perception_loop`: observe, update the frame registry (about 1 Hz); quiet
                 while a manipulation runs (the registry is paused) or the arm occludes the camera;
* ``tick``       :func:`tick_loop`: ticks the py_trees tree at ``tick_hz`` (0.4 Hz, the paper's)
                 and decides when the run is over;
* ``dialogue``   and the skills are started by behaviours as they need them;
* whatever the world runs beside them (``World.background``: the simulator's physics).
"""

from __future__ import annotations

import asyncio
import logging
import time
from collections.abc import Callable, Coroutine, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

from py_trees.common import Status

from agent.disambiguation.channel import Heard, Question, Transcript, UserChannel
from agent.disambiguation.dialogue import (
    DEFAULT_RISK,
    DialogueManager,
    QuestionRecord,
    Resolution,
)
from agent.disambiguation.models import RELATION_KINDS
from agent.disambiguation.questions import QuestionGenerator
from agent.disambiguation.relations import SceneObject
from bt.behaviours.context import EventKind, ExecutionEvent, RunContext, RunServices
from bt.behaviours.disambiguate import Disambiguate
from bt.builder import build_tree
from bt.tree_spec import NodeSpec
from core.clock import Clock
from core.conversation import LISTEN_TIMEOUT_S
from core.robot import Robot
from vision.camera import Camera
from vision.detectors import Detector
from vision.registry import Detection, FrameError, FrameRegistry

log = logging.getLogger(__name__)


class Perception(Protocol):
    """Where the registry's detections come from: a camera with a detector, a log, a ROS topic."""

    async def observe(self) -> Sequence[Detection] | None:
        """The objects seen now (None: no new observation, e.g. a camera that stopped publishing)."""
        ...


class CameraPerception:
    """A :class:`~vision.camera.Camera` and a :class:`~vision.detectors.Detector` as one Perception.

    The detector is pure computation (a network, mask geometry): it runs on a thread so the loop
    keeps going.
    """

    def __init__(self, camera: Camera, detector: Detector) -> None:
        self.camera = camera
        self.detector = detector

    async def observe(self) -> Sequence[Detection]:
        frame = await self.camera.capture()
        return await asyncio.to_thread(self.detector.detect, frame)


#: A coroutine the world runs beside the tree until ``stop`` is set (the simulator's physics).
BackgroundTask = Callable[[asyncio.Event], Coroutine[Any, Any, None]]


@dataclass
class World:
    """Everything a run acts on and hears from; built by the caller, never by the runtime."""

    robot: Robot
    perception: Perception
    clock: Clock
    channel: UserChannel
    #: Where the person stands (base frame, metres): "left" and "right" are theirs.
    user_position_m: tuple[float, float]
    #: The table's centre (base frame, metres), for "on your left side of the table".
    table_centre_m: tuple[float, float]
    background: Sequence[BackgroundTask] = ()


@dataclass(frozen=True)
class RuntimeSettings:
    """How the tree is run, whatever the world; built by the CLI."""

    tick_hz: float = 0.4
    perception_hz: float = 1.0
    policy: str = "paper"
    listen_timeout_s: float = LISTEN_TIMEOUT_S
    max_unclear: int = 2
    #: How often the dialogue assumes an answer is wrong (0 trusts every answer, as the paper did).
    answer_error_rate: float = 0.0
    max_sim_time_s: float = 900.0
    max_failed_ticks: int = 4  # ticks that fail for a reason other than ambiguity before giving up
    #: How many times each action of the tree may start its skill; one more stops the run with the
    #: goal that still does not hold (a goal the skills cannot reach is not retried for ever).
    max_attempts: int = 3
    #: The chance of acting on the wrong candidate the dialogue accepts (it asks until 1 - risk).
    risk: float = DEFAULT_RISK
    #: "analytic" relation models, or "learned": the shipped networks (the paper's RPN and RIN).
    relations: str = "analytic"
    #: A tree without the disambiguation subtree that meets an ambiguous frame waits this long
    #: (clock seconds) for the person to take all but one instance away, then gives up (exit 1).
    ambiguity_wait_s: float = 120.0


def make_question_generator(relations: str, table_centre_m: tuple[float, float]) -> QuestionGenerator:
    """The question generator with the relation models ``relations`` names."""
    if relations == "analytic":
        return QuestionGenerator(table_centre_m=table_centre_m)
    if relations == "learned":
        from agent.disambiguation.models import load_informativeness, load_presence

        return QuestionGenerator(load_presence(), load_informativeness(), table_centre_m=table_centre_m)
    raise ValueError(f"unknown relations {relations!r} (choose from {', '.join(RELATION_KINDS)})")


@dataclass
class RunFigures:
    """Latencies measured in wall time during a run (the bench's figures), milliseconds.

    The runtime measures them around the tree (no behaviour sees them): the tick loop notes when a
    tick found an ambiguity, the person's channel when the first question reaches it.
    """

    #: ambiguity detected (the tick whose condition found it) -> the first question handed to the channel
    question_ready_ms: list[float] = field(default_factory=list)
    #: wall time of each tree.tick() (pure logic)
    tick_ms: list[float] = field(default_factory=list)
    #: how late a 20 ms wall-clock timer fires while the run goes on (event-loop lag)
    loop_lag_ms: list[float] = field(default_factory=list)
    #: perf_counter() of the tick that found the ambiguity now being asked about, None when none waits
    _ambiguity_found_wall_s: float | None = field(default=None, repr=False)

    def ambiguity_found(self, wall_s: float) -> None:
        """A tick that began at ``wall_s`` (perf_counter) found an ambiguity."""
        self._ambiguity_found_wall_s = wall_s

    def question_handed(self, wall_s: float) -> None:
        """A question reached the person's channel at ``wall_s``; the first after an ambiguity counts."""
        if self._ambiguity_found_wall_s is not None:
            self.question_ready_ms.append(1e3 * (wall_s - self._ambiguity_found_wall_s))
            self._ambiguity_found_wall_s = None


@dataclass
class RunOutcome:
    """What happened in a run, as the runtime saw it (no ground truth: a real world has none)."""

    error: str | None  # None on success
    ticks: int
    sim_time_s: float
    questions: list[QuestionRecord] = field(default_factory=list)
    events: list[ExecutionEvent] = field(default_factory=list)
    transcript: list[tuple[float, str, str]] = field(default_factory=list)
    #: node path ("0.1.0") -> its last status
    statuses: dict[str, str] = field(default_factory=dict)
    #: each disambiguation round's outcome with the belief it acted on
    resolutions: list[Resolution] = field(default_factory=list)
    relations: str = "analytic"
    figures: RunFigures = field(default_factory=RunFigures)

    @property
    def success(self) -> bool:
        return self.error is None

    @property
    def resolved(self) -> dict[str, str]:
        """category -> the instance name the person chose."""
        return {e.detail["category"]: e.detail["instance_name"] for e in self.events if e.kind == EventKind.RESOLVED}


# -- perception -------------------------------------------------------------------------------------


async def perceive_once(perception: Perception, registry: FrameRegistry, clock: Clock) -> None:
    """One observation into the registry, unless the arm started or stopped moving meanwhile."""
    epoch = registry.epoch
    detections = await perception.observe()
    if detections is not None and registry.epoch == epoch:
        registry.update(list(detections), clock.now())


async def first_look(perception: Perception, registry: FrameRegistry, clock: Clock, period_s: float) -> None:
    """Look until new objects are confirmed (the registry names them after a few frames)."""
    for k in range(registry.confirm_frames):
        if k:
            await clock.sleep(period_s)
        await perceive_once(perception, registry, clock)


async def perception_loop(perception: Perception, registry: FrameRegistry, robot: Robot, clock: Clock,
                          period_s: float, stop: asyncio.Event) -> None:
    """Observe every ``period_s`` until ``stop``; not while a skill runs or the arm hides the scene."""
    while not stop.is_set():
        if not registry.paused and not robot.occludes_camera():
            await perceive_once(perception, registry, clock)
        await clock.sleep(period_s)


# -- ticking ----------------------------------------------------------------------------------------


@dataclass
class TickOutcome:
    ticks: int = 0
    error: str | None = None
    statuses: dict[str, str] = field(default_factory=dict)


#: Called after every tick with the tick count and the node index (path -> behaviour), e.g. to
#: publish the tree's status; it must return at once (it runs inside the tick task).
TickObserver = Callable[[int, dict[str, Any]], None]


class _Ambiguity:
    """When the tree has no disambiguation subtree: report an ambiguous frame, wait, give up in time.

    Why: the paper's experiment (a) runs the learned tree alone. It must never pick one of two
    bananas; it says at once which category is ambiguous and which instances it sees, keeps
    ticking (taking all but one away lets it go on), and ends after ``ambiguity_wait_s``.
    """

    def __init__(self, ctx: RunContext, clock: Clock, wait_s: float, transcript: Transcript | None) -> None:
        self.ctx = ctx
        self.clock = clock
        self.wait_s = wait_s
        self.transcript = transcript
        self.since: float | None = None
        self.category: str | None = None
        self.candidates: list[str] = []

    def after_tick(self, status: Status) -> str | None:
        """Called after every tick; the reason to stop, or None."""
        bb = self.ctx.state.blackboard
        if not bb.scene_clear:
            category = str(bb.target)
            bb.scene_clear, bb.target = True, None  # nobody else clears it: look afresh next tick
            if self.since is None or category != self.category:
                self.since, self.category = self.clock.now(), category
                self.candidates = [n for n, _ in self.ctx.services.registry.candidates(category)]
                self.ctx.record(EventKind.AMBIGUOUS_WAITING, category=category, candidates=self.candidates)
                line = (f"{category} is ambiguous: I see {', '.join(self.candidates)}. With no way to ask, I wait "
                        f"(at most {self.wait_s:.0f} s) until all but one are taken away.")
                log.warning(line)
                if self.transcript is not None:
                    self.transcript.add(self.clock.now(), "robot", line)
            if self.clock.now() - self.since >= self.wait_s:
                return (f"{category!r} stayed ambiguous ({', '.join(self.candidates)}) for {self.wait_s:.0f} s and the "
                        "tree has no disambiguation subtree: take all but one away, or learn with disambiguation")
            return None
        if self.since is not None and status != Status.FAILURE:
            self.ctx.record(EventKind.AMBIGUITY_CLEARED, category=self.category)
            if self.transcript is not None:
                self.transcript.add(self.clock.now(), "system", f"{self.category} is no longer ambiguous: going on")
            self.since = None
        return None


async def tick_loop(tree: Any, ctx: RunContext, clock: Clock, settings: RuntimeSettings,
                    node_index: dict[str, Any], transcript: Transcript | None = None,
                    figures: RunFigures | None = None, on_tick: TickObserver | None = None) -> TickOutcome:
    """Tick ``tree`` at ``settings.tick_hz`` until it succeeds, is aborted or runs out of time.

    Ticks are pure logic; the long work they start (skills, the dialogue) runs as tasks that the
    final ``interrupt`` cancels. A tick that found an ambiguous frame is followed at once by
    another, so the dialogue starts without waiting a tick period (the question is ready in
    milliseconds, not 2.5 s). A tree without the disambiguation subtree waits for the
    ambiguity to go away (:class:`_Ambiguity`).
    """
    period = 1.0 / settings.tick_hz
    out = TickOutcome()
    failed_ticks = 0
    figures = figures if figures is not None else RunFigures()
    asks = any(isinstance(node, Disambiguate) for node in node_index.values())
    waiting = None if asks else _Ambiguity(ctx, clock, settings.ambiguity_wait_s, transcript)
    again = False
    try:
        while True:
            ctx.state.begin_tick()
            was_clear = bool(ctx.state.blackboard.scene_clear)
            started = time.perf_counter()
            tree.tick()
            figures.tick_ms.append(1e3 * (time.perf_counter() - started))
            out.ticks += 1
            if on_tick is not None:
                on_tick(out.ticks, node_index)
            status = tree.root.status
            log.debug("tick %d at %.1f s: %s", out.ticks, clock.now(), status)
            if status == Status.SUCCESS:
                return out
            if ctx.state.abort_reason is not None:
                out.error = ctx.state.abort_reason
                return out
            ambiguous = not ctx.state.blackboard.scene_clear
            if was_clear and ambiguous:
                figures.ambiguity_found(started)
            if waiting is not None:
                reason = waiting.after_tick(status)
                if reason is not None:
                    out.error = reason
                    return out
            elif was_clear and ambiguous and not again:
                again = True
                continue  # start the dialogue now, not a tick period later
            again = False
            if status == Status.FAILURE and not ambiguous:
                failed_ticks += 1
                if failed_ticks >= settings.max_failed_ticks:
                    out.error = ctx.state.last_failure or "the tree kept failing"
                    return out
            if clock.now() >= settings.max_sim_time_s:
                out.error = f"not finished after {settings.max_sim_time_s:.0f} s"
                return out
            await clock.sleep(period)
    finally:
        out.statuses = {path: node.status.name for path, node in node_index.items()}
        # Terminate whatever still runs (cancels skills and the dialogue); py_trees' ``interrupt``
        # only ends a tick-tock loop, which we do not use, and would leave a skill running.
        tree.root.stop(Status.INVALID)


# -- one run ----------------------------------------------------------------------------------------


def _scene_objects(registry: FrameRegistry, category: str) -> tuple[list[SceneObject], list[SceneObject]]:
    """The candidates of ``category`` and every other object, as the question generator sees them,
    each with its track's identity (the dialogue's belief is about tracks, not names)."""
    candidates = [SceneObject(name, o.category, o.position.copy(), instance_id=o.instance_id)
                  for name, o in registry.candidates(category)]
    others = [SceneObject(registry.name_of(o), o.category, o.position.copy(), instance_id=o.instance_id)
              for o in registry.objects() if o.category != category]
    return candidates, others


async def run_tree(tree_spec: NodeSpec, world: World, settings: RuntimeSettings,
                   registry: FrameRegistry | None = None, transcript: Transcript | None = None,
                   on_tick: TickObserver | None = None) -> RunOutcome:
    """Run ``tree_spec`` in ``world`` to its end; the world's parts are closed by their owner.

    ``registry`` and ``transcript`` may be passed in so the caller can read them as the run goes
    (a simulated person asks the registry which instance a name stands for); ``on_tick`` sees
    every tick (the ROS 2 agent publishes the tree's status and the named frames from it).
    """
    clock = world.clock
    registry = registry if registry is not None else FrameRegistry()
    transcript = transcript if transcript is not None else Transcript()
    figures = RunFigures()
    dialogue = DialogueManager(_TimedChannel(world.channel, lambda: figures.question_handed(time.perf_counter())), clock, policy=settings.policy,
                               generator=make_question_generator(settings.relations, world.table_centre_m),
                               answer_error_rate=settings.answer_error_rate, risk=settings.risk,
                               listen_timeout_s=settings.listen_timeout_s,
                               max_unclear=settings.max_unclear, transcript=transcript)

    async def disambiguate(category: str) -> str:
        """One round about ``category``: the dialogue watches the registry's candidates as it goes
        and resolves the chosen track itself, in the same step as its last look at them."""
        candidates, others = _scene_objects(registry, category)

        def commit(chosen: SceneObject) -> None:
            if chosen.instance_id is None:  # every candidate from _scene_objects has one
                raise FrameError(f"{chosen.name} has no track")
            registry.resolve(category, chosen.instance_id)

        return await dialogue.disambiguate(category, candidates, others, world.user_position_m,
                                           watch=lambda: _scene_objects(registry, category), commit=commit)

    ctx = RunContext(RunServices(world.robot, registry, clock, disambiguate, max_attempts=settings.max_attempts))
    tree, node_index = build_tree(tree_spec, ctx)
    tree.setup()
    stop = asyncio.Event()
    period_s = 1.0 / settings.perception_hz
    background = [clock.create_task(task(stop), name=f"background-{i}") for i, task in enumerate(world.background)]
    outcome = TickOutcome()
    lag_probe = asyncio.create_task(_loop_lag(figures.loop_lag_ms, stop), name="loop-lag")  # not a participant
    try:
        await clock.create_task(first_look(world.perception, registry, clock, period_s), name="first-look")
        perception = clock.create_task(perception_loop(world.perception, registry, world.robot, clock, period_s, stop),
                                       name="perception")
        ticking = clock.create_task(tick_loop(tree, ctx, clock, settings, node_index, transcript, figures, on_tick),
                                    name="tick")
        try:
            outcome = await ticking
        finally:
            stop.set()
        await asyncio.gather(perception, *background)
    finally:
        stop.set()
        for task in background:
            if not task.done():
                task.cancel()
        await lag_probe
    return RunOutcome(error=outcome.error, ticks=outcome.ticks, sim_time_s=clock.now(),
                      questions=list(dialogue.records), events=list(ctx.state.events),
                      transcript=list(transcript.lines), statuses=outcome.statuses,
                      resolutions=list(dialogue.resolutions), relations=settings.relations, figures=figures)


class _TimedChannel:
    """The person's channel, noting when the first question of a round is handed to it (a figure)."""

    def __init__(self, inner: UserChannel, on_ask: Callable[[], None]) -> None:
        self.inner = inner
        self.on_ask = on_ask

    async def say(self, text: str) -> None:
        await self.inner.say(text)

    async def ask(self, question: Question, listen_timeout_s: float) -> Heard:
        self.on_ask()
        return await self.inner.ask(question, listen_timeout_s)

    async def close(self) -> None:
        await self.inner.close()


async def _loop_lag(samples: list[float], stop: asyncio.Event, period_s: float = 0.02) -> None:
    """How late a wall-clock timer fires while the run goes on: the loop's responsiveness.

    Not a clock participant (it sleeps in wall time), so it never holds simulated time back.
    """
    loop = asyncio.get_running_loop()
    while not stop.is_set():
        due = loop.time() + period_s
        await asyncio.sleep(period_s)
        samples.append(1e3 * max(0.0, loop.time() - due))
