"""Errors the command line turns into exit statuses with a one-line reason.

Why: libraries raise their own typed errors (DemonstrationError, SceneError, AudioError, …); a
command translates them at its boundary into one of these, so ``main`` needs to know only two.

    CommandError
    ├── BadInputError      exit 2: a file, option or answer the user gave cannot be used
    └── TaskFailedError    exit 1: the input was fine, the robot did not finish the task
"""

from __future__ import annotations


class CommandError(RuntimeError):
    exit_status = 1


class BadInputError(CommandError):
    exit_status = 2


class TaskFailedError(CommandError):
    exit_status = 1
