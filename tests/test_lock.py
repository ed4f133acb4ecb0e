"""The lock files agree with pyproject.toml, and scripts/check_lock.py (run by the test command) says when not."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import REPO

CHECK = REPO / "scripts" / "check_lock.py"


def check(pyproject: Path, requirements: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, str(CHECK), "--pyproject", str(pyproject), "--requirements",
                           str(requirements)], capture_output=True, text=True, timeout=60)


@pytest.fixture
def copies(tmp_path: Path) -> tuple[Path, Path]:
    """pyproject.toml and requirements/ copied, for a test to change one of them."""
    shutil.copytree(REPO / "requirements", tmp_path / "requirements")
    shutil.copy(REPO / "pyproject.toml", tmp_path / "pyproject.toml")
    return tmp_path / "pyproject.toml", tmp_path / "requirements"


def edit(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert old in text, f"{old!r} is not in {path}"
    path.write_text(text.replace(old, new, 1))


def test_the_committed_locks_agree_with_pyproject() -> None:
    result = check(REPO / "pyproject.toml", REPO / "requirements")
    assert result.returncode == 0, result.stderr


def test_every_pin_of_the_locks_is_exact_and_hashed() -> None:
    for name in ("test.txt", "demo.txt", "uv.txt"):
        text = (REPO / "requirements" / name).read_text()
        pins = re.findall(r"^([A-Za-z0-9][\w.-]*)(\S*) \\$", text, flags=re.MULTILINE)
        assert pins, name
        assert all(spec.startswith("==") for _, spec in pins), name
        assert text.count("==") <= text.count("--hash=sha256:"), name


def test_the_demo_lock_leaves_out_what_the_demo_does_not_use() -> None:
    demo = (REPO / "requirements" / "demo.txt").read_text()
    for package in ("torch", "transformers", "matplotlib", "pytest", "mypy", "ros-jazzy-rclpy"):
        assert not re.search(rf"^{package}==", demo, flags=re.MULTILINE), package


@pytest.mark.parametrize(("old", "new", "named"), [
    ('    "pydantic>=2.6",\n', '    "pydantic>=2.6",\n    "requests>=2",\n', "requests"),  # a new dependency
    ('"numpy>=1.26"', '"numpy>=9"', "numpy"),  # a range the locked version is outside
    ('    "matplotlib>=3.7",\n', "", "matplotlib"),  # a dependency dropped, still locked as one
    ('"pytest>=8"', '"pytest>=8", "pytest-timeout>=2"', "pytest-timeout"),  # a new test dependency
], ids=["added", "narrowed", "removed", "added-to-an-extra"])
def test_a_changed_pyproject_is_caught(copies: tuple[Path, Path], old: str, new: str, named: str) -> None:
    pyproject, requirements = copies
    edit(pyproject, old, new)
    result = check(pyproject, requirements)
    assert result.returncode == 1
    assert all(line.startswith("check_lock: ") and line.endswith("run scripts/lock.sh")
               for line in result.stderr.strip().splitlines())
    assert named in result.stderr


def test_a_demo_pin_apart_from_the_test_lock_is_caught(copies: tuple[Path, Path]) -> None:
    pyproject, requirements = copies
    demo = requirements / "demo.txt"
    version = re.search(r"^numpy==(\S+) ", demo.read_text(), flags=re.MULTILINE)
    assert version
    edit(demo, f"numpy=={version.group(1)} ", "numpy==1.26.0 ")
    result = check(pyproject, requirements)
    assert result.returncode == 1 and "numpy==1.26.0" in result.stderr


def test_a_pin_without_its_hashes_is_caught(copies: tuple[Path, Path]) -> None:
    pyproject, requirements = copies
    lock = requirements / "test.txt"
    text = lock.read_text()
    match = re.search(r"^(pyyaml==\S+) \\\n((?:    --hash=\S+(?: \\)?\n)+)", text, flags=re.MULTILINE)
    assert match
    lock.write_text(text.replace(match.group(0), match.group(1) + "\n"))
    result = check(pyproject, requirements)
    assert result.returncode == 1 and "pyyaml without a hash" in result.stderr


def test_an_unreadable_lock_is_one_line_and_exit_2(copies: tuple[Path, Path]) -> None:
    pyproject, requirements = copies
    (requirements / "test.txt").unlink()
    result = check(pyproject, requirements)
    assert result.returncode == 2
    assert len(result.stderr.strip().splitlines()) == 1 and "test.txt" in result.stderr
