"""Disambiguate: ask the person which instance of the ambiguous category is meant.

Reads ``target`` from the blackboard, runs the dialogue as a task, renames the chosen instance to
the plain category name and sets ``scene_clear`` again. If the scene becomes unambiguous on its own
(the person took a banana away), the dialogue is cancelled and the tree goes on without a guess.

A dialogue that fails on purpose (a :class:`core.errors.ClarifyError` with an exit status: no clear
answer, the person's side closed, an unreadable recording) or times out fails the run with its
reason. Any other exception is a bug: it is raised from the tick, so the command line reports an
internal error (exit 3) instead of a task failure that blames the person's answers.

Who resolves: the disambiguator (:data:`bt.behaviours.context.Disambiguator`) resolves the
chosen track in the registry itself, in the same step as its last look at the candidates, so no
tick can act on a set that changed between the answer and the resolution; this behaviour then
records it, even if the category is no longer ambiguous by then. There is no other way: a
disambiguator that returns a choice without resolving it is a bug (:class:`UnresolvedChoiceError`).
"""

from __future__ import annotations

import asyncio
import logging

import py_trees
from py_trees.common import Status

from bt.behaviours.context import EventKind, RunContext, UnresolvedChoiceError
from core.errors import EXIT_INTERNAL_ERROR, exit_status_of

log = logging.getLogger(__name__)


def _expected(error: BaseException) -> bool:
    """A way a dialogue ends on purpose (or times out), not a bug of ours."""
    return isinstance(error, TimeoutError) or exit_status_of(error) != EXIT_INTERNAL_ERROR


class Disambiguate(py_trees.behaviour.Behaviour):
    """Ask which instance of the blackboard's ``target`` is meant; SUCCESS once it is resolved.

    RUNNING while the dialogue runs (it is polled, never awaited: a tick stays instantaneous);
    SUCCESS when the disambiguator resolved its choice, or when the scene stopped being ambiguous
    on its own (the dialogue is then cancelled, nothing is guessed); FAILURE with the run's
    ``abort_reason`` set when the dialogue ended without a usable choice.
    """

    def __init__(self, name: str, context: RunContext) -> None:
        super().__init__(name)
        self.context = context
        self._task: asyncio.Task[str] | None = None
        self._category: str | None = None

    def initialise(self) -> None:
        self._category = self.context.state.blackboard.target
        self._task = None
        if self._category and self.context.services.registry.is_ambiguous(self._category):
            self.context.record(EventKind.DISAMBIGUATION_STARTED, category=self._category,
                                candidates=[n for n, _ in self.context.services.registry.candidates(self._category)])
            self._task = self.context.spawn(self.context.services.disambiguator(self._category), name="dialogue")

    def _clear(self) -> Status:
        self.context.state.blackboard.scene_clear = True
        self.context.state.blackboard.target = None
        return Status.SUCCESS

    def update(self) -> Status:
        category = self._category
        task = self._task
        committed = self.context.services.registry.resolved().get(category) if category is not None else None
        if category is not None and task is not None and task.done() and not task.cancelled() \
                and task.exception() is None and committed is not None:
            self._task = None
            return self._resolved(category, task.result(), committed)
        if task is not None and not task.done() and committed is not None:
            return Status.RUNNING  # chosen and resolved; the dialogue is thanking the person
        if category is None or not self.context.services.registry.is_ambiguous(category):
            if task is not None and not task.done():
                task.cancel()
                self.context.record(EventKind.DISAMBIGUATION_CANCELLED, category=category,
                                    reason="the scene is no longer ambiguous")
            elif task is not None and not task.cancelled():
                error = task.exception()  # a bug is a bug even if the scene cleared meanwhile
                if error is not None and not _expected(error):
                    self._task = None
                    raise error
            self._task = None
            return self._clear()
        assert task is not None  # is_ambiguous held in initialise, or we returned above
        if not task.done():
            return Status.RUNNING
        self._task = None
        if task.cancelled():
            self.context.state.abort_reason = "the dialogue was cancelled"
            return Status.FAILURE
        error = task.exception()
        if error is not None:
            if not _expected(error):
                raise error
            self.context.state.abort_reason = f"could not tell which {category} is meant: {error}"
            self.context.record(EventKind.DISAMBIGUATION_FAILED, category=category, reason=str(error))
            return Status.FAILURE
        raise UnresolvedChoiceError(f"the disambiguator chose {task.result()!r} for {category!r} "
                                    "without resolving it in the registry")

    def _resolved(self, category: str, chosen: str, instance_id: int) -> Status:
        self.context.record(EventKind.RESOLVED, category=category, instance_name=chosen, instance=instance_id)
        return self._clear()

    def terminate(self, new_status: Status) -> None:
        task, self._task = self._task, None
        if task is None:
            return
        if not task.done():
            task.cancel()
        elif not task.cancelled():
            task.exception()  # retrieved, so asyncio does not log it as lost
