"""Streaming estimate of stride frequency and relative leg phases from stamped samples.

``PhaseTracker`` keeps the latest samples of every leg in a ring buffer keyed by their
stamps (``add`` is O(legs); the buffer is bounded in samples and in time, so no work grows
with the length of the stream). ``estimate`` then works on the buffer only:

* Frequency: upward crossings of every leg's mid level (a Schmitt trigger at ±25 % of the
  half swing, so noise does not double-count), each located to a sub-sample time by a
  least-squares line through the samples between the two thresholds; per leg, a line fit of
  crossing time against cycle count gives the period.
* Phases: the fundamental Fourier coefficient of every leg over whole strides, integrating
  the piecewise-linear signal exactly against e^{-2 pi i f t} (non-uniform sample times are
  exact, and over a whole period the mean and every harmonic of the waveform drop out).
  Leg j relative to leg 1 is phi_j = arg(Z_j conj Z_1) / 2 pi, so x_j(t) = x_1(t + phi_j T),
  the convention of ``cpg_ros.analysis.phases`` and Table 4 of the paper. Strides are taken
  from the newest back, up to the window, while each agrees with the newer ones; right after
  a gait change the estimate therefore rests on the strides of the new gait only.
* With two or more strides the frequency is refined from the rotation of the coefficients
  from one stride to the next.
"""

from dataclasses import dataclass, field

import numpy as np

from cpg_ros.model.crossings import upward_crossings

HYSTERESIS = 0.25  # Schmitt thresholds at mid level ± this fraction of the half swing


@dataclass
class TrackEstimate:
    t: float                  # stamp of the newest sample, s
    frequency: float          # stride frequency, Hz (0 when no leg oscillates)
    phases: np.ndarray        # relative phase of every leg to leg 1, cycles in [0, 1)
    leg_frequencies: np.ndarray  # per-leg frequency from its own crossings, Hz (0 = none)
    swings: np.ndarray        # peak-to-peak swing of every leg over the newest stride
    strides: int              # whole strides the phases rest on
    spread: np.ndarray        # largest deviation of a stride's phase from the estimate
    ok: bool                  # phases and frequency are valid
    reason: str = ''          # why not, when not ok
    samples: int = 0          # samples in the buffer
    waveform: dict = field(default_factory=dict)  # per-leg data of the newest stride


def _regular_run(cr, med, tol):
    """Cycle numbers of the newest run of crossings whose intervals are each within ``tol``
    of a whole number of ``med`` (a missed crossing is bridged; a gait change or a glitch
    ends the run). Returns (times, cycle numbers)."""
    d = np.diff(cr)
    r = d / med
    k = np.round(r)
    good = (k >= 1) & (np.abs(r - k) < tol * np.maximum(k, 1))
    start = d.size
    while start > 0 and good[start - 1]:
        start -= 1
    return cr[start:], np.concatenate([[0.0], np.cumsum(k[start:])])


def period_from_crossings(cr, tol=0.15, med=None):
    """Period of a train of crossing times: a line fit of time against cycle number over
    the newest regular run (``_regular_run``; ``med`` the typical interval, default the
    median). ``None`` with fewer than two crossings."""
    crs = [np.asarray(c, dtype=float) for c in (cr if isinstance(cr, list) else [cr])]
    if med is None:
        diffs = np.concatenate([np.diff(c) for c in crs if c.size >= 2] or [np.empty(0)])
        if diffs.size == 0:
            return None
        med = float(np.median(diffs))
    if not med > 0:
        return None
    num = den = 0.0
    for c in crs:
        if c.size < 2:
            continue
        tt, n = _regular_run(c, med, tol)
        if tt.size < 2:
            continue
        nc = n - n.mean()
        num += float(np.dot(nc, tt - tt.mean()))
        den += float(np.dot(nc, nc))
    if not den > 0:
        return None
    return num / den


def fourier_blocks(t, x, t_end, period, blocks, t_ref):
    """Fundamental coefficient Z (shape (blocks, legs)) of the piecewise-linear signal on
    each whole-period block [t_end - (b+1) T, t_end - b T], b = 0 newest:
    Z = integral of x(t) exp(-2 pi i (t - t_ref) / T) dt."""
    edges = t_end - period * np.arange(blocks + 1)
    inner = edges[(edges > t[0]) & (edges < t[-1])]
    xe = np.column_stack([np.interp(inner, t, x[:, j]) for j in range(x.shape[1])]) \
        if inner.size else np.empty((0, x.shape[1]))
    tt = np.concatenate([t, inner])
    xx = np.concatenate([x, xe], axis=0)
    order = np.argsort(tt, kind='stable')
    tt, xx = tt[order], xx[order]
    keep = np.concatenate([[True], np.diff(tt) > 0])
    tt, xx = tt[keep], xx[keep]
    t0, t1 = tt[:-1], tt[1:]
    h = t1 - t0
    w = 2.0 * np.pi / period
    u = -1j * w
    e0 = np.exp(u * (t0 - t_ref))
    e1 = np.exp(u * (t1 - t_ref))
    i0 = (e1 - e0) / u                       # integral of e^{u t} over the segment
    i1 = (h * e1 / u - (e1 - e0) / (u * u)) / h  # integral of (t - t0)/h e^{u t}
    k0 = i0 - i1
    contrib = xx[:-1] * k0[:, None] + xx[1:] * i1[:, None]
    mid = 0.5 * (t0 + t1)
    bid = np.floor((t_end - mid) / period).astype(int)
    z = np.zeros((blocks, x.shape[1]), dtype=complex)
    sel = (bid >= 0) & (bid < blocks)
    for j in range(x.shape[1]):
        z[:, j] = np.bincount(bid[sel], weights=contrib[sel, j].real, minlength=blocks)[
            :blocks] + 1j * np.bincount(bid[sel], weights=contrib[sel, j].imag,
                                        minlength=blocks)[:blocks]
    return z


class PhaseTracker:
    """Ring buffer of stamped samples of ``legs`` signals and the estimate above.

    ``window_strides``: history an estimate uses (the phases use its whole strides);
    ``consistency``: a stride whose phases differ from the newer strides' estimate by more
    than this (cycles) ends the window; ``capacity``: samples kept at most.
    """

    def __init__(self, legs, window_strides=3.0, consistency=0.025, capacity=None):
        if legs < 1:
            raise ValueError(f'legs must be >= 1, got {legs}')
        self.legs = int(legs)
        self.window_strides = float(window_strides)
        self.consistency = float(consistency)
        if capacity is None:
            capacity = int(min(32768, max(2048, (1 << 22) // self.legs)))
        self.capacity = int(capacity)
        self._t = np.zeros(self.capacity)
        self._x = np.zeros((self.capacity, self.legs))
        self._head = 0       # next write position
        self._count = 0
        self.period = None   # last period estimate, s
        self.locked = False  # the last estimate succeeded (else the whole buffer is used)
        self.last_t = None

    def reset(self):
        """Forget every sample and the period (a clock reset)."""
        self._head = self._count = 0
        self.period, self.locked, self.last_t = None, False, None

    def __len__(self):
        return self._count

    def horizon(self):
        """Seconds of history kept: the window plus one stride (all of the buffer while
        the last estimate failed, so a wrong period cannot starve the next one)."""
        if self.period is None or not self.locked:
            return np.inf
        return (self.window_strides + 1.0) * self.period

    def add(self, t, values):
        """Append one sample; ``False`` (and nothing stored) unless ``t`` is later than the
        previous sample and every value is finite. O(legs)."""
        t = float(t)
        if self.last_t is not None and not t > self.last_t:
            return False
        v = np.asarray(values, dtype=float)
        if v.shape != (self.legs,) or not np.isfinite(t) or not np.all(np.isfinite(v)):
            return False
        self._t[self._head] = t
        self._x[self._head] = v
        self._head = (self._head + 1) % self.capacity
        self._count = min(self._count + 1, self.capacity)
        self.last_t = t
        # drop samples older than the horizon (amortised O(1): each leaves once)
        h = self.horizon()
        if np.isfinite(h):
            while self._count > 2:
                tail = (self._head - self._count) % self.capacity
                if self._t[tail] >= t - h:
                    break
                self._count -= 1
        return True

    def data(self):
        """The buffered samples, oldest first: (t, x)."""
        idx = (np.arange(self._head - self._count, self._head)) % self.capacity
        return self._t[idx], self._x[idx]

    def estimate(self):
        """Frequency and phases from the buffer (``TrackEstimate``; ``ok`` False with a
        ``reason`` when there is not enough to go on)."""
        zeros = np.zeros(self.legs)
        t, x = self.data()

        def fail(reason, swings=zeros, leg_f=zeros):
            self.locked = False
            return TrackEstimate(t=float(t[-1]) if t.size else 0.0, frequency=0.0,
                                 phases=zeros.copy(), leg_frequencies=leg_f, swings=swings,
                                 strides=0, spread=zeros.copy(), ok=False, reason=reason,
                                 samples=int(t.size))

        if t.size < 4:
            return fail('waiting for samples')
        t_end = float(t[-1])
        crossings, med, half = self._crossings(*self._window(t, x))
        leg_f = _leg_frequencies(crossings, med)
        # swing over the newest stride (or the window while the period is unknown)
        swings = 2 * half
        if self.period is not None:
            rs = np.searchsorted(t, t_end - self.period)
            if t.size - rs >= 2:
                swings = x[rs:].max(axis=0) - x[rs:].min(axis=0)
        if any(c.size == 0 for c in crossings):
            return fail('no rhythm on every leg' if any(c.size for c in crossings)
                        else 'no rhythm', swings, leg_f)
        period = period_from_crossings(crossings, med=med)
        if period is None or not period > 0:
            return fail('no regular rhythm', swings, leg_f)
        self.period = period
        self.locked = True
        blocks = int(min(np.floor(self.window_strides + 1e-9),
                         np.floor((t_end - t[0]) / period + 1e-9)))
        if blocks < 1:
            return fail('less than one stride of samples', swings, leg_f)
        z = fourier_blocks(t, x, t_end, period, blocks, t_ref=t_end)
        if np.any(np.abs(z[0]) == 0) or not np.all(np.isfinite(z)):
            return fail('no fundamental', swings, leg_f)
        phases, spread, used = self._phases(z, blocks)
        newest = {'t': t, 'x': x, 'period': period, 't_end': t_end}
        return TrackEstimate(t=t_end, frequency=_refined_frequency(z, used, period),
                             phases=phases, leg_frequencies=leg_f, swings=swings,
                             strides=used, spread=spread, ok=True, samples=int(t.size),
                             waveform=newest)

    def _window(self, t, x):
        """The samples the crossings and levels use: the window once locked, else all."""
        if self.period is not None and self.locked:
            start = np.searchsorted(t, float(t[-1]) - self.window_strides * self.period)
            if t.size - start >= 4:
                return t[start:], x[start:]
        return t, x

    def _crossings(self, tw, xw):
        """Every leg's upward crossings of its mid level (with hysteresis), the typical
        interval pooled over the legs (robust to a few irregular ones) and the legs'
        half swings."""
        hi, lo = xw.max(axis=0), xw.min(axis=0)
        level, half = 0.5 * (hi + lo), 0.5 * (hi - lo)
        crossings = [upward_crossings(tw, xw[:, j], level[j], HYSTERESIS * half[j])
                     if half[j] > 0 else np.empty(0) for j in range(self.legs)]
        diffs = np.concatenate([np.diff(c) for c in crossings if c.size >= 2]
                               or [np.empty(0)])
        return crossings, float(np.median(diffs)) if diffs.size else 0.0, half

    def _phases(self, z, blocks):
        """Phases relative to leg 1 from the strides' Fourier coefficients ``z`` (newest
        first), accumulated while the strides agree within ``consistency``: (phases,
        spread, strides used)."""
        rel = z * np.conj(z[:, :1])
        acc = rel[0].copy()
        used = 1
        for b in range(1, blocks):
            dev = np.abs(np.angle(np.exp(1j * (np.angle(rel[b]) - np.angle(acc))))) / (
                2 * np.pi)
            if np.max(dev) > self.consistency or np.any(np.abs(rel[b]) == 0):
                break
            acc += rel[b]
            used += 1
        phases = np.mod(np.angle(acc) / (2 * np.pi), 1.0)
        phases[0] = 0.0
        phases[np.isclose(phases, 1.0, rtol=0, atol=1e-12)] = 0.0
        spread = np.zeros(self.legs)
        for b in range(used):
            spread = np.maximum(spread, np.abs(np.angle(rel[b] * np.conj(acc))) / (2 * np.pi))
        return phases, spread, used


def _leg_frequencies(crossings, med):
    """Each leg's own frequency from its crossings (0 where it has none)."""
    out = np.zeros(len(crossings))
    if med > 0:
        for j, c in enumerate(crossings):
            p = period_from_crossings(c, med=med)
            if p is not None and p > 0:
                out[j] = 1.0 / p
    return out


def _refined_frequency(z, used, period):
    """1 / period, refined by the rotation of the coefficients from one stride to the next
    (older -> newer) when several strides agree."""
    freq = 1.0 / period
    if used >= 2:
        rot = np.sum(z[:used - 1] * np.conj(z[1:used]))
        if abs(rot) > 0:
            f_ref = freq + np.angle(rot) / (2 * np.pi * period)
            if np.isfinite(f_ref) and abs(f_ref - freq) < 0.1 * freq:
                return float(f_ref)
    return float(freq)
