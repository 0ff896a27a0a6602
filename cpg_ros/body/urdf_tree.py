"""A legged robot's kinematic tree from its URDF text: the trunk, the legs, the masses.

The trunk is the root link and every link fixed to it (a root past a ``floating`` joint,
as a ``world`` link has it, is skipped); its frame is the link the leg joints hang from
(REP 103: x forward, y left, z up). A leg is a chain of movable joints leaving the trunk,
one after another, down to a leaf link: its foot. Links on fixed joints (sensors, covers,
rotors) belong to the link they are fixed to; of several leaves below a leg's last joint
the foot is the one farthest from that joint (a ``<link>`` with a sphere collision there
gives the foot's radius). Every joint's place and axis are taken in the trunk frame at the
URDF's zero pose (all joint angles 0); ``Leg.foot_at`` is the chain's forward kinematics
at any angles, the check of the profile built from it.

Parsing is ``urdf_parser_py``'s (PyPI ``urdf-parser-py`` 0.0.4; on ROS 2 the package
``urdfdom_py`` of the ROS organisation, the same module that ROS's Python tools read
``robot_description`` with): pure Python on the standard library's ElementTree and PyYAML,
never loading a mesh. yourdfpy, the other maintained parser on PyPI, imports trimesh and
lxml at its top for the meshes and scenes this needs none of, and has no rosdep key. The
parser is imported here only, when a URDF is read. Its complaints about tags it does not
know (``<ros2_control>``, ``<gazebo>`` extensions) are dropped: they are not errors.
"""

import math
import re
from dataclasses import dataclass
from typing import Optional, Tuple

import numpy as np

from cpg_ros.body.schema import ProfileError

MOVABLE = ('revolute', 'continuous', 'prismatic')
PARSER = 'urdf-parser-py==0.0.4'      # the pin of the Makefile


class UrdfError(ProfileError):
    """A URDF that gives no legged robot; the message names the source and the link or
    joint."""


@dataclass(frozen=True)
class Joint:
    name: str
    position: np.ndarray      # trunk frame, zero pose
    axis: np.ndarray          # unit vector, trunk frame, zero pose
    lower: float
    upper: float
    effort: float
    damping: Optional[float] = None     # <dynamics damping>, N m s/rad
    friction: Optional[float] = None    # <dynamics friction>, N m


@dataclass(frozen=True)
class Leg:
    joints: Tuple[Joint, ...]
    foot_link: str
    foot: np.ndarray          # the foot point, trunk frame, zero pose
    foot_radius: Optional[float]
    masses: Tuple[float, ...]     # kg: each joint's moving link (fixed links included)
    foot_mass: float          # kg: the foot link and what is fixed below it
    steps: tuple              # per joint: (4x4 from the previous moving frame, local axis)
    tip: np.ndarray           # the foot point in the last moving frame

    def foot_at(self, q):
        """Foot points (samples, 3) in the trunk frame at the robot's joint angles ``q``
        (samples, joints): the URDF chain's forward kinematics."""
        q = np.atleast_2d(np.asarray(q, dtype=float))
        out = np.empty((q.shape[0], 3))
        for s, angles in enumerate(q):
            t = np.eye(4)
            for (pre, axis), a in zip(self.steps, angles):
                t = t @ pre
                t[:3, :3] = t[:3, :3] @ _rotation(axis, a)
            out[s] = t[:3, :3] @ self.tip + t[:3, 3]
        return out


@dataclass(frozen=True)
class Tree:
    name: str                 # the URDF's robot name
    trunk: str                # the trunk frame's link
    legs: Tuple[Leg, ...]
    trunk_mass: float         # kg: the trunk's links
    trunk_com: np.ndarray     # their centre of mass, trunk frame
    trunk_box: Optional[Tuple[float, float, float]]   # the trunk link's box collision
    mass: float               # kg: every link of the URDF


def _rotation(axis, angle):
    """Rodrigues: the rotation by ``angle`` about the unit ``axis``."""
    x, y, z = axis
    c, s = math.cos(angle), math.sin(angle)
    k = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    return np.eye(3) + s * k + (1.0 - c) * (k @ k)


def _rpy(r, p, y):
    """URDF's fixed-axis roll, pitch, yaw: Rz(y) Ry(p) Rx(r)."""
    cr, sr, cp, sp, cy, sy = (math.cos(r), math.sin(r), math.cos(p), math.sin(p),
                              math.cos(y), math.sin(y))
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def _pose(origin):
    t = np.eye(4)
    if origin is not None:
        t[:3, :3] = _rpy(*(origin.rpy if origin.rpy is not None else (0.0, 0.0, 0.0)))
        t[:3, 3] = origin.xyz if origin.xyz is not None else (0.0, 0.0, 0.0)
    return t


def _ignore(message):
    """The parser's word on a tag or attribute it does not know: not an error here."""


def parse(text, source='<urdf>'):
    """The ``urdf_parser_py`` robot of the URDF ``text``; ``UrdfError`` (one line) if it is
    not one."""
    import xml.etree.ElementTree as ET
    try:
        from urdf_parser_py import urdf, xml_reflection
        from urdf_parser_py.xml_reflection import core
    except ImportError:
        raise UrdfError(f'{source}: reading a URDF needs urdf_parser_py: pip install '
                        f'--no-deps {PARSER} (on ROS 2: the package urdfdom_py)') from None
    if not isinstance(text, str) or not text.strip():
        raise UrdfError(f'{source}: no URDF text (empty)')
    if '<xacro:' in text or 'xmlns:xacro' in text:
        raise UrdfError(f'{source}: a xacro file: expand it first (xacro FILE > robot.urdf)')
    # without its declaration: a parser on lxml refuses a str that declares an encoding
    text = re.sub(r'^\s*<\?xml[^>]*\?>', '', text)
    saved = core.on_error, xml_reflection.on_error
    core.on_error = xml_reflection.on_error = _ignore
    try:
        robot = urdf.URDF.from_xml_string(text)
    except ET.ParseError as exc:
        raise UrdfError(f'{source}: malformed XML: {exc}') from None
    except Exception as exc:  # noqa: BLE001 - the parser raises bare Exceptions
        msg = ' '.join(str(exc).split()) or type(exc).__name__
        raise UrdfError(f'{source}: not a URDF robot: {msg}') from None
    finally:
        core.on_error, xml_reflection.on_error = saved
    if not robot.links:
        raise UrdfError(f'{source}: no <link> in the URDF')
    return robot


class _Walk:
    """The tree of a parsed robot: children, rigid groups, masses."""

    def __init__(self, robot, source):
        self.robot, self.source = robot, source
        self.children = {}
        for j in robot.joints:
            if j.parent not in robot.link_map or j.child not in robot.link_map:
                self.fail(f"joint {j.name!r}: links {j.parent!r} -> {j.child!r}, one of "
                          'which is not a <link>')
            self.children.setdefault(j.parent, []).append(j)
        parents = {}
        for j in robot.joints:
            if j.child in parents:
                self.fail(f'link {j.child!r} is the child of two joints ({parents[j.child]!r}, '
                          f'{j.name!r}): the links must form a tree')
            parents[j.child] = j.name
        roots = [n for n in robot.link_map if n not in parents]
        if len(roots) != 1:
            self.fail(f'the links must form one tree, found the roots {roots}')
        self.root = roots[0]

    def fail(self, msg):
        raise UrdfError(f'{self.source}: {msg}')

    def group(self, link, t=None):
        """The links rigidly fixed to ``link`` (itself included): name -> 4x4 from
        ``link``'s frame; and the non-fixed joints leaving them, as (link, joint)."""
        members, out = {link: np.eye(4) if t is None else t}, []
        todo = [link]
        while todo:
            here = todo.pop()
            for j in self.children.get(here, ()):
                if j.type == 'fixed':
                    members[j.child] = members[here] @ _pose(j.origin)
                    todo.append(j.child)
                else:
                    out.append((here, j))
        return members, out

    def mass(self, name):
        inertial = self.robot.link_map[name].inertial
        return float(inertial.mass or 0.0) if inertial is not None else 0.0

    def com(self, name):
        inertial = self.robot.link_map[name].inertial
        if inertial is None or inertial.origin is None or inertial.origin.xyz is None:
            return np.zeros(3)
        return np.asarray(inertial.origin.xyz, dtype=float)

    def subtree(self, link):
        out, todo = [], [link]
        while todo:
            here = todo.pop()
            out.append(here)
            todo += [j.child for j in self.children.get(here, ())]
        return out


def _trunk(walk, ignore):
    """The trunk frame's link, the trunk's links (name -> 4x4 from the trunk frame) and the
    joints leaving it."""
    root = walk.root
    members, out = walk.group(root)
    while len(out) == 1 and out[0][1].type in ('floating', 'planar'):
        members, out = walk.group(out[0][1].child)
    movable = [(link, j) for link, j in out if j.type in MOVABLE and j.name not in ignore]
    if not movable:
        walk.fail(f'no legs: no movable joint leaves the trunk (the {len(members)} links '
                  f'fixed to {root!r}' + (f'; ignored: {", ".join(ignore)})' if ignore else ')'))
    parents = {link for link, _ in movable}
    frame = (parents.pop() if len(parents) == 1 else
             max(members, key=lambda n: (walk.mass(n), n == root)))
    back = np.linalg.inv(members[frame])
    return frame, {n: back @ t for n, t in members.items()}, out


def _joint(walk, j, t):
    """The profile's facts of the movable joint ``j`` whose frame is ``t`` (trunk)."""
    if j.type == 'prismatic':
        walk.fail(f'joint {j.name!r} is prismatic: a leg joint must turn (revolute)')
    if j.type == 'continuous':
        walk.fail(f'joint {j.name!r} is continuous, without limits: a leg joint needs its '
                  'range (a revolute joint with <limit lower upper effort>)')
    if j.limit is None:
        walk.fail(f'joint {j.name!r} has no <limit>: a leg joint needs its range and effort')
    lo, hi, effort = (float(j.limit.lower or 0.0), float(j.limit.upper or 0.0),
                      float(j.limit.effort or 0.0))
    if not lo < hi:
        walk.fail(f'joint {j.name!r}: its <limit> gives no range (lower {lo:g}, upper '
                  f'{hi:g})')
    if not effort > 0.0:
        walk.fail(f'joint {j.name!r}: its <limit> effort must be > 0 (the torque limit), got '
                  f'{effort:g}')
    local = np.asarray(j.axis if j.axis is not None else (1.0, 0.0, 0.0), dtype=float)
    norm = float(np.linalg.norm(local))
    if not norm > 1e-9:
        walk.fail(f'joint {j.name!r}: its <axis> is zero')
    local = local / norm
    dyn = getattr(j, 'dynamics', None)
    values = []
    for key in ('damping', 'friction'):
        v = None if dyn is None else getattr(dyn, key, None)
        if v is not None and not (math.isfinite(float(v)) and float(v) >= 0.0):
            walk.fail(f'joint {j.name!r}: its <dynamics> {key} must be >= 0, got {v!r}')
        values.append(None if v is None else float(v))
    return Joint(j.name, t[:3, 3].copy(), t[:3, :3] @ local, lo, hi, effort, *values), local


def _foot(walk, leaf_group, last):
    """The foot of a leg whose last moving link's group is ``leaf_group`` (name -> 4x4
    from that link): (link, point in that frame, radius)."""
    leaves = [n for n in leaf_group if not walk.children.get(n)]
    name = max(leaves, key=lambda n: (np.linalg.norm(leaf_group[n][:3, 3]), n))
    spheres = [(c, leaf_group[name] @ _pose(c.origin))
               for c in walk.robot.link_map[name].collisions
               if type(c.geometry).__name__ == 'Sphere']
    if name == last:        # no foot link: the farthest sphere of the last link
        if not spheres:
            walk.fail(f"link {last!r}: a leg's last link needs a foot (a fixed child link, "
                      'or a sphere collision)')
        c, t = max(spheres, key=lambda s: np.linalg.norm(s[1][:3, 3]))
        return name, t[:3, 3].copy(), float(c.geometry.radius)
    radius = float(spheres[0][0].geometry.radius) if spheres else None
    return name, leaf_group[name][:3, 3].copy(), radius


def _leg(walk, first, t_parent):
    """The leg starting at the movable joint ``first`` on a trunk link at ``t_parent``."""
    joints, steps, masses = [], [], []
    t_move = np.eye(4)        # the current moving frame, trunk frame (zero pose)
    pre, j = t_parent, first
    while True:
        t_joint = t_move @ pre @ _pose(j.origin)
        spec, local = _joint(walk, j, t_joint)
        joints.append(spec)
        steps.append((pre @ _pose(j.origin), local))
        t_move = t_joint
        group, out = walk.group(j.child)
        masses.append(sum(walk.mass(n) for n in group))
        if not out:
            break
        if len(out) > 1:
            walk.fail(f'the leg of joint {first.name!r} forks at link {j.child!r} (joints '
                      f'{", ".join(sorted(x.name for _, x in out))})')
        link, j = out[0]
        if j.type not in MOVABLE:
            walk.fail(f'joint {j.name!r} is {j.type}: a leg joint must turn (revolute)')
        pre = group[link]
    foot_link, tip, radius = _foot(walk, group, j.child)
    foot_mass = 0.0
    if foot_link != j.child:
        foot_mass = sum(walk.mass(n) for n in walk.subtree(foot_link))
        masses[-1] -= foot_mass
    foot = t_move[:3, :3] @ tip + t_move[:3, 3]
    return Leg(tuple(joints), foot_link, foot, radius, tuple(masses), foot_mass,
               tuple(steps), tip)


def read_tree(text, source='<urdf>', ignore=()):
    """The ``Tree`` of the URDF ``text``; the chains starting at the joints named in
    ``ignore`` (a head, a tail, a turning sensor) are no legs. ``UrdfError`` names the
    link or joint that gives no legged robot."""
    robot = parse(text, source)
    walk = _Walk(robot, source)
    unknown = [n for n in ignore if n not in robot.joint_map]
    if unknown:
        walk.fail(f'ignore: no joint {unknown[0]!r} in the URDF')
    frame, trunk, out = _trunk(walk, ignore)
    legs = tuple(_leg(walk, j, trunk[link]) for link, j in out
                 if j.type in MOVABLE and j.name not in ignore)
    trunk_mass = sum(walk.mass(n) for n in trunk)
    com = np.zeros(3)
    if trunk_mass > 0.0:
        com = sum(walk.mass(n) * (t[:3, :3] @ walk.com(n) + t[:3, 3])
                  for n, t in trunk.items()) / trunk_mass
    box = next((tuple(float(v) for v in c.geometry.size)
                for c in robot.link_map[frame].collisions
                if type(c.geometry).__name__ == 'Box'), None)
    return Tree(name=str(robot.name or ''), trunk=frame, legs=legs,
                trunk_mass=trunk_mass, trunk_com=com, trunk_box=box,
                mass=sum(walk.mass(n) for n in robot.link_map))
