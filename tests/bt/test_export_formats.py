"""Exports: the paper's string list (compared with the paper's own tree) and BehaviorTree.CPP v4 XML."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import yaml

from agent.cli import main
from bt.export import BTCPP_NODES, paper_strings, to_btcpp, to_paper
from bt.learning import learn_tree
from bt.learning.synthetic import BANANA_IN_BOWL, generate
from bt.tree_spec import save_tree

# The tree the paper's code learned from banana_in_bowl_hri (matiov/disambiguate-BT-execution,
# demonstrations/banana_in_bowl_hri/bt1/tree.yaml), with its spread tolerance and action numbering.
PAPER_HRI = [
    "s(", "f(", "clear", "disambiguate", ")", "s(", "f(",
    "object_roughly_at banana 0.023 0.003 0.056 TOL bowl", "s(", "f(", "in_gripper banana", "s(", "f(",
    "gripper_state open", "open_gripper", ")", "pick banana", ")", ")",
    "drop banana 0.023 0.003 0.056 TOL bowl", ")", ")", "in_gripper none", "gripper_state open", ")", ")",
]


@pytest.fixture(scope="module")
def tree():
    return learn_tree(generate(np.random.default_rng(5), BANANA_IN_BOWL, 3)).tree


def test_paper_strings_have_the_paper_structure(tree) -> None:
    strings = paper_strings(tree)
    assert strings.count("s(") + strings.count("f(") == strings.count(")")
    shape = [s.split()[0] for s in strings]
    assert shape == [s.split()[0] for s in PAPER_HRI]
    at = next(s for s in strings if s.startswith("object_roughly_at")).split()
    assert at[1] == "banana" and at[-1] == "bowl" and float(at[5]) == pytest.approx(0.10)


def test_paper_export_on_the_real_hri_data_matches_the_papers_tree() -> None:
    data = Path(__file__).parents[2] / "data" / "paper-demonstrations" / "banana_in_bowl_hri"  # shipped
    from core.demonstrations import load_demonstrations
    from bt.learning import FrameOptions, LearningOptions

    learned = learn_tree(load_demonstrations(data), options=LearningOptions(FrameOptions(tolerance="spread")))
    strings = paper_strings(learned.tree)
    assert [s.split()[0] for s in strings] == [s.split()[0] for s in PAPER_HRI]
    at = next(s for s in strings if s.startswith("object_roughly_at")).split()
    assert at[2:5] == ["0.023", "0.003", "0.056"]
    assert float(at[5]) == pytest.approx(0.07083784299369934, abs=1e-5)  # the paper's own tolerance


def test_paper_file_is_a_yaml_list_one_node_per_line(tree) -> None:
    text = to_paper(tree)
    assert yaml.safe_load(text) == paper_strings(tree)
    assert len(text.strip().splitlines()) == len(paper_strings(tree))


def test_btcpp_is_well_formed_v4_with_a_node_model(tree) -> None:
    root = ET.fromstring(to_btcpp(tree))
    assert root.tag == "root" and root.get("BTCPP_format") == "4"
    trees = root.findall("BehaviorTree")
    assert len(trees) == 1 and trees[0].get("ID") == root.get("main_tree_to_execute")
    leaves = [e for e in trees[0].iter() if e.tag not in ("BehaviorTree", "ReactiveSequence", "ReactiveFallback")]
    assert len(leaves) == sum(1 for n in tree.walk() if not n.is_composite)
    model = {e.get("ID"): e for e in root.find("TreeNodesModel")}
    for leaf in leaves:
        assert leaf.tag in model, leaf.tag
        ports = {p.get("name") for p in model[leaf.tag].findall("input_port")}
        assert ports == set(leaf.attrib) - {"name"}
    pick = next(e for e in leaves if e.tag == "Pick")
    assert len(pick.get("position").split(";")) == 3 and len(pick.get("orientation").split(";")) == 4
    assert model["Pick"].tag == "Action" and model["ObjectRoughlyAt"].tag == "Condition"
    assert set(model) <= {v[0] for v in BTCPP_NODES.values()}


@pytest.mark.parametrize("fmt", ["yaml", "paper", "btcpp"])
def test_export_command_writes_each_format(tree, tmp_path: Path, fmt: str) -> None:
    save_tree(tree, tmp_path / "tree.yaml")
    out = tmp_path / f"out.{fmt}"
    assert main(["export", str(tmp_path / "tree.yaml"), "--format", fmt, "-o", str(out)]) == 0
    text = out.read_text()
    assert text and ("BTCPP_format" in text) == (fmt == "btcpp") and ("- s(" in text) == (fmt == "paper")


def test_export_command_rejects_a_bad_tree(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "bad.yaml").write_text("format: clarify-bt-tree/1\nroot: {type: jump}\n")
    assert main(["export", str(tmp_path / "bad.yaml"), "--format", "paper"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "jump" in err
