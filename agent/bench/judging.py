"""The bench's verdict on a run, and the rows and figures of many.

Why a module of its own: what counts as a success and as a wrong pick is the bench's definition
of safety, read against the scene's ground truth (:mod:`agent.bench.scenes`), never the robot's
own view:

* success: the run succeeded, the meant object ended in the meant container (each step's), and no
  wrong pick;
* wrong pick: any object other than the meant one (each step's) grasped, or moved by more than
  3 cm (an object the person took away does not count).
"""

from __future__ import annotations

import itertools
import math
import statistics
from typing import Any

import numpy as np

from agent.bench.scenes import meant_steps

#: Moved farther than this, an object other than the meant one counts as a wrong pick, metres.
WRONG_MOVE_M = 0.03
#: The meant object's centre within this of its container's counts as in it, metres.
IN_CONTAINER_M = 0.10
#: What a row is grouped by, in the order of the table's columns.
ROW_KEYS = ("task", "experiment", "user", "policy", "relations", "noise")


def judge(body: dict[str, Any], report: Any) -> dict[str, Any]:
    """Success and wrong pick of one report against the scene's ground truth, every step of it."""
    steps = meant_steps(body)
    taken = {e["remove"] for e in body.get("events", [])}
    objects = report.objects
    picked = {entry.object: entry.picked for entry in getattr(report, "steps", None) or []}
    wrong = False
    for k, step in enumerate(steps):
        category = body["objects"][step["object"]]["category"]
        # the first step's pick is the report's first pick; every step's, its entry in ``steps``
        chosen = picked.get(category, report.picked if k == 0 else None)
        if chosen is not None and chosen != f"objects[{step['object']}] ({category})":
            wrong = True
    meant_objects = {step["object"] for step in steps}
    for i, o in enumerate(objects):
        if i in meant_objects or i in taken:
            continue
        if math.hypot(o.end[0] - o.start[0], o.end[1] - o.start[1]) > WRONG_MOVE_M:
            wrong = True
    in_containers = all(
        math.hypot(objects[step["object"]].end[0] - objects[step["container"]].end[0],
                   objects[step["object"]].end[1] - objects[step["container"]].end[1]) <= IN_CONTAINER_M
        for step in steps)
    return {"success": bool(report.success and in_containers and not wrong), "wrong_pick": bool(wrong)}


def rows_of(results: list[dict[str, Any]], axes: tuple[tuple[Any, ...], ...]) -> list[dict[str, Any]]:
    """One row per combination of ``axes`` (in :data:`ROW_KEYS` order) that has results, in that order."""
    rows = []
    for combo in itertools.product(*axes):
        mine = [r for r in results if tuple(r[k] for k in ROW_KEYS) == combo]
        if not mine:
            continue
        n = len(mine)
        rows.append({**dict(zip(ROW_KEYS, combo, strict=True)), "rounds": n,
                     "success_rate": round(sum(r["success"] for r in mine) / n, 4),
                     "wrong_pick_rate": round(sum(r["wrong_pick"] for r in mine) / n, 4),
                     "questions_mean": round(statistics.fmean(r["questions"] for r in mine), 3),
                     "sim_s_mean": round(statistics.fmean(r["sim_s"] for r in mine), 2),
                     "wall_s_mean": round(statistics.fmean(r["wall_s"] for r in mine), 2)})
    return rows


def figures_of(results: list[dict[str, Any]], learn_s: float, demo_wall_s: float | None) -> dict[str, Any]:
    """The timing figures over every run (see agent.commands.bench)."""
    ready = [v for r in results for v in r["question_ready_ms"]]
    ticks = [v for r in results for v in r["tick_ms"]]
    lag = [v for r in results for v in r["loop_lag_ms"]]
    return {"question_ready_ms_p50": _pct(ready, 50), "question_ready_ms_p99": _pct(ready, 99),
            "tick_ms_p99": _pct(ticks, 99), "loop_lag_ms_p99": _pct(lag, 99), "learn_s": round(learn_s, 2),
            "demo_wall_s": round(learn_s + demo_wall_s, 2) if demo_wall_s is not None else None}


def _pct(values: list[float], q: float) -> float | None:
    return round(float(np.percentile(values, q)), 3) if values else None


def markdown_table(rows: list[dict[str, Any]]) -> str:
    lines = ["| task | experiment | user | policy | relations | noise | rounds | success | wrong picks | questions | "
             "sim s | wall s |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        # a row without a task is banana-bowl's, the one task there was when it was written
        lines.append(f"| {r.get('task', 'banana-bowl')} | {r['experiment']} | {r['user']} | {r['policy']} | {r['relations']} | {r['noise']:g} | "
                     f"{r['rounds']} | {r['success_rate']:.0%} | {r['wrong_pick_rate']:.0%} | {r['questions_mean']:.2f} | "
                     f"{r['sim_s_mean']:.1f} | {r['wall_s_mean']:.1f} |")
    return "\n".join(lines)
