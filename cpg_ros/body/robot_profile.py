"""Robot profiles as data (``config/robots/<name>.yaml``), validated on load.

A ``RobotProfile`` is composed of one part per concern, each in its own module with the
table of its fields:

- ``body`` (``body/geometry.py``): which leg is which cell, each leg's joints by the
  robot's names, the kinematics, the joint conventions and limits, the trunk, the masses
  and the stance;
- ``controller`` (``body/leg_controller.py``): every joint's torque limit, recommended PD
  gains and dynamics (armature, damping, friction loss);
- ``shaping`` (``body/gait_shaping.py``): the gait shaping defaults and per gait;
- ``criteria`` (``body/sim_criteria.py``): when a simulated run has fallen or is accepted;
- ``feedback`` (``body/feedback/gains.py``): the closed loop's gains (its defaults, with
  the profile's ``feedback:`` section over them).

``body/schema.py`` validates every field; each error message names the file, the field and
the value.

File format (see ``config/robots/unitree_go2.yaml``)::

    name: <text>                      mass: <kg>          body_length: <m, hip to hip>
    trunk: {size: [x, y, z], mass: <kg>, com: [x, y, z]}  (for the generated model)
    leg_kind: mammal | insect | yaw_pitch
    kinematics: {<dimension>: <m>, ..., foot_radius: <m>, knee: 1 | -1}
        mammal: thigh, calf;  insect: coxa, femur, tibia;  yaw_pitch: coxa, tibia
    link_masses: {<link>: <kg>, ...}  (optional, for the generated model)
    joint_dynamics: {armature: <kg m^2>, damping: <N m s/rad>, friction_loss: <N m>}
                                      (optional: every joint's, for the generated model)
    joint_defaults: [<joint>, ...]    (chain order: 3 joints, 2 for yaw_pitch)
        <joint>: {sign: 1 | -1, zero: <rad>, range: [lo, hi], torque: <N m>,
                  kp: <N m/rad>, kd: <N m s/rad>}, optionally any joint_dynamics field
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
    fall_height: <m>                  fall_tilt: <deg, default 60>
    accept_height: <m>                accept_tilt: <deg>   (optional; the fall limits)
    shaping: <gait shape>             (defaults for every gait)
    gaits: {<gait name>: <gait shape>, ...}   (overrides per gait of the library)
    feedback: {<gain>: <number>, ...}  (optional: the closed loop's gains, body/feedback)
        <gait shape>: {duty: 0.05..0.95, step_length: <m a stride>, swing_height: <m>,
                       swing_apex: 0.1..0.9 (share of the swing at the highest point),
                       reach: [<m>, <m>] (largest foot excursion, x and y),
                       max_yaw_step: <rad a stride>, body_height: <m>,
                       body_pitch: <rad, + nose down: the ground the feet are drawn on,
                                    seen from the body, rises toward the front>,
                       stance_width: <m outward>, foot_forward: <m>}
"""

from dataclasses import dataclass
from pathlib import Path

from cpg_ros.body import geometry, schema
from cpg_ros.body import segments as segments_mod
from cpg_ros.body.feedback.gains import FEEDBACK_FIELDS, Gains, parse_gains
from cpg_ros.body.gait_shaping import Shaping, parse_shaping
from cpg_ros.body.geometry import BodyGeometry, Trunk
from cpg_ros.body.leg_controller import (DRIVE_FIELDS, DYNAMICS_FIELDS, LegController,
                                         dynamics_stated)
from cpg_ros.body.schema import Field, ProfileError
from cpg_ros.body.sim_criteria import CRITERIA_FIELDS, SimCriteria, parse_criteria
from cpg_ros.errors import CpgError
from cpg_ros.share import config_path, read_yaml

TOP_FIELDS = (
    Field('name', 'name', 'the robot\'s name', required=True),
    Field('description', 'text', 'one line', default=''),
    Field('mass', 'number', 'kg, the whole robot (the generated model\'s trunk takes what '
          'the legs leave)', positive=True, default=0.0),
    Field('body_length', 'number', 'm, hip to hip: the unit of "body lengths a stride"',
          required=True, positive=True),
    Field('trunk', 'section', 'the generated model\'s trunk', fields=geometry.TRUNK_FIELDS),
    Field('leg_kind', 'choice', 'the legs\' kinematics', required=True,
          choices=tuple(geometry.DIMENSIONS)),
    Field('kinematics', 'raw', 'every leg\'s dimensions (a leg may override)',
          required=True),
    Field('link_masses', 'section', 'kg per leg', fields=geometry.LINK_FIELDS),
    Field('joint_dynamics', 'section', 'every joint\'s dynamics', fields=DYNAMICS_FIELDS),
    Field('joint_defaults', 'raw', 'per chain index: the joints\' fields', required=True),
    Field('legs', 'raw', 'in cell order', required=True),
    Field('stance', 'raw', 'how the robot stands', required=True),
    Field('shaping', 'raw', 'the gait shape of every gait'),
    Field('gaits', 'raw', 'gait shapes per gait'),
    Field('segments', 'raw', 'a many-legged body (body/segments.py)'),
    Field('mjcf', 'raw', 'the robot\'s own model'),
    Field('feedback', 'section', 'the closed loop\'s gains (body/feedback/gains.py)',
          fields=FEEDBACK_FIELDS),
) + CRITERIA_FIELDS


@dataclass(frozen=True)
class RobotProfile:
    name: str
    path: str
    description: str
    body: BodyGeometry
    controller: LegController
    shaping: Shaping
    criteria: SimCriteria
    feedback: Gains = Gains()


def _chain(path, entries, n_joints, dynamics):
    """The validated ``joint_defaults``: every field of a joint, per chain index."""
    if not isinstance(entries, list) or len(entries) != n_joints:
        schema.fail(path, "field 'joint_defaults'", f'must list {n_joints} joints (chain '
                    f'order), got {entries!r}')
    table = geometry.JOINT_FIELDS + DRIVE_FIELDS
    out = []
    for i, entry in enumerate(entries):
        where = f'joint_defaults[{i}]'
        schema.require(path, where, entry, table)
        out.append(schema.validate(path, where, entry, table, where, base=dynamics))
    return out


def parse_profile(data, path='<data>', pairs=None):
    """Validate the parsed YAML document ``data`` and build a ``RobotProfile``. A
    many-legged body (``segments``) gets its legs generated, ``pairs`` of them if given."""
    path = str(path)
    schema.mapping(path, 'top level', data, TOP_FIELDS)
    seg = None
    if 'segments' in data:
        data, seg = segments_mod.expand(data, path, pairs)
    elif pairs is not None:
        schema.fail(path, 'top level', f'has no \'segments\' to generate {2 * pairs} legs '
                    'from')
    schema.require(path, 'top level', data, TOP_FIELDS)
    top = schema.validate(path, 'top level', data, TOP_FIELDS)
    kind = top['leg_kind']
    kin = schema.validate(path, "field 'kinematics'", top['kinematics'],
                          geometry.kinematics_fields(kind), 'kinematics')
    chain = _chain(path, top['joint_defaults'], geometry.JOINTS[kind], top['joint_dynamics'])
    legs, joints = geometry.parse_legs(path, top['legs'], kind, kin, chain,
                                       geometry.JOINT_FIELDS + DRIVE_FIELDS)
    stance = geometry.parse_stance(path, top['stance'], kind, legs, kin['foot_radius'])
    body = BodyGeometry(
        leg_kind=kind, legs=legs, foot_radius=kin['foot_radius'], knee=float(kin['knee']),
        stance=stance, mass=top['mass'], body_length=top['body_length'],
        trunk=Trunk(**top['trunk']), link_masses=schema.given(top['link_masses']),
        segments=seg, mjcf=geometry.parse_mjcf(path, top['mjcf']))
    criteria = parse_criteria(path, {f.name: top[f.name] for f in CRITERIA_FIELDS},
                              stance.body_height)
    return RobotProfile(name=top['name'], path=path, description=top['description'],
                        body=body,
                        controller=LegController.from_values(joints, dynamics_stated(data)),
                        shaping=parse_shaping(path, top['shaping'], top['gaits']),
                        criteria=criteria,
                        feedback=parse_gains(path, top['feedback']))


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
