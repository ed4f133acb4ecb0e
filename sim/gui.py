"""PyBullet's window: the simulated world shown to a person (``run --gui``, ``record-demos --gui``).

Why a module of its own: the window is the one part of sim/ that needs a display, and both the
lead-through (sim/leadthrough.py) and a watched run (agent/runtime.py) open it the same way.
PyBullet allows one GUI client per process.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from sim.scene import SceneError
from sim.world import SimWorld


class DisplayError(SceneError):
    """There is no display to open PyBullet's window on."""


#: PyBullet's own default window size.
DEFAULT_WINDOW_SIZE = (1024, 768)


class GuiSimWorld(SimWorld):
    """The simulated world in PyBullet's window (only one per process)."""

    #: The window's size in pixels: software OpenGL (a VM, Xvfb) draws a small one, without the side
    #: panels, more than twice as fast (docs/measurements.md).
    window_size: tuple[int, int] = DEFAULT_WINDOW_SIZE

    @classmethod
    def sized(cls, window_size: tuple[int, int]) -> type[GuiSimWorld]:
        """This world with a window of ``window_size`` (width, height) pixels."""
        return type(cls.__name__, (cls,), {"window_size": tuple(window_size), "__module__": cls.__module__})

    def _connect(self) -> int:
        pb = self.pb
        width, height = self.window_size
        client = pb.connect(pb.GUI, options=f"--width={int(width)} --height={int(height)}")
        if client < 0:
            raise DisplayError(f"PyBullet could not open its window on display {os.environ.get('DISPLAY')!r}")
        # the side panels (camera previews) cost a render each frame and show nothing the scene does not
        pb.configureDebugVisualizer(pb.COV_ENABLE_RGB_BUFFER_PREVIEW, 0, physicsClientId=client)
        pb.configureDebugVisualizer(pb.COV_ENABLE_DEPTH_BUFFER_PREVIEW, 0, physicsClientId=client)
        pb.configureDebugVisualizer(pb.COV_ENABLE_SEGMENTATION_MARK_PREVIEW, 0, physicsClientId=client)
        # shadows double the cost of every frame; with software OpenGL (a VM, Xvfb) the window then
        # takes the CPU the control loop needs
        pb.configureDebugVisualizer(pb.COV_ENABLE_SHADOWS, 0, physicsClientId=client)
        # the side panels (PyBullet's sliders and explorer) hold nothing for a person watching a run
        pb.configureDebugVisualizer(pb.COV_ENABLE_GUI, 0, physicsClientId=client)
        pb.resetDebugVisualizerCamera(1.0, 90.0, -60.0, [0.38, 0.0, 0.05], physicsClientId=client)
        return client


def require_display(option: str = "--gui") -> None:
    """Raise :class:`DisplayError` with what to do instead when no X display is set."""
    if not os.environ.get("DISPLAY"):
        raise DisplayError(f"{option} needs a display (DISPLAY is not set); run without {option} for headless, "
                           "or start one with xvfb-run")


@dataclass(frozen=True)
class WindowCamera:
    """The window's camera as PyBullet reports it: turns a mouse pixel into a ray, a point into a pixel.

    Why our own rays: PyBullet's built-in mouse picking drags whatever body the ray hits first, which
    near the gripper is the arm itself (pulled against its motors); collision groups do not stop it.
    """

    width: int
    height: int
    eye: np.ndarray
    forward: np.ndarray
    horizontal: np.ndarray  # the far plane's full width, as a vector (PyBullet's far plane: 10 km)
    vertical: np.ndarray
    view: tuple[float, ...]
    projection: tuple[float, ...]

    @classmethod
    def read(cls, pb: Any, client: int) -> WindowCamera | None:
        """The current camera (the person may have turned it), or None before the window draws."""
        (width, height, view, projection, _up, forward, horizontal, vertical,
         _yaw, _pitch, distance, target) = pb.getDebugVisualizerCamera(physicsClientId=client)
        if not width or not height:
            return None
        f = np.array(forward, dtype=float)
        f /= np.linalg.norm(f)
        return cls(int(width), int(height), np.array(target, dtype=float) - distance * f, f,
                   np.array(horizontal, dtype=float), np.array(vertical, dtype=float),
                   tuple(view), tuple(projection))

    def ray(self, x: float, y: float) -> tuple[np.ndarray, np.ndarray]:
        """Origin and unit direction of the ray through window pixel (x, y)."""
        to = (self.eye + self.forward * _FAR_PLANE_M + (x / self.width - 0.5) * self.horizontal
              + (0.5 - y / self.height) * self.vertical)
        direction = to - self.eye
        return self.eye, direction / np.linalg.norm(direction)

    def pixel(self, point: Sequence[float]) -> tuple[float, float]:
        """Where a world point appears in the window (pixels from the top left)."""
        view = np.array(self.view, dtype=float).reshape(4, 4).T  # PyBullet's matrices are column-major
        projection = np.array(self.projection, dtype=float).reshape(4, 4).T
        clip = projection @ view @ np.array([*point, 1.0])
        ndc = clip[:3] / clip[3]
        return (ndc[0] + 1.0) * 0.5 * self.width, (1.0 - ndc[1]) * 0.5 * self.height


_FAR_PLANE_M = 10000.0


def ray_hits_sphere(origin: np.ndarray, direction: np.ndarray, centre: Sequence[float] | np.ndarray, radius: float) -> bool:
    """True when the ray (unit direction) passes within ``radius`` of ``centre``, in front of its origin."""
    to_centre = np.asarray(centre, dtype=float) - origin
    along = float(to_centre @ direction)
    return along > 0 and float(np.linalg.norm(to_centre - along * direction)) <= radius


def ray_at_height(origin: np.ndarray, direction: np.ndarray, z: float) -> np.ndarray | None:
    """Where the ray crosses the horizontal plane at height ``z``; None when it never does ahead."""
    if abs(direction[2]) < 1e-6:
        return None
    t = (z - origin[2]) / direction[2]
    return None if t <= 0 else origin + t * direction


__all__ = ["DEFAULT_WINDOW_SIZE", "GuiSimWorld", "DisplayError", "WindowCamera", "require_display", "ray_hits_sphere",
           "ray_at_height"]
