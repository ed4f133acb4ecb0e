"""``clarify-bt run``: execute a learned tree in a scene, asking the person when it is ambiguous."""

from __future__ import annotations

import argparse
import sys
from typing import TYPE_CHECKING, TextIO

from agent.commands import options
from agent.detection import DETECTOR_KINDS
from agent.disambiguation.policies import POLICIES
from agent.users import USER_KINDS, UserSettings, channel_factory
from bt.tree_spec import NodeSpec, load_tree
from core.conversation import LISTEN_TIMEOUT_S
from core.errors import BadInputError, TaskFailedError
from core.inputs import check_output_file, check_outputs_apart
from core.robot import SLIP_PHASES
from sim.robot_model import ROBOT_MODELS
from speech.recognizers.factory import ENGINES

if TYPE_CHECKING:  # the simulator pulls in PyBullet, the report pydantic; load them only when a run starts
    from agent.report import RunReport
    from agent.simulation import RunSettings
    from sim.scene import Scene

#: The most times one action may start its skill (``--max-attempts``).
MAX_ATTEMPTS = 20


def add_run_options(parser: argparse.ArgumentParser) -> None:
    """Options shared by ``run`` and ``demo``."""
    parser.add_argument("--user", choices=USER_KINDS, default="sim",
                        help="who answers: simulated (text), a simulated person with their own view and words "
                             "(person), simulated through TTS+STT, keyboard, microphone")
    parser.add_argument("--answers", metavar="FILE", help="replay answers: one per line, text or a WAV path")
    parser.add_argument("--policy", choices=tuple(POLICIES), default="paper",
                        help="paper: one candidate per question; split: questions about groups")
    parser.add_argument("--seed", type=options.seed, default=0, help="random seed (simulated user, world)")
    parser.add_argument("--tick-hz", type=options.tick_hz, default=0.4, help="tree ticks per second (paper: 0.4)")
    parser.add_argument("--realtime", action="store_true", help="pace to the wall clock instead of simulated time (a person's answers, --user voice or text, always are)")
    parser.add_argument("--gui", action="store_true", help="watch the run in PyBullet's window, paced to the wall clock (needs a display)")
    parser.add_argument("--window-size", type=options.window_size, default=(1024, 768), metavar="WxH",
                        help="the window's size in pixels with --gui (default 1024x768; smaller draws faster "
                             "with software OpenGL)")
    parser.add_argument("--robot-model", choices=ROBOT_MODELS, default="yumi",
                        help="YuMi meshes, or primitive shapes with the same kinematics (faster)")
    parser.add_argument("--engine", choices=ENGINES, default="auto",
                        help="speech recogniser for sim-voice, voice and WAV answers")
    parser.add_argument("--vosk-model", metavar="DIR", help="vosk model folder (else $CLARIFY_BT_VOSK_MODEL, ~/.cache/vosk)")
    parser.add_argument("--listen-timeout", type=options.seconds, default=LISTEN_TIMEOUT_S, metavar="S", help="seconds to wait for an answer")
    parser.add_argument("--max-attempts", type=options.count(MAX_ATTEMPTS), default=3, metavar="N",
                        help="times each action (pick, drop, place, open gripper) may run its skill; when its goal "
                             "still does not hold after that, the run stops and says so, exit 1 (default 3)")
    parser.add_argument("--detector", choices=DETECTOR_KINDS, default="sim",
                        help="sim: the simulator's segmentation; detr: a DETR checkpoint on the camera image")
    parser.add_argument("--detector-checkpoint", metavar="DIR",
                        help="local transformers object-detection checkpoint for --detector detr (nothing is downloaded)")
    parser.add_argument("--detection-noise", action="store_true",
                        help="simulated detector misses, jitters and mislabels now and then (vision.noise.DetectionNoise.typical)")
    parser.add_argument("--slip-probability", type=options.probability_below(1.0), default=0.0, metavar="P",
                        help="fault injection: a carried object slips out of the gripper with probability P")
    parser.add_argument("--slip-once-in", choices=SLIP_PHASES, metavar="PHASE",
                        help="fault injection: the object slips out of the gripper once, in this phase: pick (the "
                             "lift), carry (on the way to the target) or drop (over it)")
    parser.add_argument("--save-audio", metavar="FILE.wav",
                        help="sim-voice: save the whole spoken conversation (robot and person) as one WAV")
    options.add_dialogue_options(parser)
    parser.add_argument("--ambiguity-wait", type=options.seconds, default=120.0, metavar="S",
                        help="a tree without disambiguation waits S seconds for an ambiguity to go away (default 120)")
    parser.add_argument("--report", metavar="FILE", help="write the run report (JSON) here")
    parser.add_argument("--render", metavar="F.svg", help="draw the tree with each node's last status in colour")


def check_run_inputs(args: argparse.Namespace) -> None:
    """Before any work: the outputs can be written, none replaces an input or another output, and the
    answers file can be replayed.

    (Numeric options are checked by their argparse types, :mod:`agent.commands.options`.)
    """
    render = getattr(args, "render", None)
    if args.report is not None:
        check_output_file(args.report, "report")
    if render is not None:
        from bt.render import check_render_path

        check_output_file(render, "rendering")
        check_render_path(render)
    if args.save_audio is not None:
        check_output_file(args.save_audio, "conversation WAV")
    recordings: list[str] = []
    if args.answers is not None:
        from agent.users.answers import is_wav_line, read_answers

        recordings = [line for line in read_answers(args.answers) if is_wav_line(line)]
    check_outputs_apart(
        outputs=[("--report", args.report), ("--render", render), ("--save-audio", args.save_audio)],
        inputs=[("--tree", getattr(args, "tree", None)), ("--scene", getattr(args, "scene", None)),
                ("--answers", args.answers), *(("--answers recording", wav) for wav in recordings)],
        input_folders=[("--detector-checkpoint", args.detector_checkpoint), ("--vosk-model", args.vosk_model)],
        output_folders=[("--demos-dir", getattr(args, "demos_dir", None))])


def settings_from(args: argparse.Namespace) -> tuple[RunSettings, UserSettings]:
    """Frozen settings from the parsed options (ranges already checked by :mod:`agent.commands.options`)."""
    from agent.runtime import RuntimeSettings
    from agent.simulation import Pace, RunSettings
    from vision.noise import DetectionNoise

    if args.gui:
        from sim.gui import require_display

        require_display()
    kind = "answers" if args.answers else args.user
    spoken = False
    if args.answers:
        from agent.users.answers import is_wav_line, read_answers

        spoken = any(is_wav_line(line) for line in read_answers(args.answers))
    # A person talks and types in wall-clock seconds: their listening timeout must be wall seconds (in simulated
    # time, which runs at the physics' pace while the robot listens, a slow typist would see it pass early).
    # A watched run is paced: simulated time never ahead of the wall clock, nor of its physics.
    if args.user in ("voice", "text"):
        pace = Pace.WALL
    else:
        pace = Pace.PACED if args.realtime or args.gui else Pace.SIMULATED
    runtime = RuntimeSettings(tick_hz=args.tick_hz, policy=args.policy, listen_timeout_s=args.listen_timeout,
                              ambiguity_wait_s=args.ambiguity_wait, max_attempts=args.max_attempts,
                              **options.dialogue_settings(args, channel=kind, spoken=spoken))
    run = RunSettings(runtime=runtime, pace=pace, gui=args.gui, window_size=args.window_size, robot_model=args.robot_model,
                      seed=args.seed, detector=args.detector, detector_checkpoint=args.detector_checkpoint,
                      detection_noise=DetectionNoise.typical() if args.detection_noise else None,
                      slip_probability=args.slip_probability, slip_once_in=args.slip_once_in)
    run.detector_choice.check()
    if args.user == "voice" and not args.answers:  # before any work: a person needs a microphone and a speaker
        from speech.audio import require_audio_devices

        require_audio_devices()
    if args.save_audio and args.user != "sim-voice":
        raise BadInputError(f"--save-audio records the sim-voice conversation; --user {args.user} has none to save")
    user = UserSettings(kind=args.user, answers_file=args.answers, noise_p=args.user_noise or 0.0, seed=args.seed,
                        save_audio=args.save_audio, engine=args.engine, vosk_model=args.vosk_model, listen_timeout_s=args.listen_timeout)
    return run, user


def print_dialogue(report: RunReport, out: TextIO = sys.stdout) -> None:
    for line in report.transcript:
        print(f"  [{line['t_s']:7.1f} s] {line['speaker']:>6}: {line['text']}", file=out)


def print_outcome(report: RunReport, out: TextIO = sys.stdout) -> None:
    for belief in report.beliefs:
        print(f"acted on {belief['category']} = {belief['chosen']} at belief {belief['belief']:.4%} "
              f"after {belief['questions']} question(s) ({report.relations} relations)", file=out)
    if report.success:
        moved = ("; ".join(f"picked {step.picked}, put in {step.placed_in}" for step in report.steps)
                 if len(report.steps) > 1 else f"picked {report.picked}, put in {report.placed_in}")
        print(f"success: {moved}; {len(report.questions)} question(s), "
              f"{report.ticks} ticks, {report.sim_time_s:.1f} s simulated, {report.wall_s:.1f} s wall", file=out)
    else:
        print(f"task failed: {report.error} ({report.ticks} ticks, {report.sim_time_s:.1f} s simulated)", file=out)


def check_tree_fits_scene(tree: NodeSpec, scene: Scene) -> None:
    """Every object the tree acts on or refers to must be a category in the scene (else exit 2)."""
    needed = sorted({str(node.params[key]) for node in tree.walk() for key in ("object", "frame")
                     if key in node.params and node.params[key] != "none"})
    present = set(scene.categories())
    missing = [name for name in needed if name not in present]
    if missing:
        raise BadInputError(f"the tree needs {', '.join(missing)}, which the scene does not have "
                            f"(scene: {', '.join(sorted(present)) or 'nothing'})")


def check_intended_marks(scene: Scene) -> None:
    """A simulated person answers from ``intended``: each repeated category needs exactly one mark."""
    for category in sorted(set(scene.categories())):
        objects = [o for o in scene.objects if o.category == category]
        marked = sum(1 for o in objects if o.intended)
        if len(objects) > 1 and marked != 1:
            raise BadInputError(f"{scene.source}: {category} appears {len(objects)} times and {marked} of them are "
                                "marked 'intended: true'; the simulated user needs exactly one")


def execute(tree: NodeSpec, scene: Scene, args: argparse.Namespace,
            settings: tuple[RunSettings, UserSettings]) -> int:
    """Run, print the dialogue and the outcome, save the report; the exit status of a run."""
    check_tree_fits_scene(tree, scene)
    if args.user in ("sim", "person", "sim-voice") and not args.answers:
        check_intended_marks(scene)
    from agent.simulation import run_task

    run_settings, user_settings = settings
    factory = channel_factory(user_settings)

    report = run_task(tree, scene, run_settings, factory)
    print_dialogue(report)
    print_outcome(report)
    if args.report:
        report.save(args.report)
    if args.render:
        from bt.render import render

        render(tree, report.tree_status, args.render)
    if not report.success:
        raise TaskFailedError(report.error or "the task failed")
    return 0


def handle(args: argparse.Namespace) -> int:
    from sim.scene import load_scene

    check_run_inputs(args)
    tree = load_tree(args.tree)
    settings = settings_from(args)
    # The scene is checked as this run's camera will see it (robot model, camera, window meshes).
    scene = load_scene(args.scene, view=settings[0].view())
    return execute(tree, scene, args, settings)


def register(sub: argparse._SubParsersAction) -> None:
    parser = sub.add_parser("run", help="run a learned tree in a scene", description=__doc__)
    parser.add_argument("--tree", required=True, help="tree file written by 'clarify-bt learn'")
    parser.add_argument("--scene", required=True, help="scene YAML (objects, user position)")
    add_run_options(parser)
    parser.set_defaults(handler=handle)
