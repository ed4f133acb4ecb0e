"""The workspace's figures agree with each other: objects stand on the slab, the person beside it."""

from __future__ import annotations

from core.workspace import (
    DEFAULT_USER_POSITION_M,
    TABLE_CENTRE_M,
    TABLE_HALF_EXTENTS_M,
    TABLE_X_RANGE_M,
    TABLE_Y_RANGE_M,
)


def _slab() -> tuple[tuple[float, float], tuple[float, float]]:
    (cx, cy), (hx, hy, _) = TABLE_CENTRE_M, TABLE_HALF_EXTENTS_M
    return (cx - hx, cx + hx), (cy - hy, cy + hy)


def test_the_area_objects_may_stand_on_lies_on_the_table_slab() -> None:
    (x0, x1), (y0, y1) = _slab()
    assert x0 <= TABLE_X_RANGE_M[0] < TABLE_X_RANGE_M[1] <= x1
    assert y0 <= TABLE_Y_RANGE_M[0] < TABLE_Y_RANGE_M[1] <= y1


def test_the_person_stands_off_the_table_across_from_the_robot_by_default() -> None:
    (_, x1), (y0, y1) = _slab()
    x, y = DEFAULT_USER_POSITION_M
    assert x > x1 and y0 <= y <= y1  # beyond the far edge, facing the robot at the origin
