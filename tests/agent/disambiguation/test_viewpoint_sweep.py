"""Every question the robot would ask is true of what it describes, as the person sees it, wherever they stand.

The judge is the simulated person's own view (:mod:`agent.users.person_view`): it reads the
question's words and measures from the person's eyes, written apart from the robot's relations.
The person walks around three sides of the table; each scene is drawn like the bench's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from agent.disambiguation.questions import QuestionGenerator
from agent.disambiguation.relations import SceneObject, view_boxes
from agent.users.person_view import PersonView, read_question
from core.workspace import TABLE_CENTRE_M

#: Three sides of the table (the robot stands at the fourth): 5 places on each.
POSITIONS_M = (
    [(1.2, y) for y in (-0.5, -0.25, 0.0, 0.25, 0.5)]
    + [(x, -1.0) for x in (0.0, 0.2, 0.4, 0.6, 0.8)]
    + [(x, 1.0) for x in (0.0, 0.2, 0.4, 0.6, 0.8)]
)
SCENES = 200
DISTRACTORS = ("cup", "apple", "orange", "sports ball", "carrot", "cell phone", "book")


def random_scene(rng: np.random.Generator) -> tuple[list[SceneObject], list[SceneObject]]:
    """Candidates (2 to 6 bananas) and the other objects (a bowl and 0 to 2 distractors), bench-like."""
    placed: list[SceneObject] = []

    def put(category: str, name: str, x_range: tuple[float, float], y_half: float) -> None:
        for _ in range(100):
            xy = (float(rng.uniform(*x_range)), float(rng.uniform(-y_half, y_half)))
            gaps = [0.15 if "bowl" in (category, o.category) else 0.10 for o in placed]
            if all(math.dist(xy, o.position_m[:2]) >= g for o, g in zip(placed, gaps, strict=True)):
                placed.append(SceneObject(name, category, np.array([*xy, 0.0])))
                return

    put("bowl", "bowl", (0.38, 0.56), 0.30)
    for i in range(int(rng.integers(2, 7))):
        put("banana", f"banana_{i + 1}", (0.34, 0.50), 0.25)
    for category in rng.choice(DISTRACTORS, size=int(rng.integers(0, 3)), replace=False):
        put(str(category), str(category).replace(" ", "_"), (0.28, 0.62), 0.35)
    candidates = [o for o in placed if o.category == "banana"]
    return candidates, [o for o in placed if o.category != "banana"]


@dataclass
class Sweep:
    scenes: int = 0
    positions: int = 0
    questions: int = 0
    unreadable: int = 0
    disagreements: int = 0  # (question, candidate) pairs the person judges otherwise
    wrong_questions: int = 0  # questions with at least one
    unsure: int = 0
    last_resort: int = 0  # questions from a description the robot marks as not robust
    examples: list[str] | None = None


def sweep(scenes: int = SCENES, seed: int = 0, positions: list[tuple[float, float]] = POSITIONS_M) -> Sweep:
    """Judge every question the generator offers (descriptions and the split policy's groups)."""
    rng = np.random.default_rng(seed)
    gen = QuestionGenerator(table_centre_m=TABLE_CENTRE_M)
    out = Sweep(scenes=scenes, positions=len(positions), examples=[])
    for _ in range(scenes):
        candidates, others = random_scene(rng)
        if len(candidates) < 2:
            continue
        xy = {c.name: tuple(c.position_m[:2]) for c in candidates}
        landmarks = {o.category: tuple(o.position_m[:2]) for o in others}
        for user in positions:
            person = PersonView(user, TABLE_CENTRE_M)
            asked: list[tuple[str, tuple[str, ...]]] = []
            for name, descriptions in gen.describe(candidates, others, user).items():
                asked += [(d.question_text("banana"), (name,)) for d in descriptions]
                asked += [(t, (name,)) for t in descriptions[0].confirmation_texts("banana")]
                out.last_resort += sum(not d.robust for d in descriptions)
            asked += [(g.text, g.members) for g in gen.groups(candidates, candidates, others, user)]
            for text, about in asked:
                out.questions += 1
                meaning = read_question(text)
                if meaning is None:
                    out.unreadable += 1
                    continue
                wrong = False
                for name in xy:
                    verdict = person.judge(meaning, name, xy, landmarks)
                    if verdict.holds is None:
                        out.unsure += 1
                    elif verdict.holds != (name in about):
                        out.disagreements += 1
                        wrong = True
                        if len(out.examples) < 5:
                            out.examples.append(f"person at {user}: {text!r} about {about}, "
                                                f"{'true' if verdict.holds else 'false'} of {name}; {xy}, {landmarks}")
                out.wrong_questions += wrong
    return out


def test_no_question_is_true_of_another_candidate_or_false_of_its_own_from_any_side() -> None:
    result = sweep()
    print(f"\nviewpoint sweep: {result.scenes} scenes x {result.positions} positions, {result.questions} questions, "
          f"{result.wrong_questions} with a disagreement ({result.disagreements} question-candidate pairs), {result.unsure} unsure verdicts, {result.unreadable} unreadable, "
          f"{result.last_resort} last-resort ordinals")
    assert result.questions > 10_000
    assert result.unreadable == 0
    assert result.disagreements == 0, "\n".join(result.examples or [])


def test_two_apples_before_a_cup_seen_from_the_side_get_no_question_true_of_both() -> None:
    # the person at the table's side, the cup straight ahead, two apples 10 cm to either side of
    # it and 22 cm nearer: "in front of the cup" is true of both for anyone standing there
    user = (0.45, -1.0)
    apples = [SceneObject("apple_1", "apple", np.array([0.35, -0.22, 0.0])),
              SceneObject("apple_2", "apple", np.array([0.55, -0.22, 0.0]))]
    cup = [SceneObject("cup", "cup", np.array([0.45, 0.0, 0.0]))]
    descriptions = QuestionGenerator(table_centre_m=TABLE_CENTRE_M).describe(apples, cup, user)
    texts = {d.question_text("apple") for ds in descriptions.values() for d in ds}
    assert "Is the apple in front of the cup?" not in texts
    person = PersonView(user, TABLE_CENTRE_M)
    xy = {a.name: tuple(a.position_m[:2]) for a in apples}
    meaning = read_question("Is the apple in front of the cup?")
    assert meaning is not None
    assert all(person.judge(meaning, a, xy, {"cup": (0.45, 0.0)}).holds for a in xy)
    # what it asks instead tells them apart: apple_1 is on the person's left (the robot's -x)
    first = descriptions["apple_1"][0]
    assert first.robust and "left" in first.phrase


def test_both_apples_left_of_the_cup_is_not_a_question() -> None:
    user = (0.45, -1.0)
    apples = [SceneObject("apple_1", "apple", np.array([0.33, -0.05, 0.0])),
              SceneObject("apple_2", "apple", np.array([0.33, 0.07, 0.0]))]
    cup = [SceneObject("cup", "cup", np.array([0.45, 0.0, 0.0]))]
    descriptions = QuestionGenerator(table_centre_m=TABLE_CENTRE_M).describe(apples, cup, user)
    texts = {d.question_text("apple") for ds in descriptions.values() for d in ds}
    assert "Is the apple to the left of the cup?" not in texts


def test_turning_the_gaze_30_degrees_changes_no_view_box() -> None:
    rng = np.random.default_rng(1)
    for user in POSITIONS_M:
        candidates, others = random_scene(rng)
        objects = candidates + others
        view = QuestionGenerator.viewpoint(user, objects)
        boxes = view_boxes(objects, view, TABLE_CENTRE_M)
        for turn_deg in (-30.0, -10.0, 10.0, 30.0):
            assert np.allclose(view_boxes(objects, view.turned(turn_deg), TABLE_CENTRE_M), boxes, atol=1e-9)
