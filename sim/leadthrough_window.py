"""The lead-through's input in PyBullet's window: a magenta handle the gripper follows, and keys.

How a person drives it:

* **drag the handle** with the left mouse button: it slides over the table at its height;
* **up / down arrows** raise and lower it; the **yaw slider** turns the gripper (mod 180°,
  a parallel gripper is the same grasp turned half a turn);
* the letter keys of :data:`sim.leadthrough.KEYS` record pick, drop and place, and start the next
  demonstration.

Why our own dragging instead of PyBullet's mouse picking: the picking ray takes the first body it
hits, which near the gripper is the arm, and drags it against its motors. Here picking is off; a
press whose ray passes through the handle's sphere grabs the handle, and the ray's crossing with the
handle's horizontal plane moves it (:class:`sim.gui.WindowCamera`). Every method runs on the
physics worker, which owns the window's client.
"""

from __future__ import annotations

import math

import numpy as np

from sim.gui import WindowCamera, ray_at_height, ray_hits_sphere
from sim.leadthrough import KEYS, MIN_TOOL_Z_M, KeyPress, LeadEvent, LeadView, MoveTo
from sim.world import SimWorld
from core.pose import Pose

#: The handle: a translucent magenta bubble around the fingertips (no object is magenta).
HANDLE_RGBA = (0.95, 0.1, 0.85, 0.6)
HANDLE_RADIUS_M = 0.04
#: A press this close to the handle (its radius times this) grabs it: the gripper hides part of it.
GRAB_SLACK = 1.5
#: How fast the arrows raise and lower the handle, and the least one tap moves it.
HEIGHT_SPEED_M_S = 0.12
HEIGHT_TAP_M = 0.005
#: Where the handle may go (base frame): over the table, above it, below the camera.
HANDLE_BOUNDS_M = ((0.05, 0.85), (-0.6, 0.6), (MIN_TOOL_Z_M, 0.5))
#: pybullet's getMouseEvents codes (the module has no names for them)
MOUSE_BUTTON_EVENT = 2
LEFT_BUTTON = 0
#: Where the status lines are drawn (world frame): above the robot, in the window's view.
STATUS_ANCHORS_M = ((0.0, -0.3, 0.62), (0.0, -0.3, 0.57))


class GuiEventSource:
    """PyBullet's window as the lead-through's :class:`~sim.leadthrough.EventSource`."""

    def __init__(self) -> None:
        self._handle = -1
        self._yaw_slider = -1
        self._texts: dict[int, int] = {}
        self.position = np.zeros(3)
        self._drawn_at = np.zeros(3)
        self._grab_offset: np.ndarray | None = None  # handle minus the grab point, while dragging
        self._mouse: tuple[float, float] | None = None
        self._seen_down: set[int] = set()
        self._last_poll_s: float | None = None

    # -- EventSource ------------------------------------------------------------------------------

    def setup(self, world: SimWorld) -> None:
        pb, cid = world.pb, world.client
        pb.configureDebugVisualizer(pb.COV_ENABLE_KEYBOARD_SHORTCUTS, 0, physicsClientId=cid)
        pb.configureDebugVisualizer(pb.COV_ENABLE_MOUSE_PICKING, 0, physicsClientId=cid)
        pb.configureDebugVisualizer(pb.COV_ENABLE_GUI, 1, physicsClientId=cid)  # the slider's panel
        self.position = np.array(world.tool_pose("right").position, dtype=float)
        visual = pb.createVisualShape(pb.GEOM_SPHERE, radius=HANDLE_RADIUS_M, rgbaColor=list(HANDLE_RGBA),
                                      physicsClientId=cid)
        # no mass, no collision shape: the handle is only drawn, and moved by resetting its pose
        self._handle = pb.createMultiBody(0.0, -1, visual, list(self.position), physicsClientId=cid)
        self._yaw_slider = pb.addUserDebugParameter("gripper yaw (deg)", -180.0, 180.0, 0.0, physicsClientId=cid)

    def poll(self, view: LeadView) -> list[LeadEvent]:
        world = view.world
        pb, cid = world.pb, world.client
        dt = 0.0 if self._last_poll_s is None else max(0.0, view.now_s - self._last_poll_s)
        self._last_poll_s = view.now_s
        camera = WindowCamera.read(pb, cid)
        # In order: when a slow frame brings the drag's last moves and its release in one batch, the
        # handle goes where the pointer was released, not where the previous poll left it.
        for event_type, x, y, button, state in pb.getMouseEvents(physicsClientId=cid):
            self._mouse = (float(x), float(y))
            if self._grab_offset is not None and camera is not None:
                self._drag(camera, *self._mouse)
            if event_type == MOUSE_BUTTON_EVENT and button == LEFT_BUTTON and camera is not None:
                if state & pb.KEY_WAS_TRIGGERED:
                    self._grab(camera, *self._mouse)
                if state & pb.KEY_WAS_RELEASED:
                    self._grab_offset = None
        # still held with no motion: the arrows moved the handle's plane, so the pointer's ray meets it elsewhere
        if self._grab_offset is not None and self._mouse is not None and camera is not None:
            self._drag(camera, *self._mouse)
        events: list[LeadEvent] = []
        for code, state in pb.getKeyboardEvents(physicsClientId=cid).items():
            if code in (pb.B3G_UP_ARROW, pb.B3G_DOWN_ARROW):
                sign = 1.0 if code == pb.B3G_UP_ARROW else -1.0
                if state & (pb.KEY_IS_DOWN | pb.KEY_WAS_TRIGGERED):
                    self._seen_down.add(code)
                    self._move_to(self.position + [0.0, 0.0, sign * max(HEIGHT_SPEED_M_S * dt, HEIGHT_TAP_M)])
                elif state & pb.KEY_WAS_RELEASED:
                    if code not in self._seen_down:  # a tap between two polls: down and up unseen
                        self._move_to(self.position + [0.0, 0.0, sign * HEIGHT_TAP_M])
                    self._seen_down.discard(code)
            elif 0 <= code < 256 and chr(code) in KEYS:
                # a press, or a tap whose press fell between two polls (only its release is seen)
                if state & pb.KEY_WAS_TRIGGERED:
                    self._seen_down.add(code)
                    events.append(KeyPress(chr(code)))
                elif state & pb.KEY_WAS_RELEASED:
                    if code not in self._seen_down:
                        events.append(KeyPress(chr(code)))
                    self._seen_down.discard(code)
        if not np.array_equal(self.position, self._drawn_at):
            pb.resetBasePositionAndOrientation(self._handle, list(self.position), [0, 0, 0, 1], physicsClientId=cid)
            self._drawn_at = self.position.copy()
        yaw = math.radians(pb.readUserDebugParameter(self._yaw_slider, physicsClientId=cid))
        return [MoveTo((float(self.position[0]), float(self.position[1]), float(self.position[2])), yaw), *events]

    def reset(self, world: SimWorld, goal: Pose) -> None:
        self._grab_offset = None
        self.position = np.array(goal.position, dtype=float)
        world.pb.resetBasePositionAndOrientation(self._handle, list(self.position), [0, 0, 0, 1],
                                                 physicsClientId=world.client)

    def show(self, world: SimWorld, text: str) -> None:
        pb, cid = world.pb, world.client
        # one debug text per line (PyBullet draws no line breaks), above the robot, facing the camera
        for k, line in enumerate(text.splitlines()[:len(STATUS_ANCHORS_M)]):
            kwargs = {"replaceItemUniqueId": self._texts[k]} if k in self._texts else {}
            self._texts[k] = pb.addUserDebugText(line, list(STATUS_ANCHORS_M[k]), textColorRGB=[0.05, 0.05, 0.05],
                                                 textSize=1.2, physicsClientId=cid, **kwargs)

    # -- dragging ---------------------------------------------------------------------------------

    def _grab(self, camera: WindowCamera, x: float, y: float) -> None:
        origin, direction = camera.ray(x, y)
        if not ray_hits_sphere(origin, direction, self.position, HANDLE_RADIUS_M * GRAB_SLACK):
            return
        point = ray_at_height(origin, direction, float(self.position[2]))
        if point is not None:
            self._grab_offset = self.position - point

    def _drag(self, camera: WindowCamera, x: float, y: float) -> None:
        assert self._grab_offset is not None
        origin, direction = camera.ray(x, y)
        point = ray_at_height(origin, direction, float(self.position[2]))
        if point is not None:
            self._move_to(point + self._grab_offset)

    def _move_to(self, position: np.ndarray) -> None:
        self.position = np.array([min(max(float(v), lo), hi) for v, (lo, hi) in zip(position, HANDLE_BOUNDS_M)])


__all__ = ["GuiEventSource", "HANDLE_RADIUS_M", "HANDLE_RGBA"]
