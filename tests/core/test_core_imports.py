"""core/ imports only the standard library, numpy and PyYAML (docs/design.md, 'Architecture'): a whitelist over its AST.

Why a whitelist beside import-linter's forbidden contract (pyproject.toml): the contract names the
libraries we know of; this fails for any other, the day it is added. Every import statement counts,
at module level or inside a function (a lazy import is still a dependency), and so does a call of
``importlib.import_module`` or ``__import__``, whose name the walk cannot check unless it is a constant.
"""

from __future__ import annotations

import ast
import sys

from tests.conftest import REPO

CORE = REPO / "core"
#: What core may import besides the standard library: itself, numpy and PyYAML.
ALLOWED = frozenset({"core", "numpy", "yaml"})


def _allowed(module: str) -> bool:
    top = module.split(".")[0]
    return top in ALLOWED or top in sys.stdlib_module_names


def foreign_imports(source: str, name: str) -> list[str]:
    """``FILE:LINE module`` for every import in ``source`` of something outside the whitelist."""
    found: list[str] = []
    for node in ast.walk(ast.parse(source, name)):
        modules: list[str] = []
        if isinstance(node, ast.Import):
            modules = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            modules = ["core"] if node.level else [node.module or ""]  # a relative import is core's own
        elif isinstance(node, ast.Call):
            func = node.func
            called = func.attr if isinstance(func, ast.Attribute) else func.id if isinstance(func, ast.Name) else ""
            if called in ("import_module", "__import__"):
                argument = node.args[0] if node.args else None
                constant = argument.value if isinstance(argument, ast.Constant) else None
                modules = [constant if isinstance(constant, str) else "<a name computed at run time>"]
        found += [f"{name}:{node.lineno} {m}" for m in modules if not _allowed(m)]
    return found


def test_core_imports_only_the_standard_library_numpy_and_yaml() -> None:
    files = sorted(CORE.rglob("*.py"))
    assert len(files) >= 10, files  # the walk sees core (a wrong path would pass vacuously)
    found = [hit for path in files for hit in foreign_imports(path.read_text(encoding="utf-8"),
                                                                str(path.relative_to(REPO)))]
    assert not found, "core/ must import only the standard library, numpy and yaml: " + "; ".join(found)


def test_the_walk_finds_every_way_of_importing_a_library() -> None:
    source = "\n".join([
        "import os, pydantic",
        "from torch import nn",
        "from . import clock",
        "import numpy.linalg",
        "def later():",
        "    import py_trees.behaviour",
        "    import importlib",
        "    importlib.import_module('vosk')",
        "    __import__(name)",
    ])
    assert foreign_imports(source, "x.py") == [
        "x.py:1 pydantic", "x.py:2 torch", "x.py:6 py_trees.behaviour", "x.py:8 vosk",
        "x.py:9 <a name computed at run time>"]


def test_the_whitelist_is_not_the_standard_library_plus_anything() -> None:
    assert not _allowed("pydantic") and not _allowed("pybullet") and not _allowed("yamlx")
    assert _allowed("yaml.constructor") and _allowed("collections.abc") and _allowed("__future__")
