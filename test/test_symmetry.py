"""Primary Hopf patterns (eq. 12) against Tables 1 and 2 of the paper, typed in by hand."""

from fractions import Fraction as F

import numpy as np
import pytest

from cpg_ros.model.symmetry import Pattern, pattern_by_name, primary_patterns

h, q, tq = F(1, 2), F(1, 4), F(3, 4)

# Table 1, rows top to bottom = cells (7,8), (5,6), (3,4), (1,2); '+' variants.
TABLE_1 = {
    (0, 0, 'pronk'): [(0, 0), (0, 0), (0, 0), (0, 0)],
    (0, 1, 'pace'): [(0, h), (0, h), (0, h), (0, h)],
    (1, 0, 'jump'): [(tq, tq), (h, h), (q, q), (0, 0)],
    (1, 1, 'walk'): [(tq, q), (h, 0), (q, tq), (0, h)],
    (2, 0, 'bound'): [(h, h), (0, 0), (h, h), (0, 0)],
    (2, 1, 'trot'): [(h, 0), (0, h), (h, 0), (0, h)],
}
s1, s2, s3, s5 = F(1, 6), F(1, 3), F(2, 3), F(5, 6)
# Table 2, rows top to bottom = cells (11,12), (9,10), ..., (1,2); '+' variants.
TABLE_2 = {
    (0, 0, 'pronk'): [(0, 0)] * 6,
    (0, 1, 'pace'): [(0, h)] * 6,
    (3, 0, 'lurch'): [(h, h), (0, 0), (h, h), (0, 0), (h, h), (0, 0)],
    (3, 1, 'tripod'): [(h, 0), (0, h), (h, 0), (0, h), (h, 0), (0, h)],
    (1, 0, 'inchworm'): [(s5, s5), (s3, s3), (h, h), (s2, s2), (s1, s1), (0, 0)],
    (1, 1, 'metachronal'): [(s5, s2), (s3, s1), (h, 0), (s2, s5), (s1, s3), (0, h)],
    (2, 0, 'caterpillar'): [(s3, s3), (s2, s2), (0, 0), (s3, s3), (s2, s2), (0, 0)],
    (2, 1, 'rolling_tripod'): [(s3, s1), (s2, s5), (0, h), (s3, s1), (s2, s5), (0, h)],
}


def flatten(rows):
    out = []
    for left, right in reversed(rows):
        out += [left, right]
    return out


@pytest.mark.parametrize('n,table', [(2, TABLE_1), (3, TABLE_2)])
def test_tables_1_and_2_from_eq_12(n, table):
    for (j, k, name), rows in table.items():
        expected = flatten(rows)
        variants = 0 < j < n
        plus = Pattern(n, j, k, +1 if variants else 0)
        assert plus.fractions == expected, name
        assert plus.base_name == name
        assert plus.name == name + ('+' if variants else '')
        if variants:  # the '-' variant: every phase negated (Tables: "choose + or -")
            minus = Pattern(n, j, k, -1)
            assert minus.fractions == [(-f) % 1 for f in expected]
            assert minus.name == name + '-'


@pytest.mark.parametrize('n', [1, 2, 3, 4, 10, 20])
def test_pattern_count_and_names_unique(n):
    pats = primary_patterns(n)
    # j = 0 and j = n: one pattern per k; 0 < j < n: two variants per k
    assert len(pats) == 2 * 2 + 4 * (n - 1)
    names = [p.name for p in pats]
    assert len(set(names)) == len(names)
    for p in pats:
        assert pattern_by_name(n, p.name) == p


def test_biped_and_systematic_names():
    assert pattern_by_name(1, 'hop').leg_phases.tolist() == [0.0, 0.0]
    assert pattern_by_name(1, 'walk').leg_phases.tolist() == [0.0, 0.5]
    # eq. (12), cell 3 of U_31 for 8 legs: (3 - 1) * 3 / 16
    assert pattern_by_name(4, 'u3_1+').phases[2] == pytest.approx(6 / 16)
    with pytest.raises(KeyError, match='known'):
        pattern_by_name(2, 'gallop')


@pytest.mark.parametrize('n', [2, 3, 5, 20])
def test_waves_along_leg_cells_are_integer_or_half_odd(n):
    """§4.4: the number of waves fitting into cells 1..2n is an integer or half an odd one.
    Measured from the phases: the step between neighbouring cells of one side is the same
    all along it, and n steps make j/2 waves ('+') or n - j/2 ('-', the wave runs back)."""
    for p in primary_patterns(n):
        for side in (0, 1):
            cells = p.phases[side::2]                       # one side, pairs 1..2n
            steps = np.mod(np.diff(np.r_[cells, cells[0]]), 1.0)
            assert np.allclose(steps, steps[0], atol=1e-12), p.name
        waves = n * steps[0]
        assert abs(2 * waves - round(2 * waves)) < 1e-9        # integer or half an odd
        expect = p.j / 2 if (p.sign or 1) > 0 else n - p.j / 2
        assert waves == pytest.approx(expect, abs=1e-9)
