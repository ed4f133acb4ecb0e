"""``clarify-bt demo``: teach, learn and run — the whole system on its embedded defaults.

A scripted demonstrator records three demonstrations in an unambiguous scene, the tree is learned
from them, and one of the built-in ambiguous scenes (the paper's experiments, see
:mod:`agent.experiments`) is run: the robot asks, understands, and finishes the task.
"""

from __future__ import annotations

import argparse
import json
import tempfile
from dataclasses import replace
from pathlib import Path

from agent.commands import options
from agent.commands.record_demos import staged_folder
from agent.commands.run import add_run_options, check_run_inputs, print_dialogue, print_outcome, settings_from
from core.errors import BadInputError, TaskFailedError
from agent.experiments import EXPERIMENT_NAMES, EXPERIMENTS, check, question_categories
from core.atomic_io import atomic_write_text
from core.inputs import check_output_dir
from bt.tree_spec import ascii_tree


#: Where the demo keeps the spoken conversation unless told otherwise (``--save-audio``).
DEFAULT_CONVERSATION = "clarify-bt-demo.wav"


def conversation_path(args: argparse.Namespace, experiment: str, n_experiments: int) -> str | None:
    """The WAV of one experiment's conversation: ``--save-audio`` (default on for sim-voice), one per experiment."""
    if args.user != "sim-voice" or args.no_save_audio:
        return None
    path = Path(args.save_audio or DEFAULT_CONVERSATION)
    if n_experiments > 1:
        path = path.with_name(f"{path.stem}-{experiment}{path.suffix or '.wav'}")
    return str(path)


def handle(args: argparse.Namespace) -> int:
    from agent.simulation import run_task
    from agent.users import channel_factory
    from core.demonstrations import load_demonstrations
    from bt.learning import learn_tree
    from sim.demonstrator import record_demonstrations
    from sim.scene import Scene, SceneError, demonstration_scene

    check_run_inputs(args)
    if args.demos_dir:
        check_output_dir(args.demos_dir, "demonstrations")
    names = EXPERIMENT_NAMES if args.experiment == "all" else (args.experiment,)
    run_settings, user_settings = settings_from(args)  # the demo names one conversation file per experiment
    with tempfile.TemporaryDirectory(prefix="clarify-bt-demo-") as tmp:
        demos_dir = Path(args.demos_dir) if args.demos_dir else Path(tmp) / "demos"
        print(f"1. teaching: {args.demonstrations} scripted demonstrations (put the banana in the bowl) -> {demos_dir}")
        if args.demos_dir:  # a whole new set, or nothing (as record-demos)
            with staged_folder(demos_dir) as staging:
                record_demonstrations(demonstration_scene(), n=args.demonstrations, out_dir=staging, seed=args.seed,
                                      robot_model=args.robot_model)
        else:
            record_demonstrations(demonstration_scene(), n=args.demonstrations, out_dir=demos_dir, seed=args.seed,
                                  robot_model=args.robot_model)
        demos = load_demonstrations(demos_dir)
        trees = {True: learn_tree(demos).tree}
        if any(not EXPERIMENTS[n].disambiguation for n in names):
            trees[False] = learn_tree(demos, disambiguation=False).tree
        print("2. learned tree:")
        print("   " + ascii_tree(trees[True]).replace("\n", "\n   "))
        reports = {}
        for name in names:
            experiment = EXPERIMENTS[name]
            try:
                scene = Scene.from_dict(experiment.scene, f"<experiment {name}>", view=run_settings.view())
            except SceneError as exc:  # a built-in scene must be valid: this is a bug, say so plainly
                raise BadInputError(f"built-in experiment {name}: {exc}") from exc
            subtree = "with" if experiment.disambiguation else "WITHOUT"
            print(f"3. experiment {name} ({experiment.title}; {subtree} the disambiguation subtree): "
                  f"{', '.join(o.category for o in scene.objects)}")
            audio_path = conversation_path(args, name, len(names))
            report = run_task(trees[experiment.disambiguation], scene, run_settings,
                              channel_factory(replace(user_settings, save_audio=audio_path)))
            print_dialogue(report)
            print_outcome(report)
            if audio_path is not None and Path(audio_path).is_file():
                print(f"   the conversation, as spoken and heard: {Path(audio_path).resolve()}")
            reports[name] = report
    if args.report:
        if len(reports) == 1:
            next(iter(reports.values())).save(args.report)
        else:
            body = {name: json.loads(r.to_json()) for name, r in reports.items()}
            atomic_write_text(args.report, json.dumps({"experiments": body}, indent=2) + "\n")
    problems = {name: check(EXPERIMENTS[name], r) for name, r in reports.items()}
    if len(reports) > 1:
        print()
        print(experiment_table(reports, problems))
    failed = [name for name, r in reports.items() if not r.success]
    if failed:
        raise TaskFailedError(f"experiment(s) {', '.join(failed)} failed: "
                              + "; ".join(f"{n}: {reports[n].error}" for n in failed))
    unexpected = [name for name, p in problems.items() if p]
    if unexpected and len(reports) > 1:
        raise TaskFailedError("not as the paper's experiment: "
                              + "; ".join(f"{n}: {', '.join(problems[n])}" for n in unexpected))
    return 0


def experiment_table(reports: dict, problems: dict[str, list[str]]) -> str:
    """One markdown row per experiment: questions, who was picked, where it went, as expected?"""
    lines = ["| experiment | subtree | success | questions | asked about | picked | put in | sim s | wall s | as the paper's |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for name, r in reports.items():
        exp = EXPERIMENTS[name]
        asked = question_categories(r, exp.scene["objects"])
        lines.append(f"| {name} | {'yes' if exp.disambiguation else 'no'} | {'yes' if r.success else 'NO'} | "
                     f"{len(r.questions)} | {', '.join(asked) or '-'} | {r.picked or '-'} | {r.placed_in or '-'} | "
                     f"{r.sim_time_s:.1f} | {r.wall_s:.1f} | {'yes' if not problems[name] else '; '.join(problems[name])} |")
    return "\n".join(lines)


def register(sub: argparse._SubParsersAction) -> None:
    parser = sub.add_parser("demo", help="teach, learn and run on the embedded defaults", description=__doc__)
    parser.add_argument("--experiment", choices=(*EXPERIMENT_NAMES, "all"), default="c",
                        help="which of the paper's experiments to run (default c: two bananas); all: each, with a table")
    parser.add_argument("--demonstrations", type=options.count(50), default=3, metavar="N",
                        help="demonstrations to record (1..50)")
    parser.add_argument("--demos-dir", metavar="DIR", help="keep the recorded demonstrations here (a new or empty folder)")
    add_run_options(parser)
    parser.add_argument("--no-save-audio", action="store_true",
                        help=f"do not keep the spoken conversation (default: {DEFAULT_CONVERSATION} for sim-voice)")
    # The demo of a voice-driven robot speaks and listens: the simulated person answers through TTS
    # and the recogniser (--user sim stays for text only).
    parser.set_defaults(handler=handle, user="sim-voice")
