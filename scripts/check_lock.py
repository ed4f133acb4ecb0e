"""Says whether the lock files still agree with pyproject.toml; exit 0 when they do, 1 with one line each when not.

Why a check of our own: the quickstart installs only from the locks (requirements/*.txt, made by
scripts/lock.sh), so a dependency added to or changed in pyproject.toml without refreshing them would
never be installed, and the test command would test something other than what pyproject.toml says.
Agreement means: every requirement of the package and of the extras the test command uses is pinned
in test.txt at a version its range admits, nothing is pinned as a direct dependency that pyproject.toml
no longer names, every pin carries hashes, and demo.txt pins what demo.in names (each one of the
package's dependencies) at exactly test.txt's versions, as uv.txt pins the installer (one resolution,
its subsets).

Run by the test command before anything else; ``--pyproject`` and ``--requirements`` point it elsewhere
(its tests do).
"""

from __future__ import annotations

import argparse
import re
import sys
import tomllib
from dataclasses import dataclass
from pathlib import Path

from packaging.markers import default_environment
from packaging.requirements import InvalidRequirement, Requirement
from packaging.utils import canonicalize_name
from packaging.version import InvalidVersion, Version

REPO = Path(__file__).resolve().parents[1]
#: The extras the test command installs (scripts/quickstart.sh), locked in test.txt.
TEST_EXTRAS = ("test", "ros")
#: The platform the locks are made for (scripts/lock.sh): markers are evaluated as there.
LOCK_ENVIRONMENT = {**default_environment(), "python_version": "3.11", "python_full_version": "3.11.7",
                    "sys_platform": "linux", "platform_system": "Linux", "platform_machine": "x86_64",
                    "os_name": "posix", "implementation_name": "cpython",
                    "platform_python_implementation": "CPython"}
#: The direct dependency of a locked package, as uv's ``# via`` note names it.
_VIA_PROJECT = re.compile(r"#\s+(?:via\s+)?clarify-bt \(pyproject\.toml\)")
_PIN = re.compile(r"^([A-Za-z0-9][A-Za-z0-9._-]*)==(\S+)")


class LockError(Exception):
    """A lock or pyproject.toml that cannot be read at all."""


@dataclass(frozen=True)
class Pin:
    """One locked package: its version, whether it has hashes, whether pyproject.toml asked for it directly."""

    version: str
    hashed: bool
    direct: bool


def read_pins(path: Path) -> dict[str, Pin]:
    """The pins of a requirements file written by ``uv pip compile --generate-hashes``."""
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except OSError as exc:
        raise LockError(f"{path}: cannot read it ({exc.strerror})") from exc
    pins: dict[str, Pin] = {}
    name = ""
    for line in lines:
        match = _PIN.match(line)
        if match:
            name = canonicalize_name(match.group(1))
            pins[name] = Pin(match.group(2).rstrip("\\ "), "--hash=" in line, False)
        elif name and line.strip().startswith("--hash="):
            pins[name] = Pin(pins[name].version, True, pins[name].direct)
        elif name and _VIA_PROJECT.search(line):
            pins[name] = Pin(pins[name].version, pins[name].hashed, True)
        elif line and not line[0].isspace():
            name = ""
    if not pins:
        raise LockError(f"{path}: no pinned package in it (was it written by scripts/lock.sh?)")
    return pins


def demo_inputs(path: Path) -> list[str]:
    """The package names ``demo.in`` lists (one a line, ``#`` comments)."""
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except OSError as exc:
        raise LockError(f"{path}: cannot read it ({exc.strerror})") from exc
    return [canonicalize_name(line.split("#")[0].strip()) for line in lines if line.split("#")[0].strip()]


def project_requirements(pyproject: Path, extras: tuple[str, ...]) -> list[Requirement]:
    """The package's requirements and those of ``extras`` that apply on the locked platform."""
    try:
        project = tomllib.loads(pyproject.read_text(encoding="utf-8"))["project"]
    except (OSError, tomllib.TOMLDecodeError, KeyError) as exc:
        raise LockError(f"{pyproject}: not a readable pyproject.toml with a [project] table ({exc})") from exc
    texts = list(project.get("dependencies", []))
    for extra in extras:
        texts += project.get("optional-dependencies", {}).get(extra, [])
    requirements = []
    for text in texts:
        try:
            requirement = Requirement(text)
        except InvalidRequirement as exc:
            raise LockError(f"{pyproject}: {text!r} is not a requirement ({exc})") from exc
        if requirement.marker is None or requirement.marker.evaluate(LOCK_ENVIRONMENT):
            requirements.append(requirement)
    return requirements


def disagreements(pyproject: Path, requirements: Path) -> list[str]:
    """Every way the locks and pyproject.toml disagree, one sentence each (empty when they agree)."""
    problems: list[str] = []
    test_lock, demo_lock, installer_lock = (requirements / name for name in ("test.txt", "demo.txt", "uv.txt"))
    test_pins, demo_pins = read_pins(test_lock), read_pins(demo_lock)
    wanted = {canonicalize_name(r.name): r for r in project_requirements(pyproject, TEST_EXTRAS)}
    for name, requirement in sorted(wanted.items()):
        pin = test_pins.get(name)
        if pin is None:
            problems.append(f"{test_lock.name} does not lock {requirement}, which pyproject.toml asks for")
            continue
        try:
            admitted = requirement.specifier.contains(Version(pin.version), prereleases=True)
        except InvalidVersion:
            admitted = False
        if not admitted:
            problems.append(f"{test_lock.name} locks {name}=={pin.version}, outside pyproject.toml's {requirement}")
        elif not pin.direct:
            problems.append(f"{test_lock.name} locks {name} only for another package, not for pyproject.toml's {requirement}")
    for name, pin in sorted(test_pins.items()):
        if pin.direct and name not in wanted:
            problems.append(f"{test_lock.name} locks {name} as a direct dependency, which pyproject.toml no longer names")
    for lock, pins in ((test_lock, test_pins), (demo_lock, demo_pins)):
        problems += [f"{lock.name} pins {name} without a hash" for name, pin in sorted(pins.items()) if not pin.hashed]
    package_names = {canonicalize_name(r.name) for r in project_requirements(pyproject, ())}
    for name in demo_inputs(requirements / "demo.in"):
        if name not in package_names:
            problems.append(f"demo.in names {name}, which is not among pyproject.toml's dependencies")
        elif name not in demo_pins:
            problems.append(f"{demo_lock.name} does not lock {name}, which demo.in names")
    for name, pin in sorted({**read_pins(installer_lock), **demo_pins}.items()):
        other = test_pins.get(name)
        if other is None or other.version != pin.version:
            found = f"{other.version}" if other else "nothing"
            problems.append(f"{demo_lock.name} or {installer_lock.name} locks {name}=={pin.version}, {test_lock.name} {found}")
    return problems


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pyproject", type=Path, default=REPO / "pyproject.toml")
    parser.add_argument("--requirements", type=Path, default=REPO / "requirements",
                        help="the folder with test.txt, demo.txt and uv.txt")
    args = parser.parse_args(argv)
    try:
        problems = disagreements(args.pyproject, args.requirements)
    except LockError as exc:
        print(f"check_lock: {exc}", file=sys.stderr)
        return 2
    for problem in problems:
        print(f"check_lock: {problem}; run scripts/lock.sh", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
