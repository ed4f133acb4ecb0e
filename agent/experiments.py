"""The paper's experiments, as ``clarify-bt demo --experiment`` runs them.

The contract (docs/design.md, 'The paper's experiments'):

a          the learned tree *without* the disambiguation subtree, two bananas: it never picks one,
           says which category is ambiguous and which instances it sees, and waits; the person
           takes a banana away after 30 s and it finishes (without that, it gives up after
           ``--ambiguity-wait`` seconds with exit 1)
b          with the subtree, one banana: nothing is ambiguous, no question, the same result as a
c          ambiguous pick: two bananas among other objects; the person means the one on their right
d          ambiguous drop frame: two bowls; the person means the far one
e          both: two bananas and two bowls; the bowl is asked about first, then the banana
e-remove   as e, but while the bowl is asked about the person takes a banana away: no banana
           question follows

Each experiment says what it expects (:class:`Expectation`), so the demo's table and the tests
check the same thing: the questions' categories in order, the events, and which object ended where.
The scripted demonstrator teaches in sim.scene.demonstration_scene() (one banana, one bowl).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from core.workspace import DEFAULT_USER_POSITION_M

USER = {"position": list(DEFAULT_USER_POSITION_M)}

#: When, in experiment a, the person takes the second banana away (clock seconds).
A_TAKE_AWAY_AT_S = 30.0


@dataclass(frozen=True)
class Expectation:
    """What a run of the experiment must show."""

    success: bool = True
    #: the category of each question asked, in order (a repeated question repeats its category)
    asked_about: tuple[str, ...] = ()
    #: scene index of the object picked, and of the one it ends in (None: nothing)
    picked: int | None = None
    placed_in: int | None = None
    #: event kinds that must appear, and ones that must not
    events: tuple[str, ...] = ()
    no_events: tuple[str, ...] = ()


@dataclass(frozen=True)
class Experiment:
    name: str
    title: str
    scene: dict[str, Any]
    disambiguation: bool = True  # learn the tree with the disambiguation subtree
    expect: Expectation = field(default_factory=Expectation)


_TWO_BANANAS = [
    {"category": "banana", "position": [0.40, -0.14], "yaw": 20, "intended": True},
    {"category": "banana", "position": [0.46, 0.08], "yaw": -30},
    {"category": "bowl", "position": [0.52, 0.26]},
]

_E_OBJECTS = [
    {"category": "banana", "position": [0.40, -0.05], "yaw": 0, "intended": True},
    {"category": "banana", "position": [0.50, 0.08], "yaw": 45},
    {"category": "bowl", "position": [0.38, 0.24], "intended": True},
    {"category": "bowl", "position": [0.56, -0.22]},
]

EXPERIMENTS: dict[str, Experiment] = {
    "a": Experiment(
        "a", "no disambiguation subtree, two bananas; one is taken away after 30 s",
        {"objects": _TWO_BANANAS, "user": USER, "events": [{"at_s": A_TAKE_AWAY_AT_S, "remove": 1}]},
        disambiguation=False,
        expect=Expectation(picked=0, placed_in=2, events=("ambiguous_waiting", "ambiguity_cleared"),
                           no_events=("disambiguation_started",)),
    ),
    "b": Experiment(
        "b", "with the subtree, one banana: unambiguous",
        {"objects": [{"category": "banana", "position": [0.42, -0.12], "yaw": 30},
                     {"category": "bowl", "position": [0.50, 0.20]}], "user": USER},
        expect=Expectation(picked=0, placed_in=1, no_events=("disambiguation_started",)),
    ),
    "c": Experiment(
        "c", "ambiguous pick: two bananas, a bowl and an apple",
        {"objects": [
            {"category": "banana", "position": [0.38, -0.16], "yaw": 10},
            {"category": "banana", "position": [0.44, 0.10], "yaw": -30, "intended": True},
            {"category": "bowl", "position": [0.58, -0.05]},
            {"category": "apple", "position": [0.34, 0.24]},
        ], "user": USER},
        expect=Expectation(asked_about=("banana",), picked=1, placed_in=2, events=("resolved",)),
    ),
    "d": Experiment(
        "d", "ambiguous drop: two bowls",
        {"objects": [
            {"category": "banana", "position": [0.42, 0.00], "yaw": 90},
            {"category": "bowl", "position": [0.38, 0.22]},
            {"category": "bowl", "position": [0.55, -0.20], "intended": True},
        ], "user": USER},
        expect=Expectation(asked_about=("bowl",), picked=0, placed_in=2, events=("resolved",)),
    ),
    "e": Experiment(
        "e", "both ambiguous: the bowl is asked about first, then the banana",
        {"objects": _E_OBJECTS, "user": USER},
        expect=Expectation(asked_about=("bowl", "banana"), picked=0, placed_in=2, events=("resolved",)),
    ),
    "e-remove": Experiment(
        "e-remove", "as e; a banana is taken away while the bowl is asked about: no banana question",
        {"objects": _E_OBJECTS, "user": USER, "events": [{"during_question": 1, "remove": 1}]},
        expect=Expectation(asked_about=("bowl",), picked=0, placed_in=2, events=("resolved",)),
    ),
}
EXPERIMENT_NAMES = tuple(EXPERIMENTS)


def question_categories(report: Any, scene_objects: list[dict[str, Any]]) -> list[str]:
    """The category each question of a report was about (from its candidates' names)."""
    out = []
    for q in report.questions:
        name = q.candidates[0] if q.candidates else ""
        out.append(name.rsplit("_", 1)[0] if name.rsplit("_", 1)[-1].isdigit() else name)
    return out


def check(experiment: Experiment, report: Any) -> list[str]:
    """What in ``report`` differs from what the experiment expects (empty: as expected)."""
    exp = experiment.expect
    problems = []
    if report.success != exp.success:
        problems.append(f"success {report.success} ({report.error}), expected {exp.success}")
    asked = question_categories(report, experiment.scene["objects"])
    # A misheard or unclear answer repeats a question: compare the categories in order, once each.
    distinct = [c for i, c in enumerate(asked) if i == 0 or asked[i - 1] != c]
    if tuple(distinct) != exp.asked_about:
        problems.append(f"asked about {distinct or 'nothing'}, expected {list(exp.asked_about) or 'nothing'}")
    kinds = {e["kind"] for e in report.events}
    for kind in exp.events:
        if kind not in kinds:
            problems.append(f"no {kind} event")
    for kind in exp.no_events:
        if kind in kinds:
            problems.append(f"unexpected {kind} event")
    objects = experiment.scene["objects"]

    def label(i: int | None) -> str | None:
        return None if i is None else f"objects[{i}] ({objects[i]['category']})"

    if report.picked != label(exp.picked):
        problems.append(f"picked {report.picked}, expected {label(exp.picked)}")
    if report.placed_in != label(exp.placed_in):
        problems.append(f"put in {report.placed_in}, expected {label(exp.placed_in)}")
    if exp.success and exp.picked is not None and exp.placed_in is not None and report.objects:
        end, bowl = report.objects[exp.picked].end, report.objects[exp.placed_in].end
        if ((end[0] - bowl[0]) ** 2 + (end[1] - bowl[1]) ** 2) ** 0.5 > 0.10:
            problems.append(f"objects[{exp.picked}] ended {end[:2]}, not in objects[{exp.placed_in}] at {bowl[:2]}")
    return problems
