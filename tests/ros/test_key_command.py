"""``clarify-bt ros keygen`` and the nodes' key check: a node without a usable key does not start
(one line, exit 2), before any work."""

from __future__ import annotations

import os
import stat
import subprocess
import sys

import pytest

from tests.conftest import REPO


def _clarify(*args: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    environment = {k: v for k, v in os.environ.items() if k != "CLARIFY_BT_ROS_KEY"} | (env or {})
    return subprocess.run([sys.executable, "-m", "agent", *args], cwd=REPO, text=True, capture_output=True,
                          timeout=120, env=environment)


def test_keygen_writes_an_owner_only_key_once(tmp_path):
    key = tmp_path / "ros.key"
    made = _clarify("ros", "keygen", "-o", str(key))
    assert made.returncode == 0, made.stderr
    assert stat.S_IMODE(key.stat().st_mode) == 0o600 and len(key.read_text().strip()) == 64
    again = _clarify("ros", "keygen", "-o", str(key))
    assert again.returncode == 2 and len(again.stderr.strip().splitlines()) == 1 and "exists" in again.stderr


@pytest.mark.parametrize("role", [("sim", "--scene", "tests/data/two_bananas_left.yaml"), ("agent", "--tree", "t.yaml"),
                                  ("voice", "--input", "text")])
def test_a_node_without_a_usable_key_does_not_start(tmp_path, role):
    missing = _clarify("ros", *role)
    assert missing.returncode == 2, missing.stderr
    assert missing.stderr.strip().splitlines() == [missing.stderr.strip()]
    assert "no key file" in missing.stderr and "clarify-bt ros keygen -o FILE" in missing.stderr
    key = tmp_path / "ros.key"
    assert _clarify("ros", "keygen", "-o", str(key)).returncode == 0
    key.chmod(0o644)
    shared = _clarify("ros", *role, "--key", str(key))
    assert shared.returncode == 2 and "readable by others" in shared.stderr, shared.stderr
    assert len(shared.stderr.strip().splitlines()) == 1
