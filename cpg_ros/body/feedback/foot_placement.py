"""Foot placement against the body's velocity error (Raibert 1986; the capture point of
the linear inverted pendulum, Pratt et al. 2006, gives the gain sqrt(h / g)).

Each swing foot lands shifted by k (v - v_cmd), forward and sideways (``placement_x``,
``placement_y`` seconds; bounded by ``placement_max``), v the trunk's velocity low-passed
over ``placement_strides``: a body moving faster than commanded (a push) steps further in
the direction it moves and is caught. The shift grows through the swing (smoothstep from
the shift the foot had in its stance to the new one) and holds through the stance that
follows (the foot stays where it landed): the targets never jump.
"""

import numpy as np

from cpg_ros.rhythm.ramp import smoothstep, smoothstep_slope


class FootPlacement:
    """Per leg: the touch-down shift (x, y) in the trunk frame (m)."""

    def __init__(self, legs):
        self.legs = int(legs)
        self.reset()

    def reset(self):
        self.held = np.zeros((self.legs, 2))    # the shift of the present (last) stance
        self.target = np.zeros(2)               # the next touch-down's
        self.stride = None

    def begin(self, velocity, command, gains, active):
        """The next touch-down's shift from the measured ``velocity`` (3,) or None and the
        commanded one (vx, vy)."""
        if velocity is None or not active:
            self.target = np.zeros(2)
            return
        err = np.array([velocity[0] - command[0], velocity[1] - command[1]])
        k = np.array([gains.placement_x, gains.placement_y])
        self.target = np.clip(k * err, -gains.placement_max, gains.placement_max)

    def apply(self, psi, rate, duty):
        """Shifts (n, legs, 2) and their rates for the legs' phases ``psi`` (n, legs)."""
        stride = np.floor(psi)
        last = stride[0] if self.stride is None else self.stride
        after = (stride > last[None, :])[..., None]          # touched down in this batch
        sigma = psi - stride
        span = np.maximum(1.0 - duty, 1e-6)
        s = np.clip((sigma - duty) / span, 0.0, 1.0)
        swing = (sigma >= duty)[..., None]
        w = smoothstep(s)[..., None]
        held = np.where(after, self.target, self.held[None, :, :])
        value = np.where(swing, (1.0 - w) * held + w * self.target, held)
        value_rate = np.where(swing, (self.target - held)
                              * (smoothstep_slope(s) * rate / span)[..., None], 0.0)
        self.held = np.where(after[-1], self.target, self.held)
        self.stride = stride[-1].copy()
        return value, value_rate

    def save(self):
        return (self.held.copy(), self.target.copy(),
                None if self.stride is None else self.stride.copy())

    def restore(self, saved):
        held, target, stride = saved
        self.held, self.target = held.copy(), target.copy()
        self.stride = None if stride is None else stride.copy()
