"""Spatial relations are seen from where the person stands, from 3-D positions or from 2-D boxes."""

from __future__ import annotations

import numpy as np
import pytest

from agent.disambiguation.relations import (
    PAIR_RELATIONS,
    RelationError,
    SceneObject,
    Viewpoint,
    analytic_informativeness,
    analytic_presence,
    table_relations,
    view_boxes,
)


def obj(name: str, x: float, y: float) -> SceneObject:
    return SceneObject(name, name.split("_")[0], np.array([x, y, 0.0]))


#: Where the person looks: the middle of the objects on the table.
WORKSPACE = (0.45, 0.0)


def holds(a: SceneObject, b: SceneObject, user=(1.2, 0.0)) -> set[str]:
    boxes = view_boxes([a, b], Viewpoint.facing(user, WORKSPACE))
    p = analytic_presence(boxes[:1], boxes[1:])[0]
    return {r for r, v in zip(PAIR_RELATIONS, p) if v > 0.5}


def test_person_at_plus_x_has_their_left_on_the_robot_minus_y_side() -> None:
    assert holds(obj("banana", 0.45, -0.20), obj("bowl", 0.45, 0.20)) == {"left_of"}
    assert holds(obj("banana", 0.45, 0.20), obj("bowl", 0.45, -0.20)) == {"right_of"}


def test_in_front_of_means_closer_to_the_person() -> None:
    assert holds(obj("banana", 0.60, 0.0), obj("bowl", 0.30, 0.0)) == {"in_front_of"}
    assert holds(obj("banana", 0.30, 0.0), obj("bowl", 0.60, 0.0)) == {"behind"}


def test_left_and_right_swap_when_the_person_stands_on_the_other_side() -> None:
    a, b = obj("banana", 0.45, -0.20), obj("bowl", 0.45, 0.20)
    assert holds(a, b, user=(-1.0, 0.0)) == {"right_of"}  # behind the robot, facing it: mirrored


def test_close_to_holds_with_a_direction_and_only_at_short_range() -> None:
    assert holds(obj("banana", 0.45, -0.05), obj("bowl", 0.45, 0.05)) == {"left_of", "close_to"}
    assert "close_to" not in holds(obj("banana", 0.45, -0.2), obj("bowl", 0.45, 0.2))


def test_directions_are_exclusive_and_vanish_when_objects_coincide() -> None:
    rng = np.random.default_rng(0)
    a = rng.uniform(0.2, 0.8, (500, 2))
    b = rng.uniform(0.2, 0.8, (500, 2))
    boxes = lambda c: np.hstack([c - 0.04, c + 0.04])  # noqa: E731
    p = analytic_presence(boxes(a), boxes(b))
    assert np.all((p[:, :4] > 0.5).sum(axis=1) <= 1)
    same = analytic_presence(boxes(a[:5]), boxes(a[:5]))
    assert np.all(same[:, :4] < 0.5) and np.all(same[:, 4] > 0.5)


def test_image_boxes_give_the_same_relations_as_positions() -> None:
    # person's-view image: x to the person's right, y toward the person, normalised 0..1
    banana, bowl = np.array([[0.20, 0.45, 0.28, 0.53]]), np.array([[0.60, 0.45, 0.70, 0.55]])
    p = analytic_presence(banana, bowl)[0]
    assert p[PAIR_RELATIONS.index("left_of")] > 0.9 and p[PAIR_RELATIONS.index("right_of")] < 0.1


def test_informativeness_prefers_clear_nearby_relations() -> None:
    clear = np.array([[0.30, 0.46, 0.38, 0.54]]), np.array([[0.50, 0.46, 0.58, 0.54]])
    diagonal = np.array([[0.30, 0.30, 0.38, 0.38]]), np.array([[0.50, 0.48, 0.58, 0.56]])
    far = np.array([[0.00, 0.46, 0.08, 0.54]]), np.array([[0.90, 0.46, 0.98, 0.54]])
    left = np.array([PAIR_RELATIONS.index("left_of")])
    c, d, f = (float(analytic_informativeness(a, b, left)[0]) for a, b in (clear, diagonal, far))
    assert c > d and c > f and c > 0.5
    assert float(analytic_informativeness(*clear, np.array([1]))[0]) < 0.05  # right_of does not hold


def test_table_backup_left_side_and_closer_to_you() -> None:
    v = Viewpoint.facing((1.2, 0.0), WORKSPACE)
    cands = [obj("banana_1", 0.40, -0.15), obj("banana_2", 0.55, 0.15)]
    t = table_relations(view_boxes(cands, v, table_centre_m=(0.45, 0.0)))
    assert t[0, 0] > 0.5 and t[1, 1] > 0.5  # banana_1 on the person's left half, banana_2 right
    assert t[1, 2] > 0.5 and t[0, 3] > 0.5  # banana_2 closer to the person (larger x)


def test_bad_inputs_raise_relation_errors() -> None:
    with pytest.raises(RelationError, match="stands where they look"):
        Viewpoint.facing(WORKSPACE, WORKSPACE)
    with pytest.raises(RelationError, match="user position"):
        Viewpoint.facing(("a", "b"), WORKSPACE)
    with pytest.raises(RelationError, match="boxes"):
        analytic_presence(np.zeros((2, 3)), np.zeros((2, 3)))
    with pytest.raises(RelationError, match="x_max < x_min"):
        analytic_presence(np.array([[0.5, 0.5, 0.4, 0.6]]), np.array([[0.1, 0.1, 0.2, 0.2]]))
