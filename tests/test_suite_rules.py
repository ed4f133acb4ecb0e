"""Rules the test suite keeps: an import error of ours or of a hard dependency fails, never skips.

Why: ``pytest.importorskip("bt.x")`` (or ``try: import torch except ImportError: pytest.skip``)
turns a broken import into a green run with a skip nobody reads. Skips are for what lives outside
the checkout (../shared data, Xvfb, a sound card), and say so.
"""

from __future__ import annotations

import ast
import re
import tomllib
from collections.abc import Mapping
from importlib import metadata
from pathlib import Path

from tests.conftest import REPO

PROJECT_PACKAGES = {"core", "agent", "speech", "vision", "bt", "sim"}


def _normalised(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def hard_dependencies() -> set[str]:
    """Distribution names in pyproject's [project].dependencies, normalised."""
    project = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]
    return {_normalised(re.split(r"[<>=!~;\[ ]", spec, maxsplit=1)[0]) for spec in project["dependencies"]}


def must_import(module: str, hard: set[str], distributions: Mapping[str, list[str]]) -> bool:
    top = module.split(".")[0]
    return top in PROJECT_PACKAGES or any(_normalised(d) in hard for d in distributions.get(top, []))


def skipped_imports(path: Path) -> list[tuple[int, str]]:
    """(line, module) of every ``importorskip("module")`` and every import guarded by a skip."""
    found: list[tuple[int, str]] = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if (isinstance(node, ast.Call) and getattr(node.func, "attr", getattr(node.func, "id", None)) == "importorskip"
                and node.args and isinstance(node.args[0], ast.Constant)):
            found.append((node.lineno, str(node.args[0].value)))
        if isinstance(node, ast.Try):
            catches_import = any(
                isinstance(h.type, ast.Name) and h.type.id in ("ImportError", "ModuleNotFoundError")
                and any(isinstance(n, ast.Attribute) and n.attr == "skip" for n in ast.walk(h))
                for h in node.handlers)
            if catches_import:
                for stmt in node.body:
                    for imp in ast.walk(stmt):
                        if isinstance(imp, ast.Import):
                            found += [(imp.lineno, a.name) for a in imp.names]
                        elif isinstance(imp, ast.ImportFrom) and imp.module:
                            found.append((imp.lineno, imp.module))
    return found


def test_no_test_skips_on_an_import_of_ours_or_of_a_hard_dependency() -> None:
    hard, distributions = hard_dependencies(), metadata.packages_distributions()
    assert {"torch", "py-trees", "pybullet"} <= hard  # the rule reads pyproject as it is
    offenders = [f"{path.relative_to(REPO)}:{line}: {module}"
                 for path in sorted((REPO / "tests").rglob("*.py"))
                 for line, module in skipped_imports(path) if must_import(module, hard, distributions)]
    assert not offenders, offenders


def test_the_rule_sees_both_ways_of_skipping_an_import(tmp_path: Path) -> None:
    sample = tmp_path / "test_sample.py"
    sample.write_text("import pytest\n"
                      "torch = pytest.importorskip('torch')\n"
                      "try:\n    from bt.behaviours import actions\nexcept ImportError:\n    pytest.skip('no bt')\n"
                      "extra = pytest.importorskip('some_optional_thing')\n")
    hard, distributions = hard_dependencies(), metadata.packages_distributions()
    found = sorted(m for _, m in skipped_imports(sample))
    assert found == ["bt.behaviours", "some_optional_thing", "torch"]
    assert [m for m in found if must_import(m, hard, distributions)] == ["bt.behaviours", "torch"]
