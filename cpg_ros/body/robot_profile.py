"""Robot profiles as data (``config/robots/<name>.yaml``), validated on load.

A profile says which leg is which cell (legs in cell order: pair 1 rearmost, the left leg
of a pair first, i.e. the odd cell), each leg's joints by the robot's names in chain order,
the leg kinematics (kind and dimensions), every joint's sign and zero against the kinematic
convention (``q_robot = sign * q_kin + zero``), limits, torque limit and recommended PD gains,
the stance, the gait shaping (duty factor, step length, swing height, ... per gait) and the
fall height. Every error message names the file, the field and the value.

File format (see ``config/robots/unitree_go2.yaml``)::

    name: <text>                      mass: <kg>          body_length: <m, hip to hip>
    trunk: {size: [x, y, z], mass: <kg>, com: [x, y, z]}  (for the generated model)
    leg_kind: mammal | insect | yaw_pitch
    kinematics: {<dimension>: <m>, ..., foot_radius: <m>, knee: 1 | -1}
        mammal: thigh, calf;  insect: coxa, femur, tibia;  yaw_pitch: coxa, tibia
    link_masses: {<link>: <kg>, ...}  (optional, for the generated model)
    joint_defaults: [<joint>, ...]    (chain order: 3 joints, 2 for yaw_pitch)
        <joint>: {sign: 1 | -1, zero: <rad>, range: [lo, hi], torque: <N m>,
                  kp: <N m/rad>, kd: <N m s/rad>}
    legs: [<leg>, ...]                (cell order; or generated from ``segments``)
        <leg>: {name: <text>, joints: [<name> | {name: <text>, <joint field>: ...}] x 3 (2),
                mammal: hip: [x, y, z], lateral: <m, + left>;
                insect, yaw_pitch: mount: [x, y, z], mount_yaw: <rad>;
                optional: any kinematics dimension, foot: [x, y] (stance foot, body frame),
                foot_geom: <the foot's geom in an external ``mjcf`` model>}
    segments: {...}                   (a many-legged body: see ``body/segments.py``)
    mjcf: {package: <Python package>, file: <path inside it>} | {path: <file>}
          (optional: the robot's own MJCF instead of the generated model; ``path``
           relative to the profile's folder), plus optional ``trunk: <body name>``
    stance: {body_height: <m>, foot_offset: [<m forward>, <m outward>], pose: [...]}
        insect, yaw_pitch legs also: reach_out: <m, mount to stance foot, horizontal>
        (default: coxa + femur; for yaw_pitch the reach at the body height)
    fall_height: <m>
    shaping: <gait shape>             (defaults for every gait)
    gaits: {<gait name>: <gait shape>, ...}   (overrides per gait of the library)
        <gait shape>: {duty: 0.05..0.95, step_length: <m a stride>, swing_height: <m>,
                       swing_apex: 0.1..0.9 (share of the swing at the highest point),
                       reach: [<m>, <m>] (largest foot excursion, x and y),
                       max_yaw_step: <rad a stride>, body_height: <m>,
                       body_pitch: <rad, + nose down: the ground the feet are drawn on,
                                    seen from the body, rises toward the front>,
                       stance_width: <m outward>, foot_forward: <m>}
"""

import math
import re
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Optional, Tuple

import numpy as np

from cpg_ros.body import segments as segments_mod
from cpg_ros.body.kinematics import InsectLeg, MammalLeg, YawPitchLeg
from cpg_ros.body.schema import ProfileError
from cpg_ros.errors import CpgError
from cpg_ros.model.legs import MAX_LEGS, MIN_LEGS
from cpg_ros.share import config_path, read_yaml


DIMENSIONS = {'mammal': ('thigh', 'calf'), 'insect': ('coxa', 'femur', 'tibia'),
              'yaw_pitch': ('coxa', 'tibia')}
JOINTS = {'mammal': 3, 'insect': 3, 'yaw_pitch': 2}     # joints a leg of each kind has
JOINT_FIELDS = ('sign', 'zero', 'range', 'torque', 'kp', 'kd')
SHAPE_FIELDS = ('duty', 'step_length', 'swing_height', 'swing_apex', 'reach', 'max_yaw_step',
                'body_height', 'body_pitch', 'stance_width', 'foot_forward')
TOP_FIELDS = ('name', 'description', 'mass', 'body_length', 'trunk', 'leg_kind', 'kinematics',
              'link_masses', 'joint_defaults', 'legs', 'stance', 'fall_height', 'shaping',
              'gaits', 'segments', 'mjcf')
MJCF_FIELDS = ('package', 'file', 'path', 'trunk')
NAME_RE = re.compile(r'^[A-Za-z_][A-Za-z0-9_]*$')


@dataclass(frozen=True)
class JointSpec:
    name: str
    sign: float
    zero: float
    lower: float
    upper: float
    torque: float
    kp: float
    kd: float


@dataclass(frozen=True)
class LegSpec:
    name: str
    cell: int                     # 1-based cell of the network
    joints: Tuple[JointSpec, ...]
    origin: Tuple[float, float, float]    # hip (mammal) or mount (insect), body frame
    lateral: float = 0.0          # mammal: hip pitch joint offset along y
    mount_yaw: float = 0.0        # insect, yaw_pitch
    dims: dict = field(default_factory=dict)
    foot: Optional[Tuple[float, float]] = None   # stance foot (x, y), if given
    foot_geom: Optional[str] = None     # the foot's geom in an external MJCF model

    @property
    def left(self):
        return self.cell % 2 == 1


@dataclass(frozen=True)
class GaitShape:
    """How a gait's stride is drawn (see ``leg_output``)."""

    duty: float = 0.5
    step_length: float = 0.15
    swing_height: float = 0.06
    reach: Tuple[float, float] = (0.12, 0.08)
    max_yaw_step: float = 0.5
    body_height: Optional[float] = None
    stance_width: float = 0.0
    foot_forward: float = 0.0
    swing_apex: float = 0.5
    body_pitch: float = 0.0


@dataclass
class RobotProfile:
    name: str
    path: str
    description: str
    mass: float
    body_length: float
    leg_kind: str
    legs: list
    foot_radius: float
    knee: float
    body_height: float
    foot_offset: Tuple[float, float]
    reach_out: float
    fall_height: float
    shaping: GaitShape
    gaits: dict
    trunk_size: Tuple[float, float, float] = (0.3, 0.1, 0.1)
    trunk_mass: float = 5.0
    trunk_com: Tuple[float, float, float] = (0.0, 0.0, 0.0)
    link_masses: dict = field(default_factory=dict)
    pose: Optional[tuple] = None
    segments: Optional[object] = None    # segments.Segments of a generated many-legged body
    mjcf: Optional[dict] = None          # an external model: {package, file} or {path}

    # -- derived, for the engine --------------------------------------------------------

    @property
    def n_legs(self):
        return len(self.legs)

    @property
    def n_joints(self):
        """Joints a leg has (3; 2 for the yaw-pitch leg)."""
        return JOINTS[self.leg_kind]

    def leg_names(self):
        return [leg.name for leg in self.legs]

    def joint_names(self):
        """All joints, leg by leg in cell order, chain order within a leg."""
        return [j.name for leg in self.legs for j in leg.joints]

    def _joint_array(self, attr):
        return np.array([[getattr(j, attr) for j in leg.joints] for leg in self.legs])

    @property
    def sign(self):
        return self._joint_array('sign')

    @property
    def zero(self):
        return self._joint_array('zero')

    @property
    def lower(self):
        return self._joint_array('lower')

    @property
    def upper(self):
        return self._joint_array('upper')

    @property
    def torque(self):
        return self._joint_array('torque')

    @property
    def kp(self):
        return self._joint_array('kp')

    @property
    def kd(self):
        return self._joint_array('kd')

    def to_robot(self, q):
        """Kinematic joint angles (..., legs, 3) -> the robot's."""
        return self.sign * q + self.zero

    def to_kinematic(self, q):
        return (q - self.zero) / self.sign

    def leg_reach(self):
        """The shortest leg's length from its hip pitch joint to the foot, fully straight
        (m): the bound of a body height and of the node's shaping parameters."""
        last = DIMENSIONS[self.leg_kind][-2:]          # thigh, calf or femur, tibia
        return float(min(sum(leg.dims[k] for k in last) for leg in self.legs))

    def knee_range(self):
        """Per leg, the smallest and largest knee bend |q2| the last joint's limits allow
        (in the kinematic convention, on the side of ``knee``)."""
        lo = (self.lower[:, 2] - self.zero[:, 2]) / self.sign[:, 2]
        hi = (self.upper[:, 2] - self.zero[:, 2]) / self.sign[:, 2]
        lo, hi = np.minimum(lo, hi), np.maximum(lo, hi)
        if self.knee < 0:
            bend_lo, bend_hi = np.maximum(-hi, 0.0), np.maximum(-lo, 0.0)
        else:
            bend_lo, bend_hi = np.maximum(lo, 0.0), np.maximum(hi, 0.0)
        return bend_lo, np.minimum(bend_hi, math.pi)

    def kinematics(self):
        """The legs' ``MammalLeg``, ``InsectLeg`` or ``YawPitchLeg``."""
        origin = np.array([leg.origin for leg in self.legs])
        dims = {k: np.array([leg.dims[k] for leg in self.legs])
                for k in DIMENSIONS[self.leg_kind]}
        if self.leg_kind == 'yaw_pitch':
            return YawPitchLeg(origin, [leg.mount_yaw for leg in self.legs], dims['coxa'],
                               dims['tibia'])
        knee_range = self.knee_range()
        if self.leg_kind == 'mammal':
            return MammalLeg(origin, [leg.lateral for leg in self.legs], dims['thigh'],
                             dims['calf'], self.knee, knee_range)
        return InsectLeg(origin, [leg.mount_yaw for leg in self.legs], dims['coxa'],
                         dims['femur'], dims['tibia'], self.knee, knee_range)

    def gait_shape(self, gait):
        """The shape of ``gait`` (the defaults where the profile names no such gait)."""
        return self.gaits.get(gait, self.shaping)

    def stance_feet(self, shape=None):
        """Stance foot centres (legs, 3) in the body frame for a gait shape (default: the
        profile's defaults): at the body height below the body, ``foot_offset`` (plus the
        shape's ``stance_width`` outward and ``foot_forward``) from under the hip pitch
        joint (mammal) or ``reach_out`` out along the mount direction (insect, yaw-pitch),
        unless a leg gives its ``foot``; at the foot radius above the ground."""
        shape = shape or self.shaping
        height = shape.body_height if shape.body_height is not None else self.body_height
        out = np.empty((self.n_legs, 3))
        for i, leg in enumerate(self.legs):
            side = 1.0 if leg.left else -1.0
            if leg.foot is not None:
                x, y = leg.foot
            elif self.leg_kind == 'mammal':
                x = leg.origin[0] + self.foot_offset[0]
                y = leg.origin[1] + leg.lateral + side * self.foot_offset[1]
            else:
                x = leg.origin[0] + self.reach_out * math.cos(leg.mount_yaw)
                y = leg.origin[1] + self.reach_out * math.sin(leg.mount_yaw)
                x += self.foot_offset[0]
                y += side * self.foot_offset[1]
            out[i] = (x + shape.foot_forward, y + side * shape.stance_width,
                      -height + self.foot_radius)
        return out

    def stance_pose(self, shape=None):
        """The robot's joint angles (legs, joints) holding ``stance_feet``."""
        q, _ = self.kinematics().ik(self.stance_feet(shape))
        return np.clip(self.to_robot(q), self.lower, self.upper)


# -- loading ---------------------------------------------------------------------------


def _fail(path, where, msg):
    raise ProfileError(f'{path}: {where}: {msg}')


def _num(path, where, value, lo=None, hi=None, positive=False):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        _fail(path, where, f'must be a number, got {value!r}')
    v = float(value)
    if not math.isfinite(v):
        _fail(path, where, f'must be finite, got {value!r}')
    if positive and v <= 0.0:
        _fail(path, where, f'must be > 0, got {value!r}')
    if lo is not None and v < lo:
        _fail(path, where, f'must be >= {lo}, got {value!r}')
    if hi is not None and v > hi:
        _fail(path, where, f'must be <= {hi}, got {value!r}')
    return v


def _vec(path, where, value, n, positive=False):
    if not isinstance(value, (list, tuple)) or len(value) != n:
        _fail(path, where, f'must be a list of {n} numbers, got {value!r}')
    return tuple(_num(path, f'{where}[{i}]', v, positive=positive) for i, v in enumerate(value))


def _mapping(path, where, value, known):
    if not isinstance(value, dict):
        _fail(path, where, f'must be a mapping, got {value!r}')
    for key in value:
        if key not in known:
            _fail(path, where, f'unknown field {key!r} (known: {", ".join(known)})')
    return value


def _joint_fields(path, where, entry, base):
    out = dict(base)
    for key, value in entry.items():
        here = f'{where}: field {key!r}'
        if key == 'sign':
            if isinstance(value, bool) or value not in (1, -1):
                _fail(path, here, f'must be 1 or -1, got {value!r}')
            out['sign'] = float(value)
        elif key == 'range':
            lo, hi = _vec(path, here, value, 2)
            if not lo < hi:
                _fail(path, here, f'lower limit must be below the upper, got {value!r}')
            out['lower'], out['upper'] = lo, hi
        elif key in ('torque', 'kp'):
            out[key] = _num(path, here, value, positive=True)
        elif key == 'kd':
            out[key] = _num(path, here, value, lo=0.0)
        elif key == 'zero':
            out[key] = _num(path, here, value)
    return out


def _shape(path, where, entry, base):
    _mapping(path, where, entry, SHAPE_FIELDS)
    values = {}
    for key, value in entry.items():
        here = f'{where}: field {key!r}'
        if key == 'duty':
            values[key] = _num(path, here, value, lo=0.05, hi=0.95)
        elif key == 'swing_apex':
            values[key] = _num(path, here, value, lo=0.1, hi=0.9)
        elif key == 'body_pitch':
            values[key] = _num(path, here, value, lo=-0.5, hi=0.5)
        elif key == 'reach':
            values[key] = _vec(path, here, value, 2, positive=True)
        elif key in ('step_length', 'swing_height', 'body_height', 'max_yaw_step'):
            values[key] = _num(path, here, value, lo=0.0)
            if key == 'body_height' and values[key] <= 0.0:
                _fail(path, here, f'must be > 0, got {value!r}')
        else:
            values[key] = _num(path, here, value)
    return replace(base, **values)


def parse_profile(data, path='<data>', pairs=None):
    """Validate the parsed YAML document ``data`` and build a ``RobotProfile``. A
    many-legged body (``segments``) gets its legs generated, ``pairs`` of them if given."""
    path = str(path)
    _mapping(path, 'top level', data, TOP_FIELDS)
    seg = None
    if 'segments' in data:
        data, seg = segments_mod.expand(data, path, pairs)
    elif pairs is not None:
        _fail(path, 'top level', f'has no \'segments\' to generate {2 * pairs} legs from')
    for key in ('name', 'leg_kind', 'kinematics', 'joint_defaults', 'legs', 'stance',
                'fall_height', 'body_length'):
        if key not in data:
            _fail(path, 'top level', f'missing field {key!r}')
    name = data['name']
    if not isinstance(name, str) or not NAME_RE.match(name):
        _fail(path, "field 'name'", f'must be an identifier, got {name!r}')
    kind = data['leg_kind']
    if kind not in DIMENSIONS:
        _fail(path, "field 'leg_kind'", f'must be one of {", ".join(DIMENSIONS)}, got {kind!r}')
    dims = DIMENSIONS[kind]
    n_joints = JOINTS[kind]
    kin = _mapping(path, "field 'kinematics'", data['kinematics'],
                   dims + ('foot_radius', 'knee'))
    common = {}
    for key in dims:
        if key in kin:
            common[key] = _num(path, f"kinematics: field {key!r}", kin[key],
                               lo=0.0 if key == 'coxa' else None,
                               positive=key != 'coxa')
    foot_radius = _num(path, "kinematics: field 'foot_radius'", kin.get('foot_radius', 0.0),
                       lo=0.0)
    knee = kin.get('knee', -1)
    if isinstance(knee, bool) or knee not in (1, -1):
        _fail(path, "kinematics: field 'knee'", f'must be 1 or -1, got {knee!r}')

    defaults = data['joint_defaults']
    if not isinstance(defaults, list) or len(defaults) != n_joints:
        _fail(path, "field 'joint_defaults'", f'must list {n_joints} joints (chain order), '
              f'got {defaults!r}')
    base_joints = []
    for i, entry in enumerate(defaults):
        where = f'joint_defaults[{i}]'
        _mapping(path, where, entry, JOINT_FIELDS)
        for key in JOINT_FIELDS:
            if key not in entry:
                _fail(path, where, f'missing field {key!r}')
        base_joints.append(_joint_fields(path, where, entry, {}))

    legs_data = data['legs']
    if not isinstance(legs_data, list) or len(legs_data) % 2 or not (
            MIN_LEGS <= len(legs_data) <= MAX_LEGS):
        _fail(path, "field 'legs'", f'must list an even number ({MIN_LEGS}..{MAX_LEGS}) of '
              f'legs, got {legs_data!r}')
    origin_key = 'hip' if kind == 'mammal' else 'mount'
    leg_fields = ('name', 'joints', 'foot', 'foot_geom', origin_key) + dims + (
        ('lateral',) if kind == 'mammal' else ('mount_yaw',))
    legs, seen_legs, seen_joints = [], set(), set()
    for i, entry in enumerate(legs_data):
        where = f'legs[{i}]'
        _mapping(path, where, entry, leg_fields)
        for key in ('name', 'joints', origin_key):
            if key not in entry:
                _fail(path, where, f'missing field {key!r}')
        lname = entry['name']
        if not isinstance(lname, str) or not NAME_RE.match(lname):
            _fail(path, f"{where}: field 'name'", f'must be an identifier, got {lname!r}')
        if lname in seen_legs:
            _fail(path, f"{where}: field 'name'", f'leg {lname!r} appears twice')
        seen_legs.add(lname)
        where = f'legs[{i}] ({lname})'
        joints = entry['joints']
        if not isinstance(joints, list) or len(joints) != n_joints:
            _fail(path, f"{where}: field 'joints'", f'must list {n_joints} joints in chain '
                  f'order, got {joints!r}')
        specs = []
        for k, j in enumerate(joints):
            jwhere = f'{where}: joints[{k}]'
            if isinstance(j, str):
                j = {'name': j}
            _mapping(path, jwhere, j, ('name',) + JOINT_FIELDS)
            jname = j.get('name')
            if not isinstance(jname, str) or not NAME_RE.match(jname):
                _fail(path, jwhere, f'field \'name\' must be an identifier, got {jname!r}')
            if jname in seen_joints:
                _fail(path, jwhere, f'joint {jname!r} appears twice')
            seen_joints.add(jname)
            fields = _joint_fields(path, jwhere, {k2: v for k2, v in j.items()
                                                  if k2 != 'name'}, base_joints[k])
            specs.append(JointSpec(name=jname, **fields))
        origin = _vec(path, f'{where}: field {origin_key!r}', entry[origin_key], 3)
        leg_dims = dict(common)
        for key in dims:
            if key in entry:
                leg_dims[key] = _num(path, f'{where}: field {key!r}', entry[key],
                                     lo=0.0 if key == 'coxa' else None,
                                     positive=key != 'coxa')
            if key not in leg_dims:
                _fail(path, where, f'no {key!r} length (in kinematics or the leg)')
        foot = None
        if 'foot' in entry:
            foot = _vec(path, f"{where}: field 'foot'", entry['foot'], 2)
        foot_geom = entry.get('foot_geom')
        if foot_geom is not None and (not isinstance(foot_geom, str) or not foot_geom):
            _fail(path, f"{where}: field 'foot_geom'", f'must be a geom name, got '
                  f'{foot_geom!r}')
        extra = {}
        if kind == 'mammal':
            extra['lateral'] = _num(path, f"{where}: field 'lateral'", entry.get('lateral', 0))
        else:
            extra['mount_yaw'] = _num(path, f"{where}: field 'mount_yaw'",
                                      entry.get('mount_yaw', 0))
        legs.append(LegSpec(name=lname, cell=i + 1, joints=tuple(specs), origin=origin,
                            dims=leg_dims, foot=foot, foot_geom=foot_geom, **extra))
    # cell order: in a pair the left (odd cell) is left of the right; pairs rear to front
    for k in range(0, len(legs), 2):
        left, right = legs[k], legs[k + 1]
        if not left.origin[1] > right.origin[1]:
            _fail(path, f"legs[{k}] ({left.name})",
                  f'the left leg of pair {k // 2 + 1} (odd cell {k + 1}) must be left of '
                  f'{right.name} (y {left.origin[1]} vs {right.origin[1]})')
        if k >= 2:
            prev = 0.5 * (legs[k - 2].origin[0] + legs[k - 1].origin[0])
            here = 0.5 * (left.origin[0] + right.origin[0])
            if here < prev:
                _fail(path, f"legs[{k}] ({left.name})",
                      f'pairs must go from the rear to the front (pair {k // 2 + 1} at x '
                      f'{here} is behind pair {k // 2} at x {prev})')

    st = _mapping(path, "field 'stance'", data['stance'],
                  ('body_height', 'foot_offset', 'pose', 'reach_out'))
    if 'body_height' not in st:
        _fail(path, "field 'stance'", "missing field 'body_height'")
    body_height = _num(path, "stance: field 'body_height'", st['body_height'], positive=True)
    foot_offset = _vec(path, "stance: field 'foot_offset'", st.get('foot_offset', [0, 0]), 2)
    pose = None
    if 'pose' in st:
        pose = _vec(path, "stance: field 'pose'", st['pose'], n_joints)
    reach_out = 0.0
    if kind == 'insect':
        default_out = legs[0].dims['coxa'] + legs[0].dims['femur']
        reach_out = _num(path, "stance: field 'reach_out'", st.get('reach_out', default_out),
                         positive=True)
    elif kind == 'yaw_pitch':
        # the foot at the body height: the tibia's horizontal reach there, past the coxa
        leg0 = legs[0]
        drop = body_height - foot_radius + leg0.origin[2]
        if drop >= leg0.dims['tibia']:
            _fail(path, "stance: field 'body_height'", f'{body_height!r} is beyond the '
                  f'reach of the tibia ({leg0.dims["tibia"]} m)')
        default_out = leg0.dims['coxa'] + math.sqrt(leg0.dims['tibia'] ** 2 - drop ** 2)
        reach_out = _num(path, "stance: field 'reach_out'", st.get('reach_out', default_out),
                         positive=True)
    fall = _num(path, "field 'fall_height'", data['fall_height'], lo=0.0)
    if fall >= body_height:
        _fail(path, "field 'fall_height'", f'must be below the body height {body_height}, '
              f'got {fall!r}')
    shaping = _shape(path, "field 'shaping'", data.get('shaping', {}) or {}, GaitShape())
    gaits = {}
    g = data.get('gaits', {}) or {}
    if not isinstance(g, dict):
        _fail(path, "field 'gaits'", f'must map gait names to shapes, got {g!r}')
    for gname, entry in g.items():
        if not isinstance(gname, str) or not NAME_RE.match(gname):
            _fail(path, "field 'gaits'", f'gait name must be an identifier, got {gname!r}')
        gaits[gname] = _shape(path, f'gaits: {gname}', entry or {}, shaping)
    for key in ('mass', 'body_length'):
        if key in data:
            _num(path, f'field {key!r}', data[key], positive=True)
    trunk = _mapping(path, "field 'trunk'", data.get('trunk', {}) or {},
                     ('size', 'mass', 'com'))
    masses = _mapping(path, "field 'link_masses'", data.get('link_masses', {}) or {},
                      ('hip', 'thigh', 'calf', 'foot', 'coxa', 'femur', 'tibia'))
    link_masses = {k: _num(path, f'link_masses: field {k!r}', v, positive=True)
                   for k, v in masses.items()}
    prof = RobotProfile(
        name=name, path=path, description=str(data.get('description', '')),
        mass=float(data.get('mass', 0.0)), body_length=float(data['body_length']),
        leg_kind=kind, legs=legs, foot_radius=foot_radius, knee=float(knee),
        body_height=body_height, foot_offset=foot_offset, reach_out=reach_out,
        fall_height=fall, shaping=shaping, gaits=gaits, link_masses=link_masses, pose=pose,
        segments=seg, mjcf=_mjcf(path, data.get('mjcf')))
    if 'size' in trunk:
        prof.trunk_size = _vec(path, "trunk: field 'size'", trunk['size'], 3, positive=True)
    if 'mass' in trunk:
        prof.trunk_mass = _num(path, "trunk: field 'mass'", trunk['mass'], positive=True)
    if 'com' in trunk:
        prof.trunk_com = _vec(path, "trunk: field 'com'", trunk['com'], 3)
    return prof


def _mjcf(path, entry):
    """The ``mjcf`` field: where the robot's own model is (checked for form only; the sim
    layer finds the file)."""
    if entry is None:
        return None
    _mapping(path, "field 'mjcf'", entry, MJCF_FIELDS)
    if ('path' in entry) == ('file' in entry) or ('package' in entry) != ('file' in entry):
        _fail(path, "field 'mjcf'", f'needs either path, or package and file, got {entry!r}')
    for key, value in entry.items():
        if not isinstance(value, str) or not value:
            _fail(path, f'mjcf: field {key!r}', f'must be a non-empty text, got {value!r}')
    out = dict(entry)
    if 'path' in out and not Path(out['path']).is_absolute():
        out['path'] = str(Path(path).parent / out['path'])
    return out


def profiles_dir():
    """``config/robots`` of this package: the source tree's, else the installed share."""
    try:
        return config_path('robots', kind='dir')
    except CpgError as exc:
        raise ProfileError(str(exc)) from None


def available():
    """Names of the package's robot profiles."""
    return sorted(p.stem for p in profiles_dir().glob('*.yaml'))


def load_profile(name_or_path, legs=None):
    """A profile by name (``unitree_go2``: the package's ``config/robots/unitree_go2.yaml``)
    or by file path, validated. A many-legged body (a profile with ``segments``) is
    generated for ``legs`` legs, or for the count its name ends in: ``millipede_40`` is
    ``millipede.yaml`` with 40 legs (20 pairs)."""
    text = str(name_or_path)
    if text.endswith(('.yaml', '.yml')) or '/' in text:
        path = text
    else:
        path = str(profiles_dir() / f'{text}.yaml')
        base, count = segments_mod.split_name(text)
        if not Path(path).is_file() and count is not None and legs is None:
            based = profiles_dir() / f'{base}.yaml'
            if based.is_file():
                path, legs = str(based), count
        if not Path(path).is_file():
            raise ProfileError(f'{path}: no robot profile {text!r} (available: '
                               f'{", ".join(available())}; a body with segments as '
                               '<name>_<legs>)')
    pairs = None
    if legs is not None:
        if isinstance(legs, bool) or not isinstance(legs, int) or legs < 2 or legs % 2:
            raise ProfileError(f'{path}: legs: must be an even whole number >= 2, got '
                               f'{legs!r}')
        pairs = legs // 2
    data = read_yaml(path, ProfileError)
    return parse_profile(data, path, pairs)
