"""Rendering: node paths, graphviz pictures coloured by status, ASCII with statuses."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from bt.learning import learn_tree
from bt.learning.synthetic import BANANA_IN_BOWL, generate
from bt.render import FILL, RenderError, ascii_status_tree, iter_with_paths, node_at, node_path, render, to_dot
from bt.tree_spec import ascii_tree


@pytest.fixture(scope="module")
def tree():
    return learn_tree(generate(np.random.default_rng(5), BANANA_IN_BOWL, 3)).tree


def test_paths_are_child_indices_from_the_root(tree) -> None:
    paths = dict(iter_with_paths(tree))
    assert paths["0"] is tree and paths["0.0.1"].kind == "disambiguate" and paths["0.1.0.0"].kind == "object_roughly_at"
    assert len(paths) == sum(1 for _ in tree.walk())
    for path, node in paths.items():
        assert node_at(tree, path) is node and node_path(tree, node) == path
    with pytest.raises(KeyError):
        node_at(tree, "0.9")


def test_statuses_colour_the_nodes(tree) -> None:
    dot = to_dot(tree, {"0": "RUNNING", "0.0.0": "SUCCESS", "0.1.0.0": "FAILURE", "0.0.1": "INVALID"})
    assert dot.count(FILL["RUNNING"]) == 1 and dot.count(FILL["FAILURE"]) == 1 and dot.count(FILL["SUCCESS"]) == 1


def test_bad_status_or_path_is_refused(tree) -> None:
    with pytest.raises(RenderError, match="SUCCESS"):
        to_dot(tree, {"0": "DONE"})
    with pytest.raises(RenderError, match="no node 0.7"):
        to_dot(tree, {"0.7": "SUCCESS"})
    with pytest.raises(RenderError, match=".gif"):
        render(tree, None, "tree.gif")


@pytest.mark.parametrize("suffix", ["svg", "png"])
def test_render_writes_a_picture(tree, tmp_path: Path, suffix: str) -> None:
    out = tmp_path / f"tree.{suffix}"
    render(tree, {"0.1.0.0": "FAILURE"}, out)
    data = out.read_bytes()
    if suffix == "png":
        assert data[:8] == b"\x89PNG\r\n\x1a\n"
    else:
        svg = ET.fromstring(data)
        assert svg.tag.endswith("svg") and FILL["FAILURE"].encode() in data and b"pick banana" in data


def test_ascii_with_statuses(tree) -> None:
    plain = ascii_status_tree(tree)
    assert plain == ascii_tree(tree)
    text = ascii_status_tree(tree, {"0.1.0.0": "FAILURE"}, colour=False)
    assert "bowl? [FAILURE]" in text
    assert "\033[31m" in ascii_status_tree(tree, {"0.1.0.0": "FAILURE"})
