"""Learning on the real YuMi demonstrations published with the paper (shipped in data/paper-demonstrations)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from core.demonstrations import load_demonstrations
from bt.learning import learn_tree
from bt.tree_spec import NodeSpec, ascii_tree, dump_tree, load_tree, save_tree
from core.pose import rotate

DATA = Path(__file__).parents[2] / "data" / "paper-demonstrations"  # shipped with the project

CASES = {  # task: (pick object, drop frame)
    "banana_in_bowl_hri": ("banana", "bowl"),
    "banana_in_bowl_nohri": ("banana", "bowl"),
    "cube_in_box": ("A", "marker_61"),
}

EXPECTED_HRI = """\
Sequence
├── Fallback
│   ├── Scene Clear?
│   └── Disambiguate
└── Sequence
    ├── Fallback
    │   ├── banana roughly at (0.023, 0.003, 0.056) ± 0.10 in bowl?
    │   └── Sequence
    │       ├── Fallback
    │       │   ├── in gripper banana?
    │       │   └── Sequence
    │       │       ├── Fallback
    │       │       │   ├── gripper open?
    │       │       │   └── open gripper
    │       │       └── pick banana
    │       └── drop banana at (0.023, 0.003, 0.056) in bowl
    ├── in gripper none?
    └── gripper open?"""


def _cluster_mean(demo_set, action_type: str, frame: str) -> np.ndarray:
    return np.mean([a.position(frame) for d in demo_set.demonstrations for a in d.actions if a.type == action_type],
                   axis=0)


@pytest.mark.parametrize("task", sorted(CASES))
def test_frames_and_targets_match_the_clusters(task: str) -> None:
    demo_set = load_demonstrations(DATA / task)
    learned = learn_tree(demo_set)
    obj, drop_frame = CASES[task]
    by_type = {a.type: a for a in learned.actions}
    assert set(by_type) == {"pick", "drop"} and len(learned.actions) == 2
    assert by_type["pick"].object == obj and by_type["pick"].frame == obj
    assert by_type["drop"].object == obj and by_type["drop"].frame == drop_frame
    assert by_type["drop"].shape == "cylinder" and by_type["drop"].tolerance_m == pytest.approx(0.10)
    for action_type, frame in (("pick", obj), ("drop", drop_frame)):
        target = np.array(by_type[action_type].position)
        assert np.linalg.norm(target - _cluster_mean(demo_set, action_type, frame)) < 0.005


def test_hri_tree_is_the_one_in_the_design() -> None:
    learned = learn_tree(load_demonstrations(DATA / "banana_in_bowl_hri"))
    assert ascii_tree(learned.tree) == EXPECTED_HRI


@pytest.mark.parametrize("task", sorted(CASES))
def test_structure_without_disambiguation(task: str) -> None:
    obj, frame = CASES[task]
    tree = learn_tree(load_demonstrations(DATA / task), disambiguation=False).tree
    kinds = [n.kind for n in tree.walk()]
    assert "scene_clear" not in kinds and "disambiguate" not in kinds
    assert [c.kind for c in tree.children] == ["fallback", "in_gripper", "gripper_open"]
    goal = tree.children[0].children[0]
    assert goal.kind == "object_roughly_at" and goal.params["object"] == obj and goal.params["frame"] == frame
    picks = [n for n in tree.walk() if n.kind == "pick"]
    assert len(picks) == 1 and picks[0].params["object"] == obj


def test_drop_frame_condition_is_ticked_before_the_pick() -> None:
    tree = learn_tree(load_demonstrations(DATA / "banana_in_bowl_hri")).tree
    order = [n.kind for n in tree.walk()]
    assert order.index("object_roughly_at") < order.index("pick") < order.index("drop")


def test_saved_tree_reloads_identical(tmp_path: Path) -> None:
    tree = learn_tree(load_demonstrations(DATA / "banana_in_bowl_hri")).tree
    save_tree(tree, tmp_path / "tree.yaml")
    again = load_tree(tmp_path / "tree.yaml")
    assert isinstance(again, NodeSpec) and dump_tree(again) == dump_tree(tree) and again == tree


@pytest.mark.parametrize("task", sorted(CASES))
def test_quaternions_are_ros_xyzw_with_the_gripper_pointing_down(task: str) -> None:
    """In the base frame the tool z axis points down: (x, y, z, w) order, w last and near 0."""
    demo_set = load_demonstrations(DATA / task)
    for demo in demo_set.demonstrations:
        for action in demo.actions:
            q = action.pose_in_frame[demo_set.default_frame].orientation
            tool_z = rotate(q, np.array([0.0, 0.0, 1.0]))
            assert tool_z[2] < -0.95, (action.source, tool_z)
            assert abs(q[3]) < 0.1  # read as (w, x, y, z) it would be a small tilt of an upward gripper


def test_upstream_eps_of_8_cm_misses_the_hri_drop_and_20_cm_finds_it() -> None:
    """Why eps is 0.2 m: the three real drops in the bowl lie 6-13 cm apart."""
    from bt.learning import FrameOptions, infer_frames

    demo_set = load_demonstrations(DATA / "banana_in_bowl_hri")
    drop = lambda opts: next(a for a in infer_frames(demo_set, opts).actions if a.type == "drop")  # noqa: E731
    assert drop(FrameOptions(eps_m=0.08, eps_scales=(1.0,))).clustered is False
    assert drop(FrameOptions(eps_m=0.2, eps_scales=(1.0,))).frame == "bowl"
