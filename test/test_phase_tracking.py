"""Streaming phase estimation (cpg_ros.analysis.phase_tracking), without ROS.

The accuracy targets are issue 4's: within 0.02 cycle on sinusoids with noise of 5 % of
the amplitude and sample times jittered by ±20 % of the nominal sample period; the patterns
are eq. (12) (Tables 1 and 2 of the paper) in the convention x_j(t) = x_1(t + phi_j).
"""

import numpy as np
import pytest

from cpg_ros.analysis.phase_tracking import PhaseTracker, period_from_crossings
from cpg_ros.model.crossings import upward_crossings
from cpg_ros.model.symmetry import circular_distance, primary_patterns


def stream(tracker, phases, freq, rate, strides, rng, noise=0.0, jitter=0.0, t0=1.7e9,
           amplitude=0.3, offset=0.0, waveform=None, check_every=None):
    """Feed sinusoids (or ``waveform(cycle position)``) with x_j(t) = x_1(t + phi_j)."""
    n = int(strides * rate / freq)
    dt = 1.0 / rate
    ts = t0 + np.arange(n) * dt + rng.uniform(-jitter, jitter, n) * dt
    wave = waveform or (lambda c: np.sin(2 * np.pi * c))
    out = []
    for k in range(n):
        x = offset + amplitude * wave(freq * (ts[k] - t0) + phases)
        x = x + noise * amplitude * rng.standard_normal(len(phases))
        assert tracker.add(ts[k], x)
        if check_every and k % check_every == 0:
            out.append((ts[k], tracker.estimate()))
    return ts, out


def err(a, b):
    return float(np.max(circular_distance(a, b)))


@pytest.mark.parametrize('legs', [4, 6, 8])
def test_noise_and_jitter_within_0_02_cycle(legs):
    """Every primary pattern, 5 % noise (Gaussian, sigma = 5 % of the amplitude), ±20 %
    jitter, random frequency, offset and start time: within 0.02 cycle (issue 4)."""
    rng = np.random.default_rng(legs)
    worst = 0.0
    for pat in primary_patterns(legs // 2):
        freq = rng.uniform(0.3, 3.0)
        tr = PhaseTracker(legs, window_strides=3.0)
        stream(tr, pat.leg_phases, freq, rate=100.0 * freq, strides=5, rng=rng, noise=0.05,
               jitter=0.2, t0=rng.uniform(1e3, 2e9), offset=rng.uniform(-1, 1))
        est = tr.estimate()
        assert est.ok, est.reason
        e = err(est.phases, pat.leg_phases)
        worst = max(worst, e)
        assert e < 0.02, (pat.name, est.phases)
        assert est.phases[0] == 0.0
        assert np.all((est.phases >= 0) & (est.phases < 1))
        assert abs(est.frequency / freq - 1) < 0.005
        assert est.strides == 3
    # and with a good margin: a regression to, say, single-crossing timing would show here
    assert worst < 0.01


def test_low_sample_rate_and_harmonics():
    """A waveform with strong harmonics and only 12 samples per stride: the fundamental over
    whole strides is exact for time-shifted copies, so the error stays tiny."""
    def wave(c):
        a = 2 * np.pi * c
        return np.sin(a) + 0.5 * np.sin(2 * a + 0.3) + 0.3 * np.cos(3 * a)

    rng = np.random.default_rng(3)
    phases = np.array([0, 0.5, 0.25, 0.75])
    tr = PhaseTracker(4, 3.0)
    stream(tr, phases, 0.8, rate=12 * 0.8, strides=6, rng=rng, waveform=wave)
    est = tr.estimate()
    assert est.ok
    assert err(est.phases, phases) < 1e-3
    assert abs(est.frequency / 0.8 - 1) < 1e-3


def test_buffer_keeps_the_window_plus_one_stride():
    """The buffer keeps the window plus one stride, whatever the stream's length: after 10
    or 100 strides it holds the same number of samples (so adding one costs the same; the
    cost itself is measured in bench/monitor.py)."""
    rng = np.random.default_rng(5)
    ph = np.array([0, 0.5, 0.5, 0])
    sizes = []
    for strides in (10, 100):
        tr = PhaseTracker(4, 3.0)
        stream(tr, ph, 1.0, rate=100.0, strides=strides, rng=rng, check_every=100)
        sizes.append(len(tr))
    assert sizes[0] == sizes[1] <= (3.0 + 1.0) * 100 + 2


def test_capacity_bound_holds():
    tr = PhaseTracker(4, 3.0, capacity=64)
    rng = np.random.default_rng(6)
    stream(tr, np.zeros(4), 1.0, rate=100.0, strides=3, rng=rng)
    assert len(tr) == 64
    t, _ = tr.data()
    assert np.all(np.diff(t) > 0)


def test_rejects_old_duplicate_and_non_finite_samples():
    tr = PhaseTracker(2)
    assert tr.add(1.0, [0.0, 0.0])
    assert not tr.add(1.0, [0.0, 0.0])
    assert not tr.add(0.5, [0.0, 0.0])
    assert not tr.add(2.0, [np.nan, 0.0])
    assert not tr.add(2.0, [np.inf, 0.0])
    assert not tr.add(2.0, [0.0])
    assert len(tr) == 1
    assert not tr.estimate().ok


def test_window_restarts_at_a_gait_change():
    """Walk+ for 5 strides, then trot: one stride after the change the estimate already
    rests on the new strides only (within 0.01 of the trot), where a plain 3-stride average
    would still be half way (Table 1 walk -> trot)."""
    pats = {p.name: p.leg_phases for p in primary_patterns(2)}
    rng = np.random.default_rng(7)
    tr = PhaseTracker(4, 3.0)
    ts, _ = stream(tr, pats['walk+'], 1.0, rate=100.0, strides=5, rng=rng)
    t_switch = ts[-1] + 0.01
    ts2, ests = stream(tr, pats['trot'], 1.0, rate=100.0, strides=3, rng=rng,
                       t0=t_switch, check_every=10)
    after = [e for t, e in ests if t - t_switch >= 1.05]
    assert after and all(err(e.phases, pats['trot']) < 0.01 for e in after)
    assert after[0].strides == 1
    final = tr.estimate()
    assert final.strides == 3


def test_hysteresis_crossings_count_cycles_despite_noise():
    rng = np.random.default_rng(8)
    t = np.linspace(0, 10, 2001)
    x = np.sin(2 * np.pi * t) + 0.05 * rng.standard_normal(t.size)
    cr = upward_crossings(t, x, 0.0, 0.25)
    # rises at t = 1, ..., 9 (t = 0 has no sample below the band before it)
    assert cr.size == 9
    assert np.max(np.abs(cr - np.arange(1, 10))) < 0.01
    assert abs(period_from_crossings(cr) - 1.0) < 1e-3
    # a missed crossing does not halve the frequency
    assert abs(period_from_crossings(np.delete(cr, 4)) - 1.0) < 1e-3


def test_flat_signal_has_no_estimate():
    tr = PhaseTracker(4)
    for k in range(500):
        tr.add(k * 0.01, np.full(4, 0.1))
    est = tr.estimate()
    assert not est.ok
    assert np.all(est.swings == 0)
    assert np.all(np.isfinite(est.phases))


def test_recovers_from_a_wrong_period():
    """A period estimate far too short (a glitch) must not starve later estimates: the
    window would hold no crossing, so a failed estimate falls back to the whole buffer."""
    rng = np.random.default_rng(9)
    tr = PhaseTracker(4, 3.0)
    tr.period, tr.locked = 0.02, True
    _, ests = stream(tr, np.array([0, 0.5, 0.5, 0]), 1.0, rate=100.0, strides=4, rng=rng,
                     check_every=25)
    assert not ests[0][1].ok
    assert ests[-1][1].ok and abs(ests[-1][1].frequency - 1.0) < 1e-3
