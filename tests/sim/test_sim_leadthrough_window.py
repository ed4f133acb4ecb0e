"""The lead-through in PyBullet's real window, driven as a person drives it: mouse and keys (xdotool).

The window runs on a virtual display (Xvfb); xdotool moves the X pointer and presses keys, so the
events reach PyBullet exactly as a person's would. The window's camera math, and how a poll reads a
batch of mouse events, are checked without a display.
"""

from __future__ import annotations

import asyncio
import math
import shutil
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pybullet as pb
import pytest

from core.clock import RealtimeClock
from core.demonstrations import load_demonstrations
from core.pose import Pose
from sim.gui import WindowCamera, ray_at_height, ray_hits_sphere
from sim.leadthrough import KeyPress, LeadView, lead_through_async
from sim.leadthrough_window import HEIGHT_TAP_M, GuiEventSource
from sim.scene import demonstration_scene

REPO = Path(__file__).resolve().parents[2]


def _pinhole(eye, target, width=1024, height=768, fov_deg=60.0) -> WindowCamera:
    """A camera built the way PyBullet's window reports its own (far-plane vectors at 10 km)."""
    eye, target = np.array(eye, float), np.array(target, float)
    forward = (target - eye) / np.linalg.norm(target - eye)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    half = 10000.0 * math.tan(math.radians(fov_deg) / 2)
    view = pb.computeViewMatrix(list(eye), list(target), [0, 0, 1])
    projection = pb.computeProjectionMatrixFOV(fov_deg, width / height, 0.01, 100.0)
    return WindowCamera(width, height, eye, forward, right * 2 * half * width / height, up * 2 * half,
                        tuple(view), tuple(projection))


def test_window_camera_ray_through_a_points_pixel_passes_through_the_point() -> None:
    camera = _pinhole((1.2, 0.1, 0.9), (0.38, 0.0, 0.05))
    rng = np.random.default_rng(0)
    for point in rng.uniform([0.1, -0.4, 0.0], [0.7, 0.4, 0.4], size=(50, 3)):
        x, y = camera.pixel(point)
        origin, direction = camera.ray(x, y)
        along = (point - origin) @ direction
        assert np.linalg.norm(point - origin - along * direction) < 1e-6
        assert ray_hits_sphere(origin, direction, point, 0.001)
        crossing = ray_at_height(origin, direction, float(point[2]))
        assert crossing is not None and np.linalg.norm(crossing - point) < 1e-6
    # the centre pixel looks at the target; a ray never crosses a plane behind its origin
    origin, direction = camera.ray(512, 384)
    assert np.allclose(direction, camera.forward, atol=1e-9)
    assert ray_at_height(origin, direction, 2.0) is None
    assert not ray_hits_sphere(origin, direction, origin - direction, 0.5)


class ScriptedWindow:
    """PyBullet with the window's inputs played from a script: its camera, and mouse batches a poll reads.

    Only the display is stood in for (there is none here); bodies, poses and the handle are real
    PyBullet, on a DIRECT client.
    """

    def __init__(self, camera: WindowCamera, distance: float, target) -> None:
        self.camera, self.distance, self.target = camera, distance, target
        self.batches: list[list[tuple[int, float, float, int, int]]] = []
        self.key_batches: list[dict[int, int]] = []

    def __getattr__(self, name: str):
        return getattr(pb, name)

    def getDebugVisualizerCamera(self, **_: object):  # noqa: N802 - PyBullet's name
        c = self.camera
        return (c.width, c.height, c.view, c.projection, (0, 0, 1), tuple(c.forward), tuple(c.horizontal),
                tuple(c.vertical), 0.0, 0.0, self.distance, tuple(self.target))

    def getMouseEvents(self, **_: object):  # noqa: N802
        return self.batches.pop(0) if self.batches else []

    def getKeyboardEvents(self, **_: object):  # noqa: N802
        return self.key_batches.pop(0) if self.key_batches else {}

    def configureDebugVisualizer(self, *args, **kwargs) -> None:  # noqa: N802
        pass

    def addUserDebugParameter(self, *args, **kwargs) -> int:  # noqa: N802
        return 0

    def readUserDebugParameter(self, *args, **kwargs) -> float:  # noqa: N802
        return 0.0


MOVE, BUTTON = 1, 2  # pybullet's getMouseEvents codes


HANDLE_START_M = np.array([0.40, 0.00, 0.20])


@pytest.fixture
def scripted() -> Iterator[tuple[ScriptedWindow, GuiEventSource, LeadView]]:
    """The window's source set up over a scripted window, its handle at :data:`HANDLE_START_M`."""
    eye, target = np.array([1.2, 0.1, 0.9]), np.array([0.38, 0.0, 0.05])
    window = ScriptedWindow(_pinhole(eye, target), float(np.linalg.norm(target - eye)), target)
    cid = pb.connect(pb.DIRECT)
    try:
        tool = Pose(HANDLE_START_M.copy(), np.array([0.0, 0.0, 0.0, 1.0]))
        world = SimpleNamespace(pb=window, client=cid, tool_pose=lambda arm: tool)
        source = GuiEventSource()
        source.setup(world)
        yield window, source, LeadView(world=world, tool_settled=True, tool=tool)
    finally:
        pb.disconnect(cid)


@pytest.mark.parametrize("batches", ["press, then moves and release together", "press, moves and release together"])
def test_a_drag_released_in_the_batch_of_its_last_moves_ends_where_the_pointer_was_released(scripted, batches: str) -> None:
    """A slow frame hands a poll the drag's last moves and its release at once (CI saw it, 3.8 cm short)."""
    window, source, view = scripted
    camera = window.camera
    end = np.array([0.50, 0.15, 0.20])
    press = (BUTTON, *camera.pixel(HANDLE_START_M), 0, pb.KEY_WAS_TRIGGERED | pb.KEY_IS_DOWN)
    moves = [(MOVE, *camera.pixel((0.40 + 0.02 * k, 0.03 * k, 0.20)), -1, 0) for k in range(1, 6)]
    release = (BUTTON, *camera.pixel(end), 0, pb.KEY_WAS_RELEASED)
    if batches == "press, then moves and release together":
        window.batches = [[press], [*moves, release]]
    else:
        window.batches = [[press, *moves, release]]
    for _ in range(len(window.batches)):
        source.poll(view)
    assert np.linalg.norm(source.position - end) < 1e-6
    drawn, _ = pb.getBasePositionAndOrientation(source._handle, physicsClientId=view.world.client)
    assert np.linalg.norm(np.array(drawn) - end) < 1e-6  # the bubble is drawn where the handle is
    # released: the pointer moving on drags nothing
    window.batches = [[(MOVE, *camera.pixel(HANDLE_START_M), -1, 0)]]
    source.poll(view)
    assert np.linalg.norm(source.position - end) < 1e-6


def test_a_press_beside_the_handle_grabs_nothing(scripted) -> None:
    window, source, view = scripted
    camera, elsewhere = window.camera, (0.6, 0.3, 0.2)
    beside = camera.pixel((0.40, 0.25, 0.20))  # 25 cm off, far outside the bubble
    window.batches = [[(BUTTON, *beside, 0, pb.KEY_WAS_TRIGGERED | pb.KEY_IS_DOWN)],
                      [(MOVE, *camera.pixel(elsewhere), -1, 0),
                       (BUTTON, *camera.pixel(elsewhere), 0, pb.KEY_WAS_RELEASED)]]
    source.poll(view)
    source.poll(view)
    assert np.array_equal(source.position, HANDLE_START_M)


def test_a_key_tapped_between_two_polls_counts_once_and_a_held_one_once(scripted) -> None:
    """Only a release seen (the press fell between polls) is a press too; a press then its release is one."""
    window, source, view = scripted
    p = ord("p")
    window.key_batches = [{p: pb.KEY_WAS_RELEASED},  # tapped between two polls
                          {p: pb.KEY_WAS_TRIGGERED | pb.KEY_IS_DOWN}, {p: pb.KEY_IS_DOWN}, {p: pb.KEY_WAS_RELEASED}]
    presses = [e for _ in range(4) for e in source.poll(view) if isinstance(e, KeyPress)]
    assert presses == [KeyPress("p"), KeyPress("p")]


def test_an_arrow_tapped_between_two_polls_still_moves_the_handle_one_step(scripted) -> None:
    window, source, view = scripted
    window.key_batches = [{pb.B3G_UP_ARROW: pb.KEY_WAS_RELEASED}, {pb.B3G_DOWN_ARROW: pb.KEY_WAS_RELEASED},
                          {pb.B3G_DOWN_ARROW: pb.KEY_WAS_RELEASED}]
    source.poll(view)
    assert source.position[2] == pytest.approx(HANDLE_START_M[2] + HEIGHT_TAP_M)
    source.poll(view)
    source.poll(view)
    assert source.position[2] == pytest.approx(HANDLE_START_M[2] - HEIGHT_TAP_M)
    assert np.array_equal(source.position[:2], HANDLE_START_M[:2])  # straight up and down


# -- the real window ---------------------------------------------------------------------------------


@pytest.fixture
def xdotool(xvfb: str) -> Callable[..., str]:
    if shutil.which("xdotool") is None:
        pytest.skip("xdotool is not installed (apt-get install xdotool): it plays the person's mouse and keys")

    def run(*args: object) -> str:
        return subprocess.run(["xdotool", *map(str, args)], capture_output=True, text=True, timeout=10).stdout

    return run


class WatchedWindow(GuiEventSource):
    """The real window source; the test also keeps what each poll saw (tool, camera)."""

    def __init__(self) -> None:
        super().__init__()
        self.tool = np.zeros(3)
        self.camera: WindowCamera | None = None
        self.polls = 0
        self.world = None
        self.status = ""

    def show(self, world, text: str) -> None:
        super().show(world, text)
        self.status = text.splitlines()[0]

    def poll(self, view: LeadView):
        events = super().poll(view)
        self.world = view.world
        self.tool = view.tool.position.copy()
        self.camera = WindowCamera.read(view.world.pb, view.world.client)
        self.polls += 1
        return events


class Person:
    """Moves the X pointer and presses keys, watching the handle as a person watches the screen."""

    def __init__(self, source: WatchedWindow, xdo: Callable[..., str]) -> None:
        self.source = source
        self.xdo = xdo
        self.window = ""

    def wait(self, condition: Callable[[], bool], timeout_s: float = 60.0, what: str = "") -> None:
        deadline = time.monotonic() + timeout_s
        while not condition():
            if time.monotonic() > deadline:
                raise AssertionError(f"timed out waiting for {what}: tool {np.round(self.source.tool, 3)}, "
                                     f"handle {np.round(self.source.position, 3)}, status {self.source.status!r}")
            time.sleep(0.05)

    def tool_at_handle(self) -> bool:
        return float(np.linalg.norm(self.source.tool - self.source.position)) < 0.006

    def start(self) -> None:
        self.wait(lambda: self.source.camera is not None and self.tool_at_handle(), what="the window and the tool")
        self.window = self.xdo("search", "--name", "Bullet Physics").split()[0]

    def drag_handle_over(self, point_xy) -> None:
        """Press on the handle, move the pointer to where ``point_xy`` is at the handle's height, release."""
        camera = self.source.camera
        assert camera is not None
        x0, y0 = camera.pixel(self.source.position)
        x1, y1 = camera.pixel((point_xy[0], point_xy[1], self.source.position[2]))
        self.xdo("mousemove", round(x0), round(y0))
        time.sleep(0.3)
        self.xdo("mousedown", 1)
        time.sleep(0.3)
        for k in range(1, 16):
            self.xdo("mousemove", round(x0 + (x1 - x0) * k / 15), round(y0 + (y1 - y0) * k / 15))
            time.sleep(0.06)
        time.sleep(0.4)
        self.xdo("mouseup", 1)
        self.wait(self.tool_at_handle, what="the tool to follow the dragged handle")
        short_m = float(np.linalg.norm(self.source.position[:2] - np.asarray(point_xy[:2], dtype=float)))
        assert short_m < 0.01, f"the handle stopped {short_m * 100:.1f} cm from where the pointer was released"

    def height_to(self, z: float, tolerance_m: float = 0.006) -> None:
        """Hold an arrow key until the handle is near ``z``, then tap it there (correcting an overshoot)."""
        def gap() -> float:
            return z - float(self.source.position[2])

        key = "Up" if gap() > 0 else "Down"
        if abs(gap()) > 0.03:
            self.xdo("keydown", "--window", self.window, key)
            try:
                self.wait(lambda: abs(gap()) < 0.03 or (gap() > 0) != (key == "Up"), timeout_s=20,
                          what=f"the handle to come near z={z}")
            finally:
                self.xdo("keyup", "--window", self.window, key)
        for _ in range(30):
            time.sleep(0.3)
            if abs(gap()) <= tolerance_m:
                break
            self.xdo("key", "--window", self.window, "Up" if gap() > 0 else "Down")
        assert abs(gap()) <= tolerance_m, f"the handle is at z={self.source.position[2]:.3f}, not {z:.3f}"
        self.wait(self.tool_at_handle, what="the tool to follow the handle's height")

    def key(self, name: str, shows: str = "") -> None:
        """Press ``name``; with ``shows``, watch the status line until it says so (as a person would)."""
        self.xdo("key", "--window", self.window, name)
        time.sleep(1.2)  # a gripper closes or opens in 0.5 s
        if shows:
            self.wait(lambda: shows in self.source.status, timeout_s=15, what=f"the status to show {shows!r} after {name!r}")


def _lead_through_by_hand(tmp_path: Path, xdo: Callable[..., str], act: Callable[[Person], None]):
    source = WatchedWindow()
    person = Person(source, xdo)
    failure: list[BaseException] = []
    ended = threading.Event()

    def drive() -> None:
        try:
            person.start()
            act(person)
            if not ended.wait(30):
                raise AssertionError(f"the session did not end after the person's last key: {source.status!r}")
        except BaseException as exc:  # noqa: BLE001 - reported by the test below
            failure.append(exc)
            # end the session, so the failure is reported rather than waited out (again, should a key be lost)
            while person.window and not ended.wait(5):
                person.xdo("key", "--window", person.window, "q")

    threading.Thread(target=drive, daemon=True).start()
    try:
        demo_set = asyncio.run(lead_through_async(demonstration_scene(), 1, tmp_path / "demos", RealtimeClock(),
                                                  source=source, seed=2, gui=True, robot_model="yumi",
                                                  robot_visual="coarse"))
    except Exception as exc:
        if failure:  # the person's failure is the story; the session's ending is its consequence
            raise failure[0] from exc
        raise
    finally:
        ended.set()
    if failure:
        raise failure[0]
    return demo_set, source


@pytest.mark.slow
def test_a_person_demonstrates_with_the_mouse_and_keys(tmp_path: Path, xdotool) -> None:
    """Drag the handle over the banana, lower it, p; raise, drag over the bowl, d; n writes the demo."""
    seen: dict[str, object] = {}

    def act(person: Person) -> None:
        world = person.source.world
        ids = {o.category: o.id for o in world.scene.objects}
        start = person.source.position.copy()
        banana = world.object_frames()[ids["banana"]].position
        person.drag_handle_over(banana[:2])
        seen["dragged"] = (start, person.source.position.copy())
        person.height_to(banana[2] - 0.005)
        person.key("p", shows="holding")
        person.height_to(0.22)
        bowl = world.object_frames()[ids["bowl"]].position
        person.drag_handle_over(bowl[:2])
        person.height_to(bowl[2] + 0.12)
        person.key("d", shows="gripper open")
        person.key("n")

    _, source = _lead_through_by_hand(tmp_path, xdotool, act)
    start, dragged = seen["dragged"]
    # the drag moved the handle across the table at the height it had
    assert np.linalg.norm(dragged[:2] - start[:2]) > 0.05 and abs(dragged[2] - start[2]) < 1e-9
    loaded = load_demonstrations(tmp_path / "demos")
    assert [a.type for a in loaded.demonstrations[0].actions] == ["pick", "drop"]
    pick, drop = loaded.demonstrations[0].actions
    assert np.linalg.norm(pick.position("banana")[:2]) < 0.02  # the grasp was on the banana
    assert np.linalg.norm(drop.position("bowl")[:2]) < 0.05 and 0.05 < drop.position("bowl")[2] < 0.2
    assert source.polls > 50


@pytest.mark.slow
def test_record_demos_gui_quit_at_once_records_nothing_and_says_so(tmp_path: Path, xdotool) -> None:
    out = tmp_path / "demos"
    proc = subprocess.Popen([sys.executable, "-m", "agent.cli", "record-demos", "--gui", "-n", "2", "-o", str(out),
                             "--robot-model", "primitive"], cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)
    try:
        window = ""
        deadline = time.monotonic() + 60
        while not window and time.monotonic() < deadline and proc.poll() is None:
            time.sleep(0.5)
            window = (xdotool("search", "--name", "Bullet Physics").split() or [""])[0]
        assert window, "the window did not open"
        time.sleep(3)  # the session polls its keys once the scene is placed
        xdotool("key", "--window", window, "q")
        stdout, stderr = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert proc.returncode == 1, stderr
    assert "drag the" in stdout
    assert stderr.strip().splitlines()[-1] == (
        f"clarify-bt record-demos: no demonstration was recorded; nothing written to {out}")
    assert not out.exists()
