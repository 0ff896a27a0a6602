"""Measuring a gait switch of the pattern generator, offline (used by tests, benchmarks
and ``cpg plot --switch``).

A trial runs ``PatternGenerator`` at a fixed tick rate: steady in gait A, then a switch to
B. From the published hip signals (normalised x of every leg) it finds the upward
crossings of each leg, the phase of every leg relative to leg 1 at each crossing of leg 1
(Table 4 convention), and the first crossing after which every leg stays within the
tolerance of B's pattern.
"""

from dataclasses import dataclass

import numpy as np

from cpg_ros.analysis.phases import lags
from cpg_ros.model.crossings import upward_crossings
from cpg_ros.model.symmetry import circular_distance


@dataclass
class SwitchTrial:
    t: np.ndarray            # sample times, s (switch at t = 0)
    hip: np.ndarray          # (legs, samples): normalised x of every leg
    knee: np.ndarray         # (legs, samples): normalised y
    phase_times: np.ndarray  # crossings of leg 1 where phases were measured, s
    phases: np.ndarray       # (len(phase_times), legs)
    strides_to_land: float   # strides from the switch until the pattern holds (inf: never)
    max_step: float          # largest sample-to-sample change of any signal after switch
    steady_step: float       # the same over a steady stretch of the target gait


def leg_phases(t, hip, stride_period):
    """At every upward crossing of leg 1: every leg's phase relative to leg 1 (cycles)."""
    cross = [upward_crossings(t, row, 0.0) for row in hip]
    ref = cross[0]
    out = np.zeros((ref.size, hip.shape[0]))
    for j in range(1, hip.shape[0]):
        out[:, j] = lags(ref, cross[j], stride_period)
    return ref, out


def _max_step(values):
    return float(np.max(np.abs(np.diff(values, axis=1)))) if values.shape[1] > 1 else 0.0


def run_switch(pg, target, expected_leg_phases, rate_hz=200.0, before=2.0, after=8.0,
               tolerance=0.02, steady_strides=2.0):
    """Run ``pg`` (already in its start gait) ``before`` strides, switch to ``target``,
    run ``after`` strides, then ``steady_strides`` more as the steady reference."""
    f = pg.stride_frequency
    dt = 1.0 / rate_hz
    n_before = int(round(before / f * rate_hz))
    n_after = int(round(after / f * rate_hz))
    n_steady = int(round(steady_strides / f * rate_hz))
    total = n_before + n_after + n_steady
    hip = np.empty((pg.legs, total))
    knee = np.empty((pg.legs, total))
    for i in range(total):
        if i == n_before:
            pg.switch(target)
        pg.advance(dt)
        value, _ = pg.output()
        hip[:, i], knee[:, i] = value[0], value[1]
    t = (np.arange(total) - n_before + 1) * dt
    window = slice(n_before, n_before + n_after)
    steady = slice(n_before + n_after, total)
    both = np.vstack([hip, knee])
    max_step = _max_step(both[:, window.start - 1:window.stop])
    steady_step = _max_step(both[:, steady])
    times, ph = leg_phases(t[:n_before + n_after], hip[:, :n_before + n_after], 1.0 / f)
    if expected_leg_phases is None:  # the stand: land when every signal stops moving
        land = _stand_landing(t, both, n_before, n_before + n_after, f)
        return SwitchTrial(t, hip, knee, times, ph, land, max_step, steady_step)
    err = np.max(circular_distance(ph, np.asarray(expected_leg_phases)[None, :]), axis=1)
    err[np.isnan(err)] = 1.0
    after_switch = times > 0
    land = float('inf')
    bad = np.nonzero(after_switch & (err > tolerance))[0]
    good = np.nonzero(after_switch)[0]
    if good.size:
        first_ok = good[0] if bad.size == 0 else (bad[-1] + 1)
        if first_ok < times.size:
            land = float(times[first_ok] * f)
    return SwitchTrial(t, hip, knee, times, ph, land, max_step, steady_step)


def _stand_landing(t, both, start, stop, f, eps=1e-3):
    moving = np.nonzero(np.max(np.abs(np.diff(both[:, start:stop], axis=1)), axis=0) > eps)[0]
    if moving.size == 0:
        return 0.0
    return float(t[start + moving[-1] + 1] * f)
