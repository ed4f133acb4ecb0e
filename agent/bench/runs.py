"""The bench's runs: the trees each task is taught, and one run of a tree on a scene.

Why a module of its own: a run happens in a worker process (``--jobs``), so everything it needs
travels in one picklable job (the scene, the tree, the axes' values) and everything it measures
comes back in one dict; nothing of the command's state is shared.
"""

from __future__ import annotations

from concurrent.futures import ProcessPoolExecutor, as_completed
from typing import Any

from agent.bench.judging import ROW_KEYS, judge
from agent.bench.scenes import TASKS


def learned_trees(task: str, seed: int, robot_model: str) -> dict[bool, Any]:
    """The trees of ``task`` (with and without disambiguation) from three scripted demonstrations in
    the built-in demonstration scene of its objects and containers (every step in each demonstration)."""
    from bt.learning import learn_tree
    from sim.demonstrator import DemonstrationTask, record_demonstrations
    from sim.scene import demonstration_scene

    steps = TASKS[task]
    (thing, container, _), *rest = steps
    scene = demonstration_scene(thing, container, second_step=(rest[0][0], rest[0][1]) if rest else None)
    demos = record_demonstrations(scene, n=3, out_dir=None, seed=seed, robot_model=robot_model,
                                  task=[DemonstrationTask(o, t, a) for o, t, a in steps])
    return {True: learn_tree(demos).tree, False: learn_tree(demos, disambiguation=False).tree}


def run_one(job: dict[str, Any]) -> dict[str, Any]:
    """One run of one combination on one scene; what the row and the figures need."""
    import asyncio
    import logging

    logging.getLogger("agent.runtime").setLevel(logging.ERROR)  # experiment a's "ambiguous" line: in the report

    from agent.runtime import RuntimeSettings
    from agent.simulation import RunSettings, SimulatedRun
    from agent.users import UserSettings, assumed_error_rate, channel_factory
    from sim.scene import Scene

    body = job["scene"]
    scene = Scene.from_dict({k: v for k, v in body.items() if k != "meant"}, f"<bench {job['task']} {job['experiment']}>")
    tree = job["tree"]
    noise = job["noise"]
    # the error rate the dialogue assumes for this user: none for the plain simulated user at noise 0,
    # a person's typed rate for the simulated person (their words go through the understanding)
    runtime = RuntimeSettings(policy=job["policy"], relations=job["relations"],
                              answer_error_rate=assumed_error_rate(job["user"], noise if noise > 0 else None),
                              ambiguity_wait_s=120.0)
    settings = RunSettings(runtime=runtime, robot_model=job["robot_model"], seed=job["seed"])
    user = UserSettings(kind=job["user"], noise_p=noise, seed=job["seed"], answer_corpus=job.get("answer_corpus"))
    sim = SimulatedRun(tree, scene, settings, channel_factory(user))
    error = None
    try:
        report = asyncio.run(sim.run())
    except Exception as exc:  # noqa: BLE001 - a crash is a failed round, with its reason, not a lost bench
        error = f"{exc.__class__.__name__}: {exc}"
        return {**_key(job), "success": False, "wrong_pick": False, "questions": 0, "sim_s": 0.0, "wall_s": 0.0,
                "error": error, "question_ready_ms": [], "tick_ms": [], "loop_lag_ms": []}
    verdict = judge(body, report)
    figures = sim.outcome.figures if sim.outcome is not None else None
    return {**_key(job), **verdict, "questions": len(report.questions), "sim_s": report.sim_time_s,
            "wall_s": report.wall_s, "error": report.error,
            "question_ready_ms": list(figures.question_ready_ms) if figures else [],
            "tick_ms": list(figures.tick_ms) if figures else [],
            "loop_lag_ms": list(figures.loop_lag_ms) if figures else []}


def _key(job: dict[str, Any]) -> dict[str, Any]:
    return {k: job[k] for k in (*ROW_KEYS, "round")}


def run_all(jobs: list[dict[str, Any]], workers: int) -> list[dict[str, Any]]:
    from tqdm import tqdm

    results = []
    with tqdm(total=len(jobs), desc="bench", unit="run") as bar:
        if workers == 1:
            for job in jobs:
                results.append(run_one(job))
                bar.update()
        else:
            with ProcessPoolExecutor(max_workers=workers) as pool:
                for future in as_completed([pool.submit(run_one, job) for job in jobs]):
                    results.append(future.result())
                    bar.update()
    return results
