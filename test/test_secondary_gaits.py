"""The secondary gaits of Table 4 (paper §5) in the 4-leg library: the patterns against the
table as printed, the designed sets' cycles against the table's relations between the
waveforms, their stability, and switches into and out of them."""

import itertools

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from cpg_ros.analysis.design import secondary as sec
from cpg_ros.analysis.gait_recognition import GaitRecognizer
from cpg_ros.analysis.switch_metrics import run_switch
from cpg_ros.model import floquet
from cpg_ros.model.gaits import load_library
from cpg_ros.model.stability import cell_cycle, secondary_seed
from cpg_ros.model.symmetry import SECONDARY_PATTERNS, SecondaryPattern, circular_distance
from cpg_ros.rhythm.limit_cycle import compute
from cpg_ros.rhythm.pattern_generator import PatternGenerator

h, q = 0.5, 0.25
# Table 4 as printed (x_1 given; x_2, x_3, x_4 as (waveform, shift)): the rows marked *
# with twist 2 and 4, and K of each for cells 5..8 (§5: K's space symmetries fix them).
TABLE_4 = {
    'rotary_gallop': ((('x2', 0), ('x2', h), ('x1', h)), 'Z2(omega^2)'),
    'transverse_gallop': ((('x2', 0), ('x1', h), ('x2', h)), 'Z2(omega^2)'),
    'canter+': ((('x2', 0), ('x1', q), ('x2', q)), '1'),
    'canter-': ((('x2', 0), ('x1', -q), ('x2', -q)), '1'),
}
LIB = load_library()
SECONDARY = {name: g for name, g in LIB.gaits(4).items()
             if isinstance(g.pattern, SecondaryPattern)}


def test_table_4_relations_of_the_patterns():
    """Legs 1-4 as Table 4 prints them, at any phi; cells 5-8 from K (x_5 = x_1 ... when
    omega^2 is a space symmetry) or, for K = 1, from the generator (omega, +-1/4) twice:
    x_5(t) = x_1(t +- 1/2)."""
    for name, (rows, k) in TABLE_4.items():
        pat = SECONDARY_PATTERNS[name]
        assert pat.k == k
        for phi in (0.13, 0.37):
            ph = pat.phases_at(phi)
            wave = {'x1': 0.0, 'x2': phi}
            legs = [0.0] + [wave[w] + s for w, s in rows]
            assert np.max(circular_distance(ph[:4], np.mod(legs, 1.0))) < 1e-12, name
            back = 0.0 if k != '1' else h
            assert np.max(circular_distance(ph[4:], np.mod(ph[:4] + back, 1.0))) < 1e-12


def test_parents_are_the_primaries_at_phi_0_and_half():
    """§5.2: 'when phi is small ... the rotary gallop and the transverse gallop' are bounds
    with split pairs; at phi = 1/2 the transverse gallop is the trot, the rotary the pace,
    the canter the walk."""
    parents = {n: tuple(p.name for p in SECONDARY_PATTERNS[n].parents) for n in TABLE_4}
    assert parents == {'rotary_gallop': ('bound', 'pace'),
                       'transverse_gallop': ('bound', 'trot'),
                       'canter+': ('jump+', 'walk+'), 'canter-': ('jump-', 'walk-')}


@pytest.mark.parametrize('name', ['transverse_gallop', 'rotary_gallop', 'canter+'])
def test_balance_makes_the_parents_blocks_equal(name):
    """The search's balanced sets: at the stand the two parents' blocks of the
    linearisation (model.stability.block, Table 6's for eq. 15) are the same matrix."""
    from cpg_ros.model.stability import block
    pat = SECONDARY_PATTERNS[name]
    extra = sec.DEFAULT_EXTRA[name]
    rng = np.random.default_rng(2)
    v = rng.uniform(-0.05, 0.05, (5, 6 + 2 * len(extra)))
    v[:, 0], v[:, 1] = rng.uniform(0.6, 1.2, 5), rng.uniform(0.2, 0.6, 5)
    for row in sec.balance(pat, v, extra):
        net = sec.params_of(row, extra, digits=12).network_for(2)
        p0, p1 = pat.parents
        b0, b1 = block(net, p0.j, p0.k), block(net, p1.j, p1.k)
        if p0.sign < 0:    # the '-' variants' blocks are the conjugates of block j's
            b0, b1 = np.conj(b0), np.conj(b1)
        assert np.allclose(b0, b1, atol=1e-9), name
    p0, p1 = pat.parents
    unbalanced = sec.params_of(v[0], extra).network_for(2)     # before the balance
    assert not np.allclose(block(unbalanced, p0.j, p0.k), block(unbalanced, p1.j, p1.k))


def test_the_library_has_the_gallops_and_the_canter():
    assert {g.pattern.name for g in SECONDARY.values()} >= {
        'transverse_gallop', 'rotary_gallop', 'canter+'}
    for g in SECONDARY.values():
        assert g.source.startswith(f'cpg design --legs 4 --gait {g.name}')


@pytest.fixture(scope='module')
def cycles():
    return {name: compute(g.network(), g.pattern) for name, g in SECONDARY.items()}


def shifted(cycle, cell, shift):
    """Cell ``cell``'s x over the cycle, read ``shift`` cycles later: x(t + shift)."""
    x = cycle.states[:, cell]
    t = np.arange(cycle.samples) / cycle.samples
    return np.interp((t + shift) % 1.0, np.append(t, 1.0), np.append(x, x[0]))


@pytest.mark.parametrize('name', sorted(SECONDARY))
def test_designed_cycle_holds_table_4_between_the_waveforms(name, cycles):
    """On the cycle the node computes: Table 4's relations hold for the whole waveforms
    (x_3(t) = x_1(t + 1/2) for the transverse gallop, ...), within 1e-3 of the swing; x_2
    is not x_1 shifted by 0 or 1/2 (the parents' x_2: bound and trot, bound and pace, jump
    and walk), and phi is at least 0.1 cycle from them."""
    cyc, gait = cycles[name], SECONDARY[name]
    rows = TABLE_4[gait.pattern.name][0]
    x = cyc.states[:, :8]
    swing = np.ptp(x[:, 0])
    phi = gait.pattern.phi
    for cell, (wave, shift) in zip((1, 2, 3), rows):
        src, lead = (0, shift) if wave == 'x1' else (1, shift)
        err = np.max(np.abs(x[:, cell] - shifted(cyc, src, lead)))
        if cell > 1:
            assert err < 1e-3 * swing, (name, cell, err)
    for primary in (0.0, 0.5):
        assert np.max(np.abs(x[:, 1] - shifted(cyc, 0, primary))) > 0.3 * swing
    assert min(float(circular_distance(phi, 0.0)), float(circular_distance(phi, 0.5))) >= 0.1
    assert float(circular_distance(cyc.phases[1], phi)) < 1e-3
    assert cyc.two_waveforms


@pytest.mark.parametrize('name', sorted(SECONDARY))
def test_designed_cycle_is_stable_and_reached_from_perturbed_starts(name, cycles):
    """Every Floquet multiplier but the trivial one below 0.95 (Table 5's primary gaits:
    about 0.96); 1500 time units of scipy's DOP853 from the cycle plus uniform(-0.1, 0.1)
    on every variable end on it, phases within 0.01 cycle of Table 4 at the stored phi."""
    cyc, gait = cycles[name], SECONDARY[name]
    net = gait.network()
    found = floquet.newton_orbit(net, cyc.states[0], cyc.period)
    assert found is not None and floquet.largest_multiplier(found[2]) < 0.95
    rng = np.random.default_rng(1)
    z0 = cyc.state_at(0.3) + rng.uniform(-0.1, 0.1, net.size)
    t = np.linspace(1400.0, 1500.0, 4001)
    sol = solve_ivp(net, (0.0, 1500.0), z0, method='DOP853', rtol=1e-9, atol=1e-11,
                    t_eval=t)
    from cpg_ros.analysis.phases import estimate
    est = estimate(sol.t, sol.y[:8], min_amplitude=0.1)
    assert np.max(circular_distance(est.phases, gait.pattern.phases)) < 0.01


def test_recognised_as_their_table_4_names(cycles):
    """The monitor's recogniser names each cycle's leg phases as its secondary gait (not as
    the primary it passes through), with its phi, and reports the library gait."""
    rec = GaitRecognizer(4, library=LIB)
    for name, cyc in cycles.items():
        r = rec.recognize(cyc.phases[:4])
        assert (r.name, r.kind) == (SECONDARY[name].pattern.name, 'secondary')
        assert float(circular_distance(r.phi, SECONDARY[name].pattern.phi)) < 1e-3
        assert r.library_gaits == [name]


def switch_pairs():
    prim = [n for n, g in LIB.gaits(4).items() if n not in SECONDARY]
    pairs = [(a, b) for a in prim for b in SECONDARY]
    pairs += [(b, a) for a in prim for b in SECONDARY]
    return pairs + list(itertools.permutations(sorted(SECONDARY), 2))


@pytest.fixture(scope='module')
def switches():
    gaits = LIB.gaits(4)
    cyc = {n: compute(g.network(), g.pattern) for n, g in gaits.items()}
    out = {}
    for a, b in switch_pairs():
        pg = PatternGenerator(gaits, cyc, a)
        out[a, b] = run_switch(pg, b, gaits[b].pattern.leg_phases, before=2.37, after=6.0)
    return out


def test_switches_into_and_out_of_them_land_within_two_strides(switches):
    """As the primary switches are measured (test_pattern_generator.py): every leg within
    0.02 cycle of the target's pattern (Table 4 at its phi for a secondary gait) for good,
    within 2 strides of the switch; no sample-to-sample step above twice the largest of
    the steady gaits' on either side (a secondary gait's own signals move up to 2.7 times
    faster than Table 5's: its cells oscillate alone, c up to 1.5; until the switch's
    weight moves, the signals are still the old gait's)."""
    for (a, b), trial in switches.items():
        assert trial.strides_to_land <= 2.0, (a, b, trial.strides_to_land)
        both = np.vstack([trial.hip, trial.knee])[:, trial.t < 0.0]
        before = float(np.max(np.abs(np.diff(both, axis=1))))
        assert trial.max_step <= 2.0 * max(trial.steady_step, before), (a, b)


def test_seed_starts_on_the_uncoupled_cells_cycle():
    """Where the cells oscillate alone, the seed of a secondary gait puts every cell on the
    single cell's cycle at its Table 4 phase: for the transverse gallop cell 3 half a period
    on from cell 1, cell 2 phi on; the cell's cycle starts where x rises through the
    stand's x."""
    gait = SECONDARY['transverse_gallop']
    net = gait.network()
    z = secondary_seed(net, gait.pattern, 0.3)
    own = cell_cycle(net.cell)
    n = own.shape[0]
    assert own[0, 0] == pytest.approx(net.stand()[0], abs=1e-2)
    assert z[0] == own[0, 0]
    assert z[2] == own[n // 2, 0]
    assert z[1] == own[int(round(gait.pattern.phi * n)) % n, 0]
