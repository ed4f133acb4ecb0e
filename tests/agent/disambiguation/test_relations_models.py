"""The shipped relation networks agree with the analytic models and drop into the question generator."""

from __future__ import annotations

import argparse

import numpy as np
import pytest

from agent.disambiguation.models import INFORMATIVENESS_WEIGHTS, PRESENCE_WEIGHTS, load_informativeness, load_presence
from agent.disambiguation.models.training import TrainingOptions, agreement, generated_pairs
from agent.disambiguation.questions import QuestionGenerator, usable_landmarks
from agent.disambiguation.relations import PAIR_RELATIONS, RelationError, SceneObject, analytic_presence, view_boxes

USER = (1.2, 0.0)


@pytest.fixture(scope="module")
def nets():
    return load_presence(), load_informativeness()


def test_shipped_weights_are_small_local_files() -> None:
    for path in (PRESENCE_WEIGHTS, INFORMATIVENESS_WEIGHTS):
        assert path.is_file() and path.stat().st_size < 32_000


def test_networks_have_the_papers_shapes(nets) -> None:
    presence, informativeness = nets
    assert [w.shape for w, _ in presence.body] == [(32, 8), (16, 32)]
    assert presence.direction[0].shape == (5, 16)
    assert [w.shape for w, _ in informativeness.layers] == [(64, 13), (16, 64), (8, 16), (1, 8)]


def test_networks_agree_with_analytic_labels_on_unseen_pairs(nets) -> None:
    agree = agreement(*nets, pairs=5000, seed=777)
    assert agree.presence >= 0.95 and agree.informativeness >= 0.95, agree


def scene(rng: np.random.Generator, n: int) -> tuple[list[SceneObject], list[SceneObject]]:
    while True:
        pts = rng.uniform([0.25, -0.4], [0.7, 0.4], (n + 3, 2))
        d = np.hypot(*(pts[:, None, :] - pts[None, :, :]).transpose(2, 0, 1))
        if np.all(d[np.triu_indices(n + 3, 1)] > 0.07):
            break
    cands = [SceneObject(f"banana_{i + 1}", "banana", np.array([*pts[i], 0.0])) for i in range(n)]
    others = [SceneObject(c, c, np.array([*pts[n + k], 0.0])) for k, c in enumerate(("bowl", "cup", "apple"))]
    return cands, others


def test_network_questions_are_true_and_unique_by_analytic_labels_in_95_percent_of_scenes(nets) -> None:
    gen = QuestionGenerator(*nets)
    rng = np.random.default_rng(4242)
    good = 0
    for _ in range(200):
        n = int(rng.integers(2, 7))
        cands, others = scene(rng, n)
        marks = usable_landmarks("banana", others)
        boxes = view_boxes(cands + marks, gen.viewpoint(USER, cands + marks))
        ok = True
        for i, descs in enumerate(gen.describe(cands, others, USER).values()):
            d = descs[0]
            if d.relation in PAIR_RELATIONS:
                j = n + [m.category for m in marks].index(d.landmark)
                p = analytic_presence(boxes[:n], np.repeat(boxes[j : j + 1], n, axis=0))[:, PAIR_RELATIONS.index(d.relation)]
                ok &= bool(p[i] > 0.5) and not bool(np.any(np.delete(p, i) > 0.5))
        good += ok
    assert good >= 190


def test_missing_or_wrong_weights_raise_relation_errors(tmp_path) -> None:
    with pytest.raises(RelationError, match="no relation weights"):
        load_presence(tmp_path / "none.pt")
    (tmp_path / "bad.pt").write_bytes(b"not a torch file")
    with pytest.raises(RelationError, match="cannot read"):
        load_presence(tmp_path / "bad.pt")
    with pytest.raises(RelationError, match="not a PresenceNet"):
        load_presence(INFORMATIVENESS_WEIGHTS)


def test_train_command_writes_loadable_weights(tmp_path, capsys) -> None:
    from agent.commands import train_relations
    from core.errors import TaskFailedError

    parser = argparse.ArgumentParser()
    train_relations.register(parser.add_subparsers())
    args = parser.parse_args(["train-relations", "-o", str(tmp_path), "--presence-pairs", "1000",
                              "--informativeness-pairs", "300", "--epochs", "2", "--min-agreement", "0"])
    assert args.handler(args) == 0
    assert "presence agreement" in capsys.readouterr().out
    assert load_presence(tmp_path / "presence.pt").presence(np.zeros((1, 4)), np.ones((1, 4))).shape == (1, 5)
    args = parser.parse_args(["train-relations", "-o", str(tmp_path / "x"), "--presence-pairs", "500",
                              "--informativeness-pairs", "100", "--epochs", "1"])
    with pytest.raises(TaskFailedError, match="not saved"):
        args.handler(args)
    assert not (tmp_path / "x" / "presence.pt").exists()


def test_generated_pairs_are_reproducible() -> None:
    a1, b1 = generated_pairs(np.random.default_rng(1), 100)
    a2, b2 = generated_pairs(np.random.default_rng(1), 100)
    assert np.array_equal(a1, a2) and np.array_equal(b1, b2) and a1.shape == (100, 4)


@pytest.mark.slow
def test_full_training_reaches_95_percent_agreement() -> None:
    from agent.disambiguation.models.networks import NumpyInformativeness, NumpyPresence
    from agent.disambiguation.models.training import numpy_state, train_informativeness, train_presence

    options = TrainingOptions(seed=3)
    agree = agreement(NumpyPresence(numpy_state(train_presence(options))),
                      NumpyInformativeness(numpy_state(train_informativeness(options))), pairs=5000)
    assert agree.ok(), agree
