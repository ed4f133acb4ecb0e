"""Scene files: every bad input is one SceneError with a message that names the problem."""

from __future__ import annotations

from pathlib import Path

import pytest

from sim.scene import Scene, SceneError, default_scene, load_scene, validate


def _write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "scene.yaml"
    path.write_text(text, encoding="utf-8")
    return path


def test_design_example_loads_with_ids_in_scene_order(tmp_path: Path) -> None:
    path = _write(tmp_path, """
objects:
  - {category: banana, position: [0.40, -0.10], yaw: 30}
  - {category: banana, position: [0.45, 0.12], yaw: -20, intended: true}
  - {category: bowl,   position: [0.50, 0.25]}
  - {category: apple,  position: [0.35, 0.02]}
user: {position: [1.2, 0.0]}
""")
    scene = load_scene(path)
    assert [o.id for o in scene.objects] == ["obj0", "obj1", "obj2", "obj3"]
    assert scene.objects[1].intended and not scene.objects[0].intended
    assert scene.user_position_m == (1.2, 0.0)


def test_default_scene_is_ambiguous_and_reachable() -> None:
    scene = default_scene()
    assert scene.categories().count("banana") == 2
    validate(scene, check_reach=True)


@pytest.mark.parametrize(
    ("text", "needle"),
    [
        ("objects: [ {category: banana, position: [0.4, 0.0]", "malformed YAML"),
        ("objects: [{category: pineapple, position: [0.4, 0.0]}]", "unknown category 'pineapple'"),
        ("objects: [{category: banana, position: [0.4, 0.0]}, {category: apple, position: [0.41, 0.01]}]",
         "overlaps"),
        ("objects: [{category: banana, position: [1.5, 0.0]}]", "off the table"),
        ("objects: [{category: apple, position: [0.75, 0.0]}]", "out of both arms' reach"),
        ("objects: [{category: banana}]", "objects[0]: missing key 'position'"),
        ("objects: [{category: banana, position: [0.4]}]", "objects[0].position: too few items"),
        ("objects: []", "objects: list should have at least 1 item"),
        ("- just a list", "expected a mapping"),
        ("objects: [{category: banana, position: [0.4, 0.0], category: apple}]", "key 'category' given twice"),
        ("objects: [{category: banana, position: [0.4, 0.0]}]\nevent: []", "did you mean 'events'?"),
    ],
)
def test_bad_scene_gives_one_clear_error(tmp_path: Path, text: str, needle: str) -> None:
    with pytest.raises(SceneError, match=None) as info:
        load_scene(_write(tmp_path, text))
    assert needle in str(info.value)
    assert "\n" not in str(info.value)
    assert isinstance(info.value, ValueError)


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(SceneError, match="no such file"):
        load_scene(tmp_path / "nope.yaml")


def test_round_trip_through_dict() -> None:
    scene = default_scene()
    again = Scene.from_dict(scene.to_dict(), check_reach=False)
    assert again.objects == scene.objects
