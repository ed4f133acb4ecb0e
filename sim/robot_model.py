"""The YuMi robot model: the URDF from rtb-data, prepared for PyBullet, and its named parts.

Why a prepared copy: the rtb-data URDF (Örebro University's ``yumi_description``, BSD-3, see
``sim/NOTICE``) hangs the robot 0.1 m above a ``world`` link, names meshes by ``package://`` URIs
and has no link at the tool point. We drop the ``world`` link (so ``yumi_base_link`` sits on the
table top, z = 0, like the paper's ``abb_yumi_base_link``), resolve the meshes to absolute paths,
and add a fixed ``yumi_tool_r``/``yumi_tool_l`` link between the fingertips whose z axis points out
of the gripper and whose y axis is the fingers' closing direction. So "gripper pointing down" is
the quaternion ``[1, 0, 0, 0]`` (x, y, z, w) up to yaw, and a grasp frame's x axis (an object's
main axis) lies across the fingers.

The ``primitive`` variant replaces every mesh by the box that bounds it: the same kinematics,
loaded in milliseconds; the kinematic (IK) client always uses it. The fingers keep their own
collision meshes (small convex hulls): their boxes are twice their volume, and an open finger's box
lands on a neighbour's tip that the yumi model's finger clears, so the clearance checks of the
kinematic client would refuse grasps the physics takes.

Joint and link indices are resolved by name once at load (:class:`ArmParts`); nothing else in
sim/ uses a numeric index it did not get from here.
"""

from __future__ import annotations

from core.errors import BadInputError
import hashlib
import importlib.util
import logging
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from core.atomic_io import atomic_write_text

log = logging.getLogger(__name__)

RobotModel = Literal["yumi", "primitive"]
ROBOT_MODELS: tuple[str, ...] = ("yumi", "primitive")
#: How the yumi model looks to the camera: its fine visual meshes or its coarse collision meshes.
ROBOT_VISUALS: tuple[str, ...] = ("full", "coarse")

#: Tool point (between the fingertips) along the gripper base's z axis, metres. The fingers'
#: joints sit at 0.0837 m and the finger pads reach 0.136 m.
TOOL_OFFSET_M = 0.125
#: How far the finger pads reach below the tool point (0.136 m from the gripper base), metres.
PAD_TIPS_BELOW_TOOL_M = 0.136 - TOOL_OFFSET_M
#: One finger's travel: the gap between the pads is about twice the joint value.
FINGER_TRAVEL_M = 0.025
#: The fingers' motor force while they close on or hold an object, newtons: firm, yet soft enough
#: not to shove a light object out from between the pads.
GRASP_FORCE_N = 25.0
#: The fingers' motor force while they open or stay open, newtons.
OPEN_FORCE_N = 40.0
ARMS: tuple[str, ...] = ("right", "left")
_SUFFIX = {"right": "r", "left": "l"}
#: The arm joints in kinematic order (the YuMi's joint 7 is the third in the chain).
_ARM_JOINT_ORDER = (1, 2, 7, 3, 4, 5, 6)


#: Bump when :func:`_prepare` changes, so cached prepared URDFs are rebuilt.
_PREPARATION_VERSION = 2


def finger_force_n(finger_m: float) -> float:
    """The fingers' motor force for the target opening ``finger_m``: open, or closed on an object."""
    return OPEN_FORCE_N if finger_m > 0 else GRASP_FORCE_N


class RobotModelError(BadInputError, RuntimeError):
    """The robot description cannot be found or prepared."""


@dataclass(frozen=True)
class ArmParts:
    """One arm's joints and links by index, resolved by name at load."""

    arm: str
    joints: tuple[int, ...]  # the 7 revolute joints, base to wrist
    lower: tuple[float, ...]
    upper: tuple[float, ...]
    fingers: tuple[int, int]  # both prismatic finger joints (PyBullet ignores <mimic>)
    finger_links: tuple[int, int]
    tool_link: int
    gripper_base_link: int
    shoulder_link: int


@dataclass(frozen=True)
class RobotParts:
    """Both arms, and every link's name by its index."""

    arms: dict[str, ArmParts]
    link_names: dict[int, str]


def description_root() -> Path:
    """The folder holding ``yumi_description`` inside the installed rtb-data package."""
    spec = importlib.util.find_spec("rtbdata")
    if spec is None or not spec.submodule_search_locations:
        raise RobotModelError("package rtb-data is not installed (pip install rtb-data==1.1.0)")
    root = Path(list(spec.submodule_search_locations)[0]) / "xacro"
    if not (root / "yumi_description" / "urdf" / "yumi.urdf").is_file():
        raise RobotModelError(f"{root}: yumi_description/urdf/yumi.urdf not found in rtb-data")
    return root


def _mesh_path(root: Path, uri: str) -> Path:
    if uri.startswith("package://"):
        return root / uri[len("package://"):]
    return Path(uri)


def _bounding_box(mesh_file: Path) -> tuple[list[float], list[float]]:
    """Centre and extents of a mesh's axis-aligned bounding box (trimesh reads the STL)."""
    import trimesh

    mesh = trimesh.load(str(mesh_file), force="mesh")
    lo, hi = mesh.bounds
    centre = [(float(a) + float(b)) / 2 for a, b in zip(lo, hi)]
    extents = [max(float(b) - float(a), 0.004) for a, b in zip(lo, hi)]
    return centre, extents


def _prepare(model: str, visual: str = "full") -> str:
    root = description_root()
    tree = ET.parse(root / "yumi_description" / "urdf" / "yumi.urdf")
    robot = tree.getroot()
    for tag in ("gazebo", "transmission"):
        for element in robot.findall(tag):
            robot.remove(element)
    for element in list(robot):
        if (element.tag == "link" and element.get("name") == "world") or (
            element.tag == "joint" and element.get("name") == "world_joint"
        ):
            robot.remove(element)
    for link in robot.findall("link"):
        if link.get("name") == "yumi_base_link" and link.find("inertial") is None:
            inertial = ET.SubElement(link, "inertial")
            ET.SubElement(inertial, "mass", value="0.001")
            ET.SubElement(inertial, "inertia", ixx="1e-7", ixy="0", ixz="0", iyy="1e-7", iyz="0", izz="1e-7")
    boxes: dict[str, tuple[list[float], list[float]]] = {}
    if model == "yumi" and visual == "coarse":
        _coarse_visuals(robot)
    for link in robot.findall("link"):
        for part in list(link.findall("visual")) + list(link.findall("collision")):
            geometry = part.find("geometry")
            mesh = geometry.find("mesh") if geometry is not None else None
            if mesh is None:
                continue
            path = _mesh_path(root, mesh.get("filename", ""))
            if model == "yumi" or (part.tag == "collision" and "_finger_" in (link.get("name") or "")):
                mesh.set("filename", str(path))
                continue
            if str(path) not in boxes:
                boxes[str(path)] = _bounding_box(path)
            centre, extents = boxes[str(path)]
            assert geometry is not None  # the mesh was found inside it
            geometry.remove(mesh)
            ET.SubElement(geometry, "box", size=" ".join(f"{e:.5f}" for e in extents))
            origin = part.find("origin")
            if origin is None:
                origin = ET.SubElement(part, "origin", rpy="0 0 0")
            origin.set("xyz", " ".join(f"{c:.5f}" for c in centre))
    for s in _SUFFIX.values():
        tool = ET.SubElement(robot, "link", name=f"yumi_tool_{s}")
        inertial = ET.SubElement(tool, "inertial")
        ET.SubElement(inertial, "mass", value="0.001")
        ET.SubElement(inertial, "inertia", ixx="1e-7", ixy="0", ixz="0", iyy="1e-7", iyz="0", izz="1e-7")
        joint = ET.SubElement(robot, "joint", name=f"yumi_tool_{s}_joint", type="fixed")
        ET.SubElement(joint, "parent", link=f"gripper_{s}_base")
        ET.SubElement(joint, "child", link=f"yumi_tool_{s}")
        # a quarter turn about z: the fingers close along the gripper base's x = the tool's y
        ET.SubElement(joint, "origin", xyz=f"0 0 {TOOL_OFFSET_M}", rpy="0 0 1.5707963267949")
    return ET.tostring(robot, encoding="unicode")


def _coarse_visuals(robot: ET.Element) -> None:
    """Give every link the look of its collision mesh (the description's own coarse meshes).

    Why: the fine visual meshes hold about 1.1 million triangles, and the TinyRenderer draws
    every one of them in every camera frame (about 0.3 s at 320 x 240); the coarse meshes
    (about 0.1 million) are the real YuMi's shape as the physics sees it.
    """
    for link in robot.findall("link"):
        collision = link.find("collision/geometry/mesh")
        visual = link.find("visual/geometry/mesh")
        if collision is not None and visual is not None:
            visual.set("filename", collision.get("filename", ""))
            for attr in ("scale",):
                if collision.get(attr) is not None:
                    visual.set(attr, collision.get(attr, ""))


def prepared_urdf(model: str, visual: str = "full") -> Path:
    """Path of the prepared URDF for ``model`` ("yumi" or "primitive"), written once per content.

    ``visual``: "full" (the fine visual meshes) or "coarse" (the collision meshes, also as the
    look: renders about ten times faster); only the yumi model has a choice.
    """
    if model not in ROBOT_MODELS:
        raise RobotModelError(f"unknown robot model {model!r} (use one of {', '.join(ROBOT_MODELS)})")
    if visual not in ROBOT_VISUALS:
        raise RobotModelError(f"unknown robot visual {visual!r} (use one of {', '.join(ROBOT_VISUALS)})")
    if model != "yumi":
        visual = "full"
    source = description_root() / "yumi_description" / "urdf" / "yumi.urdf"
    key = hashlib.sha1(source.read_bytes() + f"{_PREPARATION_VERSION}:{TOOL_OFFSET_M}:{source}".encode()).hexdigest()[:12]
    suffix = "" if visual == "full" else f"-{visual}"
    path = Path(tempfile.gettempdir()) / "clarify-bt-sim" / f"yumi-{model}{suffix}-{key}.urdf"
    if not path.is_file():  # preparing the primitive model reads every mesh: do it once
        atomic_write_text(path, _prepare(model, visual))
        log.debug("prepared %s model at %s", model, path)
    return path


def resolve_parts(client: object, body: int) -> RobotParts:
    """Find every joint and link the skills use, by name; fails loudly if one is missing."""
    from sim.bullet import load_pybullet

    pb = load_pybullet()

    cid = int(client)  # type: ignore[call-overload]
    joint_by_name: dict[str, int] = {}
    link_by_name: dict[str, int] = {}
    info_by_index = {}
    for j in range(pb.getNumJoints(body, physicsClientId=cid)):
        info = pb.getJointInfo(body, j, physicsClientId=cid)
        joint_by_name[info[1].decode()] = j
        link_by_name[info[12].decode()] = j
        info_by_index[j] = info

    def joint(name: str) -> int:
        if name not in joint_by_name:
            raise RobotModelError(f"robot description has no joint {name!r}")
        return joint_by_name[name]

    def link(name: str) -> int:
        if name not in link_by_name:
            raise RobotModelError(f"robot description has no link {name!r}")
        return link_by_name[name]

    arms = {}
    for arm, s in _SUFFIX.items():
        joints = tuple(joint(f"yumi_joint_{k}_{s}") for k in _ARM_JOINT_ORDER)
        arms[arm] = ArmParts(
            arm=arm,
            joints=joints,
            lower=tuple(float(info_by_index[j][8]) for j in joints),
            upper=tuple(float(info_by_index[j][9]) for j in joints),
            fingers=(joint(f"gripper_{s}_joint"), joint(f"gripper_{s}_joint_m")),
            finger_links=(link(f"gripper_{s}_finger_r"), link(f"gripper_{s}_finger_l")),
            tool_link=link(f"yumi_tool_{s}"),
            gripper_base_link=link(f"gripper_{s}_base"),
            shoulder_link=link(f"yumi_link_2_{s}"),
        )
    return RobotParts(arms=arms, link_names={v: k for k, v in link_by_name.items()})
