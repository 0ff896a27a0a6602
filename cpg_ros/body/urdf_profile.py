"""A robot profile from the robot's URDF (its description package's file, or the
``robot_description`` that robot_state_publisher serves), plus a small overlay.

``profile_document(urdf_text, overlay)`` gives the profile's YAML document (the mapping
``robot_profile.parse_profile`` validates) and a note per field of where it came from;
``profile_from_urdf`` the validated ``RobotProfile``, ``generate`` all three;
``profile_yaml`` the file text, each field under a comment naming its source. No ROS: a
node hands in the text of its ``robot_description`` parameter or topic.

From the URDF (``urdf_tree``): the legs (the chains of movable joints from the trunk to the
leaf links), their names (the joints' common prefix), the leg kind (three joints: the first
turning about x, a mammal leg; about z, an insect leg; two joints: yaw-pitch), the cell order
(pairs from the rear, the left leg first), every joint's name, range and torque (``effort``),
its damping and friction loss where the joint has ``<dynamics>``,
its sign and zero against ``body.kinematics`` (``q_robot = sign * q_kin + zero``: the sign
is the URDF axis against the kinematic axis, the zero the kinematic angle the URDF's zero
pose has, negated), the hips or mounts, the link lengths from the joint origins (thigh and
calf; coxa, femur and tibia), the foot radius (a sphere collision on the foot), the knee's
bend direction (the side of 0 the last joint's range lies on), the masses (per link, mean
over the legs; the trunk's; the total) with the trunk's centre of mass and collision box,
and the body length (hip to hip along x). The profile is checked against the URDF: at
random joint angles within the limits, the kinematics must put every foot where the URDF's
chain does (within ``FIT_TOL``), else the leg is refused (an offset the leg model lacks).

What a URDF cannot know comes from the overlay (a YAML mapping, every field optional) or a
stated default:

    name, description           (default: the URDF's robot name)
    leg_kind                    (default: from the axes; checked against them)
    ignore: [<joint>, ...]      chains from the trunk that are no legs (a head, a tail)
    kinematics: {knee: 1 | -1, foot_radius: <m>}
    gains: {kp: <N m/rad> | [per chain joint], kd: ...}
                                (default: kp = torque / KP_ERROR, kd = KD_TIME * kp)
    stance: {pose: [<rad> per chain joint], body_height, foot_offset, reach_out}
                                (default body height: HEIGHT_SHARE of the leg; with a pose
                                 and no body height: where the pose puts the feet)
    fall_height                 (default: FALL_SHARE of the body height)
    shaping, gaits              (as in a profile; default shaping: SHAPE_SHARE of the leg)
"""

import math
import re
import textwrap
from collections import Counter

import numpy as np
import yaml

from cpg_ros.body import urdf_tree
from cpg_ros.body.kinematics import InsectLeg, MammalLeg, YawPitchLeg
from cpg_ros.body.robot_profile import parse_profile
from cpg_ros.body.schema import ProfileError
from cpg_ros.body.urdf_tree import UrdfError
from cpg_ros.share import read_yaml

OVERLAY_FIELDS = ('name', 'description', 'leg_kind', 'ignore', 'kinematics', 'gains',
                  'stance', 'fall_height', 'shaping', 'gaits')
AXIS_TOL = 0.01       # sine of the largest angle between a joint axis and the model's
FIT_TOL = 1e-3        # m: the kinematics' feet against the URDF's, at random angles
KP_ERROR = 0.25       # rad: the default kp reaches the torque limit at this error
KD_TIME = 0.02        # s: the default kd over kp (the project's robots: 2 / 100)
# the default stance height, a share of: the straight leg (mammal: thigh + calf), the
# tibia (insect: the femur about level), the tibia (yaw-pitch); the Go2 stands at 0.66 of
# its leg, the project's hexapod at 0.75 of its tibia
HEIGHT_SHARE = {'mammal': 0.65, 'insect': 0.75, 'yaw_pitch': 0.5}
FALL_SHARE = 0.4      # of the body height (the Go2's profile 0.43, the hexapod's 0.42)
# default shaping per metre of leg (thigh + calf, femur + tibia, tibia)
SHAPE_SHARE = {'step_length': 0.6, 'swing_height': 0.2, 'reach': (0.33, 0.2)}
X, Z = np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0])
# the profile format's dimensions and link names of each leg kind, chain order
DIMENSIONS = {'mammal': ('thigh', 'calf'), 'insect': ('coxa', 'femur', 'tibia'),
              'yaw_pitch': ('coxa', 'tibia')}
LINKS = {'mammal': ('hip', 'thigh', 'calf'), 'insect': ('coxa', 'femur', 'tibia'),
         'yaw_pitch': ('coxa', 'tibia')}
NAME_RE = re.compile(r'^[A-Za-z_][A-Za-z0-9_]*$')      # a profile's names


def _r(value, digits=6):
    """A number for the file: rounded, -0.0 as 0.0."""
    return float(round(float(value), digits)) + 0.0


def _vec(values, digits=6):
    return [_r(v, digits) for v in values]


def _wrap(a):
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def _sign(dot):
    return 1 if dot >= 0.0 else -1


class _Fit:
    """One leg of the URDF against the leg model of a kind: origin, offsets, dimensions,
    and each joint's sign and zero."""

    def __init__(self, leg, kind, source):
        self.leg, self.kind, self.source = leg, kind, source
        self.extra, self.dims = {}, {}
        self.signs, self.q_zero = [], []       # q_zero: the kinematic angles at URDF zero
        getattr(self, f'_{kind}')()

    def fail(self, joint, msg):
        raise UrdfError(f'{self.source}: joint {joint.name!r}: {msg}')

    def along(self, joint, ref, what):
        """The sign of ``joint``'s axis along ``ref``; refused if not along it."""
        c = float(joint.axis @ ref)
        if math.sqrt(max(0.0, 1.0 - c * c)) > AXIS_TOL:
            self.fail(joint, f'its axis {_vec(joint.axis, 4)} (trunk frame, zero pose) is not '
                      f'along {what} as a {self.kind} leg has it')
        return _sign(c)

    def _mammal(self):
        j0, j1, j2 = self.leg.joints
        s0 = self.along(j0, X, '+-x (abduction)')
        a1 = j1.axis
        if abs(float(a1 @ X)) > AXIS_TOL:
            self.fail(j1, f'its axis {_vec(a1, 4)} is not across the abduction axis (x)')
        s1 = 1 if abs(math.atan2(a1[2], a1[1])) <= 0.5 * math.pi else -1
        q0 = math.atan2(s1 * a1[2], s1 * a1[1])     # abduction at the URDF's zero pose
        s2 = self.along(j2, s1 * a1, f'the hip pitch axis of {j1.name!r}')
        c, s = math.cos(q0), math.sin(q0)
        back = np.array([[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]])    # Rx(-q0)
        p0 = j0.position
        p1, p2, pf = (back @ (p - p0) for p in (j1.position, j2.position, self.leg.foot))
        thigh, calf = p2 - p1, pf - p2
        q1 = math.atan2(-thigh[0], -thigh[2])
        q2 = _wrap(math.atan2(-calf[0], -calf[2]) - q1)
        self.origin = p0 + np.array([p1[0], 0.0, 0.0])   # the pitch joint's x, on the x axis
        self.extra = {'lateral': _r(pf[1])}
        self.dims = {'thigh': math.hypot(thigh[0], thigh[2]),
                     'calf': math.hypot(calf[0], calf[2])}
        self.signs, self.q_zero = [s0, s1, s2], [q0, q1, q2]

    def _yawed(self, pitch):
        """Insect and yaw-pitch legs: the yaw joint, the leg's direction and its plane."""
        j0 = self.leg.joints[0]
        s0 = self.along(j0, Z, '+-z (coxa yaw)')
        a1 = pitch.axis
        if abs(float(a1 @ Z)) > AXIS_TOL:
            self.fail(pitch, f'its axis {_vec(a1, 4)} is not horizontal (a pitch joint)')
        u = np.array([-a1[1], a1[0], 0.0])
        u /= np.linalg.norm(u)
        out = self.leg.foot - j0.position + sum(j.position - j0.position
                                                for j in self.leg.joints[1:])
        if float(u @ out) < 0.0:         # the leg's direction: the way it reaches out
            u = -u
        n = np.cross(u, Z)               # the model's pitch axis (positive raises the link)
        self.origin = np.array([j0.position[0], j0.position[1], pitch.position[2]])
        self.extra = {'mount_yaw': _r(math.atan2(u[1], u[0]))}
        return s0, u, n

    def _planar(self, a, b, u, q_before=0.0):
        """A link from ``a`` to ``b`` in the leg plane: its length and its angle (raised
        positive) relative to the link before."""
        v = b - a
        return math.hypot(float(v @ u), v[2]), _wrap(math.atan2(v[2], float(v @ u)) - q_before)

    def _insect(self):
        j0, j1, j2 = self.leg.joints
        s0, u, n = self._yawed(j1)
        femur, q1 = self._planar(j1.position, j2.position, u)
        tibia, q2 = self._planar(j2.position, self.leg.foot, u, q1)
        self.dims = {'coxa': float((j1.position - j0.position) @ u), 'femur': femur,
                     'tibia': tibia}
        self.signs = [s0, self.along(j1, n, 'the leg plane\'s normal'),
                      self.along(j2, n, 'the leg plane\'s normal')]
        self.q_zero = [0.0, q1, q2]

    def _yaw_pitch(self):
        j0, j1 = self.leg.joints
        s0, u, n = self._yawed(j1)
        tibia, q1 = self._planar(j1.position, self.leg.foot, u)
        self.dims = {'coxa': float((j1.position - j0.position) @ u), 'tibia': tibia}
        self.signs = [s0, self.along(j1, n, 'the leg plane\'s normal')]
        self.q_zero = [0.0, q1]

    def joints(self):
        """Each joint's profile fields: sign, zero, range, torque, and the damping and
        friction loss its ``<dynamics>`` gives."""
        out = []
        for j, s, q in zip(self.leg.joints, self.signs, self.q_zero):
            entry = {'sign': s, 'zero': _r(-s * q), 'range': _vec((j.lower, j.upper)),
                     'torque': _r(j.effort)}
            for key, value in (('damping', j.damping), ('friction_loss', j.friction)):
                if value is not None:
                    entry[key] = _r(value)
            out.append(entry)
        return out


def _kind(tree, forced, source):
    """The legs' kind: the overlay's, else from the first leg's joint count and axis."""
    counts = {len(leg.joints) for leg in tree.legs}
    for leg in tree.legs:
        n = len(leg.joints)
        if n not in (2, 3):
            raise UrdfError(f'{source}: the leg of joint {leg.joints[0].name!r} (foot '
                            f'{leg.foot_link!r}) has {n} joints; a leg has 3 (mammal, insect) '
                            'or 2 (yaw_pitch) (chains that are no legs: the overlay\'s '
                            '\'ignore\')')
    if len(counts) > 1:
        a, b = (next(leg for leg in tree.legs if len(leg.joints) == k) for k in sorted(counts))
        raise UrdfError(f'{source}: the legs differ: joint {a.joints[0].name!r} starts '
                        f'{len(a.joints)} joints, {b.joints[0].name!r} {len(b.joints)}')
    n = counts.pop()
    if forced is not None:
        if forced not in DIMENSIONS:
            raise ProfileError(f'overlay: leg_kind: must be one of {", ".join(DIMENSIONS)}, '
                               f'got {forced!r}')
        if (n == 2) != (forced == 'yaw_pitch'):
            raise UrdfError(f'{source}: the legs have {n} joints, a {forced} leg '
                            f'{2 if forced == "yaw_pitch" else 3}')
        return forced
    if n == 2:
        return 'yaw_pitch'
    a0 = tree.legs[0].joints[0].axis
    return 'mammal' if abs(a0[0]) >= abs(a0[2]) else 'insect'


def _names(tree):
    """Leg names: the joints' common prefix, else the foot link's, else leg_<k>."""
    def prefix(leg):
        words = [j.name for j in leg.joints]
        k = 0
        while k < min(map(len, words)) and len({w[k] for w in words}) == 1:
            k += 1
        return words[0][:k].rstrip('_-./ ')

    def foot(leg):
        name = leg.foot_link
        for end in ('_foot', 'foot', '_link'):
            if name.endswith(end) and len(name) > len(end):
                name = name[:-len(end)]
        return name

    n = len(tree.legs)
    for rule in (prefix, foot):
        names = [rule(leg) for leg in tree.legs]
        if len(set(names)) == n and all(NAME_RE.match(s) for s in names):
            return names
    return [f'leg_{k + 1}' for k in range(n)]


def _cell_order(fits, names, source):
    """The legs in cell order: pairs from the rear, the left leg of a pair first."""
    left = [k for k, f in enumerate(fits) if f.origin[1] > 1e-6]
    right = [k for k, f in enumerate(fits) if f.origin[1] < -1e-6]
    middle = [k for k in range(len(fits)) if k not in left and k not in right]
    if middle:
        raise UrdfError(f'{source}: leg {names[middle[0]]!r} is on the body\'s midline (y 0): '
                        'a leg must be on the left or the right')
    if len(left) != len(right):
        raise UrdfError(f'{source}: the legs are not in left-right pairs ({len(left)} left: '
                        f'{", ".join(names[k] for k in left)}; {len(right)} right: '
                        f'{", ".join(names[k] for k in right)})')
    left.sort(key=lambda k: fits[k].origin[0])
    right.sort(key=lambda k: fits[k].origin[0])
    return [k for pair in zip(left, right) for k in pair]


def _mode(values):
    return Counter(map(repr, values)).most_common(1)[0][0]


def _joints_and_legs(fits, names, order, kind, gains):
    """``joint_defaults`` (the most common value of each field per chain joint) and the
    ``legs`` entries (each with what differs from the defaults)."""
    per_leg = [fits[k].joints() for k in order]
    for leg_joints in per_leg:
        for i, entry in enumerate(leg_joints):
            for key in ('kp', 'kd'):
                given = gains.get(key)
                if isinstance(given, (list, tuple)):
                    given = given[i]
                if given is None:
                    given = (entry['torque'] / KP_ERROR if key == 'kp' else
                             KD_TIME * entry['kp'])
                entry[key] = _r(given, 3)
    defaults = []
    for i in range(len(per_leg[0])):
        column = [leg_joints[i] for leg_joints in per_leg]
        keys = list(dict.fromkeys(k for e in column for k in e))
        defaults.append({key: next(e.get(key) for e in column if repr(e.get(key)) == _mode(
            [e.get(key) for e in column])) for key in keys})
        defaults[-1] = {k: v for k, v in defaults[-1].items() if v is not None}
    legs, common = [], {}
    dims = DIMENSIONS[kind]
    for key in dims:
        common[key] = next(_r(fits[k].dims[key]) for k in order
                           if repr(_r(fits[k].dims[key])) == _mode(
                               [_r(fits[m].dims[key]) for m in order]))
    origin_key = 'hip' if kind == 'mammal' else 'mount'
    for k, leg_joints in zip(order, per_leg):
        entry = {'name': names[k], origin_key: _vec(fits[k].origin)}
        entry.update(fits[k].extra)
        entry.update({d: _r(fits[k].dims[d]) for d in dims if _r(fits[k].dims[d]) != common[d]})
        joints = []
        for i, (j, spec) in enumerate(zip(fits[k].leg.joints, leg_joints)):
            diff = {key: v for key, v in spec.items() if v != defaults[i].get(key)}
            joints.append(dict(name=j.name, **diff) if diff else j.name)
        entry['joints'] = joints
        legs.append(entry)
    return defaults, legs, common


def _knee(defaults, kind):
    """The side of 0 the last joint's range lies on, in the kinematic convention."""
    last = defaults[-1]
    lo, hi = sorted((v - last['zero']) / last['sign'] for v in last['range'])
    if kind == 'yaw_pitch':
        return -1
    return -1 if -lo >= hi else 1


def _link_masses(tree, order, kind):
    out = {}
    for i, name in enumerate(LINKS[kind]):
        m = float(np.mean([tree.legs[k].masses[i] for k in order]))
        if m > 0.0:
            out[name] = _r(m)
    foot = float(np.mean([tree.legs[k].foot_mass for k in order]))
    if foot > 0.0:
        out['foot'] = _r(foot)
    return out


def _check_overlay(overlay, where):
    if overlay is None:
        return {}
    if not isinstance(overlay, dict):
        raise ProfileError(f'{where}: must be a mapping of profile fields, got {overlay!r}')
    for key in overlay:
        if key not in OVERLAY_FIELDS:
            raise ProfileError(f'{where}: unknown field {key!r} (known: '
                               f'{", ".join(OVERLAY_FIELDS)})')
    ignore = overlay.get('ignore', [])
    if not isinstance(ignore, list) or not all(isinstance(n, str) for n in ignore):
        raise ProfileError(f"{where}: field 'ignore': must list joint names, got {ignore!r}")
    for key in ('kinematics', 'gains', 'stance', 'shaping', 'gaits'):
        if key in overlay and not isinstance(overlay[key], dict):
            raise ProfileError(f'{where}: field {key!r}: must be a mapping, got '
                               f'{overlay[key]!r}')
    for key in overlay.get('kinematics', {}):
        if key not in ('knee', 'foot_radius'):
            raise ProfileError(f'{where}: kinematics: field {key!r}: the URDF gives it (the '
                               'overlay may set knee and foot_radius)')
    for key, value in overlay.get('gains', {}).items():
        if key not in ('kp', 'kd'):
            raise ProfileError(f'{where}: gains: unknown field {key!r} (known: kp, kd)')
        if isinstance(value, bool) or not isinstance(value, (int, float, list)):
            raise ProfileError(f'{where}: gains: field {key!r}: must be a number or a list '
                               f'of one per chain joint, got {value!r}')
    return overlay


def read_overlay(path):
    """The overlay file ``path``: a YAML mapping (see the module docstring), checked."""
    return _check_overlay(read_yaml(path, ProfileError) or {}, str(path))


def _leg_length(common, kind):
    """The leg below its pitch joint, straight: thigh + calf, femur + tibia, tibia."""
    return sum(common[k] for k in DIMENSIONS[kind][-2:]) if kind != 'yaw_pitch' else \
        common['tibia']


HEIGHT_BASE = {'mammal': ('thigh', 'calf'), 'insect': ('tibia',), 'yaw_pitch': ('tibia',)}


def _model(doc):
    """The document's legs as ``body.kinematics`` has them (the defaults filled in): the
    leg model, and the joints' sign, zero, lower and upper limits (legs, joints)."""
    kind, kin = doc['leg_kind'], doc['kinematics']
    fields = []
    for entry in doc['legs']:
        row = []
        for i, j in enumerate(entry['joints']):
            f = dict(doc['joint_defaults'][i])
            f.update({k: v for k, v in j.items() if k != 'name'} if isinstance(j, dict) else {})
            row.append([f['sign'], f['zero']] + list(f['range']))
        fields.append(row)
    sign, zero, lower, upper = np.moveaxis(np.array(fields, dtype=float), -1, 0)
    dims = {k: [entry.get(k, kin.get(k)) for entry in doc['legs']] for k in DIMENSIONS[kind]}
    if kind == 'mammal':
        model = MammalLeg([e['hip'] for e in doc['legs']], [e['lateral'] for e in doc['legs']],
                          dims['thigh'], dims['calf'], kin['knee'])
    else:
        mounts, yaws = [e['mount'] for e in doc['legs']], [e['mount_yaw'] for e in doc['legs']]
        model = (InsectLeg(mounts, yaws, dims['coxa'], dims['femur'], dims['tibia'], kin['knee'])
                 if kind == 'insect' else YawPitchLeg(mounts, yaws, dims['coxa'], dims['tibia']))
    return model, sign, zero, lower, upper


def _standing(doc, pose):
    """Body height and foot placement that the robot's joint angles ``pose`` (one leg's,
    chain order) give: the feet where the kinematics put them."""
    model, sign, zero, _, _ = _model(doc)
    feet = model.fk((np.asarray(pose, dtype=float) - zero) / sign)
    legs = doc['legs']
    out = {'body_height': _r(-float(np.mean(feet[:, 2])) + doc['kinematics']['foot_radius'],
                             4)}
    side = np.where(np.arange(len(legs)) % 2 == 0, 1.0, -1.0)      # odd cells: the left
    if doc['leg_kind'] == 'mammal':
        hip = np.array([e['hip'] for e in legs])
        lateral = np.array([e['lateral'] for e in legs])
        out['foot_offset'] = [_r(np.mean(feet[:, 0] - hip[:, 0]), 4),
                              _r(np.mean(side * (feet[:, 1] - hip[:, 1] - lateral)), 4)]
    else:
        mount = np.array([e['mount'] for e in legs])
        out['reach_out'] = _r(np.mean(np.hypot(*(feet[:, :2] - mount[:, :2]).T)), 4)
    return out


def _stance(doc, overlay, kind, common, notes):
    """``stance`` and ``fall_height``: the overlay's, a pose's, or the defaults."""
    given = dict(overlay.get('stance', {}))
    leg = sum(common[k] for k in HEIGHT_BASE[kind])
    base = {'body_height': _r(HEIGHT_SHARE[kind] * leg, 4)}
    how = f'default: body height {HEIGHT_SHARE[kind]:g} x {" + ".join(HEIGHT_BASE[kind])}'
    if 'pose' in given and 'body_height' not in given:
        base = _standing(doc, given['pose'])
        how = 'overlay: the standing pose; body height and feet where the pose puts them'
    elif given:
        how = 'overlay' + ('' if 'body_height' in given else f'; {how}')
    base.update(given)
    notes['stance'] = how
    height = base['body_height']
    if 'fall_height' in overlay:
        notes['fall_height'] = 'overlay'
        fall = overlay['fall_height']
    else:
        notes['fall_height'] = f'default: {FALL_SHARE:g} x the body height'
        fall = _r(FALL_SHARE * height, 4) if isinstance(height, (int, float)) else 0.0
    return base, fall


def _shaping(overlay, kind, common, notes):
    leg = _leg_length(common, kind)
    out = {'step_length': _r(SHAPE_SHARE['step_length'] * leg, 3),
           'swing_height': _r(SHAPE_SHARE['swing_height'] * leg, 3),
           'reach': [_r(s * leg, 3) for s in SHAPE_SHARE['reach']]}
    given = overlay.get('shaping', {})
    out.update(given)
    shares = ', '.join(f'{k} {v}' for k, v in SHAPE_SHARE.items())
    notes['shaping'] = ('overlay' if given else 'default') + (
        '' if set(given) >= set(SHAPE_SHARE) else f'; per m of leg: {shares}')
    return out


def _document(text, overlay, source, overlay_source):
    """The document, the notes and the URDF's tree."""
    overlay = _check_overlay(overlay, overlay_source)
    tree = urdf_tree.read_tree(text, source, overlay.get('ignore', ()))
    kind = _kind(tree, overlay.get('leg_kind'), source)
    fits = [_Fit(leg, kind, source) for leg in tree.legs]
    names = _names(tree)
    order = _cell_order(fits, names, source)
    gains = overlay.get('gains', {})
    for key, value in gains.items():
        if isinstance(value, list) and len(value) != len(tree.legs[0].joints):
            raise ProfileError(f'{overlay_source}: gains: field {key!r}: must list '
                               f'{len(tree.legs[0].joints)} numbers (chain order), got '
                               f'{value!r}')
    defaults, legs, common = _joints_and_legs(fits, names, order, kind, gains)
    notes = {}
    kin = dict(common)
    radii = [tree.legs[k].foot_radius for k in order if tree.legs[k].foot_radius is not None]
    kin['foot_radius'] = _r(np.mean(radii)) if radii else 0.0
    if kind != 'yaw_pitch':
        kin['knee'] = _knee(defaults, kind)
    kin.update(overlay.get('kinematics', {}))
    notes['kinematics'] = ('URDF: lengths from the joint origins, foot_radius from the feet\'s '
                           'sphere collisions' + ('' if radii else ' (none: 0)') +
                           ', knee from the last joint\'s range' +
                           ('; overlay: ' + ', '.join(overlay['kinematics'])
                            if overlay.get('kinematics') else ''))
    doc = _header(tree, overlay, kind, names, order, fits, notes)
    doc.update(kinematics=kin, link_masses=_link_masses(tree, order, kind),
               joint_defaults=defaults, legs=legs)
    notes['link_masses'] = 'URDF: per leg link (fixed links included), mean over the legs'
    given = overlay.get('gains', {})
    dynamics = any('damping' in d or 'friction_loss' in d for d in defaults)
    notes['joint_defaults'] = (
        'URDF: sign and zero from the axes and the zero pose, range and torque from <limit>'
        + (', damping and friction loss from <dynamics>' if dynamics else '') + '; '
        + ('overlay: ' + ', '.join(sorted(given)) + '; ' if given else '')
        + ('' if {'kp', 'kd'} <= set(given) else
           f'default: kp = torque / {KP_ERROR:g} rad, kd = {KD_TIME:g} s x kp'))
    notes['legs'] = ('URDF: cell order (pairs from the rear, left first), names from the '
                     'joints, hips/mounts and offsets from the joint origins')
    doc['stance'], doc['fall_height'] = _stance(doc, overlay, kind, common, notes)
    doc['shaping'] = _shaping(overlay, kind, common, notes)
    if overlay.get('gaits'):
        doc['gaits'] = overlay['gaits']
        notes['gaits'] = 'overlay'
    return doc, notes, tree


def profile_document(text, overlay=None, source='<urdf>', overlay_source='overlay'):
    """The profile document (a mapping for ``parse_profile``) of the URDF ``text`` with the
    ``overlay`` mapping, validated and checked against the URDF's chains, and the notes
    (field -> where its values came from)."""
    return generate(text, overlay, source, overlay_source)[1:]


def _header(tree, overlay, kind, names, order, fits, notes):
    """name, description, mass, body_length, trunk, leg_kind."""
    name = overlay.get('name')
    if name is None:
        name = ''.join(c if c.isalnum() or c == '_' else '_' for c in tree.name) or 'robot'
        name = name if NAME_RE.match(name) else f'robot_{name}'
    n_joints = sum(len(leg.joints) for leg in tree.legs)
    xs = [fits[k].origin[0] for k in order]
    length = max(xs) - min(xs)
    notes['body_length'] = 'URDF: hip to hip along x'
    if length < 1e-3:
        length = tree.trunk_box[0] if tree.trunk_box else _leg_length(
            {d: fits[0].dims[d] for d in DIMENSIONS[kind]}, kind)
        notes['body_length'] = ('URDF: the legs are side by side: the trunk box\'s length'
                                if tree.trunk_box else 'URDF: one leg\'s length (no trunk box)')
    doc = {'name': name,
           'description': overlay.get('description', f'{tree.name or name} from its URDF '
                                      f'({len(order)} legs, {n_joints} joints, '
                                      f'{tree.mass:.3g} kg)'),
           'body_length': _r(length)}
    if tree.mass > 0.0:           # else the generated model's default masses
        doc['mass'] = _r(tree.mass)
    notes['name'] = 'overlay' if 'name' in overlay else 'URDF: the robot\'s name'
    notes['description'] = 'overlay' if 'description' in overlay else 'URDF'
    notes['mass'] = 'URDF: every link\'s mass'
    trunk = {}
    if tree.trunk_box:
        trunk['size'] = _vec(tree.trunk_box)
    if tree.trunk_mass > 0.0:
        trunk.update(mass=_r(tree.trunk_mass), com=_vec(tree.trunk_com, 4))
    if trunk:
        doc['trunk'] = trunk
    notes['trunk'] = (f'URDF: the links fixed to {tree.trunk!r}' +
                      ('' if tree.trunk_box else '; no box collision on it: the default size'))
    doc['leg_kind'] = kind
    notes['leg_kind'] = 'overlay' if 'leg_kind' in overlay else (
        'URDF: the joint count and the first joint\'s axis')
    return doc


def check_fit(tree_legs, doc, source, samples=24, seed=0):
    """Refuse a document whose kinematics put a foot elsewhere than the URDF's chain does:
    the largest distance, over random joint angles within the limits and the zero pose,
    must be within ``FIT_TOL``."""
    model, sign, zero, lower, upper = _model(doc)
    rng = np.random.default_rng(seed)
    q = np.concatenate([np.zeros((1,) + lower.shape),
                        rng.uniform(lower, upper, (samples,) + lower.shape)])
    feet = model.fk((q - zero) / sign)
    by_first = {leg.joints[0].name: leg for leg in tree_legs}
    for i, entry in enumerate(doc['legs']):
        names = [j if isinstance(j, str) else j['name'] for j in entry['joints']]
        leg = by_first[names[0]]
        err = float(np.max(np.linalg.norm(leg.foot_at(q[:, i]) - feet[:, i], axis=-1)))
        if err > FIT_TOL:
            raise UrdfError(f'{source}: leg {entry["name"]!r} (joints {", ".join(names)}): the '
                            f'{doc["leg_kind"]} leg model puts the foot {1000 * err:.1f} mm '
                            f'from the URDF\'s {leg.foot_link!r} at some joint angles (an '
                            'offset the model lacks?)')


def profile_from_urdf(text, overlay=None, source='<urdf>', overlay_source='overlay'):
    """The validated ``RobotProfile`` of the URDF ``text`` with the ``overlay`` mapping,
    checked against the URDF's chains."""
    return generate(text, overlay, source, overlay_source)[0]


def generate(text, overlay=None, source='<urdf>', overlay_source='overlay'):
    """(profile, document, notes) of the URDF ``text`` and the ``overlay`` mapping."""
    doc, notes, tree = _document(text, overlay, source, overlay_source)
    prof = parse_profile(doc, source)
    check_fit(tree.legs, doc, source)
    return prof, doc, notes


ORDER = ('name', 'description', 'mass', 'body_length', 'trunk', 'leg_kind', 'kinematics',
         'link_masses', 'joint_defaults', 'legs', 'stance', 'fall_height', 'shaping', 'gaits')


def _flow(value):
    return yaml.safe_dump(value, default_flow_style=True, sort_keys=False,
                          width=10 ** 6).strip()


def _emit(key, value, indent=''):
    """``key: value`` as YAML lines: a value on one line where it fits, else one line per
    field or item."""
    one = (f'{indent}{key}: {_flow(value)}' if isinstance(value, (dict, list)) else
           yaml.safe_dump({key: value}, default_flow_style=False, width=10 ** 6).strip())
    if not isinstance(value, (dict, list)):
        return [indent + one]
    if len(one) <= 96:
        return [one]
    lines = [f'{indent}{key}:']
    if isinstance(value, dict):
        for k, v in value.items():
            lines += _emit(k, v, indent + '  ')
        return lines
    for item in value:
        text = f'{indent}  - {_flow(item)}'
        if len(text) <= 96 or not isinstance(item, dict):
            lines.append(text)
            continue
        fields = [line for k, v in item.items() for line in _emit(k, v, indent + '    ')]
        lines += [f'{indent}  - {fields[0].lstrip()}'] + fields[1:]
    return lines


def _comment(text):
    return textwrap.wrap(text, 96, initial_indent='# ', subsequent_indent='#   ',
                         break_long_words=False, break_on_hyphens=False)


def profile_yaml(doc, notes, command=None):
    """The profile file's text: a header, then each field under a comment saying where it
    came from."""
    lines = _comment(f'Robot profile {doc["name"]}, generated from its URDF by '
                     'cpg_ros.body.urdf_profile' + (f' ({command})' if command else '') +
                     '; read by cpg_ros.body.robot_profile.')
    lines += ['# Body frame: the trunk link\'s (x forward, y left, z up). Joint angles are '
              'the robot\'s:',
              '# q_robot = sign * q_kinematic + zero (the kinematic convention of '
              'cpg_ros.body.kinematics;',
              '# signs from the URDF\'s joint axes, zeros from its zero pose). Each field '
              'says where its',
              '# values came from: the URDF, the overlay, or a default.']
    for key in ORDER:
        if key not in doc:
            continue
        if key in notes:
            lines += _comment(f'{key}: {notes[key]}')
        lines += _emit(key, doc[key])
    return '\n'.join(lines) + '\n'
