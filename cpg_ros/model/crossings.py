"""Where a sampled signal rises through a level, and the mean of phases on the circle:
the primitives below both the limit cycles (``rhythm.limit_cycle``) and the phase
estimates of recorded signals (``analysis``)."""

import numpy as np


def upward_crossings(t, x, level, band=0.0):
    """Times where ``x`` (sampled at ``t``) rises through ``level``.

    With ``band`` 0: every sample pair that goes from below the level to at or above it,
    located by linear interpolation. With ``band`` > 0 (a Schmitt trigger, for noisy
    signals): rises from below ``level - band`` to above ``level + band``, each located at
    the zero of a least-squares line through the samples from the last one below the lower
    threshold to the first one above the upper one (sub-sample, and averaging the noise of
    the samples on the way).
    """
    t = np.asarray(t, dtype=float)
    s = np.asarray(x, dtype=float) - level
    if band <= 0.0:
        idx = np.nonzero((s[:-1] < 0.0) & (s[1:] >= 0.0))[0]
        frac = s[idx] / (s[idx] - s[idx + 1])
        return t[idx] + frac * (t[idx + 1] - t[idx])
    n = s.size
    if n < 2:
        return np.empty(0)
    mark = np.zeros(n, dtype=np.int8)
    mark[s < -band] = -1
    mark[s > band] = 1
    nz = np.nonzero(mark)[0]
    if nz.size < 2:
        return np.empty(0)
    m = mark[nz]
    up = np.nonzero((m[:-1] < 0) & (m[1:] > 0))[0]
    out = np.empty(up.size)
    for i, u in enumerate(up):
        a, b = nz[u], nz[u + 1]  # last sample below, first above
        tt = t[a:b + 1]
        ss = s[a:b + 1]
        if b - a == 1:
            out[i] = tt[0] + ss[0] / (ss[0] - ss[1]) * (tt[1] - tt[0])
            continue
        tc = tt - tt.mean()
        var = float(np.dot(tc, tc))
        slope = float(np.dot(tc, ss - ss.mean())) / var if var > 0 else 0.0
        if slope <= 0:
            out[i] = tt[0] + 0.5 * (tt[-1] - tt[0])
        else:
            out[i] = min(max(tt.mean() - ss.mean() / slope, tt[0]), tt[-1])
    return out


def circular_mean(phases, axis=None):
    """Mean of phases in cycles, in [0, 1): a number, or an array along ``axis``."""
    z = np.mean(np.exp(2j * np.pi * np.asarray(phases, dtype=float)), axis=axis)
    mean = np.mod(np.angle(z) / (2.0 * np.pi), 1.0)
    return float(mean) if axis is None else mean
