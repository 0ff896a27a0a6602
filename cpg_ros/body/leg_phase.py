"""Each leg's phase in its stride, read from its own cell of the network.

A leg cell's state (x, y), normalised by the ranges of the active gait's limit cycle
(``PatternGenerator.output``: the centre of the ranges at 0, half-widths 1), goes round the
centre once a cycle (clockwise in the (x, y) plane: FitzHugh–Nagumo, eq. 14). Its angle
about the centre, measured from the point where x rises through its mid level, grows
monotonically but not uniformly in time; ``PhaseMap`` turns it into the cycle's
time-phase with a table built once from the limit cycle (cell 1's waveform, which every
leg cell follows shifted in time, x_j(t) = x_1(t + phi_j)). Phase 0 is the cell's x rising
through its mid level, which the output stage takes as the leg's touch-down.

``LegPhase`` tracks the phases of a stream of samples: unwrapped (whole strides counted),
continuous through a gait switch (the maps of the two gaits are blended with the switch's
weight, as the generator blends their waveforms and ranges), never running backward (a
sample whose phase is behind the last one holds it), and with its rate from the state's
time derivative by the chain rule. A cell too near the centre (the stand, the start of a
switch from it) holds its phase with rate 0: no NaN.
"""

import numpy as np

from cpg_ros.rhythm.pattern_generator import normalisation
from cpg_ros.rhythm.ramp import Ramp

TWO_PI = 2.0 * np.pi


def cell_angle(u, v):
    """Angle (rad, in [0, 2 pi)) of normalised cell states (u, v) about the centre, growing
    in time, 0 where u rises through 0 (at the top of the cycle: v > 0)."""
    return np.mod(np.arctan2(-v, u) + 0.5 * np.pi, TWO_PI)


def angle_rate(u, v, du, dv, r2=None):
    """d/dt of ``cell_angle`` from the states' time derivatives (chain rule)."""
    if r2 is None:
        r2 = u * u + v * v
    return (v * du - u * dv) / np.maximum(r2, 1e-300)


class PhaseMap:
    """Angle -> time-phase of one gait's cycle, tabulated on a uniform angle grid with the
    slope d phase / d angle (from a periodic cubic spline through the cycle's samples)."""

    def __init__(self, angles, phases, bins=2048):
        """``angles``: increasing (rad, spanning less than a turn), ``phases``: the
        cycle's time-phase there (cycles)."""
        angles = np.asarray(angles, dtype=float)
        phases = np.asarray(phases, dtype=float)
        if np.any(np.diff(angles) <= 0.0) or angles[-1] - angles[0] >= TWO_PI:
            raise ValueError('the cell angle does not grow monotonically over the cycle')
        # phase - angle / 2 pi is periodic in the angle: a periodic spline, closed
        excess = phases - angles / TWO_PI
        from scipy.interpolate import CubicSpline   # here: a node without a robot needs none
        spline = CubicSpline(np.append(angles, angles[0] + TWO_PI),
                             np.append(excess, excess[0]), bc_type='periodic',
                             extrapolate='periodic')
        self.bins = int(bins)
        self.step = TWO_PI / self.bins
        grid = np.arange(self.bins + 1) * self.step
        self.table = spline(grid) + grid / TWO_PI
        self.slope = spline(grid, 1) + 1.0 / TWO_PI
        if np.any(self.slope <= 0.0):
            raise ValueError('the angle-to-phase map is not increasing')

    @classmethod
    def from_cycle(cls, cycle, bins=2048):
        """The map of a ``LimitCycle`` (cell 1's waveform, normalised by the cycle's
        ranges as ``PatternGenerator.output`` does)."""
        mid, half = normalisation(cycle.lo, cycle.hi)
        w = cycle.waveform()
        u = (w[:, 0] - mid[0]) / half[0]
        v = (w[:, 1] - mid[1]) / half[1]
        ang = np.unwrap(cell_angle(u, v))
        phases = np.arange(w.shape[0]) / w.shape[0]
        # phase 0 is u rising through 0: angle 0 (up to the tabulation); shift to it
        ang = ang - TWO_PI * np.floor(ang[0] / TWO_PI + 0.5)
        return cls(ang, phases, bins)

    @classmethod
    def uniform(cls, bins=2048):
        """Phase = angle / 2 pi (for the stand, which has no cycle)."""
        n = 64
        a = TWO_PI * np.arange(n) / n
        return cls(a, a / TWO_PI, bins)

    def lookup(self, angle):
        """Phase in cycles (about [0, 1)) and d phase / d angle at ``angle`` (rad,
        [0, 2 pi))."""
        return _at((self.table, self.slope), *_cell(angle, self.bins))


def _cell(angle, bins):
    """The cell i of a uniform grid of ``bins`` cells over a turn that holds ``angle``
    (rad, [0, 2 pi)), and the fraction f of the cell below it."""
    pos = angle / (TWO_PI / bins)
    i = np.clip(pos.astype(np.intp), 0, bins - 1)
    return i, pos - i


def _at(tables, i, f):
    """Tables on that grid (bins + 1 points) at cell i, fraction f: linearly interpolated,
    a tuple."""
    return tuple(t[i] * (1.0 - f) + t[i + 1] * f for t in tables)


def _blended(a, b, w):
    """Two (phase, slope) pairs blended with weight ``w`` (0: ``a``, 1: ``b``), the phase
    the short way round the cycle."""
    (pa, sa), (pb, sb) = a, b
    return pa + w * (np.mod(pb - pa + 0.5, 1.0) - 0.5), (1.0 - w) * sa + w * sb


def normalise(states, lo, hi, legs, derivatives=None):
    """Raw network states (n, size) (x_1..x_N then y_1..y_N) -> the leg cells' normalised
    (u, v) (n, 2, legs), and likewise their derivatives if given."""
    states = np.atleast_2d(np.asarray(states, dtype=float))
    n, size = states.shape
    cells = size // 2
    mid, half = normalisation(lo, hi)
    mid, half = mid[:2, None], half[:2, None]
    u = (states.reshape(n, 2, cells)[:, :, :legs] - mid) / half
    if derivatives is None:
        return u, None
    d = np.atleast_2d(np.asarray(derivatives, dtype=float))
    return u, d.reshape(n, 2, cells)[:, :, :legs] / half


class LegPhase:
    """Leg phases of a stream of samples, see the module docstring.

    ``maps``: gait name -> ``PhaseMap`` (``maps_for`` builds them from limit cycles); a
    gait without a map (the stand) keeps the map in use. ``gait``: the starting gait.
    ``min_radius``: a normalised cell state nearer the centre than this holds its phase.
    """

    def __init__(self, maps, legs, gait=None, min_radius=0.05):
        self.maps = dict(maps)
        self.legs = int(legs)
        self.min_radius = float(min_radius)
        first = self.maps.get(gait) or PhaseMap.uniform()
        # the blend of two maps' (table, slope), its progress the switch's weight (0..1)
        self._blend = Ramp.held((first.table, first.slope))
        self.gait = gait
        self.reset()

    def reset(self):
        """Forget the history: the next sample's phase is taken as it is."""
        self.raw = None          # (legs,): the last raw phase, unwrapped
        self.phase = None        # (legs,): the last phase given (raw, clamped)

    def switch(self, gait):
        """The map moves to ``gait``'s (from the blend in use now) with the weights given
        to ``update``: the generator's switch weight, 0 at its start, 1 at its end."""
        blend = self._blend
        now = _blended(blend.start, blend.end, blend.weight)
        pmap = self.maps.get(gait)
        blend.retarget((pmap.table, pmap.slope) if pmap is not None else now, start=now)
        self.gait = gait

    def instantaneous(self, value, rate=None, weight=None):
        """Phase in [0, 1) (n, legs) of each sample alone, its rate (1/s; zeros if ``rate``
        is None), and the mask of the samples far enough from the centre to count.
        ``value``, ``rate``: (n, 2, legs) normalised cell states and their time
        derivatives (``PatternGenerator.output`` / ``run``); ``weight``: (n,) the switch's
        weight at each sample (None: the new gait's map alone)."""
        value = np.asarray(value, dtype=float)
        u, v = value[:, 0, :], value[:, 1, :]
        r2 = u * u + v * v
        valid = np.isfinite(r2) & (r2 >= self.min_radius * self.min_radius)
        ang = np.where(valid, cell_angle(u, v), 0.0)
        blend = self._blend
        i, f = _cell(ang, blend.end[0].size - 1)
        ph, sl = _at(blend.end, i, f)
        if weight is not None and blend.start is not blend.end:
            w = blend.weight_at(np.asarray(weight, dtype=float)).reshape(-1, 1)
            ph, sl = _blended(_at(blend.start, i, f), (ph, sl), w)
            blend.move_to(w[-1, 0])
        elif weight is None:
            blend.move_to(blend.length)
        ph = np.mod(ph, 1.0)
        if rate is None:
            return ph, np.zeros_like(ph), valid
        rate = np.asarray(rate, dtype=float)
        dang = angle_rate(u, v, rate[:, 0, :], rate[:, 1, :], r2)
        return ph, np.where(valid & np.isfinite(dang), sl * dang, 0.0), valid

    def update(self, value, rate=None, weight=None):
        """The tracked phases (n, legs), in cycles counted since the start (the stride
        number plus the phase in [0, 1)), and their rates (1/s), of the next n samples (see
        ``instantaneous`` for the arguments)."""
        ph, dph, valid = self.instantaneous(value, rate, weight)
        n = ph.shape[0]
        if n == 0:
            return np.empty((0, self.legs)), np.empty((0, self.legs))
        if self.raw is None:
            first = np.where(valid[0], ph[0], 0.0)
            self.raw = first.copy()
            self.phase = first.copy()
        # unwrap: each increment taken in [-1/2, 1/2); an invalid sample holds, and the
        # next valid one steps from the value held
        if np.all(valid):
            prev = np.concatenate([np.mod(self.raw, 1.0)[None, :], ph[:-1]], axis=0)
            steps = np.mod(ph - prev + 0.5, 1.0) - 0.5
        else:
            steps = np.empty_like(ph)
            last = np.mod(self.raw, 1.0)
            for i in range(n):
                steps[i] = np.where(valid[i], np.mod(ph[i] - last + 0.5, 1.0) - 0.5, 0.0)
                last = np.where(valid[i], ph[i], last)
        raw = self.raw + np.cumsum(steps, axis=0)
        out = np.maximum.accumulate(np.concatenate([self.phase[None, :], raw], axis=0),
                                    axis=0)
        held = raw <= out[:-1]          # not ahead of the phase given before: held, rate 0
        out = out[1:]
        rates = np.where(held | ~valid, 0.0, np.maximum(dph, 0.0))
        self.raw = raw[-1].copy()
        self.phase = out[-1].copy()
        return out, rates

    def update_states(self, states, derivatives=None, lo=None, hi=None, weight=None):
        """``update`` from raw network states (n, size) (x_1..x_N then y_1..y_N) and their
        time derivatives (per second) or None, normalised by the ranges ``lo``, ``hi``
        (``LimitCycle.lo``/``hi``, or ``PatternGenerator.ranges()`` during a switch)."""
        value, rate = normalise(states, lo, hi, self.legs, derivatives)
        return self.update(value, rate, weight)

    def save(self):
        return (None if self.raw is None else self.raw.copy(),
                None if self.phase is None else self.phase.copy(),
                self._blend.save(), self.gait)

    def restore(self, saved):
        raw, phase, blend, self.gait = saved
        self._blend.restore(blend)
        self.raw = None if raw is None else raw.copy()
        self.phase = None if phase is None else phase.copy()


def maps_for(cycles, bins=2048):
    """gait name -> ``PhaseMap`` for a dict of ``LimitCycle``."""
    return {name: PhaseMap.from_cycle(c, bins) for name, c in cycles.items()}
