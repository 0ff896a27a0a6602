"""Where a stance foot stands when the ground is not where the path expects it.

A foot that lands early (its load above ``contact_on`` in the last ``touchdown_window``
of its swing: a block, an upward step) stays at the height it landed for the rest of the
swing (which ``phase_events`` cuts short) and the whole stance: the leg does not push the
body away from the obstacle. The height is measured against the other loaded stance feet,
not against the drawn ground: the landing foot's height (forward kinematics of the
measured joints) less the ground plane drawn there, less the mean over the loaded stance
feet of their height less what was drawn for them (plane and offset); a body that sags
under its weight (every foot then touches early) reads 0, a 4 cm block 4 cm. A foot that
has not landed when its stance begins keeps reaching down, after ``reach_grace`` cycles
(the contact signal's delay), to at most ``reach_down`` metres below the path over
``reach_share`` of the stance, and stays where it lands (a step down, a hole). Through
the next swing the height returns smoothly (smoothstep) to the path's. Heights are
relative to the drawn ground, bounded by ``landing_max`` up and ``reach_down`` down, with
their rates for the velocity targets.

Decided once a batch from the contacts measured at the end of the previous batch; the
batch's heights in closed form. Stance begins where a leg's phase crosses a whole
number, ends at the duty factor.
"""

import numpy as np

from cpg_ros.rhythm.ramp import smoothstep, smoothstep_slope


_STATE = ('h', 'reaching', 'landed', 'h_land', 'h_lo', 'stride', 'value_last', 'lifted',
          'ground')


class StanceHeight:
    """Per leg: the foot's height offset from the path (see the module docstring)."""

    def __init__(self, legs):
        self.legs = int(legs)
        self.reset()

    def reset(self):
        n = self.legs
        self.h = np.zeros(n)                 # this stance's latched offset (m)
        self.reaching = np.zeros(n, dtype=bool)
        self.landed = np.zeros(n, dtype=bool)   # this swing's foot landed early
        self.h_land = np.zeros(n)            # ... at this height (above the drawn ground)
        self.h_lo = np.zeros(n)              # the offset at the last lift-off
        self.stride = None                   # floor of each leg's phase at the last sample
        self.value_last = np.zeros(n)        # the offset at the last sample
        self.lifted = np.zeros(n, dtype=bool)   # measured off the ground at the last begin
        self.ground = np.zeros(2)            # the ground's slopes (a, b) in the level frame

    def foot_heights(self, contact, psi_last, duty, feet, gains):
        """Each foot's height (legs,) above the ground the loaded stance feet stand on,
        from the measured ``feet`` (legs, 3) in the level frame (the trunk's heading, z
        against gravity): the ground is a plane z = a x + b y + c through the support
        feet as they stand (the heights they were set to are not taken out: a wrong one
        would feed back), its slopes fitted by least squares when three or more feet
        carry the body and low-passed (``ground_memory`` batches), c their mean; NaN
        where it cannot be told."""
        nan = np.full(self.legs, np.nan)
        if feet is None or psi_last is None:
            return nan
        psi = np.mod(psi_last, 1.0)
        z = feet[:, 2]
        support = (psi < duty) & (contact == 1) & np.all(np.isfinite(feet), axis=1)
        if np.count_nonzero(support) >= 3:
            x, y = feet[support, 0], feet[support, 1]
            a = np.stack([x, y, np.ones_like(x)], axis=1)
            fit, _, rank, _ = np.linalg.lstsq(a, z[support], rcond=None)
            if rank == 3 and np.all(np.isfinite(fit)):
                w = 1.0 / max(gains.ground_memory, 1.0)
                self.ground += w * (np.clip(fit[:2], -1.0, 1.0) - self.ground)
        if not np.any(support):
            return nan
        level = z - feet[:, 0] * self.ground[0] - feet[:, 1] * self.ground[1]
        return level - np.mean(level[support])

    def early_landings(self, contact, heights, psi_last, duty, gains):
        """The feet (legs,) that land early now: loaded (``contact`` 1) in the last
        ``touchdown_window`` of the swing, ``heights`` at least ``landing_min`` (an
        unknown height: every loaded late-swing foot)."""
        if psi_last is None or gains.touchdown <= 0.0:
            return np.zeros(self.legs, dtype=bool)
        psi = np.mod(psi_last, 1.0)
        s = (psi - duty) / max(1.0 - duty, 1e-6)
        late = (psi >= duty) & (s >= 1.0 - gains.touchdown_window) & (contact == 1)
        return late & ~(heights < gains.landing_min)

    def begin(self, contact, landed, heights, psi_last, duty, gains):
        """Landings (``landed``, at ``heights``: from ``early_landings``) and reach stops
        from ``contact`` (legs,) at the phases ``psi_last``. A foot in the air that is
        more than ``reach_tilt`` above the support's ground (the trunk tilted it up) does
        not reach down when its stance begins."""
        self.lifted = (contact == 0) & ~(heights > gains.reach_tilt)
        if psi_last is None:
            return
        psi = np.mod(psi_last, 1.0)
        swing = psi >= duty
        land = swing & ~self.landed & landed
        h = np.clip(np.where(np.isfinite(heights), heights, 0.0), 0.0, gains.landing_max)
        self.h_land = np.where(land, h, self.h_land)
        self.landed |= land
        # a foot reaching down stops where it is once it is not known to be in the air
        stop = self.reaching & ~swing & (contact != 0)
        self.h = np.where(stop, self.value_last, self.h)
        self.reaching &= ~stop

    def apply(self, psi, rate, duty, lift, lift_rate, gains):
        """Height offsets and their rates (n, legs) for the legs' phases ``psi`` (n, legs)
        and rates (1/s), the duty factor (n, 1), and the path's own lift above the drawn
        ground ``lift`` (n, legs) with its rate."""
        stride = np.floor(psi)
        last = stride[0] if self.stride is None else self.stride
        sigma = psi - stride
        stance = sigma < duty
        d = np.maximum(duty, 1e-6)
        span = np.maximum(1.0 - duty, 1e-6)
        after = stride > last[None, :]                       # touched down in this batch
        # a stance starting in this batch: at the landing height, or reaching if the foot
        # was measured in the air
        new_h = np.where(self.landed, self.h_land, 0.0)
        new_reach = ~self.landed & self.lifted & (gains.reach_down > 0.0)
        reach_on = np.where(after, new_reach[None, :], self.reaching[None, :])
        h_on = np.where(after, new_h[None, :], self.h[None, :])
        width = np.maximum(gains.reach_share * d, 1e-6)
        depth = (sigma - gains.reach_grace) / width
        ramp = -gains.reach_down * np.clip(depth, 0.0, 1.0)
        ramp_rate = np.where((depth > 0.0) & (depth < 1.0), -gains.reach_down / width * rate,
                             0.0)
        in_stance = np.where(reach_on, ramp, h_on)
        in_stance_rate = np.where(reach_on, ramp_rate, 0.0)
        # swing: from the lift-off's offset back to the path (a lift-off in this batch: the
        # last stance sample's); a foot landed early holds the height it landed at
        lo_now = stance[0] & ~stance[-1]
        k_lo = np.maximum(np.count_nonzero(stance, axis=0) - 1, 0)
        h_lo = np.where(lo_now, in_stance[k_lo, np.arange(self.legs)], self.h_lo)
        s = np.clip((sigma - duty) / span, 0.0, 1.0)
        blend = h_lo[None, :] * (1.0 - smoothstep(s))
        blend_rate = -h_lo[None, :] * smoothstep_slope(s) * rate / span
        hold = self.landed[None, :] & ~after
        in_swing = np.where(hold, self.h_land[None, :] - lift, blend)
        in_swing_rate = np.where(hold, -lift_rate, blend_rate)
        value = np.clip(np.where(stance, in_stance, in_swing), -gains.reach_down,
                        gains.landing_max)
        value_rate = np.where(stance, in_stance_rate, in_swing_rate)
        # the state after the batch
        td = after[-1]
        self.h = np.where(td, new_h, self.h)
        self.reaching = np.where(td, new_reach, self.reaching) & stance[-1]
        self.landed &= ~td
        self.h_lo = h_lo
        self.stride = stride[-1].copy()
        self.value_last = value[-1].copy()
        return value, value_rate

    def save(self):
        return tuple(None if getattr(self, k) is None else np.copy(getattr(self, k))
                     for k in _STATE)

    def restore(self, saved):
        for k, v in zip(_STATE, saved):
            setattr(self, k, None if v is None else np.copy(v))
