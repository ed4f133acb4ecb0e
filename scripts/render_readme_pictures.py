"""Render the README's pictures and results from the code, never by hand.

    .venv/bin/python scripts/render_readme_pictures.py [--demos data/paper-demonstrations/banana_in_bowl_hri]
                                                      [--bench-json bench.json]

* docs/tree.svg: the tree learned from the paper's real demonstrations;
* docs/scene.png: tests/data/two_bananas_right.yaml seen from where the person stands (TinyRenderer);
* docs/experiment_e_camera.png: the robot's own camera frame at the start of experiment e, with
  the names the frame registry gives what the detector sees (bowl_1, bowl_2, banana_1, banana_2);
* with ``--bench-json F [F ...]`` (written by ``clarify-bt bench --json``; an optional ``measured_at`` names the
  commit a run was measured at): docs/bench.png (success and
  questions per experiment and policy) and the README's results table, between the markers
  ``<!-- bench:start -->`` and ``<!-- bench:end -->``.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import yaml
from PIL import Image, ImageDraw

REPO = Path(__file__).resolve().parents[1]
START, END = "<!-- bench:start -->", "<!-- bench:end -->"


def render_scene(out: Path) -> None:
    from sim.scene import Scene
    from sim.world import SimWorld

    scene = Scene.from_dict(yaml.safe_load((REPO / "tests/data/two_bananas_right.yaml").read_text()))
    world = SimWorld.create(scene, robot_model="yumi")
    try:
        def grab() -> object:
            pb = world.pb
            view = pb.computeViewMatrix(cameraEyePosition=[1.25, -0.05, 0.75], cameraTargetPosition=[0.35, 0.03, 0.05],
                                        cameraUpVector=[0, 0, 1], physicsClientId=world.client)
            proj = pb.computeProjectionMatrixFOV(fov=45, aspect=4 / 3, nearVal=0.05, farVal=5, physicsClientId=world.client)
            _, _, rgba, _, _ = pb.getCameraImage(800, 600, view, proj, renderer=pb.ER_TINY_RENDERER,
                                                 physicsClientId=world.client)
            return rgba

        rgba = world.physics.call_sync(grab)
    finally:
        world.close()
    Image.fromarray(np.asarray(rgba, dtype=np.uint8).reshape(600, 800, 4)[:, :, :3]).save(out)


def render_experiment_e_camera(out: Path) -> None:
    """The robot's camera at the start of experiment e, boxes named as the registry names them."""
    from agent.experiments import EXPERIMENTS
    from core.clock import SimClock
    from sim.camera import SimCamera
    from sim.scene import Scene
    from sim.world import SimWorld
    from vision.detectors import SegmentationDetector
    from vision.registry import FrameRegistry

    scene = Scene.from_dict({k: v for k, v in EXPERIMENTS["e"].scene.items()}, "<experiment e>")
    world = SimWorld.create(scene, robot_model="yumi", camera_size=(640, 480))
    try:
        camera = SimCamera(world, SimClock(), size=(640, 480))
        detector, registry = SegmentationDetector(), FrameRegistry()
        frame = camera.capture_sync()
        detections = detector.detect(frame)
        for k in range(registry.confirm_frames):
            registry.update(detections, float(k))
    finally:
        world.close()
    image = Image.fromarray(frame.rgb)
    draw = ImageDraw.Draw(image)
    for det in detections:
        if det.box is None:
            continue
        nearest = min(registry.objects(), key=lambda o: float(np.linalg.norm(o.position - det.pose_in_base.position)))
        name = registry.name_of(nearest)
        draw.rectangle(det.box, outline=(255, 0, 255), width=2)
        draw.text((det.box[0] + 3, max(0, det.box[1] - 12)), name, fill=(255, 0, 255))
    draw.text((8, 8), "experiment e, the robot's camera: two bananas, two bowls - which one?", fill=(255, 255, 255))
    image.save(out)


def write_bench(bench_jsons: list[Path], docs: Path) -> None:
    """The plot and table from one or more bench results; the figures are the first file's."""
    from agent.bench.judging import markdown_table
    from agent.bench.plots import plot
    from agent.bench.scenes import TASK_AXIS

    from agent.experiments import EXPERIMENT_NAMES

    runs = [json.loads(path.read_text()) for path in bench_jsons]
    # One order whichever runs measured them: by task (rows measured before the task axis are banana-bowl's),
    # user, relations and noise, then the paper's experiments in order.
    rows = sorted((row for run in runs for row in run["rows"]),
                  key=lambda r: (TASK_AXIS.index(r.get("task", "banana-bowl")), r["user"] != "sim",
                                 r["relations"] != "analytic", r["noise"],
                                 EXPERIMENT_NAMES.index(r["experiment"]), r["policy"]))
    data = {"rows": rows}
    plot(data["rows"], str(docs / "bench.png"))
    figures = runs[0]["figures"]
    block = "\n".join([
        START,
        markdown_table(data["rows"]),
        "",
        "| figure | value |",
        "|---|---|",
        *(f"| {k} | {v} |" for k, v in figures.items()),
        "",
        *(f"Measured with `{run.get('command', 'clarify-bt bench')}` "
          f"({'/'.join(str(n) for n in sorted({r['rounds'] for r in run['rows']}))} rounds a row"
          f"{', at ' + run['measured_at'] if run.get('measured_at') else ''}).  " for run in runs),
        "",
        "![Success and questions per experiment and policy](docs/bench.png)",
        END,
    ])
    readme = REPO / "README.md"
    text = readme.read_text()
    if START in text and END in text:
        text = text[: text.index(START)] + block + text[text.index(END) + len(END):]
    else:
        raise SystemExit(f"README.md has no {START} ... {END} section to fill")
    readme.write_text(text)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--demos", default=str(REPO / "data/paper-demonstrations/banana_in_bowl_hri"))
    parser.add_argument("--bench-json", type=Path, nargs="+",
                        help="results of clarify-bt bench --json, for the table and plot (figures: the first)")
    args = parser.parse_args()
    from bt.learning import learn_tree
    from bt.render import render
    from core.demonstrations import load_demonstrations

    docs = REPO / "docs"
    docs.mkdir(exist_ok=True)
    render(learn_tree(load_demonstrations(args.demos)).tree, None, docs / "tree.svg")
    render_scene(docs / "scene.png")
    render_experiment_e_camera(docs / "experiment_e_camera.png")
    written = ["tree.svg", "scene.png", "experiment_e_camera.png"]
    if args.bench_json:
        write_bench(args.bench_json, docs)
        written += ["bench.png", "README.md's results table"]
    print("wrote " + ", ".join(written))


if __name__ == "__main__":
    main()
