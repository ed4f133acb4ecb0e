"""Minimum-cost assignment of rows to columns (the Hungarian method), for the tracker's matching.

Why not scipy's ``linear_sum_assignment``: importing ``scipy.optimize`` costs a second or more of CPU
in every process that tracks (each ``clarify-bt run``), for matrices of a handful of detections by a
handful of tracks, which this solves in microseconds.
"""

from __future__ import annotations

import numpy as np


def min_cost_assignment(cost: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rows and columns of a minimum-cost matching of a finite 2-D cost matrix, as scipy returns them:
    ``min(rows, columns)`` pairs, by ascending row.

    Shortest augmenting paths with potentials (Kuhn-Munkres, O(n^2 m) for n <= m): each row in turn is
    matched, rerouting earlier rows along the cheapest path of reduced costs.
    """
    cost = np.asarray(cost, dtype=float)
    if cost.ndim != 2:
        raise ValueError(f"a cost matrix has two dimensions, not {cost.ndim}")
    if not np.isfinite(cost).all():
        raise ValueError("the cost matrix has entries that are not finite")
    transposed = cost.shape[0] > cost.shape[1]
    matrix = (cost.T if transposed else cost).tolist()
    n = len(matrix)
    m = len(matrix[0]) if n else 0
    inf = float("inf")
    # Potentials u (rows) and v (columns), 1-based with column 0 as the free end of a path.
    u = [0.0] * (n + 1)
    v = [0.0] * (m + 1)
    row_of = [0] * (m + 1)  # row_of[j]: the row matched to column j (0: none)
    way = [0] * (m + 1)
    for row in range(1, n + 1):
        row_of[0] = row
        j0 = 0
        min_to = [inf] * (m + 1)
        used = [False] * (m + 1)
        while True:
            used[j0] = True
            i0, delta, j1 = row_of[j0], inf, 0
            costs = matrix[i0 - 1]
            for j in range(1, m + 1):
                if not used[j]:
                    reduced = costs[j - 1] - u[i0] - v[j]
                    if reduced < min_to[j]:
                        min_to[j], way[j] = reduced, j0
                    if min_to[j] < delta:
                        delta, j1 = min_to[j], j
            for j in range(m + 1):
                if used[j]:
                    u[row_of[j]] += delta
                    v[j] -= delta
                else:
                    min_to[j] -= delta
            j0 = j1
            if row_of[j0] == 0:
                break
        while j0:
            j1 = way[j0]
            row_of[j0] = row_of[j1]
            j0 = j1
    pairs = sorted((row_of[j] - 1, j - 1) for j in range(1, m + 1) if row_of[j])
    if transposed:
        pairs = sorted((c, r) for r, c in pairs)
    rows = np.array([r for r, _ in pairs], dtype=int)
    cols = np.array([c for _, c in pairs], dtype=int)
    return rows, cols
