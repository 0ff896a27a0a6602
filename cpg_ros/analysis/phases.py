"""Period, amplitude and relative phases of periodic signals (paper §5, Table 4).

Convention of Table 4: the phase of signal j relative to signal 1 is phi_j with
x_j(t) = x_1(t + phi_j T), in cycles in [0, 1). Times of upward crossings of each signal's
mid level are located by ``model.crossings.upward_crossings``; if signal 1 crosses at
t_1, signal j crosses at t_1 - phi_j T (its crossing nearest t_1 is used).
"""

from dataclasses import dataclass

import numpy as np

from cpg_ros.model.crossings import circular_mean, upward_crossings


@dataclass
class PhaseEstimate:
    period: float          # model time (or seconds) per cycle of signal 1
    phases: np.ndarray     # phi_j for every signal, cycles in [0, 1); phases[0] == 0
    amplitudes: np.ndarray  # half the peak-to-peak swing of every signal
    spread: np.ndarray     # circular spread of phi_j over the cycles used, cycles
    cycles: int            # number of cycles of signal 1 used


def lags(ref, crossings, period):
    """Phase of a signal relative to the reference at each reference crossing ``ref``:
    (t_ref - t_j) / period mod 1, with t_j the signal's crossing *nearest* to t_ref (so a
    signal in phase is not measured against its previous, possibly transient, cycle).
    NaN where the signal has no crossing."""
    ref = np.asarray(ref, dtype=float)
    out = np.full(ref.size, np.nan)
    if crossings.size == 0:
        return out
    pos = np.clip(np.searchsorted(crossings, ref), 1, max(crossings.size - 1, 1))
    before = crossings[pos - 1]
    after = crossings[np.minimum(pos, crossings.size - 1)]
    nearest = np.where(np.abs(after - ref) < np.abs(ref - before), after, before)
    return np.mod((ref - nearest) / period, 1.0)


def estimate(t, signals, min_amplitude=1e-6):
    """Period and phases of the rows of ``signals`` (shape (m, T)) sampled at times ``t``.

    Returns ``None`` when signal 1 does not complete two cycles or some signal does not
    oscillate (swing below ``min_amplitude``).
    """
    t = np.asarray(t, dtype=float)
    signals = np.atleast_2d(np.asarray(signals, dtype=float))
    hi, lo = signals.max(axis=1), signals.min(axis=1)
    amplitudes = 0.5 * (hi - lo)
    if not np.all(np.isfinite(amplitudes)) or np.any(amplitudes < min_amplitude):
        return None
    levels = 0.5 * (hi + lo)
    ref = upward_crossings(t, signals[0], levels[0])
    if ref.size < 3:
        return None
    period = float(np.median(np.diff(ref)))
    phases = np.zeros(signals.shape[0])
    spread = np.zeros(signals.shape[0])
    for i in range(1, signals.shape[0]):
        cr = upward_crossings(t, signals[i], levels[i])
        if cr.size == 0:
            return None
        lag = lags(ref, cr, period)
        phases[i] = circular_mean(lag)
        spread[i] = float(np.max(np.abs(np.mod(lag - phases[i] + 0.5, 1.0) - 0.5)))
    return PhaseEstimate(period, phases, amplitudes, spread, int(ref.size - 1))
