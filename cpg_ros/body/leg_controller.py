"""The legs' joint drives: recommended PD gains, torque limits and the joints' dynamics.

Every joint has a torque limit and recommended PD gains (``joint_defaults`` per chain
index, overridable per joint of a leg), and the dynamics of its motor and gearbox that the
generated MuJoCo model gives the joint (``sim/model.py``): rotor armature, viscous
damping and dry friction. These default to ``joint_dynamics`` (one mapping for every
joint), and a chain index's ``joint_defaults`` entry or a leg's joint may override them
like the gains::

    joint_dynamics: {armature: 0.01, damping: 0.1, friction_loss: 0.2}
    joint_defaults:
      - {sign: 1, zero: 0.0, range: [-1.047, 1.047], torque: 23.7, kp: 100.0, kd: 2.0,
         damping: 0.3}

The defaults (0.01 kg m^2, 0.1 N m s/rad, 0.2 N m) are those the generated model has
always had: a small geared motor's. A robot's own model (the profile's ``mjcf``) keeps its
file's joint dynamics.

The gains and torque limits are those of the joint PD the output stage's targets are for,
tau = clip(kp (q* - q) + kd (qd* - q'), -torque, torque): with the dynamics they tell the
output stage how the joints follow its targets (``body/joint_follow.py``). A profile that
states the dynamics (``joint_dynamics``, or a dynamics field of a joint: ``dynamics_stated``)
gets that compensation by default; one that leaves them to the defaults does not.
"""

from dataclasses import dataclass, replace
from typing import Tuple

import numpy as np

from cpg_ros.body.schema import Field

DYNAMICS_FIELDS = (
    Field('armature', 'number', 'kg m^2, the rotor inertia reflected through the gearbox',
          lo=0.0, default=0.01),
    Field('damping', 'number', 'N m s/rad, viscous damping', lo=0.0, default=0.1),
    Field('friction_loss', 'number', 'N m, dry friction', lo=0.0, default=0.2),
)
DRIVE_FIELDS = (
    Field('torque', 'number', 'N m, the torque limit', required=True, positive=True),
    Field('kp', 'number', 'N m/rad, recommended PD stiffness', required=True, positive=True),
    Field('kd', 'number', 'N m s/rad, recommended PD damping', required=True, lo=0.0),
) + DYNAMICS_FIELDS


@dataclass(frozen=True)
class JointDrive:
    torque: float              # N m
    kp: float                  # N m/rad
    kd: float                  # N m s/rad
    armature: float            # kg m^2
    damping: float             # N m s/rad
    friction_loss: float       # N m


def dynamics_stated(data):
    """Whether a profile document (its mapping, legs generated) states joint dynamics: a
    ``joint_dynamics`` section, or a dynamics field in ``joint_defaults`` or a leg's joint."""
    keys = {f.name for f in DYNAMICS_FIELDS}
    if data.get('joint_dynamics'):
        return True
    joints = list(data.get('joint_defaults') or [])
    for leg in data.get('legs') or []:
        if isinstance(leg, dict):
            joints += list(leg.get('joints') or [])
    return any(isinstance(j, dict) and keys & set(j) for j in joints)


@dataclass(frozen=True)
class LegController:
    """The drives of every joint, leg by leg in cell order, chain order within a leg.
    The attributes named after ``JointDrive``'s fields are (legs, joints) arrays."""

    drives: Tuple[Tuple[JointDrive, ...], ...]
    dynamics_stated: bool = False     # the profile gives the joints' dynamics

    @classmethod
    def from_values(cls, joints, dynamics_stated=False):
        """From validated joint fields: (legs, joints) of mappings holding
        ``DRIVE_FIELDS``."""
        names = [f.name for f in DRIVE_FIELDS]
        return cls(tuple(tuple(JointDrive(**{k: j[k] for k in names}) for j in leg)
                         for leg in joints), bool(dynamics_stated))

    def with_dynamics(self, **values):
        """The same drives with the dynamics ``values`` (armature, damping, friction_loss:
        numbers, every joint) replacing theirs; ValueError for another name or a negative
        or non-finite value."""
        names = [f.name for f in DYNAMICS_FIELDS]
        for key, value in values.items():
            if key not in names:
                raise ValueError(f'joint dynamics: {key!r} is not one of {", ".join(names)}')
            if not (np.isfinite(value) and value >= 0.0):
                raise ValueError(f'joint dynamics: {key} must be >= 0, got {value!r}')
        vals = {k: float(v) for k, v in values.items()}
        return replace(self, drives=tuple(tuple(replace(d, **vals) for d in leg)
                                          for leg in self.drives))

    def _array(self, attr):
        return np.array([[getattr(d, attr) for d in leg] for leg in self.drives])

    @property
    def torque(self):
        return self._array('torque')

    @property
    def kp(self):
        return self._array('kp')

    @property
    def kd(self):
        return self._array('kd')

    @property
    def armature(self):
        return self._array('armature')

    @property
    def damping(self):
        return self._array('damping')

    @property
    def friction_loss(self):
        return self._array('friction_loss')
