"""When a simulated robot has fallen, and when a run is accepted: the profile's limits.

A run has fallen once the trunk's origin is below ``fall_height`` or it rolls or pitches
beyond ``fall_tilt``; it is accepted if it never fell and the trunk stayed above
``accept_height`` and within ``accept_tilt`` all along (``sim/world.py``). The profile
gives ``fall_height`` (required), ``fall_tilt``, ``accept_height`` and ``accept_tilt``
(optional: without them acceptance is not falling) at its top level.
"""

from dataclasses import dataclass

from cpg_ros.body import schema
from cpg_ros.body.schema import Field

FALL_TILT = 60.0           # deg

CRITERIA_FIELDS = (
    Field('fall_height', 'number', 'm, the trunk origin below this: fallen', required=True,
          lo=0.0),
    Field('fall_tilt', 'number', 'deg, roll or pitch beyond this: fallen', positive=True,
          hi=90.0, default=FALL_TILT),
    Field('accept_height', 'number', 'm, a run is accepted with the trunk origin above this '
          'all along (default: the fall height)', lo=0.0),
    Field('accept_tilt', 'number', 'deg, and roll and pitch within this (default: the fall '
          'tilt)', positive=True, hi=90.0),
)


@dataclass(frozen=True)
class SimCriteria:
    fall_height: float         # m
    fall_tilt: float           # deg
    accept_height: float       # m, >= fall_height
    accept_tilt: float         # deg, <= fall_tilt

    def accepts(self, min_height, max_tilt):
        """A run that did not fall, with its lowest trunk height (m) and largest tilt
        (deg), is accepted."""
        return bool(min_height > self.accept_height and max_tilt <= self.accept_tilt)


def parse_criteria(path, values, body_height):
    """``SimCriteria`` from the profile's top-level ``values`` (checked against
    ``CRITERIA_FIELDS``), below the stance's ``body_height``."""
    v = dict(values)
    if v['fall_height'] >= body_height:
        schema.fail(path, "field 'fall_height'", f'must be below the body height '
                    f'{body_height}, got {v["fall_height"]!r}')
    if v['accept_height'] is None:
        v['accept_height'] = v['fall_height']
    if not v['fall_height'] <= v['accept_height'] < body_height:
        schema.fail(path, "field 'accept_height'", f'must be from the fall height '
                    f'{v["fall_height"]} to below the body height {body_height}, got '
                    f'{v["accept_height"]!r}')
    if v['accept_tilt'] is None:
        v['accept_tilt'] = v['fall_tilt']
    if v['accept_tilt'] > v['fall_tilt']:
        schema.fail(path, "field 'accept_tilt'", f'must be within the fall tilt '
                    f'{v["fall_tilt"]}, got {v["accept_tilt"]!r}')
    return SimCriteria(**v)
