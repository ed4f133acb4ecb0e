"""Disambiguate: ask the person which instance of the ambiguous category is meant.

Reads ``target`` from the blackboard, runs the dialogue as a task, renames the chosen instance to
the plain category name and sets ``scene_clear`` again. If the scene becomes unambiguous on its own
(the person took a banana away), the dialogue is cancelled and the tree goes on without a guess.

A dialogue that fails on purpose (a :class:`core.errors.ClarifyError` with an exit status: no clear
answer, the person's side closed, an unreadable recording) or times out fails the run with its
reason. Any other exception is a bug: it is raised from the tick, so the command line reports an
internal error (exit 3) instead of a task failure that blames the person's answers.

Who resolves: the runtime's disambiguator resolves the chosen track in the registry itself, in the
same step as its last look at the candidates (so no tick can act on a set that changed between the
answer and the resolution); this behaviour then records it, even if the category is no longer
ambiguous by then. A disambiguator that only returns a name (a test's) has it resolved here, at
the tick, and only while the category is still ambiguous.
"""

from __future__ import annotations

import asyncio
import logging
from typing import Any

import py_trees
from py_trees.common import Status

from bt.behaviours.context import EventKind, ExecutionContext
from core.errors import EXIT_INTERNAL_ERROR, exit_status_of
from vision.registry import FrameError

log = logging.getLogger(__name__)


def _expected(error: BaseException) -> bool:
    """A way a dialogue ends on purpose (or times out), not a bug of ours."""
    return isinstance(error, TimeoutError) or exit_status_of(error) != EXIT_INTERNAL_ERROR


class Disambiguate(py_trees.behaviour.Behaviour):
    def __init__(self, name: str, context: ExecutionContext) -> None:
        super().__init__(name)
        self.context = context
        self._task: asyncio.Task[str] | None = None
        self._category: str | None = None

    def initialise(self) -> None:
        self._category = self.context.blackboard.target
        self._task = None
        if self._category and self.context.registry.is_ambiguous(self._category):
            self.context.record(EventKind.DISAMBIGUATION_STARTED, category=self._category,
                                candidates=[n for n, _ in self.context.registry.candidates(self._category)])
            self._task = self.context.spawn(self.context.disambiguator(self._category), name="dialogue")

    def _clear(self) -> Status:
        self.context.blackboard.scene_clear = True
        self.context.blackboard.target = None
        return Status.SUCCESS

    def update(self) -> Status:
        category = self._category
        task = self._task
        committed = self.context.registry.resolved().get(category) if category is not None else None
        if category is not None and task is not None and task.done() and not task.cancelled() \
                and task.exception() is None and committed is not None:
            self._task = None
            return self._resolved(category, task.result(), committed)
        if task is not None and not task.done() and committed is not None:
            return Status.RUNNING  # chosen and resolved; the dialogue is thanking the person
        if category is None or not self.context.registry.is_ambiguous(category):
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
            self.context.abort_reason = "the dialogue was cancelled"
            return Status.FAILURE
        error = task.exception()
        if error is not None:
            if not _expected(error):
                raise error
            self.context.abort_reason = f"could not tell which {category} is meant: {error}"
            self.context.record(EventKind.DISAMBIGUATION_FAILED, category=category, reason=str(error))
            return Status.FAILURE
        chosen: Any = task.result()
        try:
            obj = self.context.registry.lookup(chosen)
            self.context.registry.resolve(category, obj.instance_id)
        except FrameError as exc:
            self.context.abort_reason = f"the chosen {category} is gone: {exc}"
            return Status.FAILURE
        return self._resolved(category, chosen, obj.instance_id)

    def _resolved(self, category: str, chosen: Any, instance_id: int) -> Status:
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
