"""Pictures of a tree: graphviz (SVG, PNG, PDF, DOT) and coloured ASCII, with each node's last status.

Node paths (shared with bt/builder.py): the root is ``"0"`` and child ``i`` of node ``p`` is
``f"{p}.{i}"``, so ``"0.1.0"`` is the first child of the root's second child. They are stable for
a given spec, so the statuses recorded during a run can be drawn on the tree that was run.

Shapes follow the BT literature: Sequence ``→`` and Fallback ``?`` boxes, conditions as ellipses,
actions as rectangles; a status colours the node (SUCCESS green, FAILURE red, RUNNING amber,
INVALID grey, no status: white).
"""

from __future__ import annotations

from core.errors import BadInputError
import os
import shutil
from collections.abc import Iterator, Mapping
from pathlib import Path

from core.atomic_io import atomic_write_bytes, atomic_write_text
from bt.node_kinds import NodeKind, Role
from bt.tree_spec import NodeSpec

STATUSES = ("SUCCESS", "FAILURE", "RUNNING", "INVALID")
FILL = {"SUCCESS": "#8fd18f", "FAILURE": "#f08c8c", "RUNNING": "#f5c969", "INVALID": "#d9d9d9"}
ANSI = {"SUCCESS": "\033[32m", "FAILURE": "\033[31m", "RUNNING": "\033[33m", "INVALID": "\033[90m"}
FORMATS = ("svg", "png", "pdf", "dot")


class RenderError(BadInputError, ValueError):
    """A rendering that cannot be made: unknown format, bad status, graphviz missing."""


def iter_with_paths(spec: NodeSpec, path: str = "0") -> Iterator[tuple[str, NodeSpec]]:
    """Depth-first (parents first) pairs of node path and node."""
    yield path, spec
    for i, child in enumerate(spec.children):
        yield from iter_with_paths(child, f"{path}.{i}")


def node_path(spec: NodeSpec, node: NodeSpec) -> str:
    """The path of ``node`` (by identity) inside ``spec``."""
    for path, candidate in iter_with_paths(spec):
        if candidate is node:
            return path
    raise KeyError(f"{node.label()!r} is not a node of this tree")


def node_at(spec: NodeSpec, path: str) -> NodeSpec:
    """The node at ``path``; raises KeyError for a path the tree does not have."""
    parts = path.split(".")
    if parts[0] != "0":
        raise KeyError(path)
    node = spec
    for part in parts[1:]:
        try:
            node = node.children[int(part)]
        except (ValueError, IndexError):
            raise KeyError(path) from None
    return node


def _check_statuses(spec: NodeSpec, statuses: Mapping[str, str] | None) -> dict[str, str]:
    if not statuses:
        return {}
    paths = {p for p, _ in iter_with_paths(spec)}
    out = {}
    for path, status in statuses.items():
        name = str(getattr(status, "name", status)).upper()  # accepts py_trees.common.Status too
        if name not in STATUSES:
            raise RenderError(f"status of node {path} must be one of {', '.join(STATUSES)}, got {status!r}")
        if path not in paths:
            raise RenderError(f"no node {path} in this tree (paths run from 0)")
        out[path] = name
    return out


def to_dot(spec: NodeSpec, statuses: Mapping[str, str] | None = None) -> str:
    """The graphviz source of the tree."""
    import graphviz

    colours = _check_statuses(spec, statuses)
    graph = graphviz.Digraph("behavior_tree", graph_attr={"ordering": "out", "rankdir": "TB"},
                             node_attr={"fontname": "Helvetica", "fontsize": "11", "style": "filled"})
    for path, node in iter_with_paths(spec):
        attrs = {"fillcolor": FILL.get(colours.get(path, ""), "white")}
        if node.kind is NodeKind.SEQUENCE:
            attrs.update(shape="box", label="→", fontsize="16")
        elif node.kind is NodeKind.FALLBACK:
            attrs.update(shape="box", label="?", fontsize="16")
        elif node.role is Role.ACTION:
            attrs.update(shape="box", label=node.label())
        else:
            attrs.update(shape="ellipse", label=node.label())
        if path in colours:
            attrs["tooltip"] = colours[path]
        graph.node(path.replace(".", "_"), **attrs)
        if "." in path:
            graph.edge(path.rsplit(".", 1)[0].replace(".", "_"), path.replace(".", "_"))
    return graph.source


def check_render_path(path: str | os.PathLike[str]) -> str:
    """The format a rendering to ``path`` takes (from its suffix); :class:`RenderError` for one we cannot draw.

    Called by the commands before any work, so a bad name never costs a run or a replaced tree.
    """
    target = Path(path)
    fmt = target.suffix.lstrip(".").lower()
    if fmt not in FORMATS:
        raise RenderError(f"{target}: cannot render to '.{fmt}' (use {', '.join('.' + f for f in FORMATS)})")
    return fmt


def render(spec: NodeSpec, statuses: Mapping[str, str] | None, path: str | os.PathLike[str]) -> None:
    """Draw ``spec`` to ``path`` (format from its suffix), nodes coloured by ``statuses`` (node path -> status)."""
    import graphviz

    target = Path(path)
    fmt = check_render_path(target)
    source = to_dot(spec, statuses)
    if fmt == "dot":
        atomic_write_text(target, source)
        return
    if shutil.which("dot") is None:
        raise RenderError("graphviz's 'dot' program is not installed (apt-get install graphviz)")
    try:
        data = graphviz.Source(source).pipe(format=fmt)
    except (graphviz.ExecutableNotFound, graphviz.CalledProcessError) as exc:
        raise RenderError(f"graphviz could not render {target}: {exc}") from exc
    atomic_write_bytes(target, data)


def ascii_status_tree(spec: NodeSpec, statuses: Mapping[str, str] | None = None, colour: bool = True) -> str:
    """The ASCII tree (as bt.tree_spec.ascii_tree) with each node's status after it, coloured on a terminal."""
    colours = _check_statuses(spec, statuses)

    def label(path: str, node: NodeSpec) -> str:
        status = colours.get(path)
        if status is None:
            return node.label()
        if colour:
            return f"{ANSI[status]}{node.label()} [{status}]\033[0m"
        return f"{node.label()} [{status}]"

    lines = [label("0", spec)]

    def visit(node: NodeSpec, path: str, prefix: str) -> None:
        for i, child in enumerate(node.children):
            last = i == len(node.children) - 1
            child_path = f"{path}.{i}"
            lines.append(f"{prefix}{'└── ' if last else '├── '}{label(child_path, child)}")
            visit(child, child_path, prefix + ("    " if last else "│   "))

    visit(spec, "0", "")
    return "\n".join(lines)
