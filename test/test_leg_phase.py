"""Leg phases from each leg's own cell: exact on the cycle, monotone and continuous through
switches, rates by the chain rule, no NaN at the stand."""

import itertools

import numpy as np
import pytest

from cpg_ros.rhythm import batching
from cpg_ros.body.leg_phase import LegPhase, PhaseMap, maps_for, normalise
from cpg_ros.body.locomotion import Locomotion
from cpg_ros.body.robot_profile import load_profile
from cpg_ros.model.gaits import load_library
from cpg_ros.rhythm.limit_cycle import for_gait
from cpg_ros.rhythm.pattern_generator import PatternGenerator

LIB = load_library()
GAITS = LIB.gaits(4)
NAMES = list(GAITS)
CYCLES = {name: for_gait(g) for name, g in GAITS.items()}
MAPS = maps_for(CYCLES)
GO2 = load_profile('unitree_go2')
# Table 4's gaits have two waveforms (x_2 is not x_1 shifted): read through cell 1's map a
# B cell's phase wobbles over the stride (docs/design.md, Secondary gaits)
TWO_WAVEFORMS = {'transverse_gallop', 'rotary_gallop', 'canter'}


def circ(a):
    return np.mod(a + 0.5, 1.0) - 0.5


@pytest.mark.parametrize('name', NAMES)
def test_phase_on_the_limit_cycle_is_the_time_phase_of_each_cell(name):
    cyc = CYCLES[name]
    value, _ = normalise(cyc.states, cyc.lo, cyc.hi, 4)
    ph, _, valid = LegPhase(MAPS, 4, name).instantaneous(value)
    assert valid.all()
    # cell j at sample i is cell 1 at phase i / N + phi_j (x_j(t) = x_1(t + phi_j))
    expect = np.arange(cyc.samples)[:, None] / cyc.samples + cyc.phases[None, :4]
    err = circ(ph - expect)
    if name in TWO_WAVEFORMS:      # within 0.01 cycle, on average within 0.002 of its own
        assert np.max(np.abs(err)) < 0.01                          # (measured 0.0069)
        assert np.max(np.abs(np.mean(err, axis=0))) < 2e-3         # (0.0017, the canter)
    else:
        assert np.max(np.abs(err)) < 1e-4
    # phase 0 is where the cell's x rises through its mid level
    x = value[:, 0, :]
    x = np.vstack([x, x[:1]])          # the cycle closes: a crossing may fall at its seam
    for j in range(4):
        up = np.nonzero((x[:-1, j] < 0.0) & (x[1:, j] >= 0.0))[0]
        assert up.size == 1
        assert abs(circ(ph[up[0] % cyc.samples, j])) < 2.0 / cyc.samples


def test_the_map_is_a_function_of_the_gait():
    # the walk's and the pronk's waveforms differ: their maps do too (so a switch blends)
    a, b = MAPS['walk'].table, MAPS['pronk'].table
    assert np.max(np.abs(circ(a - b))) > 0.005
    assert np.all(np.diff(a) > 0) and np.all(np.diff(b) > 0)


def test_rate_from_the_chain_rule_matches_the_phase_derivative():
    gen = PatternGenerator(GAITS, CYCLES, 'walk', stride_frequency=1.3)
    tracker = LegPhase(MAPS, 4, 'walk')
    dt = 0.001
    s = batching.run(gen, dt, 1500)
    ph, rate = tracker.update(s.value[:, :2], s.rate[:, :2])
    num = (ph[2:] - ph[:-2]) / (2 * dt)
    assert np.max(np.abs(num - rate[1:-1])) < 0.01 * 1.3
    # and the mean rate is the stride frequency
    assert np.allclose((ph[-1] - ph[0]) / (1499 * dt), 1.3, rtol=1e-3)


@pytest.mark.parametrize('src, dst', list(itertools.permutations(NAMES, 2)))
def test_monotone_and_continuous_through_a_switch(src, dst):
    f, dt = 1.0, 0.01
    loco = Locomotion(GO2, src, f, start='gait')
    before = loco.run(dt, 100).phase
    loco.switch(dst)
    after = np.concatenate([loco.run(dt, 25).phase for _ in range(12)])
    ph = np.concatenate([before, after])
    assert np.all(np.isfinite(ph))
    step = np.diff(ph, axis=0)
    assert step.min() > 0.15 * f * dt          # every leg keeps moving forward
    assert step.max() < 2.5 * f * dt           # and never jumps
    # it ends on the new pattern: leg j leads leg 1 by the new gait's phi_j
    rel = ph[-1] - ph[-1, 0]
    assert np.max(np.abs(circ(rel - CYCLES[dst].phases[:4]))) < 0.01


def test_stand_gives_no_nan_and_holds():
    gen = PatternGenerator(GAITS, CYCLES, 'trot', stride_frequency=1.0)
    tracker = LegPhase(MAPS, 4, 'trot')
    s = batching.run(gen, 0.01, 50)
    ph0, _ = tracker.update(s.value[:, :2], s.rate[:, :2])
    gen.switch('stand')
    tracker.switch('stand')
    phases = []
    for _ in range(400):                          # into the stand and sitting there
        gen.advance(0.01)
        v, r = gen.output()
        w = gen.transition.weight() if gen.transition else 1.0
        p, rt = tracker.update(v[None, :2], r[None, :2], [w])
        phases.append(p[0])
        assert np.all(np.isfinite(p)) and np.all(np.isfinite(rt))
    phases = np.array(phases)
    assert np.all(np.diff(phases, axis=0) >= 0.0)
    assert np.allclose(phases[-1], phases[-50])     # standing: held
    # exactly at the equilibrium (zero amplitude): held, rate 0
    eq = np.zeros((3, 2, 4))
    p, rt = tracker.update(eq, eq)
    assert np.allclose(p, phases[-1]) and np.all(rt == 0.0)


def test_never_runs_backward():
    cyc = CYCLES['trot']
    value, _ = normalise(cyc.states, cyc.lo, cyc.hi, 4)
    tracker = LegPhase(MAPS, 4, 'trot')
    fwd, _ = tracker.update(value[:300])
    back, rate = tracker.update(value[299:100:-1], np.zeros((199, 2, 4)) + 1.0)
    assert np.allclose(back, fwd[-1], rtol=0, atol=1e-12)    # going back: held
    assert np.all(rate == 0.0)
    again, _ = tracker.update(value[101:600])
    # it moves on only once the cell passes the held phase, from there, without a jump
    assert np.all(np.diff(np.concatenate([back, again]), axis=0) >= 0.0)
    assert np.allclose(again[-1], fwd[-1] + 300 / cyc.samples, atol=1e-6)
    assert np.allclose(again[:198], fwd[-1])


def test_raw_states_give_the_same_phases():
    gen = PatternGenerator(GAITS, CYCLES, 'pace', stride_frequency=2.0)
    s = batching.run(gen, 0.002, 300)
    states, fields = s.steady
    lo, hi = gen.ranges()
    a, ra = LegPhase(MAPS, 4, 'pace').update(s.value[:, :2], s.rate[:, :2])
    b, rb = LegPhase(MAPS, 4, 'pace').update_states(states, fields * gen.model_rate(), lo, hi)
    assert np.allclose(a, b, atol=1e-12) and np.allclose(ra, rb, atol=1e-9)


def test_a_batch_equals_one_sample_at_a_time():
    cyc = CYCLES['walk']
    value, _ = normalise(cyc.states, cyc.lo, cyc.hi, 4)
    a = LegPhase(MAPS, 4, 'walk')
    b = LegPhase(MAPS, 4, 'walk')
    whole, _ = a.update(value[:2000 % 1024])
    single = np.concatenate([b.update(value[i:i + 1])[0] for i in range(2000 % 1024)])
    assert np.allclose(whole, single, atol=1e-12)


def test_uniform_map_and_bad_table():
    m = PhaseMap.uniform()
    ph, sl = m.lookup(np.array([0.0, np.pi, 6.0]))
    assert np.allclose(ph, [0.0, 0.5, 6.0 / (2 * np.pi)])
    with pytest.raises(ValueError):
        PhaseMap(np.array([0.0, 1.0, 0.5]), np.array([0.0, 0.3, 0.6]))
