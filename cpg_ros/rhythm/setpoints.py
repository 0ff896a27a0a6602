"""From normalised cell signals to joint setpoints (hip from x, knee from y).

position = offset + amplitude * signal, velocity = its time derivative. A change of an
amplitude or offset is not applied at once (that would jump): the value moves linearly to
the new target over ``ramp_strides`` strides (a ``Ramp`` in seconds, at the stride
frequency of the change).
"""

import numpy as np

from cpg_ros.rhythm.ramp import Ramp

FIELDS = ('hip_amplitude', 'hip_offset', 'knee_amplitude', 'knee_offset')


class SetpointMap:
    def __init__(self, legs, hip_amplitude=0.3, hip_offset=0.0, knee_amplitude=0.3,
                 knee_offset=0.0, ramp_strides=1.0):
        self.legs = int(legs)
        self.ramp_strides = float(ramp_strides)
        self.ramps = [Ramp.held(float(v)) for v in (hip_amplitude, hip_offset,
                                                    knee_amplitude, knee_offset)]
        self.value = np.array([r.value for r in self.ramps])   # as FIELDS, now
        self.slope = np.zeros(4)      # their rates, per second (0 unless ramping)
        self.position = np.zeros(2 * self.legs)
        self.velocity = np.zeros(2 * self.legs)

    def set(self, name, value, stride_frequency):
        """Aim ``name`` (one of ``FIELDS``) at ``value``, reached in ``ramp_strides``."""
        i = FIELDS.index(name)
        self.ramps[i].retarget(float(value), self.ramp_strides / max(stride_frequency, 1e-9))
        self._present(i)

    @property
    def ramping(self):
        return not all(r.done for r in self.ramps)

    def _present(self, i):
        r = self.ramps[i]
        self.value[i], self.slope[i] = r.value, r.rate_at(r.progress)

    def advance(self, dt):
        for i, r in enumerate(self.ramps):
            if not r.done:
                r.advance(dt)
                self._present(i)

    def apply(self, signal, rate):
        """``signal``, ``rate``: (2, legs) normalised x/y and their time derivatives.
        Fills ``position`` and ``velocity``, interleaved hip, knee per leg."""
        p = self.position.reshape(self.legs, 2).T   # views: p[0] = hips, p[1] = knees
        v = self.velocity.reshape(self.legs, 2).T
        slope = self.slope[:, None] if self.ramping else None
        _fill(p, v, signal, rate, self.value[:, None], slope)
        return self.position, self.velocity

    def run(self, signal, rate, dt):
        """For each of n samples, ``advance(dt)`` then ``apply``: ``signal``, ``rate`` (n, 2,
        legs) -> positions and velocities (n, 2 legs), hip, knee per leg."""
        n = signal.shape[0]
        pos = np.empty((n, self.legs, 2))
        vel = np.empty((n, self.legs, 2))
        value, slope = self.value[:, None], None
        moving = [i for i, r in enumerate(self.ramps) if not r.done]
        if n and moving:
            value = np.repeat(value[None], n, axis=0)       # (n, 4, 1)
            slope = np.repeat(self.slope[None, :, None], n, axis=0)
            steps = np.full(n + 1, float(dt))
            for i in moving:
                r = self.ramps[i]
                steps[0] = r.progress
                progress = np.add.accumulate(steps)[1:]      # added up as ``advance`` does
                value[:, i, 0] = r.value_at(progress)
                slope[:, i, 0] = r.rate_at(progress)
                r.move_to(progress[-1])
                self._present(i)
        _fill(pos.transpose(0, 2, 1), vel.transpose(0, 2, 1), signal, rate, value, slope)
        return pos.reshape(n, 2 * self.legs), vel.reshape(n, 2 * self.legs)

    def save(self):
        return tuple(r.save() for r in self.ramps)

    def restore(self, saved):
        for i, (r, s) in enumerate(zip(self.ramps, saved)):
            r.restore(s)
            self._present(i)


def _fill(p, v, signal, rate, value, slope):
    """p = offset + amplitude * signal and v = its time derivative, (..., 2, legs) views of
    the interleaved output, from ``value`` and ``slope`` (..., 4, 1, as ``FIELDS``; slope
    None: not ramping)."""
    amp, off = value[..., 0::2, :], value[..., 1::2, :]   # (hip, knee) rows
    np.multiply(signal, amp, out=p)
    p += off
    np.multiply(rate, amp, out=v)
    if slope is not None:   # ramping: d/dt (offset + amplitude * signal)
        v += slope[..., 0::2, :] * signal
        v += slope[..., 1::2, :]
