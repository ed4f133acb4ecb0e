"""Vision benchmark: time per frame for render, detection and registry update; the DETR adapter's time.

Run: ``.venv/bin/python bench/bench_vision.py [--frames N]``. Prints a table (milliseconds, median
and 90th percentile over N frames) for the default scene (two bananas, a bowl, an apple) at
320x240 and 640x480, and the tiny randomly initialised DETR on a 640x480 image.
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

os.environ.setdefault("HF_HUB_OFFLINE", "1")


def _stats(samples: list[float]) -> tuple[float, float]:
    ms = np.array(samples) * 1000
    return float(np.median(ms)), float(np.percentile(ms, 90))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=30)
    args = parser.parse_args()

    from core.clock import SimClock
    from sim.camera import SimCamera
    from sim.scene import default_scene
    from sim.world import SimWorld
    from vision.detectors import SegmentationDetector
    from vision.detr import DetrDetector, tiny_detr
    from vision.noise import DetectionNoise
    from vision.registry import FrameRegistry

    rows: list[tuple[str, str, float, float]] = []
    world = SimWorld.create(default_scene(), robot_model="primitive", camera_size=(640, 480))
    try:
        for size in ((320, 240), (640, 480)):
            camera = SimCamera(world, SimClock(), size=size)
            detector = SegmentationDetector(noise=DetectionNoise.typical(), rng=np.random.default_rng(0))
            registry = FrameRegistry()
            render, detect, update = [], [], []
            for k in range(args.frames):
                t0 = time.perf_counter()
                frame = camera.capture_sync()
                t1 = time.perf_counter()
                detections = detector.detect(frame)
                t2 = time.perf_counter()
                registry.update(detections, float(k))
                t3 = time.perf_counter()
                render.append(t1 - t0)
                detect.append(t2 - t1)
                update.append(t3 - t2)
            label = f"{size[0]}x{size[1]}"
            rows += [("render (TinyRenderer)", label, *_stats(render)),
                     ("detect (segmentation + grasp + noise)", label, *_stats(detect)),
                     ("registry update", label, *_stats(update))]
        frame = SimCamera(world, SimClock(), size=(640, 480)).capture_sync()
    finally:
        world.close()
    detr = DetrDetector(model=tiny_detr(num_queries=10), threshold=0.0, shortest_edge=480)
    detr.detect(frame)  # warm-up: first call allocates
    times = []
    for _ in range(max(3, args.frames // 5)):
        t0 = time.perf_counter()
        detr.detect(frame)
        times.append(time.perf_counter() - t0)
    rows.append(("DETR adapter, tiny model, 10 queries", "640x480", *_stats(times)))
    detr800 = DetrDetector(model=tiny_detr(num_queries=10), threshold=0.0)
    detr800.detect(frame)
    times = []
    for _ in range(max(3, args.frames // 5)):
        t0 = time.perf_counter()
        detr800.detect(frame)
        times.append(time.perf_counter() - t0)
    rows.append(("DETR adapter, tiny, resized to 800 (DETR's)", "640x480", *_stats(times)))

    print(f"{'stage':44s} {'image':>8s} {'median ms':>10s} {'p90 ms':>8s}")
    for stage, image, median, p90 in rows:
        print(f"{stage:44s} {image:>8s} {median:10.2f} {p90:8.2f}")


if __name__ == "__main__":
    main()
