"""How a robot draws each gait's stride: the shaping defaults and the per-gait overrides.

The profile's ``shaping`` gives a ``GaitShape`` for every gait, ``gaits`` overrides it per
gait of the library (``config/robots/unitree_go2.yaml``)::

    shaping: {duty: 0.7, step_length: 0.25, ...}
    gaits:
      trot: {duty: 0.7, step_length: 0.3, swing_height: 0.1, body_pitch: 0.08}

``SHAPE_FIELDS`` is the table of a gait shape's fields (see ``body/leg_output.py`` for how
they are drawn).
"""

from dataclasses import dataclass
from typing import Dict, Optional, Tuple

from cpg_ros.body import schema
from cpg_ros.body.schema import Field

SHAPE_FIELDS = (
    Field('duty', 'number', 'stance share of the stride', lo=0.05, hi=0.95, default=0.5),
    Field('step_length', 'number', 'm of body travel a stride when no velocity is commanded',
          lo=0.0, default=0.15),
    Field('swing_height', 'number', 'm of foot lift at mid-swing', lo=0.0, default=0.06),
    Field('swing_apex', 'number', 'share of the swing at which the foot is highest',
          lo=0.1, hi=0.9, default=0.5),
    Field('reach', 'vector', 'm, the largest foot excursion from its stance point (x, y)',
          size=2, positive=True, default=(0.12, 0.08)),
    Field('max_yaw_step', 'number', 'rad, the largest body turn a stride', lo=0.0,
          default=0.5),
    Field('body_height', 'number', 'm, trunk above the ground (default: the stance\'s)',
          positive=True),
    Field('body_pitch', 'number', 'rad, + nose down: the ground the feet are drawn on, seen '
          'from the body, rises toward the front', lo=-0.5, hi=0.5, default=0.0),
    Field('stance_width', 'number', 'm outward of the stance feet', default=0.0),
    Field('foot_forward', 'number', 'm forward of the stance feet', default=0.0),
)


@dataclass(frozen=True)
class GaitShape:
    """How a gait's stride is drawn (see ``leg_output``); ``SHAPE_FIELDS`` describes each
    field."""

    duty: float
    step_length: float
    swing_height: float
    swing_apex: float
    reach: Tuple[float, float]
    max_yaw_step: float
    body_height: Optional[float]       # None: the stance's
    body_pitch: float
    stance_width: float
    foot_forward: float


@dataclass(frozen=True)
class Shaping:
    """The shaping defaults and the shapes of the gaits the profile names."""

    default: GaitShape
    gaits: Dict[str, GaitShape]

    def gait_shape(self, gait):
        """The shape of ``gait`` (the defaults where the profile names no such gait)."""
        return self.gaits.get(gait, self.default)


def parse_shaping(path, shaping, gaits):
    """``Shaping`` from the profile's ``shaping`` and ``gaits`` fields (either None)."""
    values = schema.validate(path, "field 'shaping'", shaping, SHAPE_FIELDS, 'shaping')
    default = GaitShape(**values)
    gaits = {} if gaits is None else gaits
    if not isinstance(gaits, dict):
        schema.fail(path, "field 'gaits'", f'must map gait names to shapes, got {gaits!r}')
    shapes = {}
    for name, entry in gaits.items():
        if not isinstance(name, str) or not schema.NAME_RE.match(name):
            schema.fail(path, "field 'gaits'", f'gait name must be an identifier, got '
                        f'{name!r}')
        where = f'gaits: {name}'
        shapes[name] = GaitShape(**schema.validate(path, where, entry, SHAPE_FIELDS, where,
                                                   base=values))
    return Shaping(default=default, gaits=shapes)
