"""A ROS_DOMAIN_ID of its own for every test that runs nodes, with discovery kept on this machine,
and a key of its own (ros.auth) that its nodes share, as one installation's nodes do.

Why a lock: tests run side by side (pytest-xdist, other checkouts on the same machine); two tests
on one domain would hear each other's nodes. Each domain is held by an flock on a file in the
temp folder, released when the test ends or its process dies.
"""

from __future__ import annotations

import fcntl
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path

import pytest

#: Domains ROS 2 allows on Linux with the default ports (0 is everyone's default: skipped).
DOMAINS = range(1, 102)


@pytest.fixture
def ros_domain() -> Iterator[int]:
    start = os.getpid() % len(DOMAINS)
    for k in range(len(DOMAINS)):
        domain = DOMAINS[(start + k) % len(DOMAINS)]
        handle = open(Path(tempfile.gettempdir()) / f"clarify-bt-ros-domain-{domain}.lock", "w")
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            handle.close()
            continue
        try:
            yield domain
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)
            handle.close()
        return
    pytest.fail("every ROS_DOMAIN_ID from 1 to 101 is taken by a running test")


@pytest.fixture
def ros_key_file(tmp_path: Path) -> Path:
    """A fresh key for this test's nodes (mode 0600, as ``clarify-bt ros keygen`` writes it)."""
    from ros.auth import write_key_file

    path = tmp_path / "ros.key"
    write_key_file(path)
    return path


@pytest.fixture
def ros_key(ros_key_file: Path) -> bytes:
    from ros.auth import load_key

    return load_key(ros_key_file)


@pytest.fixture
def ros_env(ros_domain: int, ros_key_file: Path) -> dict[str, str]:
    """The environment for node processes: this test's domain and key, localhost discovery only."""
    from ros.auth import KEY_ENV

    return {**os.environ, "ROS_DOMAIN_ID": str(ros_domain), "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST",
            "HF_HUB_OFFLINE": "1", "PYTHONUNBUFFERED": "1", KEY_ENV: str(ros_key_file)}
