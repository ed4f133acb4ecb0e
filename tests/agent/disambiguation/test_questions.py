"""Questions single a candidate out with a relation no look-alike shares, in plain words."""

from __future__ import annotations

import numpy as np

from agent.disambiguation.questions import QuestionGenerator, plural, usable_landmarks
from agent.disambiguation.relations import PAIR_RELATIONS, SceneObject, analytic_presence, view_boxes

USER = (1.2, 0.0)


def obj(name: str, x: float, y: float) -> SceneObject:
    return SceneObject(name, name.split("_")[0], np.array([x, y, 0.0]))


def test_paper_scene_asks_with_a_landmark_of_another_category() -> None:
    cands = [obj("banana_1", 0.45, -0.20), obj("banana_2", 0.45, 0.20)]
    others = [obj("bowl", 0.45, 0.0)]
    q = QuestionGenerator().best_question("banana_1", cands, others, USER)
    assert q is not None
    assert q.text == "Is the banana to the left of the bowl?"
    assert q.about == ("banana_1",) and q.candidates == ("banana_1", "banana_2")
    assert q.relation == "left_of" and q.landmark == "bowl"


def test_best_pair_description_holds_for_the_candidate_and_no_other() -> None:
    rng = np.random.default_rng(3)
    gen = QuestionGenerator()
    for _ in range(40):
        n = int(rng.integers(2, 6))
        cands = [obj(f"banana_{i + 1}", *rng.uniform([0.25, -0.35], [0.65, 0.35])) for i in range(n)]
        others = [obj(c, *rng.uniform([0.25, -0.35], [0.65, 0.35])) for c in ("bowl", "cup", "apple")]
        everything = cands + others
        boxes = view_boxes(everything, gen.viewpoint(USER, everything))
        for i, (name, descs) in enumerate(gen.describe(cands, others, USER).items()):
            assert descs, f"{name} has no description"
            d = descs[0]
            if d.relation in PAIR_RELATIONS:
                j = len(cands) + [o.category for o in others].index(d.landmark)
                r = PAIR_RELATIONS.index(d.relation)
                p = [analytic_presence(boxes[k : k + 1], boxes[j : j + 1])[0, r] for k in range(n)]
                assert p[i] > 0.5 and all(p[k] <= 0.5 for k in range(n) if k != i)


def test_table_position_backup_when_no_relation_is_unique() -> None:
    # both bananas left of and behind the only landmark: no pair relation tells them apart
    cands = [obj("banana_1", 0.30, -0.20), obj("banana_2", 0.30, -0.05)]
    others = [obj("bowl", 0.60, 0.25)]
    descs = QuestionGenerator(table_centre_m=(0.45, 0.0)).describe(cands, others, USER)
    relations = {d.relation for d in descs["banana_1"]}
    assert relations & {"table_leftmost", "table_left"}
    texts = [d.question_text("banana") for d in descs["banana_1"]]
    assert "Is it the banana more to your left?" in texts


def test_ambiguous_categories_are_not_landmarks() -> None:
    others = [obj("bowl_1", 0.4, 0.2), obj("bowl_2", 0.5, 0.2), obj("cup", 0.4, 0.0), obj("banana_3", 0.3, 0.0)]
    assert [o.name for o in usable_landmarks("banana", others)] == ["cup"]


def test_groups_split_by_side_with_counts() -> None:
    cands = [obj(f"banana_{i}", 0.45, y) for i, y in enumerate((-0.3, -0.1, 0.1, 0.3), start=1)]
    groups = QuestionGenerator().groups(cands, cands, [], USER)
    texts = {g.text: g.members for g in groups}
    assert texts["Is it one of the two bananas on your left?"] == ("banana_1", "banana_2")
    assert texts["Is it one of the two bananas on your right?"] == ("banana_3", "banana_4")


def test_plural() -> None:
    assert [plural(w) for w in ("banana", "glass", "box", "cherry", "toy")] == ["bananas", "glasses", "boxes", "cherries", "toys"]


def test_image_only_boxes_give_the_same_questions_as_positions() -> None:
    cands = [obj("banana_1", 0.45, -0.20), obj("banana_2", 0.45, 0.20)]
    others = [obj("bowl", 0.45, 0.0)]
    gen = QuestionGenerator()
    from_positions = gen.describe(cands, others, USER)
    # the same scene as a picture from the person's side: banana_1 on the left of the image
    boxes = np.array([[0.26, 0.46, 0.34, 0.54], [0.66, 0.46, 0.74, 0.54]])
    from_boxes = gen.describe_boxes(["banana_1", "banana_2"], boxes, ["bowl"], np.array([[0.46, 0.46, 0.54, 0.54]]))
    for name in ("banana_1", "banana_2"):
        assert from_boxes[name][0].question_text("banana") == from_positions[name][0].question_text("banana")
    assert from_boxes["banana_1"][0].question_text("banana") == "Is the banana to the left of the bowl?"
