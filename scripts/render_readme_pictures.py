"""Render the README's pictures: the learned tree (docs/tree.svg) and the scene (docs/scene.png).

    .venv/bin/python scripts/render_readme_pictures.py [--demos data/paper-demonstrations/banana_in_bowl_hri]

The scene is tests/data/two_bananas_right.yaml seen from where the person stands, with TinyRenderer.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import yaml
from PIL import Image

REPO = Path(__file__).resolve().parents[1]


def render_scene(out: Path) -> None:
    from sim.scene import Scene
    from sim.world import SimWorld

    scene = Scene.from_dict(yaml.safe_load((REPO / "tests/data/two_bananas_right.yaml").read_text()))
    world = SimWorld.create(scene, robot_model="yumi")
    try:
        def grab():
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
    import numpy as np

    Image.fromarray(np.asarray(rgba, dtype=np.uint8).reshape(600, 800, 4)[:, :, :3]).save(out)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--demos", default=str(REPO / "data/paper-demonstrations/banana_in_bowl_hri"))
    args = parser.parse_args()
    from core.demonstrations import load_demonstrations
    from bt.learning import learn_tree
    from bt.render import render

    docs = REPO / "docs"
    docs.mkdir(exist_ok=True)
    render(learn_tree(load_demonstrations(args.demos)).tree, None, docs / "tree.svg")
    render_scene(docs / "scene.png")
    print(f"wrote {docs / 'tree.svg'} and {docs / 'scene.png'}")


if __name__ == "__main__":
    main()
