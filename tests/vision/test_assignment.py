"""The tracker's assignment against every matching tried (brute force), square and rectangular."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from vision.assignment import min_cost_assignment


def _best_total(cost: np.ndarray) -> float:
    n, m = cost.shape
    if n <= m:
        return min(sum(cost[i, p[i]] for i in range(n)) for p in itertools.permutations(range(m), n))
    return min(sum(cost[p[j], j] for j in range(m)) for p in itertools.permutations(range(n), m))


@pytest.mark.parametrize("shape", [(1, 1), (1, 4), (4, 1), (3, 3), (4, 6), (6, 4), (5, 5)])
def test_the_matching_costs_no_more_than_the_best_of_all(shape) -> None:
    rng = np.random.default_rng(sum(shape))
    for _ in range(40):
        cost = rng.uniform(0.0, 1.0, size=shape)
        cost[rng.uniform(size=shape) < 0.3] = 1e6  # gated pairs, as the tracker writes them
        rows, cols = min_cost_assignment(cost)
        assert len(rows) == min(shape)
        assert list(rows) == sorted(rows) and len(set(rows)) == len(rows) and len(set(cols)) == len(cols)
        assert cost[rows, cols].sum() == pytest.approx(_best_total(cost))


def test_an_empty_matrix_matches_nothing_and_a_bad_one_is_refused() -> None:
    rows, cols = min_cost_assignment(np.zeros((0, 3)))
    assert len(rows) == len(cols) == 0
    with pytest.raises(ValueError, match="not finite"):
        min_cost_assignment(np.array([[0.0, np.inf]]))
    with pytest.raises(ValueError, match="two dimensions"):
        min_cost_assignment(np.zeros(3))
