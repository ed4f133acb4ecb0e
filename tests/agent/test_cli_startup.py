"""The CLI starts light: building the parser (``--help``, a bad option, a missing file) loads none
of the heavy libraries; each command imports what it needs when it runs.

Why: every ``clarify-bt`` subprocess of the suite and of the bench pays the parser's imports, and
sklearn+scipy alone cost seconds of CPU at module import (docs/measurements.md).
"""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from tests.conftest import REPO

#: Libraries that cost from 0.1 s to seconds to import and that no command needs to check its inputs.
#: (pydantic, ~50 ms, is left out: it is how scene and tree files are validated, which a bad-input call
#: rightly does.)
HEAVY = ("sklearn", "scipy", "torch", "transformers", "pybullet", "vosk", "pocketsphinx", "matplotlib", "PIL",
         "sounddevice", "rclpy", "tqdm", "rich", "cv2")

#: Builds the parser, runs the CLI with the given arguments, prints the heavy modules then loaded.
PROBE = (
    "import json, sys\n"
    "from agent.cli import main\n"
    "status = main(sys.argv[2:])\n"
    "heavy = sorted({m.split('.')[0] for m in sys.modules} & set(json.loads(sys.argv[1])))\n"
    "print(json.dumps({'status': status, 'heavy': heavy}))\n"
)


def _probe(*args: str) -> dict[str, object]:
    result = subprocess.run([sys.executable, "-c", PROBE, json.dumps(HEAVY), *args], cwd=REPO, text=True,
                            capture_output=True, timeout=120)
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout.strip().splitlines()[-1])


@pytest.mark.parametrize(("args", "status"), [
    ((), 2),
    (("run", "--tree", "/nonexistent/tree.yaml", "--scene", "x"), 2),
    (("learn", "/nonexistent/demos"), 2),
    (("export", "/nonexistent/tree.yaml", "--format", "paper"), 2),
    (("bench", "--rounds", "0"), 2),
])
def test_parsing_and_bad_input_load_no_heavy_library(args, status):
    outcome = _probe(*args)
    assert outcome == {"status": status, "heavy": []}
