"""A many-legged body generated for any number of legs: one pair of legs per trunk segment.

A profile with a ``segments`` section (``config/robots/millipede.yaml``) lists no legs: they
are generated from one segment, repeated ``pairs`` times from the rear to the front::

    segments:
      pairs: 10                 # (default 1); the name millipede_<legs> asks for legs / 2
      spacing: <m>              # between neighbouring pairs (a segment's length)
      mount: [x, y, z]          # the left leg's mount from its segment's centre (the right
                                # leg's is mirrored in y)
      mount_yaw: <rad>          # the left leg's direction at coxa 0 (the right's: mirrored)
      names: [<left>, <right>]  # leg names, '{pair}' = 1 (rearmost) .. pairs
      joints: [<name>, ...]     # joint names in chain order, '{leg}' = the leg's name
      joint_overrides: {<chain index>: {<joint field>: ...}}   (optional, every leg)
      size: [x, y, z]           # m, one segment's box (drawn by the generated model)
      mass: <kg>                # one segment's (the trunk's share)

The trunk is rigid: the segments are boxes of one body (``sim/model.py``). Pair k's
segment is centred at x = (k - (pairs + 1) / 2) * spacing, so the body is centred on its
middle; ``body_length`` is the distance from the rearmost to the foremost mount, (pairs - 1)
* spacing, and the total ``mass`` the segments' plus the legs' (``link_masses``). The
profile's name becomes ``<name>_<legs>``.
"""

import copy
import re
from dataclasses import dataclass
from typing import Tuple

from cpg_ros.body import schema
from cpg_ros.body.schema import Field
from cpg_ros.model.legs import MAX_LEGS, MIN_LEGS

MIN_PAIRS, MAX_PAIRS = MIN_LEGS // 2, MAX_LEGS // 2
NAME_RE = re.compile(r'^(?P<base>[A-Za-z_][A-Za-z0-9_]*?)_(?P<legs>[0-9]+)$')
FIELDS = (
    Field('pairs', 'integer', 'pairs of legs (the name <name>_<legs> asks for another count)',
          lo=MIN_PAIRS, hi=MAX_PAIRS, default=1),
    Field('spacing', 'number', 'm between neighbouring pairs', required=True, positive=True),
    Field('mount', 'vector', 'm, the left leg\'s mount from its segment\'s centre',
          required=True, size=3),
    Field('mount_yaw', 'number', 'rad, the left leg\'s direction at coxa 0', required=True),
    Field('names', 'templates', 'the left and right leg\'s names', required=True, size=2,
          placeholder='pair'),
    Field('joints', 'templates', 'joint names in chain order', required=True,
          placeholder='leg'),
    Field('joint_overrides', 'raw', 'chain index -> joint fields, for every leg'),
    Field('size', 'vector', 'm, one segment\'s box', required=True, size=3, positive=True),
    Field('mass', 'number', 'kg, one segment\'s', required=True, positive=True),
)


@dataclass(frozen=True)
class Segments:
    """What the generated model needs of a segmented trunk."""

    pairs: int
    spacing: float
    size: Tuple[float, float, float]
    mass: float

    def centres(self):
        """x of every segment's centre, rearmost first."""
        return [(k - 0.5 * (self.pairs - 1)) * self.spacing for k in range(self.pairs)]


def split_name(text):
    """``millipede_40`` -> (``millipede``, 40); anything else -> (text, None)."""
    m = NAME_RE.match(text)
    if not m:
        return text, None
    return m.group('base'), int(m.group('legs'))


def _overrides(path, value, n):
    value = {} if value is None else value
    if not isinstance(value, dict) or not all(
            isinstance(k, int) and 0 <= k < n and isinstance(v, dict)
            for k, v in value.items()):
        schema.fail(path, "segments: field 'joint_overrides'", f'must map chain indices (0..'
                    f'{n - 1}) to joint fields, got {value!r}')
    return value


def expand(data, path, pairs=None):
    """The profile document ``data`` with its legs, name, body length, mass and trunk
    generated from its ``segments`` section (``pairs`` overrides the section's count);
    returns (document, ``Segments``)."""
    where = "field 'segments'"
    schema.require(path, where, data['segments'], FIELDS)
    if 'legs' in data:
        schema.fail(path, "field 'legs'", 'a profile with segments generates its legs: give '
                    'one or the other')
    seg = schema.validate(path, where, data['segments'], FIELDS, 'segments')
    if pairs is not None and (isinstance(pairs, bool) or not isinstance(pairs, int)
                              or not MIN_PAIRS <= pairs <= MAX_PAIRS):
        schema.fail(path, 'legs', f'must be a whole number of pairs in {MIN_PAIRS}..'
                    f'{MAX_PAIRS} ({MIN_LEGS}..{MAX_LEGS} legs), got {2 * pairs!r}')
    count = seg['pairs'] if pairs is None else pairs
    spacing, mount, yaw = seg['spacing'], seg['mount'], seg['mount_yaw']
    if mount[1] <= 0.0:
        schema.fail(path, "segments: field 'mount'", f'the left mount needs y > 0, got '
                    f'{mount!r}')
    size, mass, names, joints = seg['size'], seg['mass'], seg['names'], seg['joints']
    overrides = _overrides(path, seg['joint_overrides'], len(joints))

    out = copy.deepcopy({k: v for k, v in data.items() if k != 'segments'})
    body = Segments(pairs=count, spacing=spacing, size=size, mass=mass)
    legs = []
    for k, x in enumerate(body.centres()):
        for side, template in ((1.0, names[0]), (-1.0, names[1])):
            leg = template.format(pair=k + 1)
            chain = []
            for i, j in enumerate(joints):
                name = j.format(leg=leg)
                chain.append(dict(overrides[i], name=name) if i in overrides else name)
            legs.append({'name': leg, 'joints': chain,
                         'mount': [x + mount[0], side * mount[1], mount[2]],
                         'mount_yaw': side * yaw})
    out['legs'] = legs
    out['name'] = f"{data.get('name', 'segments')}_{2 * count}"
    out.setdefault('body_length', max((count - 1) * spacing, spacing))
    link = sum(float(v) for v in (data.get('link_masses') or {}).values()
               if isinstance(v, (int, float)) and not isinstance(v, bool))
    out['mass'] = count * mass + 2 * count * link
    trunk = dict(out.get('trunk') or {})
    trunk.setdefault('size', [count * spacing, size[1], size[2]])
    trunk['mass'] = count * mass
    out['trunk'] = trunk
    return out, body
