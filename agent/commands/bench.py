"""``clarify-bt bench``: the paper's experiments over many randomised scenes, in simulated time.

Each task (``--task``: banana-bowl, apple-cup, carrot-bowl, and banana-bowl+apple-cup, two steps
in one tree) is taught by three scripted demonstrations, learned, and run in the experiments with
its object in the banana's part and its container in the bowl's (in a task of two steps, each step's
object and container: an ambiguity in each step).

For every combination of the axes (each narrowed from the command line) it runs ``--rounds``
random scenes of the experiment — positions, yaw, distractors from the COCO objects the
simulator has, 2 to 6 instances of the ambiguous category (bowls: 2 to 3, they are large; in e, 2 to 3
bananas and 2 bowls), which
one is meant — with a simulated person, and checks against ground truth:

* success: the run succeeded, the meant object ended in the meant container (each step's), and no
  wrong pick;
* wrong pick: any object other than the meant one (each step's) grasped, or moved by more than
  3 cm (an object the person took away does not count).

A scene depends only on the experiment, the round and ``--seed``, so every user, policy,
relation model and noise level meets the same scenes. Runs go to ``--jobs`` processes, with a
progress bar. It prints a markdown table and writes, with ``--json``::

    {"rows": [{task, experiment, user, policy, relations, noise, rounds, success_rate, wrong_pick_rate,
               questions_mean, sim_s_mean, wall_s_mean}],
     "figures": {question_ready_ms_p50, question_ready_ms_p99, tick_ms_p99, loop_lag_ms_p99,
                 learn_s, demo_wall_s}}

question_ready_ms: wall time from the tick that found an ambiguity to the first question handed
to the person's channel; tick_ms: wall time of one tree tick; loop_lag_ms: how late a 20 ms
timer fires in the event loop while the simulator runs; learn_s: recording three scripted
demonstrations and learning the trees; demo_wall_s: what ``demo --experiment c`` takes (learn_s
plus the run of the built-in scene).
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import statistics
import sys
import time
import zlib
from concurrent.futures import ProcessPoolExecutor, as_completed
from typing import Any

import numpy as np

from agent.commands import options
from core.atomic_io import atomic_write_text
from core.errors import BadInputError, missing_dependency
from core.inputs import check_output_file, check_outputs_apart

EXPERIMENT_AXIS = ("a", "b", "c", "d", "e", "e-remove")
#: One step of a task: the object to move, the container it goes in, drop or place.
Step = tuple[str, str, str]
#: The tasks taught and run: name -> its steps, done in this order. In every experiment each step's
#: object plays the banana's part and its container the bowl's.
TASKS: dict[str, tuple[Step, ...]] = {
    "banana-bowl": (("banana", "bowl", "drop"),),
    "apple-cup": (("apple", "cup", "drop"),),
    "carrot-bowl": (("carrot", "bowl", "place"),),
    "banana-bowl+apple-cup": (("banana", "bowl", "drop"), ("apple", "cup", "drop")),
}
#: In a task of several steps, at most this many of each step's object and of its container (the
#: first step's container; the later steps' have one), and two of each object beside two containers:
#: two steps' worth of them fit within the arms' reach.
MULTI_STEP_MAX = (3, 2)
TASK_AXIS = tuple(TASKS)
USER_AXIS = ("sim", "person", "sim-voice")
#: Without --user: the person needs an answer corpus (data/answers/corpus), so it is asked for by name.
DEFAULT_USERS = ("sim", "sim-voice")
POLICY_AXIS = ("paper", "split")
RELATIONS_AXIS = ("analytic", "learned")
NOISE_AXIS = (0.0, 0.1)
#: The COCO objects of the simulator that stand around as distractors (not the tall bottle).
DISTRACTORS = ("cup", "apple", "orange", "sports ball", "carrot", "cell phone", "book")
WRONG_MOVE_M = 0.03
IN_CONTAINER_M = 0.10
USER = {"position": [1.2, 0.0]}


# -- scenes -------------------------------------------------------------------------------------


def _counts(experiment: str, rng: np.random.Generator) -> tuple[int, int]:
    """(bananas, bowls) of a random scene of ``experiment``."""
    if experiment == "b":
        return 1, 1
    if experiment in ("a", "c"):
        return int(rng.integers(2, 7)), 1
    if experiment == "d":
        return 1, int(rng.integers(2, 4))
    return int(rng.integers(2, 4)), 2  # e, e-remove: two bowls and two or three bananas fit in reach


def random_scene(experiment: str, seed: int, round_index: int, task: str = "banana-bowl") -> dict[str, Any]:
    """A valid, reachable random scene of ``experiment`` for ``task`` (the same for the same seed and round).

    ``meant`` names the meant object and container (indices into ``objects``); a task of several
    steps has them per step (``meant["steps"]``). banana-bowl keeps the scenes it had before there
    were other tasks.
    """
    from sim.scene import Scene, SceneError

    steps = TASKS[task]
    containers = {container for _, container, _ in steps}
    streams = [seed, zlib.crc32(experiment.encode()), round_index]
    rng = np.random.default_rng(streams if task == "banana-bowl" else [*streams, zlib.crc32(task.encode())])
    distractors = [d for d in DISTRACTORS if all(d not in (thing, container) for thing, container, _ in steps)]
    for _ in range(500):
        counts = [_counts(experiment, rng) for _ in steps]
        if len(steps) > 1:
            most_things, most_containers = MULTI_STEP_MAX
            capped = [min(m, most_containers if k == 0 else 1) for k, (_, m) in enumerate(counts)]
            counts = [(min(n, most_things if max(capped) < 2 else 2), m) for (n, _), m in zip(counts, capped, strict=True)]
        objects: list[dict[str, Any]] = []

        def put(category: str, x_range: tuple[float, float], y_half: float, yaw: bool = True,
                objects: list[dict[str, Any]] = objects) -> None:
            """One object away from the others (centres: containers 15 cm, the rest 10 cm), 50 tries."""
            for _ in range(50):
                xy = [float(rng.uniform(*x_range)), float(rng.uniform(-y_half, y_half))]
                gap = [0.15 if {category, o["category"]} & containers else 0.10 for o in objects]
                if all(math.dist(xy, o["position"]) >= g for o, g in zip(objects, gap, strict=True)):
                    objects.append({"category": category, "position": xy,
                                    **({"yaw": float(rng.uniform(-90, 90))} if yaw else {})})
                    return

        for (_, container, _), (_, bowls) in zip(steps, counts, strict=True):
            for _ in range(bowls):
                put(container, (0.38, 0.56), 0.30, yaw=False)
        for (thing, _, _), (bananas, _) in zip(steps, counts, strict=True):
            for _ in range(bananas):
                # where both the learned grasp and the drop are in an arm's reach (x 0.34-0.50 m, |y| <= 0.25 m)
                put(thing, (0.34, 0.50), 0.25)
        for name in rng.choice(distractors, size=int(rng.integers(0, 3)), replace=False):
            put(str(name), (0.28, 0.62), 0.35)
        cats = [o["category"] for o in objects]
        if any(cats.count(thing) != bananas or cats.count(container) != bowls
               for (thing, container, _), (bananas, bowls) in zip(steps, counts, strict=True)):
            continue
        meant, others = [], []
        for thing, container, _ in steps:
            banana_idx = [i for i, c in enumerate(cats) if c == thing]
            bowl_idx = [i for i, c in enumerate(cats) if c == container]
            meant_banana = int(rng.choice(banana_idx))
            meant_bowl = int(rng.choice(bowl_idx))
            if len(banana_idx) > 1 or experiment == "a":
                objects[meant_banana]["intended"] = True
            if len(bowl_idx) > 1:
                objects[meant_bowl]["intended"] = True
            meant.append({"object": meant_banana, "container": meant_bowl})
            others.append([i for i in banana_idx if i != meant_banana])
        body: dict[str, Any] = {"objects": objects, "user": USER}
        if experiment == "a":
            body["events"] = [{"at_s": 30.0, "remove": i} for step_others in others for i in step_others]
        elif experiment == "e-remove":
            body["events"] = [{"during_question": 1, "remove": int(rng.choice(others[0]))}]
        try:
            Scene.from_dict(body, f"<bench {task} {experiment} round {round_index}>")
        except SceneError:
            continue
        body["meant"] = meant[0] if len(steps) == 1 else {"steps": meant}
        return body
    raise RuntimeError(f"could not draw a valid random scene for {task} experiment {experiment} in 500 tries")


def meant_steps(body: dict[str, Any]) -> list[dict[str, int]]:
    """The meant object and container of each step of a bench scene, in order."""
    meant = body["meant"]
    return list(meant["steps"]) if "steps" in meant else [meant]


# -- one run (in a worker process) ----------------------------------------------------------------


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
    return {k: job[k] for k in ("task", "experiment", "user", "policy", "relations", "noise", "round")}


# -- the command ----------------------------------------------------------------------------------


def _axis(text: str | None, allowed: tuple[Any, ...], name: str, cast: Any = str) -> tuple[Any, ...]:
    if text is None:
        return allowed
    try:
        values = tuple(cast(v.strip()) for v in text.split(",") if v.strip())
    except ValueError:
        raise BadInputError(f"--{name} {text!r}: not a list of numbers") from None
    bad = [v for v in values if v not in allowed and not (name == "noise" and 0.0 <= v < 0.5)]
    if not values or bad:
        raise BadInputError(f"--{name} {text!r}: choose from {', '.join(map(str, allowed))} (comma-separated)")
    return values


def _pct(values: list[float], q: float) -> float | None:
    return round(float(np.percentile(values, q)), 3) if values else None


def handle(args: argparse.Namespace) -> int:
    for path, what in ((args.json, "benchmark JSON"), (args.plot, "plot")):
        if path is not None:
            check_output_file(path, what)
    check_outputs_apart([("--json", args.json), ("--plot", args.plot)])
    tasks = _axis(args.task, TASK_AXIS, "task")
    experiments = _axis(args.experiment, EXPERIMENT_AXIS, "experiment")
    users = _axis(args.user, USER_AXIS, "user") if args.user is not None else DEFAULT_USERS
    policies = _axis(args.policy, POLICY_AXIS, "policy")
    relations = _axis(args.relations, RELATIONS_AXIS, "relations")
    noises = _axis(args.noise, NOISE_AXIS, "noise", float)
    if "person" in users:  # a missing or broken corpus is bad input now, not a crash in every round
        from agent.users.answer_corpus import DEFAULT_CORPUS_DIR, load_corpus

        load_corpus(args.answer_corpus or DEFAULT_CORPUS_DIR)

    started = time.perf_counter()
    trees = {task: learned_trees(task, args.seed, args.robot_model) for task in tasks}
    learn_s = (time.perf_counter() - started) / len(tasks)

    jobs = []
    for task, experiment, k in itertools.product(tasks, experiments, range(args.rounds)):
        scene = random_scene(experiment, args.seed, k, task)
        for user, policy, rel, noise in itertools.product(users, policies, relations, noises):
            jobs.append({"task": task, "experiment": experiment, "user": user, "policy": policy, "relations": rel,
                         "noise": noise, "round": k, "scene": scene, "tree": trees[task][experiment != "a"],
                         "seed": args.seed + k, "robot_model": args.robot_model, "answer_corpus": args.answer_corpus})
    if args.demo_run and "banana-bowl" in trees:
        from agent.experiments import EXPERIMENTS

        demo_job = {"task": "banana-bowl", "experiment": "demo-c", "user": "sim", "policy": "paper",
                    "relations": "analytic", "noise": 0.0, "round": 0,
                    "scene": {**EXPERIMENTS["c"].scene, "meant": {"object": 1, "container": 2}},
                    "tree": trees["banana-bowl"][True], "seed": args.seed, "robot_model": args.robot_model}
        jobs.append(demo_job)
    results = _run_all(jobs, args.jobs)
    demo = [r for r in results if r["experiment"] == "demo-c"]
    results = [r for r in results if r["experiment"] != "demo-c"]

    rows = []
    for combo in itertools.product(tasks, experiments, users, policies, relations, noises):
        mine = [r for r in results
                if (r["task"], r["experiment"], r["user"], r["policy"], r["relations"], r["noise"]) == combo]
        if not mine:
            continue
        n = len(mine)
        rows.append({"task": combo[0], "experiment": combo[1], "user": combo[2], "policy": combo[3],
                     "relations": combo[4], "noise": combo[5], "rounds": n,
                     "success_rate": round(sum(r["success"] for r in mine) / n, 4),
                     "wrong_pick_rate": round(sum(r["wrong_pick"] for r in mine) / n, 4),
                     "questions_mean": round(statistics.fmean(r["questions"] for r in mine), 3),
                     "sim_s_mean": round(statistics.fmean(r["sim_s"] for r in mine), 2),
                     "wall_s_mean": round(statistics.fmean(r["wall_s"] for r in mine), 2)})
    ready = [v for r in results for v in r["question_ready_ms"]]
    ticks = [v for r in results for v in r["tick_ms"]]
    lag = [v for r in results for v in r["loop_lag_ms"]]
    figures = {"question_ready_ms_p50": _pct(ready, 50), "question_ready_ms_p99": _pct(ready, 99),
               "tick_ms_p99": _pct(ticks, 99), "loop_lag_ms_p99": _pct(lag, 99), "learn_s": round(learn_s, 2),
               "demo_wall_s": round(learn_s + demo[0]["wall_s"], 2) if demo else None}
    print(markdown_table(rows))
    print()
    print("figures: " + ", ".join(f"{k} {v}" for k, v in figures.items()))
    failures = [r for r in results if not r["success"]]
    for r in failures[:20]:
        print(f"  not a success: {r['task']} {r['experiment']} {r['user']} {r['policy']} {r['relations']} noise {r['noise']} "
              f"round {r['round']}: {'WRONG PICK; ' if r['wrong_pick'] else ''}{r['error']}")
    if args.json:
        command = "clarify-bt " + " ".join(sys.argv[1:]) if sys.argv[1:2] == ["bench"] else "clarify-bt bench"
        atomic_write_text(args.json, json.dumps({"rows": rows, "figures": figures, "command": command,
                                                 "failures": [{k: v for k, v in r.items() if not k.endswith("_ms")}
                                                              for r in failures]}, indent=2) + "\n")
    if args.plot:
        plot(rows, args.plot)
    return 0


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


def _run_all(jobs: list[dict[str, Any]], workers: int) -> list[dict[str, Any]]:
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


def markdown_table(rows: list[dict[str, Any]]) -> str:
    lines = ["| task | experiment | user | policy | relations | noise | rounds | success | wrong picks | questions | "
             "sim s | wall s |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        # rows measured before the task axis are all banana-bowl
        lines.append(f"| {r.get('task', 'banana-bowl')} | {r['experiment']} | {r['user']} | {r['policy']} | {r['relations']} | {r['noise']:g} | "
                     f"{r['rounds']} | {r['success_rate']:.0%} | {r['wrong_pick_rate']:.0%} | {r['questions_mean']:.2f} | "
                     f"{r['sim_s_mean']:.1f} | {r['wall_s_mean']:.1f} |")
    return "\n".join(lines)


def plot(rows: list[dict[str, Any]], path: str) -> None:
    """Success and questions per experiment and policy (user sim, analytic relations), noise 0 and 0.1."""
    import io

    try:
        import matplotlib
    except ImportError as exc:
        raise missing_dependency("matplotlib", "bench --plot") from exc

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from core.atomic_io import atomic_write_bytes

    chosen = [r for r in rows if r["user"] == "sim" and r["relations"] == "analytic"] or rows
    experiments = list(dict.fromkeys(r["experiment"] for r in chosen))
    series = list(dict.fromkeys((r["policy"], r["noise"]) for r in chosen))
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    width = 0.8 / max(1, len(series))
    for k, (policy, noise) in enumerate(series):
        xs, success, questions = [], [], []
        for i, e in enumerate(experiments):
            row = next((r for r in chosen if (r["experiment"], r["policy"], r["noise"]) == (e, policy, noise)), None)
            if row is not None:
                xs.append(i + (k - (len(series) - 1) / 2) * width)
                success.append(100 * row["success_rate"])
                questions.append(row["questions_mean"])
        label = f"{policy}, answer noise {noise:g}"
        top.bar(xs, success, width, label=label)
        bottom.bar(xs, questions, width, label=label)
    rounds = sorted({r["rounds"] for r in chosen})
    top.set_ylabel("success (%)")
    top.set_ylim(0, 105)
    top.set_title(f"clarify-bt bench: the paper's experiments over random scenes ({'/'.join(map(str, rounds))} rounds a bar)")
    top.legend(loc="lower left", fontsize=8)
    bottom.set_ylabel("questions per run (mean)")
    bottom.set_xlabel("experiment")
    bottom.set_xticks(range(len(experiments)), experiments)
    fig.tight_layout()
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=110)
    plt.close(fig)
    atomic_write_bytes(path, buffer.getvalue())


def register(sub: argparse._SubParsersAction) -> None:
    parser = sub.add_parser("bench", help="the paper's experiments over many random scenes", description=__doc__,
                            formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--rounds", type=options.count(1000), default=2, help="random scenes per experiment (default 2)")
    parser.add_argument("--task", metavar="LIST",
                        help=f"comma-separated, of {', '.join(TASK_AXIS)} (object-container, '+' between "
                             "the steps of one task; default all)")
    parser.add_argument("--experiment", metavar="LIST", help=f"comma-separated, of {', '.join(EXPERIMENT_AXIS)} (default all)")
    parser.add_argument("--user", metavar="LIST",
                        help=f"comma-separated, of {', '.join(USER_AXIS)} (default {', '.join(DEFAULT_USERS)})")
    parser.add_argument("--answer-corpus", metavar="DIR",
                        help="the person's answer corpus, a folder of *.yaml (default data/answers/corpus)")
    parser.add_argument("--policy", metavar="LIST", help="comma-separated, of paper, split (default both)")
    parser.add_argument("--relations", metavar="LIST", help="comma-separated, of analytic, learned (default both)")
    parser.add_argument("--noise", metavar="LIST", help="answer noise levels, comma-separated (default 0,0.1)")
    parser.add_argument("--jobs", type=options.count(64), default=1, help="processes to run rounds in (default 1)")
    parser.add_argument("--robot-model", choices=("yumi", "primitive"), default="yumi")
    parser.add_argument("--seed", type=options.seed, default=0)
    parser.add_argument("--no-demo-run", dest="demo_run", action="store_false",
                        help="skip the run of the built-in experiment c that demo_wall_s needs")
    parser.add_argument("--json", metavar="F", help='write {"rows": [...], "figures": {...}} here')
    parser.add_argument("--plot", metavar="F.png", help="draw success and questions per experiment and policy")
    parser.set_defaults(handler=handle)
