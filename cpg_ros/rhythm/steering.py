"""Steered gait switches: the network pushed along a reference from one pattern to another.

Carrying the state over to the new parameters often fails (each gait's symmetric state lies
in an invariant subspace of the others' dynamics), and restarting near the stand is slow
(the walk grows at 0.0034 per time unit). So a switch *steers*: for ``duration`` strides the
new gait's network is integrated with an added input K (r(t) - z), where the reference r(t)
moves every cell smoothly from its phase in the old pattern to its phase in the new one, and
from the old waveform to the new one; then K is released over ``hold`` strides, with the
state on the new gait's limit cycle. The published values are those of the integrated
network.

A ``Shape`` is what a reference is made of (a gait's limit cycle, the stand, or a switch
caught half-way); a ``Transition`` is one switch, and ``Transition.integrate`` its RK4. The
cells of a primary gait follow one waveform (cell 1's, shifted by each cell's phase); those
of a secondary gait (Table 4) two, so its shape holds every cell's own waveform
(``LimitCycle.cell_waveforms``), and a blend with it is made per cell.
"""

from dataclasses import dataclass

import numpy as np

from cpg_ros.model.rk4 import rk4
from cpg_ros.rhythm.ramp import smoothstep


@dataclass
class Shape:
    """What a steering reference is made of: cell 1's waveform over one cycle (samples, dim),
    or every cell's (samples, dim, cells) where they differ, every cell's phase, the
    variable ranges and the period."""

    waveform: np.ndarray
    phases: np.ndarray
    lo: np.ndarray
    hi: np.ndarray
    period: float


def cycle_shape(cycle):
    wave = cycle.cell_waveforms() if cycle.two_waveforms else cycle.waveform()
    return Shape(wave, cycle.phases.copy(), cycle.lo.copy(), cycle.hi.copy(), cycle.period)


def per_cell(waveform, cells):
    """A waveform as every cell's, (samples, dim, cells) (a view where it is one for all)."""
    if waveform.ndim == 3:
        return waveform
    return np.broadcast_to(waveform[:, :, None], waveform.shape + (cells,))


def stand_shape(equilibrium, like):
    """The stand as a shape: a constant waveform, keeping ``like``'s phases, ranges and
    period (so that the clock and the normalisation carry on)."""
    samples = like.waveform.shape[0]
    wave = np.repeat(np.asarray(equilibrium, dtype=float)[None, :], samples, axis=0)
    return Shape(wave, like.phases.copy(), like.lo.copy(), like.hi.copy(), like.period)


def sample_waveform(waveform, phases):
    """waveform (samples, dim), or every cell's (samples, dim, cells), at ``phases`` (...,
    cells) -> (..., dim, cells), linearly interpolated."""
    samples = waveform.shape[0]
    pos = np.mod(phases, 1.0) * samples
    i0 = pos.astype(np.intp)
    frac = (pos - i0)[..., None]
    i0 %= samples
    i1 = i0 + 1
    i1 %= samples
    if waveform.ndim == 3:    # cell m's own waveform: entry [i, :, m]
        cells = np.arange(waveform.shape[2])
        out = waveform[i0, :, cells] * (1.0 - frac)
        out += waveform[i1, :, cells] * frac
        return np.swapaxes(out, -1, -2)
    out = waveform[i0] * (1.0 - frac)
    out += waveform[i1] * frac
    return np.swapaxes(out, -1, -2)


class Transition:
    """A steered switch from shape ``src`` to shape ``dst``, starting at cell 1's reference
    phase ``theta`` (cycles): ``duration`` strides of steering at gain ``gain`` (ramped in
    over its first fifth), then ``hold`` strides of release.

    ``src_field``: the old gait's vector field, for a switch between networks whose stands
    differ (a Table 4 gait's cells have their own a): then the field integrated moves from
    the old network's to the new one's with the reference's weight, since the new field at
    the old state is far from the old one (a step in every velocity at the switch); None:
    the new network's field from the start (gaits that share the stand, Table 5's)."""

    def __init__(self, src, dst, theta, duration, hold, gain, src_field=None):
        self.src, self.dst = src, dst
        self.theta = theta                     # cell 1's reference phase, cycles
        self.duration, self.hold = duration, hold
        self.gain = gain
        self.src_field = src_field
        self.progress = 0.0                    # strides since the start
        self.delta = np.mod(dst.phases - src.phases + 0.5, 1.0) - 0.5  # in [-0.5, 0.5)
        self._both = None   # both waveforms side by side: one lookup for the two
        a, b = src.waveform, dst.waveform
        if a.shape[0] == b.shape[0]:
            if a.ndim == 3 or b.ndim == 3:
                cells = src.phases.size
                a, b = per_cell(a, cells), per_cell(b, cells)
            self._both = np.concatenate([a, b], axis=1)

    @property
    def length(self):
        return self.duration + self.hold

    @property
    def done(self):
        return self.progress >= self.length

    def weight(self, progress=None):
        """How far the reference has moved from the old shape to the new one (0..1)."""
        p = self.progress if progress is None else progress
        return smoothstep(p / self.duration)

    def gains(self, progress):
        """The steering gain K at ``progress`` (strides; a number or an array)."""
        p = np.asarray(progress, dtype=float)
        ramp_in = smoothstep(p / (0.2 * self.duration))   # the start may not sit on the ref
        release = 1.0 - smoothstep((p - self.duration) / self.hold)
        out = self.gain * np.where(p < 0.2 * self.duration, ramp_in,
                                   np.where(p > self.duration, release, 1.0))
        return float(out) if out.ndim == 0 else out

    def period(self, progress=None):
        w = self.weight(progress)
        return (1.0 - w) * self.src.period + w * self.dst.period

    def ranges(self):
        w = self.weight()
        return (1.0 - w) * self.src.lo + w * self.dst.lo, (1.0 - w) * self.src.hi + w * (
            self.dst.hi)

    def references(self, theta, progress):
        """The steering target at many (theta, progress), arrays of one shape S -> S +
        (dim, cells), in one lookup of both waveforms."""
        w = smoothstep(np.asarray(progress, dtype=float) / self.duration)[..., None]
        ph = np.asarray(theta, dtype=float)[..., None] + self.src.phases + w * self.delta
        if self._both is not None:
            ab = sample_waveform(self._both, ph)
            dim = self.src.waveform.shape[1]
            a, b = ab[..., :dim, :], ab[..., dim:, :]
        else:
            a = sample_waveform(self.src.waveform, ph)
            b = sample_waveform(self.dst.waveform, ph)
        w = w[..., None]
        return a * (1.0 - w) + w * b

    def field(self, z, rhs, weight=None):
        """The networks' part of the steered field at ``z``: the new one's, ``rhs``, or the
        blend with ``src_field`` at ``weight`` (default the switch's weight now)."""
        if self.src_field is None:
            return rhs(z)
        w = self.weight() if weight is None else float(weight)
        if w >= 1.0:
            return rhs(z)
        return (1.0 - w) * self.src_field(z) + w * rhs(z)

    def snapshot(self):
        """The shape the reference has now (to start another switch from mid-way)."""
        w = self.weight()
        a, b = self.src.waveform, self.dst.waveform
        if a.ndim == 3 or b.ndim == 3:
            cells = self.src.phases.size
            a, b = per_cell(a, cells), per_cell(b, cells)
        wave = (1.0 - w) * a + w * b
        lo, hi = self.ranges()
        return Shape(wave, np.mod(self.src.phases + w * self.delta, 1.0), lo, hi,
                     self.period())

    def integrate(self, z, strides, h_max, rhs=None):
        """Steer the state ``z`` for ``strides`` strides (at most what is left): RK4 on
        rhs(z) + K (r - z) (rhs None: the stand's network is not integrated, the state just
        follows the reference), in steps of at most ``h_max`` model time. Every stage's
        reference and gain are looked up in one go. Advances ``progress`` and ``theta``;
        returns (new state, (gain, reference) at the end, for the velocities)."""
        steps = max(1, int(np.ceil(strides * self.period() / h_max - 1e-9)))
        ds = strides / steps
        k = np.arange(steps) * ds
        p0, th0 = self.progress + k, self.theta + k
        stage = np.array([0.0, 0.5 * ds, ds])
        ps = p0[:, None] + stage
        refs = self.references(th0[:, None] + stage, ps).reshape(steps, 3, -1)
        gains = self.gains(ps)
        hs = [ds * self.period(p) for p in p0.tolist()]
        blend = self.src_field
        weights = smoothstep(ps / self.duration) if blend is not None else None

        def field(i, s, v):
            out = refs[i, s] - v
            out *= gains[i, s]
            if rhs is not None:
                out += self.field(v, rhs, None if blend is None else weights[i, s])
            return out
        z = rk4(field, z, hs, steps)
        self.progress, self.theta = float(p0[-1] + ds), float(th0[-1] + ds)
        return z, (float(gains[-1, 2]), refs[-1, 2])
