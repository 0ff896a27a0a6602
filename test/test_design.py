"""Parameter design for any leg count (issue 5): the search, the stored sets, Table 2, §4.4."""

import functools
from fractions import Fraction as F

import numpy as np
import pytest
import yaml

from cpg_ros.analysis import design
from cpg_ros.cli import main
from cpg_ros.errors import CpgError
from cpg_ros.model.cells import FitzHughNagumo
from cpg_ros.model.gaits import ParameterSet, load_library
from cpg_ros.model.network import Coupling, Network, paper_couplings
from cpg_ros.model.stability import block, modes
from cpg_ros.model.symmetry import Pattern, circular_distance

LIB = load_library()
DESIGNED = [(legs, name) for legs in LIB.leg_counts() if legs != 4 for name in LIB.gaits(legs)]

# Table 2 of the paper (hexapod gaits, + variants), all twelve cells, written as the table is
# printed: rows top to bottom are cells 11|12, 9|10, 7|8, 5|6, 3|4, 1|2 (left | right).
H = F(1, 2)
TABLE_2 = {
    'pronk': [(0, 0)] * 6,
    'pace': [(0, H)] * 6,
    'lurch': [(H, H), (0, 0), (H, H), (0, 0), (H, H), (0, 0)],
    'tripod': [(H, 0), (0, H), (H, 0), (0, H), (H, 0), (0, H)],
    'inchworm': [(F(5, 6), F(5, 6)), (F(2, 3), F(2, 3)), (H, H), (F(1, 3), F(1, 3)),
                 (F(1, 6), F(1, 6)), (0, 0)],
    'metachronal': [(F(5, 6), F(1, 3)), (F(2, 3), F(1, 6)), (H, 0), (F(1, 3), F(5, 6)),
                    (F(1, 6), F(2, 3)), (0, H)],
    'caterpillar': [(F(2, 3), F(2, 3)), (F(1, 3), F(1, 3)), (0, 0), (F(2, 3), F(2, 3)),
                    (F(1, 3), F(1, 3)), (0, 0)],
    'rolling_tripod': [(F(2, 3), F(1, 6)), (F(1, 3), F(5, 6)), (0, H), (F(2, 3), F(1, 6)),
                       (F(1, 3), F(5, 6)), (0, H)],
}


def table_2_phases(name):
    """Cells 1..12 in order, from the printed table."""
    return np.array([float(v) for row in reversed(TABLE_2[name]) for v in row])


@functools.lru_cache(maxsize=None)
def seeded_run(legs, name):
    """The stored set, simulated from its seeded start (issue 5's acceptance run)."""
    gait = LIB.get(legs, name)
    return design.verify(gait.network(), gait.pattern, n_random=0, seed=0).seeded


# --- the search -----------------------------------------------------------------------

def test_vectorised_blocks_equal_the_stability_blocks():
    """The search scores the true linearisation: its batched 2x2 eigenvalues are those of
    stability.block, extra orbits included."""
    rng = np.random.default_rng(3)
    for n, extra in ((1, [(1, True)]), (3, [(2, False), (1, True)]), (20, [(20, True)])):
        v = np.r_[rng.uniform(0.4, 0.5), rng.uniform(-0.05, 0.05, 4 + 2 * len(extra))]
        ps = design.from_vector(v, extra, digits=12)
        lam = design.block_spectra(n, design.to_vector(ps), extra)[0]
        net = ps.network_for(n)
        for j in range(n + 1):
            for k in (0, 1):
                ref = np.linalg.eigvals(block(net, j, k))
                assert all(np.min(np.abs(ref - e)) < 1e-9 for e in lam[j, k]), (n, j, k)


def table_6_walk_growth(c, alpha, beta, gamma, delta, a=0.02, b=0.2):
    """The largest growth rate of Table 6's block for the walk, U_11: the real 4 x 4
    matrix [[A - B - 2C, -B], [B, A - B - 2C]] with eq. (16)'s A (the Jacobian of eq. 14 at
    the stand, written out here), B = diag(α, β), C = diag(γ, δ)."""
    roots = np.roots([-1.0 / 3.0, 0.0, 1.0 - 1.0 / b, a / b])   # x' = y' = 0 of eq. (14)
    x0 = roots[np.abs(roots.imag) < 1e-12].real
    x0 = x0[np.argmin(np.abs(x0))]
    A = np.array([[c * (1 - x0 * x0), c], [-1.0 / c, -b / c]])
    B, C = np.diag([alpha, beta]), np.diag([gamma, delta])
    D = A - B - 2 * C
    return float(np.max(np.linalg.eigvals(np.block([[D, -B], [B, D]])).real))


def test_score_of_table_5_walk():
    """Table 5's walk set: walk+ grows at the rate of Table 6's U_11 block (0.003355) and
    leads, so its score as walk+ is positive; as pace (damped) or walk- it is negative."""
    walk = LIB.get(4, 'walk')
    expected = table_6_walk_growth(walk.c, walk.alpha, walk.beta, walk.gamma, walk.delta)
    assert expected == pytest.approx(0.003355, abs=5e-7)
    v = np.array([[walk.c, walk.alpha, walk.beta, walk.gamma, walk.delta]])
    score, g_t, g_o = design.scores(walk.pattern, v)
    assert score[0] > 0 and g_t[0] == pytest.approx(expected, abs=1e-12) and g_o[0] < 0
    assert modes(walk.network())[0].growth_rate == pytest.approx(expected, abs=1e-12)
    assert design.scores(Pattern(2, 0, 1), v)[0][0] < 0
    assert design.scores(Pattern(2, 1, 1, -1), v)[0][0] < 0   # the other variant


def test_resonant_terms_do_not_touch_the_target_block():
    pat = Pattern(20, 2, 1, 1)
    terms = design.resonant_terms(pat)
    assert (20, False) in terms and (10, True) in terms
    cell = FitzHughNagumo(0.02, 0.2, 0.42)
    base = Network(20, cell, paper_couplings(0.01, 0.02, -0.01, 0.005))
    more = Network(20, cell, paper_couplings(0.01, 0.02, -0.01, 0.005)
                   + [Coupling(m, cr, (0.02, 0.02)) for m, cr in terms])
    assert np.allclose(block(base, 2, 1), block(more, 2, 1))
    for j, k in ((1, 1), (3, 1), (2, 0)):   # neighbours are damped by equal positive strengths
        assert (np.linalg.eigvals(block(more, j, k)).real.max()
                < np.linalg.eigvals(block(base, j, k)).real.max() - 0.01)


def test_gait_names_and_targets():
    assert design.gait_name(Pattern(3, 1, 1, 1)) == 'metachronal'
    assert design.gait_name(Pattern(3, 1, 1, -1)) == 'metachronal_minus'
    assert design.gait_name(Pattern(20, 3, 1, 1)) == 'wave_3'
    assert design.gait_name(Pattern(20, 0, 1)) == 'pace'
    assert design.gait_name(Pattern(1, 0, 0)) == 'hop'
    assert design.resolve_target(20, 'wave_3_minus') == Pattern(20, 3, 1, -1)
    assert design.resolve_target(3, 'metachronal-') == Pattern(3, 1, 1, -1)
    with pytest.raises(KeyError):
        design.resolve_target(3, 'wave_3')


@pytest.mark.parametrize('legs,target', [(6, 'tripod'), (6, 'metachronal-'), (2, 'walk')])
def test_seeded_design_run_reaches_a_verified_set(legs, target):
    """A seeded search, small budget: the set it returns has the target leading at the stand
    and its seeded start reaches the pattern on every cell; the same seed gives the same set."""
    res = design.design(legs // 2, target, seed=0, samples=3000, refine=3, candidates=3,
                        n_random=1)
    pat = design.resolve_target(legs // 2, target)
    assert res.modes[0].pattern == pat   # sign included: the ± variant the set grows
    assert res.target_growth > 0 > res.other_growth
    assert res.verification.seeded.reached and res.verification.seeded.cell_error < 0.01
    again = design.search(pat, np.random.default_rng(0), samples=3000, refine=3)
    assert again[0][0] == res.params


def test_design_reports_failure_when_the_search_finds_nothing():
    """Couplings bounded to 1e-9 leave every block of the linearisation at A, so no mode can
    lead: no candidate scores above 0 at either threshold and none is simulated."""
    with pytest.raises(design.DesignError, match='0 candidates simulated'):
        design.design(3, 'tripod', samples=200, refine=1, candidates=2, bound=1e-9)


# --- the stored library ---------------------------------------------------------------

def test_library_holds_the_issue_5_gaits():
    assert set(LIB.gaits(2)) == {'hop', 'walk'}
    assert set(LIB.gaits(6)) == set(TABLE_2)
    for legs in (8, 10, 12, 20):
        waves = {f'wave_{j}' for j in range(1, legs // 2)}
        assert set(LIB.gaits(legs)) == waves | {'pronk', 'pace'}, legs
    assert set(LIB.gaits(40)) == {'wave_2', 'wave_3', 'wave_4'}
    table_5 = [n for n, g in LIB.gaits(4).items() if g.source == 'Table 5']
    assert table_5 == ['pronk', 'pace', 'bound', 'trot', 'jump', 'walk']
    assert LIB.get(4, 'walk').c == 0.44 and LIB.get(4, 'walk').beta == 0.0102   # Table 5


@pytest.mark.parametrize('legs,name', DESIGNED)
def test_stored_set_leads_with_its_pattern_and_names_its_command(legs, name):
    gait = LIB.get(legs, name)
    assert gait.source.startswith(f'cpg design --legs {legs} --gait ')
    assert design.gait_name(gait.pattern) == name
    ms = modes(gait.network())
    assert ms[0].pattern == gait.pattern and ms[0].growth_rate > 0
    assert ms[0].growth_rate >= design.MIN_GROWTH   # grows within ~2000 time units


@pytest.mark.parametrize('legs,name', [(2, 'walk'), (40, 'wave_3')])
def test_stored_source_command_reproduces_the_set(legs, name):
    """The `source` of a stored set is the command that finds exactly those numbers."""
    gait = LIB.get(legs, name)
    argv = gait.source.split()
    opts = dict(zip(argv[2::2], argv[3::2]))
    pat = design.resolve_target(legs // 2, opts['--gait'])
    extra = design.parse_extra(opts.get('--extra', ''), pat)
    res = design.design(int(opts['--legs']) // 2, pat, seed=int(opts['--seed']),
                        extra_terms=extra, bound=float(opts.get('--bound', 0.03)), n_random=0)
    stored = ParameterSet(gait.c, gait.alpha, gait.beta, gait.gamma, gait.delta,
                          tuple(gait.extra_couplings))
    assert res.params == stored


@pytest.mark.parametrize('legs,name', DESIGNED)
def test_stored_set_reaches_its_pattern_from_the_seeded_start(legs, name):
    """Every designed set, from the stand plus its pattern's eigenvector (and 0.001 noise):
    every one of the 4n cells within 0.01 cycle of eq. (12), period in a sane range."""
    res = seeded_run(legs, name)
    pat = LIB.get(legs, name).pattern
    assert res.reached and res.pattern == pat.name
    assert res.cell_error < 0.01 and res.drift < 0.01
    assert 6.5 < res.period < 8.5 and res.amplitude > 0.1   # measured: 6.90 to 8.36


@pytest.mark.parametrize('name', sorted(TABLE_2))
def test_hexapod_sets_produce_table_2(name):
    """Table 2 of the paper, + variants: the six leg cells and all twelve cells within 0.01
    cycle of the printed phases."""
    res = seeded_run(6, name)
    dist = circular_distance(res.phases, table_2_phases(name))
    assert res.oscillating and dist.size == 12
    assert np.max(dist[:6]) < 0.01
    assert np.max(dist) < 0.01


def _waves_along_leg_cells(phases, n_pairs):
    """Measured number of waves along cells 1..2n (§4.4): the phase step between neighbouring
    cells of one side, times the n cells of that side that drive legs. The step is taken as
    the circular mean of all 2n steps around the left ring, folded into [0, 1)."""
    left = phases[0::2]
    steps = np.mod(np.roll(left, -1) - left, 1.0)
    ang = np.angle(np.mean(np.exp(2j * np.pi * steps)))
    step = np.mod(ang / (2 * np.pi), 1.0)
    spread = np.max(circular_distance(steps, step))
    return n_pairs * step, spread


TABLE_5 = [(4, n) for n, g in LIB.gaits(4).items() if g.source == 'Table 5']
WAVES = [(legs, name) for legs, name in DESIGNED + TABLE_5
         if LIB.get(legs, name).pattern.j > 0]


@pytest.mark.parametrize('legs,name', WAVES)
def test_wave_number_is_integer_or_half_odd(legs, name):
    """§4.4: "the number of waves that fits into ... cell 1 through 2n, is either an integer
    or half-an-odd integer". Measured from the simulated phases of every wave in the
    library (j > 0; the 4-leg Table 5 sets included); it equals j/2 of the pattern."""
    gait = LIB.get(legs, name)
    res = seeded_run(legs, name) if legs != 4 else design.verify(
        gait.network(), gait.pattern, n_random=0).seeded
    assert res.reached
    waves, spread = _waves_along_leg_cells(res.phases, legs // 2)
    assert spread < 0.01                       # one constant phase step along the side
    twice = 2 * waves
    assert abs(twice - round(twice)) < 0.02    # integer or half an odd integer
    sign = gait.pattern.sign or 1
    expect = gait.pattern.waves if sign > 0 else legs // 2 - gait.pattern.waves
    assert round(twice) / 2 == pytest.approx(float(expect))


# --- writing the gaits file -----------------------------------------------------------

def _copy_library(tmp_path):
    src = load_library().path
    dst = tmp_path / 'gaits.yaml'
    dst.write_text(open(src, encoding='utf-8').read(), encoding='utf-8')
    return dst


def test_shipped_library_is_in_the_form_the_writer_emits():
    """config/gaits.yaml is exactly what ``write_gait`` writes for its data, so adding a gait
    changes nothing else in the file."""
    text = open(LIB.path, encoding='utf-8').read()
    assert design.library_file.dump(yaml.safe_load(text)) == text


def test_write_replaces_one_entry_and_keeps_every_other_line(tmp_path):
    path = _copy_library(tmp_path)
    before = path.read_text(encoding='utf-8')
    fields = {'pattern': 'walk', 'c': 0.42, 'alpha': 0.03, 'beta': 0.026, 'gamma': -0.03,
              'delta': -0.025, 'extra_couplings': [{'offset': 1, 'cross': True,
                                                    'x': 1e-05, 'y': -0.002}],
              'source': 'cpg design --legs 2 --gait walk --seed 9', 'note': "it's a test"}
    assert design.write_gait(str(path), 2, 'walk', fields) == 'replaced'
    after = path.read_text(encoding='utf-8')
    old, new = before.splitlines(), after.splitlines()
    start = old.index('    walk:')                # the 2-leg walk, the first entry
    end = old.index('    hop:')
    new_end = new.index('    hop:')
    assert old[:start] == new[:start] and old[end:] == new[new_end:]
    assert any('Table 5' in ln for ln in new) and new[0].startswith('# cpg_ros gait library')
    data = yaml.safe_load(after)
    assert data['legs'][2]['walk'] == fields and list(data['legs'][2]) == ['walk', 'hop']
    lib = load_library(str(path))
    assert lib.get(2, 'walk').extra_couplings[0].strength == (1e-05, -0.002)
    assert lib.gaits(4) == LIB.gaits(4)
    with pytest.raises(CpgError, match='Table 5'):
        design.write_gait(str(path), 4, 'walk', fields)
    fields14 = dict(fields, source='cpg design --legs 14 --gait pace --seed 0', pattern='u0_1')
    assert design.write_gait(str(path), 14, 'pace', fields14) == 'inserted'
    assert list(yaml.safe_load(path.read_text())['legs']) == [2, 4, 6, 8, 10, 12, 14, 20, 40]


def test_write_into_a_hand_written_file_says_it_rewrote_it(tmp_path):
    path = tmp_path / 'mine.yaml'
    path.write_text('# my gaits\nlegs:\n  2: {walk: {pattern: walk, c: 0.42, alpha: 0.03, '
                    'beta: 0.026, gamma: -0.03, delta: -0.025}}\n', encoding='utf-8')
    fields = {'pattern': 'hop', 'c': 0.47, 'alpha': 0.02, 'beta': 0.02, 'gamma': 0.02,
              'delta': 0.02, 'source': 'cpg design --legs 2 --gait hop --seed 0'}
    assert design.write_gait(str(path), 2, 'hop', fields) == 'rewritten'
    lib = load_library(str(path))
    assert list(lib.gaits(2)) == ['walk', 'hop'] and lib.get(2, 'walk').c == 0.42


def test_cli_design_write(tmp_path, capsys):
    path = _copy_library(tmp_path)
    code = main(['design', '--legs', '2', '--gait', 'walk', '--seed', '1', '--samples', '2000',
                 '--candidates', '2', '--random', '1', '--write', '--name', 'walk_test',
                 '--gaits-file', str(path)])
    out = capsys.readouterr().out
    assert code == 0
    assert 'seeded: reached' in out and '<- target' in out
    assert "inserted gait 'walk_test' for 2 legs" in out
    gait = load_library(str(path)).get(2, 'walk_test')
    assert gait.source == 'cpg design --legs 2 --gait walk --seed 1 --samples 2000 --candidates 2'
    assert 'seeded start reached it' in gait.note


def test_cli_design_refuses_to_replace_table_5(tmp_path, capsys):
    path = _copy_library(tmp_path)
    code = main(['design', '--legs', '4', '--gait', 'walk', '--write', '--gaits-file',
                 str(path)])
    assert code == 2 and 'Table 5' in capsys.readouterr().err
