"""Symmetry of the network, its primary Hopf patterns (paper §3, §4) and the secondary
gaits of the quadruped network (§5, Table 4).

* ``omega`` (eq. 7) and ``kappa`` (eq. 8) as permutations of cell indices 0..4n-1.
* ``Pattern``: the phase of every cell in the primary pattern on U_jk, eq. (12).
* Names: Table 1 (4 legs) and Table 2 (6 legs); bipeds as §4.1; systematic names otherwise.
* ``SecondaryPattern``: a Table 4 pair H > K whose gait carries two waveforms (marked * in
  the table), every cell's phase from the spatio-temporal symmetries with a free phase phi
  of the second waveform (§5.2).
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


def circular_distance(a, b):
    """Distance between phases in cycles, elementwise, in [0, 0.5]."""
    d = np.mod(np.asarray(a, dtype=float) - np.asarray(b, dtype=float), 1.0)
    return np.minimum(d, 1.0 - d)


def format_fraction(f):
    if f.denominator == 1:
        return str(f.numerator)
    return f'{f.numerator}/{f.denominator}'


# --- secondary gaits (§5, Table 4) ---------------------------------------------------------
#
# A spatio-temporal symmetry (sigma, theta) of a periodic solution, sigma = omega^p kappa^q,
# means x_{sigma(i)}(t) = x_i(t + theta) (§5: the walk's (omega, 1/4) gives x_3(t) =
# x_1(t + 1/4)); theta = 0 for the space symmetries K. From cell 1 (phase 0) the
# generators reach the cells carrying x_1's waveform (A); the first cell they miss carries
# the second waveform x_2 (B, §5.2: x_2(t) ~ A_2 sin(2 pi (t + phi))) at phase phi, and its
# images the rest. Each row below is a Table 4 pair marked *, for 4 legs (8 cells).
Q = Fraction(1, 4)
H = Fraction(1, 2)
_TABLE_4 = (
    # name, H, K, twist, generators ((p, q, theta): omega^p kappa^q shifted by theta)
    ('loping_trot', 'Z4(kappa omega)', 'Z4(kappa omega)', '0', ((1, 1, 0),)),
    ('rotary_gallop', 'Z4(kappa omega)', 'Z2(omega^2)', '2', ((1, 1, H),)),
    ('rotary_canter+', 'Z4(kappa omega)', '1', '4+', ((1, 1, Q),)),
    ('rotary_canter-', 'Z4(kappa omega)', '1', '4-', ((1, 1, -Q),)),
    ('loping_rack', 'Z4(omega)', 'Z4(omega)', '0', ((1, 0, 0),)),
    ('transverse_gallop', 'Z4(omega)', 'Z2(omega^2)', '2', ((1, 0, H),)),
    ('canter+', 'Z4(omega)', '1', '4+', ((1, 0, Q),)),
    ('canter-', 'Z4(omega)', '1', '4-', ((1, 0, -Q),)),
    ('loping_bound', 'D2(kappa, omega^2)', 'D2(kappa, omega^2)', '0', ((0, 1, 0), (2, 0, 0))),
    ('running_walk', 'D2(kappa, omega^2)', 'Z2(omega^2)', '2', ((0, 1, H), (2, 0, 0))),
)


def _permutation(n_pairs, p, q):
    """omega^p kappa^q as an index permutation (omega and kappa commute)."""
    perm = np.arange(4 * n_pairs)
    for _ in range(p % (2 * n_pairs)):
        perm = omega(n_pairs)[perm]
    if q % 2:
        perm = kappa(n_pairs)[perm]
    return perm


@dataclass(frozen=True)
class SecondaryPattern:
    """A Table 4 secondary gait of the 4-leg network: cells carry x_1's waveform (A) or a
    second one (B) at the free phase ``phi`` (cycles; None for the family). ``phases`` are
    every cell's phase relative to cell 1 in the sense of §5.2, x_m ~ A_m sin(2 pi (t +
    phase_m)): exact for the A cells, the first harmonic's for the B cells."""

    name: str
    h: str
    k: str
    twist: str
    generators: tuple
    phi: float = None
    n_pairs: int = 2

    has_variants = False

    @property
    def base_name(self):
        return self.name

    def at(self, phi):
        """The same gait at free phase ``phi``."""
        return SecondaryPattern(self.name, self.h, self.k, self.twist, self.generators,
                                None if phi is None else float(phi) % 1.0, self.n_pairs)

    def _orbits(self):
        """(offset, uses) per cell: phase = offset + phi * uses, uses 1 on the B cells."""
        cells = 4 * self.n_pairs
        perms = [(_permutation(self.n_pairs, p, q), Fraction(theta))
                 for p, q, theta in self.generators]
        offset, uses = [None] * cells, [0] * cells
        for wave in (0, 1):
            start = 0 if wave == 0 else next((i for i in range(cells) if offset[i] is None),
                                             None)
            if start is None:
                break
            offset[start], uses[start] = Fraction(0), wave
            todo = [start]
            while todo:
                i = todo.pop()
                for perm, theta in perms:
                    j = int(perm[i])
                    if offset[j] is None:
                        offset[j], uses[j] = (offset[i] + theta) % 1, wave
                        todo.append(j)
        if any(o is None for o in offset):
            raise ValueError(f'{self.name}: the generators leave cells without a waveform')
        return offset, uses

    @property
    def offsets(self):
        return np.array([float(o) for o in self._orbits()[0]])

    @property
    def uses(self):
        """1 on the cells that carry the second waveform (B), else 0."""
        return np.array(self._orbits()[1])

    @property
    def waveform(self):
        """'A' or 'B' per leg (cells 1..4)."""
        return tuple('B' if u else 'A' for u in self.uses[:2 * self.n_pairs])

    def phases_at(self, phi):
        """Every cell's phase (cycles in [0, 1)) with the second waveform at ``phi``."""
        return np.mod(self.offsets + float(phi) * self.uses, 1.0)

    @property
    def phases(self):
        if self.phi is None:
            raise ValueError(f'{self.name}: a family of gaits; its phases need phi')
        return self.phases_at(self.phi)

    @property
    def leg_phases(self):
        return self.phases[:2 * self.n_pairs]

    def fit(self, phases):
        """The free phase that fits ``phases`` (the first len(phases) cells) best and the
        largest distance left (cycles)."""
        p = np.asarray(phases, dtype=float)
        m = p.size
        off, use = self.offsets[:m], self.uses[:m].astype(bool)
        phi = float(np.mod(np.angle(np.mean(np.exp(2j * np.pi * (p[use] - off[use]))))
                           / (2 * np.pi), 1.0))
        return phi, float(np.max(circular_distance(p, self.phases_at(phi)[:m])))

    @property
    def parents(self):
        """The primary patterns the family passes through at phi = 0 and phi = 1/2 (Table
        4's rows above it), on every cell; None where none does."""
        out = []
        for phi in (0.0, 0.5):
            ph = self.phases_at(phi)
            hit = [p for p in primary_patterns(self.n_pairs)
                   if np.max(circular_distance(p.phases, ph)) < 1e-9]
            out.append(hit[0] if hit else None)
        return tuple(out)


SECONDARY_PATTERNS = {row[0]: SecondaryPattern(*row) for row in _TABLE_4}


def secondary_patterns(n_pairs):
    """The Table 4 secondary gaits (4 legs only; none for other leg counts)."""
    return list(SECONDARY_PATTERNS.values()) if n_pairs == 2 else []


def pattern_by_name(n_pairs, name, phi=None):
    """Look a pattern up by the name ``Pattern.name`` gives it, or a Table 4 secondary gait
    (at free phase ``phi``); ``UnknownPattern`` if neither."""
    for pat in primary_patterns(n_pairs):
        if pat.name == name:
            return pat
    for pat in secondary_patterns(n_pairs):
        if pat.name == name:
            return pat.at(phi)
    known = ', '.join(p.name for p in primary_patterns(n_pairs) + secondary_patterns(n_pairs))
    raise UnknownPattern(f'no pattern {name!r} for {2 * n_pairs} legs (known: {known})')
