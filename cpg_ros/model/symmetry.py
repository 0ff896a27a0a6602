"""Symmetry of the network and its primary Hopf patterns (paper §3, §4).

* ``omega`` (eq. 7) and ``kappa`` (eq. 8) as permutations of cell indices 0..4n-1.
* ``Pattern``: the phase of every cell in the primary pattern on U_jk, eq. (12).
* Names: Table 1 (4 legs) and Table 2 (6 legs); bipeds as §4.1; systematic names otherwise.
"""

from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from cpg_ros.errors import CpgError

# Table 1 (quadrupeds) and Table 2 (hexapods): the name of the pattern on U_jk, keyed (j, k).
TABLE_1_NAMES = {(0, 0): 'pronk', (0, 1): 'pace', (1, 0): 'jump', (1, 1): 'walk',
                 (2, 0): 'bound', (2, 1): 'trot'}
TABLE_2_NAMES = {(0, 0): 'pronk', (0, 1): 'pace', (3, 0): 'lurch', (3, 1): 'tripod',
                 (1, 0): 'inchworm', (1, 1): 'metachronal', (2, 0): 'caterpillar',
                 (2, 1): 'rolling_tripod'}
# §4.1: the two bipedal patterns, legs in phase (hop) and half a period apart (walk).
BIPED_NAMES = {(0, 0): 'hop', (0, 1): 'walk'}
PATTERN_NAMES = {1: BIPED_NAMES, 2: TABLE_1_NAMES, 3: TABLE_2_NAMES}


class UnknownPattern(CpgError, KeyError):
    """No primary pattern of that name; the message lists the known ones."""

    def __str__(self):
        return self.args[0] if self.args else ''


def omega(n_pairs):
    """Eq. (7): cell i -> i+2 (mod 4n), as an index permutation ``perm[i] = image``."""
    cells = 4 * n_pairs
    return (np.arange(cells) + 2) % cells


def kappa(n_pairs):
    """Eq. (8): cell 2i-1 <-> 2i, as an index permutation."""
    return np.arange(4 * n_pairs) ^ 1


def phase_numerators(n_pairs, j, k, sign=1):
    """Eq. (12) for cells 1..4n as whole numbers of 1/(4n) cycle: cell m (odd) has phase
    sign (m - 1) j / 4n, cell m (even) sign (m - 2) j / 4n + k / 2, modulo one cycle. The
    one definition of eq. (12): ``Pattern.fractions`` and ``Pattern.phases`` divide it."""
    cells = 4 * n_pairs
    m = np.arange(1, cells + 1)
    base = np.where(m % 2 == 1, m - 1, m - 2)
    return np.mod(sign * base * j + np.where(m % 2 == 0, 2 * n_pairs * k, 0), cells)


@dataclass(frozen=True)
class Pattern:
    """The primary pattern on U_jk with sign ±1 (0 where the sign has no effect)."""

    n_pairs: int
    j: int
    k: int
    sign: int = 0

    @property
    def has_variants(self):
        return 0 < self.j < self.n_pairs

    @property
    def base_name(self):
        names = PATTERN_NAMES.get(self.n_pairs, {})
        return names.get((self.j, self.k), f'u{self.j}_{self.k}')

    @property
    def name(self):
        """Table name (or ``u<j>_<k>``), with ``+``/``-`` where the variants differ."""
        if not self.has_variants:
            return self.base_name
        return self.base_name + ('+' if self.sign > 0 else '-')

    @property
    def fractions(self):
        """Eq. (12): the phase of every cell as an exact fraction of a cycle."""
        cells = 4 * self.n_pairs
        return [Fraction(int(v), cells) for v in self.numerators]

    @property
    def numerators(self):
        return phase_numerators(self.n_pairs, self.j, self.k, self.sign or 1)

    @property
    def phases(self):
        """Phase of every cell relative to cell 1, in cycles: x_m(t) = x_1(t + phase_m)."""
        return self.numerators / float(4 * self.n_pairs)

    @property
    def leg_phases(self):
        """Phases of the leg-driving cells 1..2n."""
        return self.phases[:2 * self.n_pairs]

    @property
    def waves(self):
        """Number of waves along the leg-driving half, cells 1..2n (paper §4.4): j/2."""
        return Fraction(self.j, 2)


def primary_patterns(n_pairs):
    """Every primary Hopf pattern U_jk, 0 <= j <= n, k in {0, 1}, both variants where they
    differ (paper §4, eq. 12)."""
    out = []
    for j in range(n_pairs + 1):
        for k in (0, 1):
            if 0 < j < n_pairs:
                out.append(Pattern(n_pairs, j, k, +1))
                out.append(Pattern(n_pairs, j, k, -1))
            else:
                out.append(Pattern(n_pairs, j, k, 0))
    return out


def pattern_by_name(n_pairs, name):
    """Look a pattern up by the name ``Pattern.name`` gives it; ``KeyError`` if unknown."""
    for pat in primary_patterns(n_pairs):
        if pat.name == name:
            return pat
    known = ', '.join(p.name for p in primary_patterns(n_pairs))
    raise UnknownPattern(f'no primary pattern {name!r} for {2 * n_pairs} legs '
                         f'(known: {known})')


def circular_distance(a, b):
    """Distance between phases in cycles, elementwise, in [0, 0.5]."""
    d = np.mod(np.asarray(a, dtype=float) - np.asarray(b, dtype=float), 1.0)
    return np.minimum(d, 1.0 - d)


def format_fraction(f):
    if f.denominator == 1:
        return str(f.numerator)
    return f'{f.numerator}/{f.denominator}'
