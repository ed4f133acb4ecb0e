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
import sys
import time
from typing import Any

from agent.bench.judging import figures_of, markdown_table, rows_of
from agent.bench.plots import plot
from agent.bench.runs import learned_trees, run_all
from agent.bench.scenes import EXPERIMENT_AXIS, TASK_AXIS, random_scene
from agent.commands import options
from agent.disambiguation.models import RELATION_KINDS
from agent.disambiguation.policies import POLICIES
from core.atomic_io import atomic_write_text
from core.errors import BadInputError
from core.inputs import check_output_file, check_outputs_apart

USER_AXIS = ("sim", "person", "sim-voice")
#: Without --user: the person needs an answer corpus (data/answers/corpus), so it is asked for by name.
DEFAULT_USERS = ("sim", "sim-voice")
POLICY_AXIS = tuple(POLICIES)
RELATIONS_AXIS = RELATION_KINDS
NOISE_AXIS = (0.0, 0.1)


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
    results = run_all(jobs, args.jobs)
    demo = [r for r in results if r["experiment"] == "demo-c"]
    results = [r for r in results if r["experiment"] != "demo-c"]

    rows = rows_of(results, (tasks, experiments, users, policies, relations, noises))
    figures = figures_of(results, learn_s, demo[0]["wall_s"] if demo else None)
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
