"""The one way sim/ loads PyBullet: on first use, with its import-time banner silenced.

Why on first use: importing pybullet costs about 0.25 s of CPU, and ``sim.scene`` (validating a
scene file, which every ``run`` and ``demo`` does before any work, even on bad input) needs none of
it. Why silenced: pybullet's C code prints its build time to stderr on import, and a command's
stderr is kept for its one-line reason (README: exit statuses).
"""

from __future__ import annotations

import os
import sys
from typing import Any


def load_pybullet() -> Any:
    """The pybullet module, imported once with file descriptor 2 pointed at /dev/null."""
    loaded = sys.modules.get("pybullet")
    if loaded is not None:
        return loaded
    sys.stderr.flush()
    saved = os.dup(2)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 2)
        import pybullet
    finally:
        os.dup2(saved, 2)
        os.close(saved)
        os.close(devnull)
    return pybullet
