"""A many-legged body generated for any number of legs: one pair of legs per trunk segment.

A profile with a ``segments`` section (``config/robots/millipede.yaml``) lists no legs: they
are generated from one segment, repeated ``pairs`` times from the rear to the front::

    segments:
      pairs: 10                 # default; the name millipede_<legs> asks for legs / 2 pairs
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
import math
import re
from dataclasses import dataclass
from typing import Tuple

from cpg_ros.body.schema import ProfileError
from cpg_ros.model.legs import MAX_LEGS, MIN_LEGS

FIELDS = ('pairs', 'spacing', 'mount', 'mount_yaw', 'names', 'joints', 'joint_overrides',
          'size', 'mass')
NAME_RE = re.compile(r'^(?P<base>[A-Za-z_][A-Za-z0-9_]*?)_(?P<legs>[0-9]+)$')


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


def _fail(path, where, msg):
    raise ProfileError(f'{path}: {where}: {msg}')


def _number(path, where, value, positive=False):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(
            value):
        _fail(path, where, f'must be a finite number, got {value!r}')
    if positive and value <= 0:
        _fail(path, where, f'must be > 0, got {value!r}')
    return float(value)


def _vector(path, where, value, positive=False):
    if not isinstance(value, (list, tuple)) or len(value) != 3:
        _fail(path, where, f'must be a list of 3 numbers, got {value!r}')
    return tuple(_number(path, f'{where}[{i}]', v, positive) for i, v in enumerate(value))


def _names(path, where, value, n, key):
    if not isinstance(value, list) or len(value) != n or not all(
            isinstance(v, str) and '{' + key + '}' in v for v in value):
        _fail(path, where, f'must list {n} names each containing {{{key}}}, got {value!r}')
    return value


def expand(data, path, pairs=None):
    """The profile document ``data`` with its legs, name, body length, mass and trunk
    generated from its ``segments`` section (``pairs`` overrides the section's count);
    returns (document, ``Segments``)."""
    seg = data['segments']
    where = "field 'segments'"
    if not isinstance(seg, dict):
        _fail(path, where, f'must be a mapping, got {seg!r}')
    for key in seg:
        if key not in FIELDS:
            _fail(path, where, f'unknown field {key!r} (known: {", ".join(FIELDS)})')
    for key in ('spacing', 'mount', 'mount_yaw', 'names', 'joints', 'size', 'mass'):
        if key not in seg:
            _fail(path, where, f'missing field {key!r}')
    if 'legs' in data:
        _fail(path, "field 'legs'", 'a profile with segments generates its legs: give one '
              'or the other')
    count = seg.get('pairs', 1) if pairs is None else pairs
    if isinstance(count, bool) or not isinstance(count, int) or not (
            MIN_LEGS <= 2 * count <= MAX_LEGS):
        what = 'segments: field \'pairs\'' if pairs is None else 'legs'
        shown = count if pairs is None else 2 * count
        _fail(path, what, f'must be a whole number of pairs in {MIN_LEGS // 2}..'
              f'{MAX_LEGS // 2} ({MIN_LEGS}..{MAX_LEGS} legs), got {shown!r}')
    spacing = _number(path, "segments: field 'spacing'", seg['spacing'], positive=True)
    mount = _vector(path, "segments: field 'mount'", seg['mount'])
    if mount[1] <= 0.0:
        _fail(path, "segments: field 'mount'", f'the left mount needs y > 0, got {mount!r}')
    yaw = _number(path, "segments: field 'mount_yaw'", seg['mount_yaw'])
    size = _vector(path, "segments: field 'size'", seg['size'], positive=True)
    mass = _number(path, "segments: field 'mass'", seg['mass'], positive=True)
    names = _names(path, "segments: field 'names'", seg['names'], 2, 'pair')
    joints = seg['joints']
    if not isinstance(joints, list) or not joints or not all(
            isinstance(j, str) and '{leg}' in j for j in joints):
        _fail(path, "segments: field 'joints'", f'must list joint names each containing '
              f'{{leg}}, got {joints!r}')
    overrides = seg.get('joint_overrides', {}) or {}
    if not isinstance(overrides, dict) or not all(
            isinstance(k, int) and 0 <= k < len(joints) and isinstance(v, dict)
            for k, v in overrides.items()):
        _fail(path, "segments: field 'joint_overrides'", f'must map chain indices (0..'
              f'{len(joints) - 1}) to joint fields, got {overrides!r}')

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
