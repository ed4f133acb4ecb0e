"""Lead-through teaching: a scripted person drives the GUI session; the demos teach pick banana, drop in bowl."""

from __future__ import annotations

import asyncio
from pathlib import Path

import numpy as np
import pytest

from core.clock import SimClock
from core.demonstrations import load_demonstrations
from sim.leadthrough import KeyPress, MoveTo, ScriptedEventSource, lead_through_async
from sim.scene import demonstration_scene
from sim.world import SimWorld
from core.pose import yaw_of


def _over(category: str, height_m: float):
    """A script step: the tool at ``height_m`` above the (only) ``category`` object's grasp frame."""

    def step(world: SimWorld) -> MoveTo:
        obj = next(o.id for o in world.scene.objects if o.category == category)
        frame = world.object_frames()[obj]
        x, y, z = frame.position
        return MoveTo((float(x), float(y), float(z) + height_m), yaw_of(frame.orientation))

    return step


def _script(n: int) -> list:
    one = [_over("banana", 0.08), _over("banana", -0.01), KeyPress("p"), _over("banana", 0.12),
           _over("bowl", 0.14), _over("bowl", 0.10), KeyPress("d"), KeyPress("n")]
    return one * n + [KeyPress("q")]


def _run(tmp_path: Path, gui: bool) -> tuple[Path, ScriptedEventSource]:
    source = ScriptedEventSource(_script(3))
    out = tmp_path / "demos"
    asyncio.run(lead_through_async(demonstration_scene(), 3, out, SimClock(), source=source, seed=2,
                                   gui=gui, robot_visual="coarse"))
    return out, source


def _check_learned(out: Path) -> None:
    import bt.learning as learning
    loaded = load_demonstrations(out)
    assert len(loaded.demonstrations) == 3
    assert all([a.type for a in d.actions] == ["pick", "drop"] for d in loaded.demonstrations)
    picks = np.array([d.actions[0].position("banana") for d in loaded.demonstrations])
    assert np.ptp(picks, axis=0).max() < 0.02
    text = learning.learn_tree(loaded).describe()
    assert "pick  banana     in banana" in text and "in bowl" in text, text


@pytest.mark.slow
@pytest.mark.window_on_simulated_time  # SimClock and a scripted person: slow frames only make it take longer
def test_gui_lead_through_records_three_demonstrations(tmp_path: Path, xvfb: str) -> None:
    out, source = _run(tmp_path, gui=True)
    assert (out / "info.yaml").is_file() and (out / "demo3" / "data_2.yaml").is_file()
    assert any("demonstrations 2/3" in line for line in source.shown)
    _check_learned(out)


def test_lead_through_records_three_demonstrations_without_a_window(tmp_path: Path) -> None:
    """The same session headless: every demonstration after a re-placement records its pick and drop
    (an arm that swings to another IK branch at a joint limit would knock the banana away)."""
    out, source = _run(tmp_path, gui=False)
    assert any(line.startswith("demonstrations 2/3, actions 2, gripper open") for line in source.shown)
    _check_learned(out)


def test_keys_out_of_turn_record_nothing_and_say_why(tmp_path: Path) -> None:
    # pick in the air, drop with an empty gripper, next with nothing recorded: each refused on screen
    script = [MoveTo((0.35, 0.15, 0.20)), KeyPress("p"), KeyPress("d"), KeyPress("n"), KeyPress("q")]
    source = ScriptedEventSource(script)
    demo_set = asyncio.run(lead_through_async(demonstration_scene(), 2, tmp_path / "demos", SimClock(),
                                              source=source, gui=False, robot_visual="coarse"))
    assert demo_set.demonstrations == ()
    assert not (tmp_path / "demos").exists()
    said = "\n".join(source.shown)
    for reason in ("nothing between the fingers: not recorded", "drop: nothing in the gripper",
                   "nothing recorded in this demonstration yet"):
        assert reason in said


def _beside(category: str, dy_m: float, height_m: float):
    """A script step: the tool ``dy_m`` beside the (only) ``category`` object (base frame), ``height_m`` up."""

    def step(world: SimWorld) -> MoveTo:
        obj = next(o.id for o in world.scene.objects if o.category == category)
        x, y, _ = world.object_frames()[obj].position
        return MoveTo((float(x), float(y) + dy_m, height_m), 0.0)

    return step


def test_place_key_records_a_place_the_learner_puts_beside_the_bowl(tmp_path: Path) -> None:
    import bt.learning as learning
    one = [_over("banana", 0.08), _over("banana", -0.01), KeyPress("p"), _over("banana", 0.12),
           _beside("bowl", -0.15, 0.12), _beside("bowl", -0.15, 0.03), KeyPress("l"), KeyPress("n")]
    out = tmp_path / "demos"
    asyncio.run(lead_through_async(demonstration_scene(), 3, out, SimClock(), source=ScriptedEventSource(one * 3),
                                   seed=4, gui=False, robot_visual="coarse"))
    loaded = load_demonstrations(out)
    assert [[a.type for a in d.actions] for d in loaded.demonstrations] == [["pick", "place"]] * 3
    places = np.array([d.actions[1].position("bowl") for d in loaded.demonstrations])
    # beside the bowl in the bowl's frame, whatever yaw each placement gave the bowl: a bowl's
    # frame has no yaw of its own (as vision sees it), so it does not turn the offset
    assert np.allclose(places[:, :2], [0.0, -0.15], atol=0.01)
    text = learning.learn_tree(loaded).describe()
    assert "place banana" in text and "in bowl" in text, text
