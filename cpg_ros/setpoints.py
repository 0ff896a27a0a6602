"""From normalised cell signals to joint setpoints (hip from x, knee from y).

position = offset + amplitude * signal, velocity = its time derivative. A change of an
amplitude or offset is not applied at once (that would jump): the value moves linearly to
the new target over ``ramp_strides`` strides.
"""

import numpy as np

FIELDS = ('hip_amplitude', 'hip_offset', 'knee_amplitude', 'knee_offset')


class SetpointMap:
    def __init__(self, legs, hip_amplitude=0.3, hip_offset=0.0, knee_amplitude=0.3,
                 knee_offset=0.0, ramp_strides=1.0):
        self.legs = int(legs)
        self.ramp_strides = float(ramp_strides)
        self.value = np.array([hip_amplitude, hip_offset, knee_amplitude, knee_offset], float)
        self.target = self.value.copy()
        self.slope = np.zeros(4)      # per second, while ramping
        self.position = np.zeros(2 * self.legs)
        self.velocity = np.zeros(2 * self.legs)

    def set(self, name, value, stride_frequency):
        """Aim ``name`` (one of ``FIELDS``) at ``value``, reached in ``ramp_strides``."""
        i = FIELDS.index(name)
        self.target[i] = float(value)
        duration = self.ramp_strides / max(stride_frequency, 1e-9)
        self.slope[i] = (self.target[i] - self.value[i]) / duration

    @property
    def ramping(self):
        return bool(np.any(self.slope))

    def advance(self, dt):
        if not self.ramping:
            return
        step = self.slope * dt
        left = self.target - self.value
        done = np.abs(step) >= np.abs(left)
        self.value = np.where(done, self.target, self.value + step)
        self.slope[done] = 0.0

    def apply(self, signal, rate):
        """``signal``, ``rate``: (2, legs) normalised x/y and their time derivatives.
        Fills ``position`` and ``velocity``, interleaved hip, knee per leg."""
        amp_h, off_h, amp_k, off_k = self.value
        s_h, o_h, s_k, o_k = self.slope
        pos, vel = self.position, self.velocity
        pos[0::2] = off_h + amp_h * signal[0]
        pos[1::2] = off_k + amp_k * signal[1]
        vel[0::2] = amp_h * rate[0] + s_h * signal[0] + o_h
        vel[1::2] = amp_k * rate[1] + s_k * signal[1] + o_k
        return pos, vel
