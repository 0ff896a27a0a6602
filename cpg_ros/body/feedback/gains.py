"""The feedback's gains and bounds: defaults here, a profile's ``feedback:`` section over
them, a node parameter over both (``Gains.replace``). Every value is checked against its
range when set; 0 turns a term off.

Units: phases in cycles (strides), times in seconds unless named ``*_strides``, lengths in
metres, loads as shares of the weight a leg carries standing (m g / legs).
"""

import math
from dataclasses import dataclass, fields, replace

from cpg_ros.body.schema import Field, ProfileError, given


@dataclass(frozen=True)
class Gains:
    """See the module docstring and ``cpg_ros.body.feedback`` for what each term does."""

    # the measured state
    stale: float = 0.1              # s: an input older than this is missing (open loop)
    contact_on: float = 0.35        # load share above which a foot counts as landed
    contact_off: float = 0.2        # ... and below which as lifted (hysteresis)
    effort_contact_on: float = 0.5  # contact_on when the loads come from the efforts (a
    #                                 swing leg's inertia and losses, taken out, leave noise)
    velocity_strides: float = 0.5   # strides: the speed loop's low-pass of the body velocity
    placement_strides: float = 0.25  # strides: the foot placement's (faster) low-pass
    tilt_strides: float = 1.0       # strides: the posture loop's low-pass of roll and pitch
    # touch-down and lift-off
    touchdown: float = 1.0          # share of the rest of its swing a landed foot skips
    touchdown_window: float = 0.5   # the last share of the swing in which a contact lands
    liftoff: float = 1.0            # share of the rest of its stance an unloaded foot skips
    liftoff_window: float = 0.15    # cycles before lift-off in which an unloaded foot lifts
    advance_rate: float = 4.0       # a skipped phase passes at this times the network's rate
    phase_relax: float = 0.5        # share of its rate a leg ahead gives up in swing
    max_offset: float = 0.3         # cycles: the largest offset of a leg from the network
    reach_down: float = 0.05        # m: how far a foot not landed keeps reaching down
    reach_share: float = 0.35       # of the stance, over which it reaches that far
    reach_grace: float = 0.06       # cycles of stance before it starts (the contact's delay)
    reach_tilt: float = 0.02        # m: a foot this far above the support's ground does not
    #                                 reach (the trunk's tilt lifted it, not a hole)
    landing_min: float = 0.03       # m: a landing this far above the support's ground is early
    landing_max: float = 0.08       # m: the highest landing a stance keeps
    ground_memory: float = 5.0      # batches: the low-pass of the ground's fitted slopes
    # speed
    speed_kp: float = 0.3           # m/s per m/s
    speed_ki: float = 1.5           # 1/s
    speed_max: float = 0.6          # m/s: the largest correction
    stride_share: float = 0.75      # of the reach-limited stride, the most it may ask for
    speed_probe: float = 0.1        # m/s: beyond the correction the body went fastest at
    speed_memory: float = 3.0       # s: ... over which that fastest speed is forgotten
    yaw_step: float = 0.1           # rad a stride: the most the corrected stride may turn
    lateral_kp: float = 0.0         # the same sideways (slower: the gait sways)
    lateral_ki: float = 0.5
    lateral_max: float = 0.3
    yaw_kp: float = 0.3             # rad/s per rad/s
    yaw_ki: float = 1.0             # 1/s
    yaw_max: float = 0.2            # rad/s
    # posture
    posture_kp: float = 0.0         # ground slope per rad of tilt (slow: slopes stay,
    posture_ki: float = 1.0         # 1/s                a push's roll passes)
    posture_max: float = 0.36       # the largest ground slope drawn across (tan 20 deg)
    posture_pitch_max: float = 0.36  # ... and along the heading
    posture_height: float = 0.07    # m: the largest height change of a foot it makes
    # foot placement (Raibert, capture point: sqrt(h / g) = 0.17 s for the Go2's 0.28 m)
    placement_x: float = 0.1        # s: m of touch-down shift per m/s of velocity error
    placement_y: float = 0.25       # s
    placement_max: float = 0.1      # m

    def __post_init__(self):
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise ValueError(f'feedback gain {f.name}: a finite number, got {v!r}')
            if v < 0.0:
                raise ValueError(f'feedback gain {f.name}: >= 0, got {v!r}')
            object.__setattr__(self, f.name, float(v))
        for name in ('touchdown', 'liftoff', 'touchdown_window', 'reach_share'):
            if getattr(self, name) > 1.0:
                raise ValueError(f'feedback gain {name}: a share in [0, 1], got '
                                 f'{getattr(self, name)!r}')
        if self.contact_off > min(self.contact_on, self.effort_contact_on):
            raise ValueError('feedback gains: contact_off above contact_on')
        if self.max_offset >= 0.5 or self.phase_relax >= 1.0:
            raise ValueError('feedback gains: max_offset < 0.5 and phase_relax < 1 (the leg '
                             'phases must keep running forward)')
        for name in ('velocity_strides', 'placement_strides', 'tilt_strides', 'stale'):
            if getattr(self, name) <= 0.0:
                raise ValueError(f'feedback gain {name}: > 0')

    def replace(self, **values):
        """A copy with ``values`` (ValueError naming an unknown one)."""
        known = {f.name for f in fields(self)}
        unknown = sorted(set(values) - known)
        if unknown:
            raise ValueError(f'feedback gains: unknown {", ".join(unknown)}')
        return replace(self, **values)


NAMES = tuple(f.name for f in fields(Gains))
# the profile's ``feedback:`` section: any gain, over the defaults above
FEEDBACK_FIELDS = tuple(Field(name, 'number', 'a feedback gain (body/feedback/gains.py)',
                              lo=0.0) for name in NAMES)


def parse_gains(path, values):
    """A profile's validated ``feedback:`` section (name -> number or None) -> ``Gains``
    (``ProfileError`` on a combination out of range)."""
    try:
        return Gains().replace(**given(values or {}))
    except ValueError as exc:
        raise ProfileError(f"{path}: field 'feedback': {exc}") from None
