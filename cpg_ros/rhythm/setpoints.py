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
        if not np.count_nonzero(self.slope):  # not ramping
            return
        step = self.slope * dt
        left = self.target - self.value
        done = np.abs(step) >= np.abs(left)
        self.value = np.where(done, self.target, self.value + step)
        self.slope[done] = 0.0

    def apply(self, signal, rate):
        """``signal``, ``rate``: (2, legs) normalised x/y and their time derivatives.
        Fills ``position`` and ``velocity``, interleaved hip, knee per leg."""
        pos, vel = self.position, self.velocity
        amp, off = self.value[0::2, None], self.value[1::2, None]  # (hip, knee) columns
        p = pos.reshape(self.legs, 2).T   # views: p[0] = pos[0::2] (hips), p[1] = knees
        v = vel.reshape(self.legs, 2).T
        np.multiply(signal, amp, out=p)
        p += off
        np.multiply(rate, amp, out=v)
        if np.count_nonzero(self.slope):  # ramping: d/dt (offset + amplitude * signal)
            v += self.slope[0::2, None] * signal
            v += self.slope[1::2, None]
        return pos, vel

    def run(self, signal, rate, dt):
        """For each of n samples, ``advance(dt)`` then ``apply``: ``signal``, ``rate`` (n, 2,
        legs) -> positions and velocities (n, 2 legs), hip, knee per leg. Without a ramp, all
        samples at once."""
        n = signal.shape[0]
        pos = np.empty((n, self.legs, 2))
        vel = np.empty((n, self.legs, 2))
        if np.count_nonzero(self.slope):   # ramping: sample by sample
            for i in range(n):
                self.advance(dt)
                p, v = self.apply(signal[i], rate[i])
                pos[i].reshape(-1)[:] = p
                vel[i].reshape(-1)[:] = v
            return pos.reshape(n, 2 * self.legs), vel.reshape(n, 2 * self.legs)
        amp, off = self.value[0::2, None], self.value[1::2, None]
        p = pos.transpose(0, 2, 1)         # views (n, 2, legs)
        np.multiply(signal, amp, out=p)
        p += off
        np.multiply(rate, amp, out=vel.transpose(0, 2, 1))
        return pos.reshape(n, 2 * self.legs), vel.reshape(n, 2 * self.legs)

    def save(self):
        return self.value.copy(), self.target.copy(), self.slope.copy()

    def restore(self, saved):
        value, target, slope = saved
        self.value, self.target, self.slope = value.copy(), target.copy(), slope.copy()
