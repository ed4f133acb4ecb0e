"""The error root, and the one table that maps an error to the command line's exit status.

Why: every package raises its own typed errors (SceneError, TreeFileError, AudioFileError,
SkillError, …). Each derives from one of the two kinds below, so the command line needs to know
only :func:`exit_status_of` and no list of errors per command can drift out of date.

    ClarifyError                 every error raised on purpose; its message is one line
    ├── BadInputError    exit 2  a file, option, answer or device the user gave cannot be used
    │   (SceneError, TreeFileError, DemonstrationError, SpeechError, ScenarioError, …)
    │   └── MissingDependencyError  a feature's library is not in this environment
    └── TaskFailedError  exit 1  the input was fine; the robot did not finish the task
        (SkillError, DisambiguationFailedError, …)

A :class:`ClarifyError` of neither kind (``WorkerClosedError``, ``ClockDeadlockError``) is a bug
in our own code: exit 3, "internal error", like any other unexpected exception.
"""

from __future__ import annotations

#: Exit statuses (contract: docs/design.md, 'Exit statuses').
EXIT_SUCCESS = 0
EXIT_TASK_FAILED = 1
EXIT_BAD_INPUT = 2
EXIT_INTERNAL_ERROR = 3


class ClarifyError(Exception):
    """Root of every error clarify-bt raises on purpose."""


class BadInputError(ClarifyError):
    """A file, option, answer or device the user gave cannot be used (exit 2)."""


class MissingDependencyError(BadInputError):
    """A feature's library is not installed here (the demo's environment holds only what the demo uses)."""


def missing_dependency(package: str, feature: str) -> MissingDependencyError:
    """The one-line refusal of a feature whose ``package`` is not installed, with the way to install it."""
    return MissingDependencyError(
        f"{feature} needs the Python package {package}, which this environment does not have (the demo's "
        f"environment holds only what the demo uses): install it with `pip install {package}`, or the whole "
        f"locked environment with scripts/quickstart.sh test")


class TaskFailedError(ClarifyError):
    """The input was fine, but the robot did not finish the task (exit 1)."""


_EXIT_STATUS: tuple[tuple[type[ClarifyError], int], ...] = (
    (BadInputError, EXIT_BAD_INPUT),
    (TaskFailedError, EXIT_TASK_FAILED),
)


def exit_status_of(error: BaseException) -> int:
    """The command line's exit status for ``error`` (the one place this is decided)."""
    for kind, status in _EXIT_STATUS:
        if isinstance(error, kind):
            return status
    return EXIT_INTERNAL_ERROR
