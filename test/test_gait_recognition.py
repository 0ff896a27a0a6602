"""Gait naming (cpg_ros.analysis.gait_recognition) against the paper's tables, without ROS."""

import numpy as np
import pytest

from cpg_ros.analysis.gait_recognition import GaitRecognizer, waveform_difference
from cpg_ros.model.gaits import load_library
from cpg_ros.model.symmetry import circular_distance, primary_patterns, secondary_patterns

h, q, tq = 0.5, 0.25, 0.75
# Table 1, legs LH, RH, LF, RF (cells 1-4; bottom two rows of the table), '+' variants
TABLE_1_LEGS = {'pronk': (0, 0, 0, 0), 'pace': (0, h, 0, h), 'jump+': (0, 0, q, q),
                'walk+': (0, h, q, tq), 'bound': (0, 0, h, h), 'trot': (0, h, h, 0),
                'jump-': (0, 0, tq, tq), 'walk-': (0, h, tq, q)}
# Table 2, legs in pairs from the rear (bottom three rows)
s1, s2, s3 = 1 / 6, 1 / 3, 2 / 3
TABLE_2_LEGS = {'pronk': (0, 0, 0, 0, 0, 0), 'pace': (0, h, 0, h, 0, h),
                'lurch': (0, 0, h, h, 0, 0), 'tripod': (0, h, h, 0, 0, h),
                'inchworm+': (0, 0, s1, s1, s2, s2), 'metachronal+': (0, h, s1, s3, s2, 5 / 6),
                'caterpillar+': (0, 0, s2, s2, s3, s3),
                'rolling_tripod+': (0, h, s2, 5 / 6, s3, s1)}


@pytest.mark.parametrize('legs,table', [(4, TABLE_1_LEGS), (6, TABLE_2_LEGS)])
def test_tables_1_and_2_named(legs, table):
    rec = GaitRecognizer(legs)
    for name, phases in table.items():
        r = rec.recognize(phases)
        assert (r.name, r.kind) == (name, 'primary')
        assert r.distance < 1e-12


@pytest.mark.parametrize('legs', [2, 8, 20])
def test_every_primary_pattern_named(legs):
    rec = GaitRecognizer(legs)
    for pat in primary_patterns(legs // 2):
        r = rec.recognize(pat.leg_phases)
        if legs == 2:
            # §4.1: on the legs, U_1k repeats U_0k (they differ in the hidden cells 3, 4)
            assert r.name == {0: 'hop', 1: 'walk'}[pat.k]
        else:
            assert r.name == pat.name


def test_biped_names():
    rec = GaitRecognizer(2)
    assert rec.recognize([0, 0]).name == 'hop'
    assert rec.recognize([0, 0.5]).name == 'walk'


def test_tolerance_and_nearest():
    rec = GaitRecognizer(4, tolerance=0.05)
    walk = np.array(TABLE_1_LEGS['walk+'])
    assert rec.recognize(walk + [0, 0.049, -0.03, 0.02]).name == 'walk+'
    r = rec.recognize(walk + [0, 0.0, 0.0, 0.13])
    assert r.name == 'unknown' and r.kind == 'unknown'
    # nearer than the walk+ (0.13): the canter+ of Table 4 with phi = 0.565, 0.065 away
    assert r.nearest == 'canter+' and r.nearest_distance == pytest.approx(0.065)
    assert r.phi == pytest.approx(0.565)
    # no secondary gaits for 6 legs: the nearest is the primary one
    tripod = np.array(TABLE_2_LEGS['tripod'])
    r = GaitRecognizer(6).recognize(tripod + [0, 0, 0, 0, 0.1, 0])
    assert (r.name, r.nearest) == ('unknown', 'tripod')
    assert r.nearest_distance == pytest.approx(0.1)
    assert GaitRecognizer(4, tolerance=0.2).recognize(walk + [0, 0, 0, 0.13]).name == 'walk+'


def test_stand_below_amplitude_on_every_leg():
    rec = GaitRecognizer(4)
    assert rec.recognize(np.zeros(4), swings=[0.005] * 4, stand_amplitude=0.01).name == 'stand'
    # one leg still swinging: not a stand
    r = rec.recognize(np.zeros(4), swings=[0.005, 0.005, 0.005, 0.5], stand_amplitude=0.01)
    assert r.name == 'pronk'


# §5.2 of the paper: relative phases of the rotary gallop, transverse gallop and canter,
# legs LH, RH, LF, RF, as functions of the second waveform's phase phi.
SECTION_5_2 = {'rotary_gallop': lambda p: (0, p, p + h, h),
               'transverse_gallop': lambda p: (0, p, h, p + h),
               'canter+': lambda p: (0, p, q, p + q)}


@pytest.mark.parametrize('name', sorted(SECTION_5_2))
@pytest.mark.parametrize('phi', [0.1, 0.15, 0.85])
def test_section_5_2_secondary_gaits(name, phi):
    rec = GaitRecognizer(4)
    r = rec.recognize(np.mod(SECTION_5_2[name](phi), 1.0))
    assert (r.name, r.kind) == (name, 'secondary')
    assert r.phi == pytest.approx(phi)
    assert r.waveform.count('B') == 2


# Table 4 of the paper, the secondary gaits (marked *): for each, the signal of legs 2, 3, 4
# (RH, LF, RF) as printed, x_w(t + shift); leg 1 (LH) is x_1(t). x_1 is the first waveform
# (phase 0), x_2 or x_3 the second one, whose own phase is the free phi.
TABLE_4 = {
    'loping_trot': (('x2', 0), ('x2', 0), ('x1', 0)),
    'rotary_gallop': (('x2', 0), ('x2', h), ('x1', h)),
    'rotary_canter+': (('x2', 0), ('x2', q), ('x1', q)),
    'rotary_canter-': (('x2', 0), ('x2', -q), ('x1', -q)),
    'loping_rack': (('x2', 0), ('x1', 0), ('x2', 0)),
    'transverse_gallop': (('x2', 0), ('x1', h), ('x2', h)),
    'canter+': (('x2', 0), ('x1', q), ('x2', q)),
    'canter-': (('x2', 0), ('x1', -q), ('x2', -q)),
    'loping_bound': (('x1', 0), ('x3', 0), ('x3', 0)),
    'running_walk': (('x1', h), ('x3', 0), ('x3', h)),
}


@pytest.mark.parametrize('name', sorted(TABLE_4))
@pytest.mark.parametrize('phi', [0.12, 0.37, 0.81])
def test_table_4_secondary_gaits(name, phi):
    """Every secondary gait of Table 4, off the primary gaits it passes through: the leg
    phases the table gives for a second waveform at phase phi are named as that gait, with
    that phi, and the legs carrying the second waveform marked B."""
    legs = (('x1', 0),) + TABLE_4[name]
    phases = np.mod([shift + (phi if w != 'x1' else 0.0) for w, shift in legs], 1.0)
    r = GaitRecognizer(4).recognize(phases)
    assert (r.name, r.kind) == (name, 'secondary')
    assert r.distance < 1e-9
    assert float(circular_distance(r.phi, phi)) < 1e-9
    assert r.waveform == tuple('A' if w == 'x1' else 'B' for w, _ in legs)


def test_the_ten_secondary_gaits_are_table_4s():
    assert sorted(g.name for g in secondary_patterns(2)) == sorted(TABLE_4)


def test_secondary_families_pass_through_primaries_which_win():
    """Table 4: at phi = 0 and 1/2 the gallops are primary gaits (bound, trot, pace); the
    canter at phi = 1/2 is the walk+."""
    rec = GaitRecognizer(4)
    assert rec.recognize(SECTION_5_2['transverse_gallop'](0.0)).name == 'bound'
    assert rec.recognize(np.mod(SECTION_5_2['transverse_gallop'](h), 1)).name == 'trot'
    assert rec.recognize(np.mod(SECTION_5_2['rotary_gallop'](h), 1)).name == 'pace'
    assert rec.recognize(np.mod(SECTION_5_2['canter+'](h), 1)).name == 'walk+'


def test_every_secondary_family_recognised_off_its_primaries():
    rec = GaitRecognizer(4)
    for g in secondary_patterns(2):
        r = rec.recognize(g.phases_at(0.37)[:4])
        assert r.name == g.name, (g.name, r.name)
    assert GaitRecognizer(6).secondary == ()


def test_library_names_reported():
    lib = load_library()
    rec = GaitRecognizer(4, library=lib)
    assert rec.recognize(TABLE_1_LEGS['walk+']).library_gaits == ['walk']
    assert rec.recognize(TABLE_1_LEGS['walk-']).library_gaits == []
    assert rec.recognize(TABLE_1_LEGS['trot']).library_gaits == ['trot']


def test_waveform_difference():
    t = np.linspace(0, 3, 601)
    a = np.sin(2 * np.pi * t)
    same = np.sin(2 * np.pi * (t + 0.3))
    other = 0.5 * np.sin(2 * np.pi * (t + 0.3)) + 0.3 * np.sin(4 * np.pi * (t + 0.3))
    x = np.column_stack([a, same, other])
    d, ratio = waveform_difference(t, x, 1.0, 3.0, 0, 1, 0.3)
    assert d < 1e-3 and ratio == pytest.approx(1.0, abs=1e-3)
    d, ratio = waveform_difference(t, x, 1.0, 3.0, 0, 2, 0.3)
    assert d > 0.4 and ratio == pytest.approx(np.hypot(0.5, 0.3), rel=0.02)
