"""The real-time engine: accuracy, stalls, switching (issue: cpg_node), safety."""

import itertools

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from cpg_ros.model.gaits import load_library
from cpg_ros.rhythm.limit_cycle import compute
from cpg_ros.rhythm.pattern_generator import PatternGenerator
from cpg_ros.rhythm.ramp import smoothstep
from cpg_ros.rhythm.steering import Transition, cycle_shape
from cpg_ros.model.gaits import STAND
from cpg_ros.model.crossings import upward_crossings
from cpg_ros.analysis.switch_metrics import run_switch

LIB = load_library()
GAITS = LIB.gaits(4)
CYCLES = {name: compute(g.network(), g.pattern) for name, g in GAITS.items()}
NAMES = [n for n, g in GAITS.items() if g.source == 'Table 5']   # secondary: their file


def engine(gait='walk', **kw):
    return PatternGenerator(GAITS, CYCLES, gait, **kw)


@pytest.mark.parametrize('name', ['walk', 'pronk'])
def test_phase_accuracy_over_100_strides(name):
    """Phases stay within 0.002 cycle of a solve_ivp reference at rtol 1e-9."""
    pg = engine(name)
    rate = 200.0
    z0 = pg.z.copy()
    period = CYCLES[name].period
    ticks = int(100 * rate)
    tail = int(3 * rate)
    xs = np.empty((8, tail))
    for i in range(ticks):
        pg.advance(1.0 / rate)
        if i >= ticks - tail:
            xs[:, i - (ticks - tail)] = pg.z[:8]
    model_t = (np.arange(ticks - tail, ticks) + 1) / rate * period
    ref = solve_ivp(GAITS[name].network(), (0.0, model_t[-1]), z0, method='DOP853',
                    rtol=1e-9, atol=1e-12, t_eval=model_t).y[:8]
    for cell in range(8):
        level = 0.5 * (ref[cell].max() + ref[cell].min())
        ours = upward_crossings(model_t, xs[cell], level)
        theirs = upward_crossings(model_t, ref[cell], level)
        assert ours.size == theirs.size >= 2
        assert np.max(np.abs(ours - theirs)) / period < 0.002


def test_stall_catches_up_with_bounded_work():
    """After a stalled executor the next tick integrates to the current time."""
    steady, stalled = engine('trot', stride_frequency=2.0), engine('trot', stride_frequency=2.0)
    for _ in range(100):
        steady.advance(0.005)
        stalled.advance(0.005)
    for _ in range(100):          # 0.5 s in ticks ...
        steady.advance(0.005)
    stalled.advance(0.5)          # ... or in one go
    assert np.max(np.abs(steady.z - stalled.z)) < 1e-4
    # a very long stall: whole periods are skipped, work stays bounded (counted in steps)
    long_b = engine('trot', stride_frequency=10.0)
    steps = []
    rk4 = long_b.network.rk4

    def counting(z, h, n, *args, **kw):
        steps.append(n)
        return rk4(z, h, n, *args, **kw)
    long_b.network.rk4 = counting
    long_b.advance(3600.0)           # an hour: 36000 strides, 5e6 steps of h_max
    assert long_b.skipped_periods > 30000
    assert sum(steps) <= long_b.max_steps
    phase_b = CYCLES['trot'].phase_of(long_b.z)
    assert min(phase_b, 1 - phase_b) < 0.01 + 3600 * 10 * 1e-6


@pytest.fixture(scope='module')
def switch_matrix():
    out = {}
    for a, b in itertools.permutations(NAMES + [STAND], 2):
        pg = engine(a if a != STAND else 'walk')
        if a == STAND:
            pg.start(STAND)
        expected = GAITS[b].pattern.leg_phases if b != STAND else None
        out[a, b] = run_switch(pg, b, expected, before=2.37, after=6.0)
    return out


def test_switches_land_within_two_strides_median_four_worst(switch_matrix):
    """Each of the 30 ordered switches among the Table 5 gaits reaches its Table 1 pattern
    (every leg within 0.02 cycle) within 2 strides in the median and 4 at worst."""
    lands = [switch_matrix[a, b].strides_to_land
             for a, b in itertools.permutations(NAMES, 2)]
    assert len(lands) == 30
    assert np.median(lands) <= 2.0
    assert max(lands) <= 4.0
    for a in NAMES:  # from and to the stand, too
        assert switch_matrix[STAND, a].strides_to_land <= 4.0
        assert switch_matrix[a, STAND].strides_to_land <= 4.0


def test_switches_do_not_jump(switch_matrix):
    """Largest sample-to-sample change during a switch within 2x the steady gait's."""
    for (a, b), trial in switch_matrix.items():
        steady = trial.steady_step if b != STAND else switch_matrix[STAND, a].steady_step
        assert trial.max_step <= 2.0 * steady, (a, b, trial.max_step, steady)


def test_stays_in_target_after_landing(switch_matrix):
    trial = switch_matrix['pronk', 'walk']
    late = trial.phase_times > 3.0
    expected = GAITS['walk'].pattern.leg_phases
    d = np.abs(np.mod(trial.phases[late] - expected + 0.5, 1.0) - 0.5)
    assert late.sum() >= 3 and np.max(d) < 0.02


def test_switch_mid_way_lands_on_the_last_target():
    pg = engine('pronk')
    for _ in range(300):
        pg.advance(0.005)
    pg.switch('trot')
    for _ in range(100):
        pg.advance(0.005)
    assert pg.switching
    trial = run_switch(pg, 'walk', GAITS['walk'].pattern.leg_phases, before=0.0, after=6.0)
    assert trial.strides_to_land <= 4.0
    assert trial.max_step <= 2.0 * trial.steady_step


def test_same_gait_is_no_switch():
    pg = engine('walk')
    assert pg.switch('walk') is False and not pg.switching
    with pytest.raises(KeyError, match='available'):
        pg.switch('gallop')


def test_stride_frequency_change_is_continuous():
    pg = engine('bound')
    prev = None
    steps = []
    for i in range(800):
        if i == 400:
            pg.stride_frequency = 2.0
        pg.advance(0.005)
        value, _ = pg.output()
        if prev is not None:
            steps.append(np.max(np.abs(value - prev)))
        prev = value
    steps = np.array(steps)
    # at twice the frequency a tick moves at most twice as far as before: the baseline is
    # the largest step of the two strides before the change (a jump would exceed it)
    assert np.max(steps[395:410]) <= 2.05 * np.max(steps[:395])
    assert np.max(steps[600:]) >= 1.8 * np.max(steps[:395])   # and it did speed up


def test_velocity_is_the_vector_field():
    pg = engine('trot')
    for _ in range(37):
        pg.advance(0.005)
    value, rate = pg.output()
    before = value.copy()
    pg.advance(1e-5)
    after, _ = pg.output()
    assert np.allclose((after - before) / 1e-5, rate, rtol=1e-3, atol=1e-3)


def test_stand_outputs_equilibrium_and_no_motion():
    pg = engine('walk')
    pg.start(STAND)
    pg.advance(0.3)
    value, rate = pg.output()
    assert np.all(np.isfinite(value)) and np.all(rate == 0)
    assert np.ptp(value[0]) == 0.0


def test_divergence_resets_to_the_stand():
    pg = engine('walk')
    pg.z[3] = np.nan
    pg.advance(0.005)
    assert pg.gait == STAND and pg.resets == 1 and pg.take_divergence()
    assert not pg.take_divergence()
    value, rate = pg.output()
    assert np.all(np.isfinite(value)) and np.all(np.isfinite(rate))
    pg.z[:] = 1e6
    pg.gait = 'walk'
    pg.advance(0.005)
    assert pg.gait == STAND and pg.resets == 2


def test_hexapod_switches_meet_the_same_requirements():
    """Among the eight 6-leg gaits (Table 2 patterns) too: every ordered switch lands within
    2 strides in the median and 4 at worst, with no step above 2x the steady one."""
    gaits = LIB.gaits(6)
    assert len(gaits) == 8
    cycles = {name: compute(g.network(), g.pattern) for name, g in gaits.items()}
    lands = []
    for a, b in itertools.permutations(gaits, 2):
        pg = PatternGenerator(gaits, cycles, a)
        trial = run_switch(pg, b, gaits[b].pattern.leg_phases, before=2.37, after=5.0)
        lands.append(trial.strides_to_land)
        assert trial.max_step <= 2.0 * trial.steady_step, (a, b)
    assert np.median(lands) <= 2.0 and max(lands) <= 4.0


def test_steering_references_all_at_once_equal_the_definition():
    """Transition.references: at each (theta, progress), the old and new waveforms, linearly
    interpolated at theta + old phase + w delta, blended with weight w = smoothstep."""
    src, dst = cycle_shape(CYCLES['walk']), cycle_shape(CYCLES['pronk'])
    tr = Transition(src, dst, 0.3, 1.0, 0.25, 4.0)
    rng = np.random.default_rng(5)
    theta, prog = rng.uniform(-2, 3, (4, 3)), rng.uniform(-0.1, 1.3, (4, 3))
    got = tr.references(theta, prog)
    assert got.shape == (4, 3, 2, 8)

    def lerp(wave, ph):
        n = wave.shape[0]
        x = (ph % 1.0) * n
        i = int(np.floor(x))
        f = x - i
        return (1 - f) * wave[i % n] + f * wave[(i + 1) % n]
    for idx in np.ndindex(4, 3):
        w = smoothstep(prog[idx])
        for c in range(8):
            ph = theta[idx] + src.phases[c] + w * tr.delta[c]
            want = (1 - w) * lerp(src.waveform, ph) + w * lerp(dst.waveform, ph)
            assert np.allclose(got[idx][:, c], want, rtol=0, atol=1e-12)


def test_a_gait_added_later_can_be_switched_to():
    """A limit cycle that arrives after construction (computed behind the first) makes its
    gait selectable; its network is built when it is added, not at its first step."""
    pg = PatternGenerator(dict(GAITS), {'walk': CYCLES['walk']}, 'walk')
    with pytest.raises(KeyError, match='trot'):
        pg.switch('trot')
    pg.add('trot', GAITS['trot'], CYCLES['trot'])
    assert pg.networks['trot']._linear is not None
    assert 'trot' in pg.available() and pg.switch('trot')
    for _ in range(400):
        pg.advance(0.01)
    assert not pg.switching and pg.gait == 'trot'
