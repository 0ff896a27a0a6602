"""The robot's body: its legs (cells, joints, kinematics), trunk, masses and stance.

The legs come in cell order (pair 1 rearmost, the left leg of a pair first, i.e. the odd
cell), each with its joints in chain order by the robot's names, each joint's sign and
zero against the kinematic convention (``q_robot = sign * q_kin + zero``) and its limits;
the leg kinematics (``leg_kind`` and dimensions, a leg may override any); the trunk and
link masses of the generated model (or the robot's own model, ``mjcf``); the stance. The
tables below are the fields of each part of the document (``body/robot_profile.py`` has
the whole format).
"""

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional, Tuple

import numpy as np

from cpg_ros.body import schema
from cpg_ros.body.kinematics import InsectLeg, MammalLeg, YawPitchLeg
from cpg_ros.body.schema import Field
from cpg_ros.model.legs import MAX_LEGS, MIN_LEGS

DIMENSIONS = {'mammal': ('thigh', 'calf'), 'insect': ('coxa', 'femur', 'tibia'),
              'yaw_pitch': ('coxa', 'tibia')}
JOINTS = {'mammal': 3, 'insect': 3, 'yaw_pitch': 2}     # joints a leg of each kind has

JOINT_FIELDS = (
    Field('sign', 'choice', 'the robot\'s angle against the kinematic one', required=True,
          choices=(1, -1)),
    Field('zero', 'number', 'rad, the robot\'s angle at kinematic 0', required=True),
    Field('range', 'range', 'rad, the joint\'s lower and upper limit', required=True),
)
TRUNK_FIELDS = (
    Field('size', 'vector', 'm, the generated model\'s trunk box', size=3, positive=True,
          default=(0.3, 0.1, 0.1)),
    Field('mass', 'number', 'kg (used where the profile gives no total mass)',
          positive=True, default=5.0),
    Field('com', 'vector', 'm, the trunk\'s centre of mass', size=3,
          default=(0.0, 0.0, 0.0)),
)
LINK_FIELDS = tuple(Field(k, 'number', 'kg, per leg, for the generated model', positive=True)
                    for k in ('hip', 'thigh', 'calf', 'foot', 'coxa', 'femur', 'tibia'))
# the link masses (kg) of a leg whose profile gives none: a Go2-class leg (its public model's),
# a small insect's and a yaw-pitch leg's
DEFAULT_LINKS = {'mammal': {'hip': 0.678, 'thigh': 1.152, 'calf': 0.154, 'foot': 0.04},
                 'insect': {'coxa': 0.05, 'femur': 0.08, 'tibia': 0.04, 'foot': 0.01},
                 'yaw_pitch': {'coxa': 0.05, 'tibia': 0.05, 'foot': 0.01}}
# where a mammal leg's links have their centres of mass, as a share of the link from its
# joint (the hip link's along the hip pitch joint's lateral offset): the generated model's,
# close to the Go2's public model (thigh 0.0327 m of 0.213 below the hip pitch axis, calf
# 0.141 of 0.213 below the knee: the knee motor sits at the hip)
LINK_COM = {'hip': 0.3, 'thigh': 0.15, 'calf': 0.55}
THIGH_ROD = 0.6       # the thigh's own inertia: a rod of this share of its length
MJCF_FIELDS = (
    Field('package', 'text', 'a Python package holding the model (located, not imported)'),
    Field('file', 'text', 'the model\'s path inside that package'),
    Field('path', 'text', 'or the model file, relative to the profile\'s folder'),
    Field('trunk', 'text', 'the trunk\'s body in that model'),
)


def _dimension(key):
    if key == 'coxa':        # may be 0: the femur's joint on the coxa's
        return Field(key, 'number', 'm', lo=0.0)
    return Field(key, 'number', 'm', positive=True)


def kinematics_fields(kind):
    return tuple(_dimension(k) for k in DIMENSIONS[kind]) + (
        Field('foot_radius', 'number', 'm, the foot sphere', lo=0.0, default=0.0),
        Field('knee', 'choice', 'the sign of the bent knee\'s angle', choices=(1, -1),
              default=-1))


def leg_fields(kind):
    origin = ('hip', 'the abduction joint on the body') if kind == 'mammal' else (
        'mount', 'the coxa joint on the body')
    turn = (Field('lateral', 'number', 'm, the hip pitch joint this far out (+ left)',
                  default=0.0) if kind == 'mammal' else
            Field('mount_yaw', 'number', 'rad, the leg\'s direction at coxa 0', default=0.0))
    return (Field('name', 'name', 'the leg\'s name', required=True),
            Field('joints', 'raw', 'its joints in chain order', required=True),
            Field('foot', 'vector', 'm, the stance foot (x, y) in the body frame', size=2),
            Field('foot_geom', 'text', 'the foot\'s geom in an external model'),
            Field(origin[0], 'vector', f'm, {origin[1]}', required=True, size=3),
            turn) + tuple(_dimension(k) for k in DIMENSIONS[kind])


def stance_fields(kind):
    return (Field('body_height', 'number', 'm, the trunk origin above the ground',
                  required=True, positive=True),
            Field('foot_offset', 'vector', 'm, the feet (forward, outward) from their '
                  'stance point', size=2, default=(0.0, 0.0)),
            Field('pose', 'vector', 'rad, the robot\'s standing joint angles (for reference)',
                  size=JOINTS[kind]),
            Field('reach_out', 'number', 'm, mount to stance foot, horizontal (insect, '
                  'yaw_pitch)', positive=True))


@dataclass(frozen=True)
class JointSpec:
    name: str
    sign: float
    zero: float
    lower: float
    upper: float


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
class Trunk:
    size: Tuple[float, float, float]      # m, the generated model's box
    mass: float                           # kg
    com: Tuple[float, float, float]       # m


@dataclass(frozen=True)
class Stance:
    body_height: float                    # m, trunk origin above the ground
    foot_offset: Tuple[float, float]      # m, forward, outward
    reach_out: float                      # m (insect, yaw_pitch; 0 for a mammal)
    pose: Optional[tuple] = None          # rad, for reference


@dataclass(frozen=True)
class BodyGeometry:
    leg_kind: str
    legs: Tuple[LegSpec, ...]
    foot_radius: float
    knee: float
    stance: Stance
    mass: float                           # kg, the whole robot (0: not given)
    body_length: float                    # m, the unit of "body lengths a stride"
    trunk: Trunk
    link_masses: dict                     # kg per leg, the links given
    segments: Optional[object] = None     # segments.Segments of a generated many-legged body
    mjcf: Optional[dict] = None           # an external model: {package, file} or {path}

    @property
    def n_legs(self):
        return len(self.legs)

    @property
    def n_joints(self):
        """Joints a leg has (3; 2 for the yaw-pitch leg)."""
        return JOINTS[self.leg_kind]

    def leg_names(self):
        return [leg.name for leg in self.legs]

    def leg_link_masses(self):
        """kg per link of a leg: the profile's ``link_masses`` over ``DEFAULT_LINKS``."""
        masses = dict(DEFAULT_LINKS[self.leg_kind])
        masses.update(self.link_masses)
        return masses

    def robot_mass(self):
        """kg, the whole robot: ``mass``, or (not given, or less than the legs) the trunk's
        and the legs' (the generated model's total)."""
        legs = self.n_legs * sum(self.leg_link_masses().values())
        return self.mass if self.mass > legs else self.trunk.mass + legs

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

    def stance_feet(self, shape=None):
        """Stance foot centres (legs, 3) in the body frame for a gait shape (None: the
        stance alone): at the body height below the body, ``foot_offset`` (plus the
        shape's ``stance_width`` outward and ``foot_forward``) from under the hip pitch
        joint (mammal) or ``reach_out`` out along the mount direction (insect, yaw-pitch),
        unless a leg gives its ``foot``; at the foot radius above the ground."""
        st = self.stance
        height, width, forward = st.body_height, 0.0, 0.0
        if shape is not None:
            if shape.body_height is not None:
                height = shape.body_height
            width, forward = shape.stance_width, shape.foot_forward
        out = np.empty((self.n_legs, 3))
        for i, leg in enumerate(self.legs):
            side = 1.0 if leg.left else -1.0
            if leg.foot is not None:
                x, y = leg.foot
            elif self.leg_kind == 'mammal':
                x = leg.origin[0] + st.foot_offset[0]
                y = leg.origin[1] + leg.lateral + side * st.foot_offset[1]
            else:
                x = leg.origin[0] + st.reach_out * math.cos(leg.mount_yaw)
                y = leg.origin[1] + st.reach_out * math.sin(leg.mount_yaw)
                x += st.foot_offset[0]
                y += side * st.foot_offset[1]
            out[i] = (x + forward, y + side * width, -height + self.foot_radius)
        return out

    def stance_pose(self, shape=None):
        """The robot's joint angles (legs, joints) holding ``stance_feet(shape)``."""
        q, _ = self.kinematics().ik(self.stance_feet(shape))
        return np.clip(self.to_robot(q), self.lower, self.upper)


# -- loading ---------------------------------------------------------------------------


def parse_legs(path, entries, kind, kinematics, chain, joint_table):
    """The legs (``LegSpec``) of the profile's ``legs`` list, and every joint's values
    (legs, joints) of ``joint_table``: a leg's joint entry over its chain index's
    ``chain`` values (the validated ``joint_defaults``)."""
    n_joints = JOINTS[kind]
    if not isinstance(entries, list) or len(entries) % 2 or not (
            MIN_LEGS <= len(entries) <= MAX_LEGS):
        schema.fail(path, "field 'legs'", f'must list an even number ({MIN_LEGS}..{MAX_LEGS}) '
                    f'of legs, got {entries!r}')
    table = leg_fields(kind)
    origin_key, turn_key = ('hip', 'lateral') if kind == 'mammal' else ('mount', 'mount_yaw')
    named_joint = (Field('name', 'name', 'the joint\'s name', required=True),) + joint_table
    legs, values, seen_legs, seen_joints = [], [], set(), set()
    for i, entry in enumerate(entries):
        schema.require(path, f'legs[{i}]', entry, table)
        name = schema.check(path, f"legs[{i}]: field 'name'", table[0], entry['name'])
        if name in seen_legs:
            schema.fail(path, f"legs[{i}]: field 'name'", f'leg {name!r} appears twice')
        seen_legs.add(name)
        where = f'legs[{i}] ({name})'
        v = schema.validate(path, f'legs[{i}]', entry, table, where)
        joints = v['joints']
        if not isinstance(joints, list) or len(joints) != n_joints:
            schema.fail(path, f"{where}: field 'joints'", f'must list {n_joints} joints in '
                        f'chain order, got {joints!r}')
        specs, leg_values = [], []
        for k, j in enumerate(joints):
            jwhere = f'{where}: joints[{k}]'
            jv = schema.validate(path, jwhere, {'name': j} if isinstance(j, str) else j,
                                 named_joint, jwhere, base=chain[k])
            if jv['name'] in seen_joints:
                schema.fail(path, jwhere, f'joint {jv["name"]!r} appears twice')
            seen_joints.add(jv['name'])
            specs.append(JointSpec(name=jv['name'], sign=float(jv['sign']),
                                   zero=jv['zero'], lower=jv['range'][0],
                                   upper=jv['range'][1]))
            leg_values.append(jv)
        dims = {k: kinematics[k] for k in DIMENSIONS[kind] if kinematics[k] is not None}
        dims.update(schema.given({k: v[k] for k in DIMENSIONS[kind]}))
        for key in DIMENSIONS[kind]:
            if key not in dims:
                schema.fail(path, where, f'no {key!r} length (in kinematics or the leg)')
        legs.append(LegSpec(name=name, cell=i + 1, joints=tuple(specs), origin=v[origin_key],
                            dims=dims, foot=v['foot'], foot_geom=v['foot_geom'],
                            **{turn_key: v[turn_key]}))
        values.append(leg_values)
    _check_cell_order(path, legs)
    return tuple(legs), values


def _check_cell_order(path, legs):
    """In a pair the left (odd cell) is left of the right; pairs go rear to front."""
    for k in range(0, len(legs), 2):
        left, right = legs[k], legs[k + 1]
        if not left.origin[1] > right.origin[1]:
            schema.fail(path, f"legs[{k}] ({left.name})",
                        f'the left leg of pair {k // 2 + 1} (odd cell {k + 1}) must be left '
                        f'of {right.name} (y {left.origin[1]} vs {right.origin[1]})')
        if k >= 2:
            prev = 0.5 * (legs[k - 2].origin[0] + legs[k - 1].origin[0])
            here = 0.5 * (left.origin[0] + right.origin[0])
            if here < prev:
                schema.fail(path, f"legs[{k}] ({left.name})",
                            f'pairs must go from the rear to the front (pair {k // 2 + 1} '
                            f'at x {here} is behind pair {k // 2} at x {prev})')


def parse_stance(path, entry, kind, legs, foot_radius):
    """The ``stance`` field; an insect's or yaw-pitch leg's ``reach_out`` defaults to
    coxa + femur, or the tibia's reach at the body height past the coxa."""
    v = schema.validate(path, "field 'stance'", entry, stance_fields(kind), 'stance')
    reach_out = 0.0
    if kind == 'insect':
        leg0 = legs[0]
        reach_out = v['reach_out'] or leg0.dims['coxa'] + leg0.dims['femur']
    elif kind == 'yaw_pitch':
        leg0 = legs[0]
        drop = v['body_height'] - foot_radius + leg0.origin[2]
        if drop >= leg0.dims['tibia']:
            schema.fail(path, "stance: field 'body_height'", f'{v["body_height"]!r} is beyond '
                        f'the reach of the tibia ({leg0.dims["tibia"]} m)')
        reach_out = v['reach_out'] or (leg0.dims['coxa']
                                       + math.sqrt(leg0.dims['tibia'] ** 2 - drop ** 2))
    return Stance(body_height=v['body_height'], foot_offset=v['foot_offset'],
                  reach_out=reach_out, pose=v['pose'])


def parse_mjcf(path, entry):
    """The ``mjcf`` field: where the robot's own model is (checked for form only; the sim
    layer finds the file)."""
    if entry is None:
        return None
    schema.mapping(path, "field 'mjcf'", entry, MJCF_FIELDS)
    if ('path' in entry) == ('file' in entry) or ('package' in entry) != ('file' in entry):
        schema.fail(path, "field 'mjcf'", f'needs either path, or package and file, got '
                    f'{entry!r}')
    out = schema.given(schema.validate(path, "field 'mjcf'", entry, MJCF_FIELDS, 'mjcf'))
    if 'path' in out and not Path(out['path']).is_absolute():
        out['path'] = str(Path(path).parent / out['path'])
    return out
