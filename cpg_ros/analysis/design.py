"""Design of parameter sets for a target primary pattern, any leg count (issue 5).

The paper gives parameters only for four legs (Table 5). For 2n legs this module searches
the FitzHugh–Nagumo parameter c and the coupling strengths (α, β, γ, δ) of eq. (15), and
optionally the strengths of extra Γ-orbits of connections (§3: "as many connections as
desired may be added", each with all its Γ-images), so that at the stand

* the target mode U_jk, with the requested ± variant, is unstable with a Hopf eigenvalue,
* every other eigenvalue of the linearisation is as damped as possible.

The linearisation splits into one 2 x 2 block per V_jk (``cpg_ros.stability``); the search
works on those blocks only. The score of a set is ``min(g_target - θ, θ - g_other)``: g the
growth rates (real parts) of the target's eigenvalue and of the fastest other eigenvalue,
θ a threshold. θ = 0 asks for the target to be the only unstable mode, the others as damped
as possible. For many legs neighbouring j differ little (the blocks vary smoothly with
ζ^j), so that margin is small and the target grows slowly; then (``threshold=None``, auto)
θ = 0.004 lets other modes grow too, slower than the target by the margin. The (0, 0) block
is A alone (Table 6: pronk), so c must rise above the single cell's Hopf point (``hopf_c``,
0.447 for a = 0.02, b = 0.2) for U00; other targets search c in 0.40..0.50.

A linear prediction is not a stable gait, so every candidate is then simulated
(``verify``): from the stand plus a small perturbation along the target's eigenvector (the
*seeded start*) and from random small starts. A pattern is *reached* when every cell's phase
is within ``tol`` (0.01 cycle) of eq. (12) in two consecutive measurement windows. Random
numbers come from ``numpy.random.default_rng(seed)``: runs are reproducible, and every
search budget is a count (samples, refinements, candidates), not a wall-clock time.
"""

import copy
import re
import time
from dataclasses import dataclass, field

import numpy as np
import yaml
from scipy.optimize import minimize

from cpg_ros.analysis import phases as phase_mod
from cpg_ros.model.cells import FitzHughNagumo
from cpg_ros.model.network import Coupling, Network, paper_couplings
from cpg_ros.analysis.simulation import integrate
from cpg_ros.model.stability import block, modes
from cpg_ros.model.symmetry import PATTERN_NAMES, Pattern, circular_distance, primary_patterns

PAPER_TERMS = ((1, False), (0, True))   # eq. (15): (α, β) one-way i -> i+2; (γ, δ) 2i-1 <-> 2i
DEFAULT_CELL = (0.02, 0.2)              # a, b of §6
C_RANGE = (0.40, 0.50)                  # around the cell's Hopf point c = 0.447
COUPLING_BOUND = 0.03                   # the scale of Table 5's strengths
TOL = 0.01                              # cycles, issue 5: "every leg within 0.01 cycle"
SEED_AMPLITUDE = 0.02                   # largest |x|, |y| offset of the seeded start
SEED_NOISE = 0.001                      # and the generic noise added to it
RANDOM_AMPLITUDE = 0.05                 # random starts: stand + uniform(-0.05, 0.05)
MIN_FREQUENCY = 0.05                    # |Im| of a Hopf eigenvalue, rad per time unit
MIN_GROWTH = 0.002                      # slower targets take > 2000 time units to grow
AUTO_THRESHOLD = 0.004                  # the threshold used then


class DesignError(RuntimeError):
    """The search found no verified set within its budget."""


def hopf_c(a=DEFAULT_CELL[0], b=DEFAULT_CELL[1]):
    """The c at which a single cell's stand loses stability: trace A = c (1 - x0^2) - b / c
    = 0 (0.4474 for a = 0.02, b = 0.2). U00's block is A alone, so pronk needs c above it."""
    x0 = FitzHughNagumo(a, b, 0.44).equilibrium()[0]
    return float(np.sqrt(b / (1.0 - x0 * x0)))


def pronk_c_range(a=DEFAULT_CELL[0], b=DEFAULT_CELL[1]):
    c0 = hopf_c(a, b)
    return (round(c0 + 0.0005, 4), round(c0 + 0.1, 4))


# --- names -----------------------------------------------------------------------------

def gait_name(pattern):
    """The library (and ROS service) name of the gait that produces ``pattern``.

    Table names where the paper has them (Tables 1, 2; hop / walk for 2 legs) without the
    sign, ``_minus`` appended for the - variant; otherwise ``pronk`` (U00), ``pace`` (U01),
    ``wave_<j>`` (U_j1, left-right antiphase waves, §4.4) and ``inphase_wave_<j>`` (U_j0).
    """
    named = PATTERN_NAMES.get(pattern.n_pairs, {})
    if (pattern.j, pattern.k) in named:
        base = named[(pattern.j, pattern.k)]
    elif pattern.j == 0:
        base = 'pronk' if pattern.k == 0 else 'pace'
    else:
        base = ('wave_' if pattern.k else 'inphase_wave_') + str(pattern.j)
    return base + ('_minus' if pattern.has_variants and pattern.sign < 0 else '')


def resolve_target(n_pairs, name):
    """A pattern from its name in ``cpg gaits`` (``tripod``, ``metachronal+``, ``u3_1-``) or
    its gait name (``metachronal``, ``wave_3``, ``wave_3_minus``); ``KeyError`` if neither."""
    for pat in primary_patterns(n_pairs):
        if name in (pat.name, gait_name(pat)):
            return pat
    known = ', '.join(f'{gait_name(p)} ({p.name})' for p in primary_patterns(n_pairs))
    raise KeyError(f'no primary pattern {name!r} for {2 * n_pairs} legs (known: {known})')


# --- parameter sets --------------------------------------------------------------------

@dataclass(frozen=True)
class ParameterSet:
    """c, the four strengths of eq. (15) and extra coupling terms (``Coupling`` objects)."""

    c: float
    alpha: float
    beta: float
    gamma: float
    delta: float
    extra: tuple = ()
    a: float = DEFAULT_CELL[0]
    b: float = DEFAULT_CELL[1]

    def couplings(self):
        return paper_couplings(self.alpha, self.beta, self.gamma, self.delta) + list(self.extra)

    def network(self, n_pairs):
        return Network(n_pairs, FitzHughNagumo(self.a, self.b, self.c), self.couplings())

    def gait_fields(self, pattern):
        """The fields of a ``config/gaits.yaml`` entry (without source and note)."""
        out = {'pattern': pattern.name, 'c': self.c, 'alpha': self.alpha, 'beta': self.beta,
               'gamma': self.gamma, 'delta': self.delta}
        if (self.a, self.b) != DEFAULT_CELL:
            out.update(a=self.a, b=self.b)
        if self.extra:
            out['extra_couplings'] = [{'offset': t.offset, 'cross': t.cross,
                                       'x': t.strength[0], 'y': t.strength[1]}
                                      for t in self.extra]
        return out

    def vector(self):
        v = [self.c, self.alpha, self.beta, self.gamma, self.delta]
        for t in self.extra:
            v += list(t.strength)
        return np.array(v, dtype=float)

    @classmethod
    def from_vector(cls, v, extra_terms=(), a=DEFAULT_CELL[0], b=DEFAULT_CELL[1], digits=6):
        v = [round(float(x), digits) + 0.0 for x in v]
        extra = tuple(Coupling(int(m), bool(cr), (v[5 + 2 * i], v[6 + 2 * i]))
                      for i, (m, cr) in enumerate(extra_terms))
        return cls(v[0], v[1], v[2], v[3], v[4], extra, a, b)


def resonant_terms(pattern):
    """Extra coupling orbits (offset, cross) the target mode does not feel: the factor
    ζ^(-j m) (-1)^(k cross) of its block is 1 (§3 Γ-orbits, offsets 1..2n-1 one way on the same
    side, 0..2n-1 across). With equal positive strengths they damp every other mode whose
    factor is not 1, and leave the target alone."""
    n = pattern.n_pairs
    out = []
    for cross in (False, True):
        for m in range(0 if cross else 1, 2 * n):
            if (pattern.k * int(cross) * n - pattern.j * m) % (2 * n) == 0:
                if (m, cross) not in PAPER_TERMS:
                    out.append((m, cross))
    return out


# --- the linearisation, vectorised over many sets ---------------------------------------

def _term_factors(n_pairs, terms):
    """ζ^(-j m) (-1)^(k cross) - 1 for blocks j = 0..n, k = 0, 1: shape (terms, n+1, 2)."""
    zeta = np.exp(1j * np.pi / n_pairs)
    j = np.arange(n_pairs + 1)[:, None]
    k = np.arange(2)[None, :]
    return np.array([zeta ** (-j * m) * (-1.0) ** (k * int(cr)) - 1.0 for m, cr in terms])


def block_spectra(n_pairs, vectors, extra_terms=(), a=DEFAULT_CELL[0], b=DEFAULT_CELL[1]):
    """Both eigenvalues of every block (j, k), j = 0..n, for each parameter vector
    [c, α, β, γ, δ, x_1, y_1, ...]: complex array of shape (sets, n+1, 2, 2)."""
    p = np.atleast_2d(np.asarray(vectors, dtype=float))
    terms = list(PAPER_TERMS) + list(extra_terms)
    fac = _term_factors(n_pairs, terms)
    x0 = FitzHughNagumo(a, b, 0.44).equilibrium()[0]   # the stand does not depend on c
    c = p[:, 0, None, None]
    fx = np.tensordot(p[:, 1::2][:, :len(terms)], fac, axes=(1, 0))
    fy = np.tensordot(p[:, 2::2][:, :len(terms)], fac, axes=(1, 0))
    d11 = c * (1.0 - x0 * x0) + fx
    d22 = -b / c + fy
    half = 0.5 * (d11 + d22)
    disc = np.sqrt(half * half - (d11 * d22 + 1.0))   # det = d11 d22 - c (-1/c)
    return np.stack([half + disc, half - disc], axis=-1)


def _signs(n_pairs, lam):
    """The ± variant each eigenvalue grows: +1 for Im >= 0 in blocks 0 < j < n, else 0."""
    j = np.arange(n_pairs + 1)[None, :, None, None]
    inner = (j > 0) & (j < n_pairs)
    return np.where(inner, np.where(lam.imag >= 0, 1, -1), 0)


def scores(pattern, vectors, extra_terms=(), threshold=0.0, a=DEFAULT_CELL[0],
           b=DEFAULT_CELL[1]):
    """(score, target growth, largest other growth) for each parameter vector; the score is
    ``min(g_target - threshold, threshold - g_other)``."""
    n = pattern.n_pairs
    lam = block_spectra(n, vectors, extra_terms, a, b)
    re = lam.real.copy()
    sign = _signs(n, lam)
    tj, tk = pattern.j, pattern.k
    tgt = lam[:, tj, tk, :]
    ok = (sign[:, tj, tk, :] == pattern.sign) & (np.abs(tgt.imag) > MIN_FREQUENCY)
    cand = np.where(ok, tgt.real, -np.inf)
    best = np.argmax(cand, axis=1)
    g_t = cand[np.arange(len(cand)), best]
    if pattern.has_variants:
        re[np.arange(len(re)), tj, tk, best] = -np.inf
    else:  # j = 0 or n: a real block, its Hopf pair is one mode
        re[:, tj, tk, :] = np.where(ok, -np.inf, re[:, tj, tk, :])
    g_o = re.reshape(len(re), -1).max(axis=1)
    score = np.minimum(g_t - threshold, threshold - g_o)
    score[~np.isfinite(score)] = -1.0
    return score, g_t, g_o


# --- the search ----------------------------------------------------------------------

def _box(n_extra, c_range, bound):
    lo = np.array([c_range[0]] + [-bound] * (4 + 2 * n_extra))
    hi = np.array([c_range[1]] + [bound] * (4 + 2 * n_extra))
    return lo, hi


def search(pattern, rng, extra_terms=(), samples=20000, refine=6, c_range=C_RANGE,
           bound=COUPLING_BOUND, threshold=0.0, digits=6):
    """Random search of the box, then Nelder–Mead from the ``refine`` best samples.

    Returns candidate ``ParameterSet``s, best score first, rounded to ``digits`` decimals
    (the stored numbers are the ones scored and verified), each with its score."""
    lo, hi = _box(len(extra_terms), c_range, bound)
    vec = lo + (hi - lo) * rng.random((samples, lo.size))
    s, _, _ = scores(pattern, vec, extra_terms, threshold)
    order = np.argsort(-s)[:refine]

    def cost(v):
        if np.any(v < lo) or np.any(v > hi):
            return 1.0
        return -scores(pattern, v[None, :], extra_terms, threshold)[0][0]

    out = []
    for i in order:
        res = minimize(cost, vec[i], method='Nelder-Mead',
                       options={'maxiter': 400 * lo.size, 'xatol': 1e-7, 'fatol': 1e-8})
        best = res.x if res.fun < -s[i] else vec[i]
        ps = ParameterSet.from_vector(best, extra_terms, digits=digits)
        sc = scores(pattern, ps.vector()[None, :], extra_terms, threshold)
        out.append((ps, float(sc[0][0]), float(sc[1][0]), float(sc[2][0])))
    out.sort(key=lambda r: -r[1])
    unique = []
    for row in out:
        if all(np.max(np.abs(row[0].vector() - u[0].vector())) > 1e-4 for u in unique):
            unique.append(row)
    return unique


# --- verification by simulation -------------------------------------------------------

def target_eigenvector(network, pattern):
    """Eigenvalue and eigenvector (one cell's state, complex) of the target's block."""
    lam, vec = np.linalg.eig(block(network, pattern.j, pattern.k))
    want = np.sign(lam.imag) == (pattern.sign or 1)
    score = np.where(want, lam.real, -np.inf)
    i = int(np.argmax(score))
    return lam[i], vec[:, i]


def seeded_start(network, pattern, rng, amplitude=SEED_AMPLITUDE, noise=SEED_NOISE):
    """The stand plus a small perturbation shaped like the target mode: cell at position p,
    side s gets Re(w ζ^(j p) (-1)^(k s)) (eq. 10), w the block's eigenvector, scaled to
    ``amplitude``; plus uniform noise of size ``noise`` on every variable. Without the noise
    the start would keep the pattern's spatial symmetry exactly (the flow preserves it), and
    could not show an instability of the wave to other modes."""
    _, w = target_eigenvector(network, pattern)
    zeta = np.exp(1j * np.pi / network.n_pairs)
    idx = np.arange(network.cells)
    shape = zeta ** (pattern.j * (idx // 2)) * (-1.0) ** (pattern.k * (idx % 2))
    pert = np.real(w[:, None] * shape[None, :])
    pert *= amplitude / np.max(np.abs(pert))
    return network.stand() + pert.reshape(-1) + rng.uniform(-noise, noise, network.size)


def random_start(network, rng, amplitude=RANDOM_AMPLITUDE):
    return network.stand() + rng.uniform(-amplitude, amplitude, network.size)


@dataclass
class StartResult:
    """What one start settled into."""

    label: str
    oscillating: bool
    reached: bool
    leg_error: float = float('nan')    # cycles, cells 1..2n
    cell_error: float = float('nan')   # cycles, all 4n cells
    drift: float = float('nan')        # change of the phases between the two windows
    period: float = float('nan')
    amplitude: float = float('nan')    # x amplitude, smallest over the cells
    pattern: str = ''                  # the nearest primary pattern's name
    phases: np.ndarray = None          # every cell relative to cell 1, last window (cycles)


def nearest_pattern(n_pairs, phases):
    """The primary pattern closest to measured phases, and its distance (cycles)."""
    best = min(primary_patterns(n_pairs),
               key=lambda p: np.max(circular_distance(phases, p.phases)))
    return best, float(np.max(circular_distance(phases, best.phases)))


def run_start(network, z0, pattern, label, duration, window=70.0, tol=TOL):
    """Simulate from ``z0`` for ``duration``; measure phases in the last two windows."""
    t, z = integrate(network, z0, duration, keep_from=max(0.0, duration - 2 * window))
    x = network.cell_signal(z)
    mid = t[0] + window
    first = last = None
    if duration >= 2 * window:
        first = phase_mod.estimate(t[t <= mid], x[:, t <= mid], min_amplitude=0.1)
        last = phase_mod.estimate(t[t >= mid], x[:, t >= mid], min_amplitude=0.1)
    if first is None or last is None:
        amp = float(np.min(0.5 * (x.max(axis=1) - x.min(axis=1))))
        return StartResult(label, False, False, amplitude=amp)
    ref = pattern.phases
    dist = circular_distance(last.phases, ref)
    drift = float(np.max(circular_distance(last.phases, first.phases)))
    near, _ = nearest_pattern(network.n_pairs, last.phases)
    legs = network.legs
    reached = bool(np.max(dist) < tol and drift < tol)
    return StartResult(label, True, reached, float(np.max(dist[:legs])), float(np.max(dist)),
                       drift, last.period, float(np.min(last.amplitudes)), near.name,
                       last.phases)


@dataclass
class Verification:
    pattern: Pattern
    seeded: StartResult
    random: list = field(default_factory=list)
    duration: float = 0.0

    @property
    def random_reached(self):
        return sum(r.reached for r in self.random)


def default_duration(growth):
    """Simulated time: enough for a perturbation of 0.01 to grow (ln 100 / g) plus 2000."""
    return float(min(8000.0, 2000.0 + np.log(100.0) / max(growth, 1e-3)))


def verify(network, pattern, n_random=5, seed=0, duration=None, tol=TOL, seeded_only=False):
    """Simulate the seeded start and ``n_random`` random small starts (seeded RNG)."""
    if duration is None:
        duration = default_duration(modes_growth(network, pattern))
    rng = np.random.default_rng(seed)
    seeded = run_start(network, seeded_start(network, pattern, rng), pattern, 'seeded',
                       duration, tol=tol)
    out = Verification(pattern, seeded, [], duration)
    if seeded_only or not seeded.reached:
        return out
    for i in range(n_random):
        out.random.append(run_start(network, random_start(network, rng), pattern,
                                    f'random {i + 1}', duration, tol=tol))
    return out


def modes_growth(network, pattern):
    lam, _ = target_eigenvector(network, pattern)
    return float(lam.real)


# --- the whole design ----------------------------------------------------------------

@dataclass
class DesignResult:
    pattern: Pattern
    params: ParameterSet
    score: float
    target_growth: float
    other_growth: float
    threshold: float
    modes: list
    verification: Verification
    settings: dict        # the search settings used (for the note)
    tried: int            # candidates simulated
    elapsed: float        # seconds

    @property
    def n_pairs(self):
        return self.pattern.n_pairs


def design(n_pairs, target, seed=0, extra_terms=(), samples=20000, refine=6, candidates=6,
           c_range=None, bound=COUPLING_BOUND, threshold=None, n_random=5, duration=None,
           log=None):
    """Search a set for ``target`` (a Pattern or its name) and verify candidates in score
    order until one's seeded start reaches the pattern; ``DesignError`` if none of the first
    ``candidates`` does. ``log(msg)`` receives progress lines.

    ``threshold`` None (auto): 0 (the target the only unstable mode) unless the best such set
    grows slower than ``MIN_GROWTH``, then ``AUTO_THRESHOLD`` (other modes may grow, slower
    than the target); also when no set at threshold 0 scores above 0. ``c_range`` None:
    ``C_RANGE``, or ``pronk_c_range()`` for U00, whose block is A alone."""
    start = time.monotonic()
    pattern = target if isinstance(target, Pattern) else resolve_target(n_pairs, target)
    if c_range is None:
        c_range = pronk_c_range() if (pattern.j, pattern.k) == (0, 0) else C_RANGE
    extra_terms = tuple(extra_terms)
    rng = np.random.default_rng(seed)
    th = 0.0 if threshold is None else float(threshold)
    cands = search(pattern, rng, extra_terms, samples, refine, c_range, bound, th)
    if threshold is None and (not cands or cands[0][2] < MIN_GROWTH or cands[0][1] <= 0):
        if log and cands:
            log(f'threshold 0: best score {cands[0][1]:+.5f}, target growth '
                f'{cands[0][2]:+.5f} (wanted > 0 and >= {MIN_GROWTH}); searching again with '
                f'threshold {AUTO_THRESHOLD}')
        th = AUTO_THRESHOLD
        cands = search(pattern, np.random.default_rng(seed), extra_terms, samples, refine,
                       c_range, bound, th)
    settings = {'seed': seed, 'samples': samples, 'refine': refine, 'c_range': tuple(c_range),
                'bound': bound, 'threshold': th, 'extra_terms': extra_terms}
    tried = 0
    for ps, sc, g_t, g_o in cands[:candidates]:
        if sc <= 0 or g_t <= 0:
            continue
        tried += 1
        net = ps.network(n_pairs)
        ver = verify(net, pattern, n_random=n_random, seed=seed, duration=duration)
        if log:
            s = ver.seeded
            log(f'candidate {tried}: score {sc:+.5f} (target {g_t:+.5f}, others <= {g_o:+.5f}); '
                f'seeded start -> {s.pattern or "no oscillation"} (error {s.cell_error:.4f})')
        if ver.seeded.reached:
            return DesignResult(pattern, ps, sc, g_t, g_o, th, modes(net), ver, settings,
                                tried, time.monotonic() - start)
    best = f'{cands[0][1]:+.5f}' if cands else 'none'
    raise DesignError(f'no verified set for {pattern.name} ({2 * n_pairs} legs): best score '
                      f'{best} at threshold {th}, {tried} candidates simulated, none reached '
                      'the pattern from its seeded start')


def parse_extra(text, pattern):
    """Extra coupling orbits from ``--extra``: comma-separated ``M`` (one way, same side,
    cell i -> i + 2M), ``Mx`` (across: 2i-1 <- 2(i-M), 2i <- 2(i-M)-1) and ``resonant``
    (``resonant_terms(pattern)``)."""
    out = []
    for item in (t.strip() for t in text.split(',') if t.strip()):
        if item == 'resonant':
            terms = resonant_terms(pattern)
        else:
            cross = item.endswith('x')
            digits = item[:-1] if cross else item
            if not digits.isdigit():
                raise ValueError(f'--extra: {item!r} is not M, Mx or resonant')
            m = int(digits) % (2 * pattern.n_pairs)
            if not cross and m == 0:
                raise ValueError(f'--extra: offset {digits} on the same side connects each '
                                 'cell to itself')
            terms = [(m, cross)]
        for term in terms:
            if term in PAPER_TERMS:
                raise ValueError(f'--extra: {item!r} is already a term of eq. (15)')
            if term not in out:
                out.append(term)
    return tuple(out)


# --- report and gaits file ------------------------------------------------------------

def describe_start(r):
    if not r.oscillating:
        return f'{r.label}: no oscillation (x amplitude {r.amplitude:.3g})'
    return (f'{r.label}: {"reached" if r.reached else "missed"}, nearest {r.pattern}, '
            f'error legs {r.leg_error:.4f} / all cells {r.cell_error:.4f} cycle, '
            f'period {r.period:.3f}, amplitude {r.amplitude:.3f}')


def note(result):
    """The ``note`` of a library entry: how the set was found and what it did."""
    st = result.settings
    ver = result.verification
    s = ver.seeded
    extra = ''
    if st['extra_terms']:
        extra = ', extra orbits ' + ' '.join(f'{m}{"x" if cr else ""}'
                                             for m, cr in st['extra_terms'])
    lo, hi = st['c_range']
    return (f'cpg design: {st["samples"]} random sets (seed {st["seed"]}) in c {lo}..{hi}, '
            f'|strengths| <= {st["bound"]}{extra}, Nelder-Mead from the {st["refine"]} best, '
            f'threshold {st["threshold"]}; at the stand {result.pattern.name} grows at '
            f'{result.target_growth:+.5f}, every other mode at most {result.other_growth:+.5f}'
            f'; simulated {ver.duration:.0f} time units: seeded start reached it (error '
            f'{s.cell_error:.4f} cycle on all cells), {ver.random_reached}/{len(ver.random)} '
            f'random starts; period {s.period:.3f}, x amplitude {s.amplitude:.3f}')


def report(result):
    """Lines printed by ``cpg design``: the set, the mode table and the verification."""
    pat, ps, st = result.pattern, result.params, result.settings
    ver = result.verification
    lo, hi = st['c_range']
    out = [f'{gait_name(pat)}: pattern {pat.name} (U{pat.j},{pat.k}, waves along cells '
           f'1..{2 * pat.n_pairs}: {pat.waves}) for {2 * pat.n_pairs} legs, '
           f'{4 * pat.n_pairs} cells',
           f'search: {st["samples"]} random sets (seed {st["seed"]}), c in [{lo}, {hi}], '
           f'strengths in [-{st["bound"]}, {st["bound"]}], Nelder-Mead from the '
           f'{st["refine"]} best, threshold {st["threshold"]}; {result.tried} candidate(s) '
           f'simulated, {result.elapsed:.1f} s',
           f'set: c {ps.c}, alpha {ps.alpha}, beta {ps.beta}, gamma {ps.gamma}, '
           f'delta {ps.delta} (a {ps.a}, b {ps.b})']
    for t in ps.extra:
        out.append(f'  extra coupling: offset {t.offset}, {"across" if t.cross else "same side"}'
                   f', x {t.strength[0]}, y {t.strength[1]}')
    out.append(f'score {result.score:+.5f}: target grows at {result.target_growth:+.5f}, '
               f'every other eigenvalue at most {result.other_growth:+.5f}')
    out.append('modes at the stand (leading eigenvalue of each U_jk, by growth rate):')
    out.append('  mode     pattern           growth rate  frequency  period')
    for m in result.modes:
        per = f'{1.0 / m.frequency:.3f}' if m.frequency > 0 else '-'
        mark = '  <- target' if m.pattern == pat else ''
        out.append(f'  U{m.pattern.j},{m.pattern.k:<5} {m.pattern.name:<16} '
                   f'{m.growth_rate:+.6f}    {m.frequency:.6f}   {per}{mark}')
    out.append(f'verification: {ver.duration:.0f} time units from each start, phases over the '
               f'last two windows of 70, target within {TOL} cycle on every cell')
    for r in [ver.seeded] + ver.random:
        out.append('  ' + describe_start(r))
    out.append(f'seeded start reached {pat.name}; {ver.random_reached}/{len(ver.random)} random '
               f'starts (stand + uniform(-{RANDOM_AMPLITUDE}, {RANDOM_AMPLITUDE})) reached it')
    return out


def _scalar(value):
    if isinstance(value, bool):
        return 'true' if value else 'false'
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        text = repr(value)
        if 'e' in text and '.' not in text.split('e')[0]:
            text = text.replace('e', '.0e')   # YAML 1.1 floats need a dot
        return text
    text = str(value)
    if re.fullmatch(r'[a-z][a-z0-9_+-]*', text):
        return text
    return "'" + text.replace("'", "''") + "'"


def entry_text(name, fields, indent=4, width=99):
    """One gait as a flow mapping, wrapped like the Table 5 entries of the file."""
    tokens = []
    for key, value in fields.items():
        if key == 'extra_couplings':
            items = ['{' + ', '.join(f'{k}: {_scalar(v)}' for k, v in t.items()) + '}'
                     for t in value]
            items[0] = 'extra_couplings: [' + items[0]
            items[-1] += ']'
            tokens += items
        else:
            tokens.append(f'{key}: {_scalar(value)}')
    head = ' ' * indent + f'{name}: {{'
    cont = ' ' * (indent + len(name) + 3)
    lines, line = [], head
    for i, tok in enumerate(tokens):
        piece = tok + ('}' if i == len(tokens) - 1 else ',')
        if line not in (head, cont) and len(line) + 1 + len(piece) > width:
            lines.append(line)
            line = cont
        line += ('' if line in (head, cont) else ' ') + piece
    lines.append(line)
    return '\n'.join(lines) + '\n'


_LEGS_RE = re.compile(r'^legs:\s*(#.*)?$')
_HEADER_RE = re.compile(r'^(\s+)(\d+):\s*(#.*)?$')


def _indent(line):
    return len(line) - len(line.lstrip(' '))


def _content(line):
    stripped = line.strip()
    return bool(stripped) and not stripped.startswith('#')


def _edit_text(text, legs, name, fields):
    """Insert (or replace) one entry in the text of a gaits file, keeping everything else;
    None when the file is not laid out as block mappings this can follow."""
    lines = text.splitlines(keepends=True)
    top = [i for i, ln in enumerate(lines) if _LEGS_RE.match(ln)]
    if len(top) != 1:
        return None
    headers = []   # (line index, indent, leg count)
    for i in range(top[0] + 1, len(lines)):
        if _content(lines[i]) and _indent(lines[i]) == 0:
            break
        m = _HEADER_RE.match(lines[i])
        if m:
            headers.append((i, len(m.group(1)), int(m.group(2))))
    if not headers or len({h[1] for h in headers}) != 1:
        return None
    ind = headers[0][1]
    text_lines = [ln if ln.endswith('\n') else ln + '\n' for ln in lines]
    mine = [h for h in headers if h[2] == legs]
    if not mine:
        block = [' ' * ind + f'{legs}:\n', entry_text(name, fields, 2 * ind)]
        later = [h for h in headers if h[2] > legs]
        if later:
            at = later[0][0]
            while at > top[0] + 1 and lines[at - 1].strip().startswith('#'):
                at -= 1   # keep a header's comment with its header
        else:
            at = len(text_lines)
            while at > top[0] + 1 and not _content(text_lines[at - 1]):
                at -= 1
        return ''.join(text_lines[:at] + block + text_lines[at:])
    h = mine[0][0]
    end = h + 1
    while end < len(lines) and (not _content(lines[end]) or _indent(lines[end]) > ind):
        end += 1
    while end > h + 1 and not _content(lines[end - 1]):
        end -= 1
    entry_indent = next((_indent(lines[i]) for i in range(h + 1, end) if _content(lines[i])),
                        2 * ind)
    gi = None
    for i in range(h + 1, end):
        if _indent(lines[i]) == entry_indent and lines[i].lstrip().startswith(name + ':'):
            gi = i
            break
    new = entry_text(name, fields, entry_indent)
    if gi is None:
        return ''.join(text_lines[:end] + [new] + text_lines[end:])
    stop = gi + 1
    while stop < end and (not _content(lines[stop]) or _indent(lines[stop]) > entry_indent):
        stop += 1
    return ''.join(text_lines[:gi] + [new] + text_lines[stop:])


HEADER = ('# cpg_ros gait library (rewritten by `cpg design --write`, which could not keep this '
          'file\'s layout).\n# Fields: see config/gaits.yaml of the package.\n')


def check_writable(path, legs, name):
    """``ValueError`` unless ``write_gait`` may add ``name`` under ``legs`` in ``path``;
    returns the file's text and data."""
    from cpg_ros.model.gaits import NAME_RE, STAND, load_library
    if not NAME_RE.match(name) or name == STAND:
        raise ValueError(f'gait name {name!r} must match [a-z][a-z0-9_]* and not be {STAND}')
    load_library(path)   # a valid library, or GaitFileError
    with open(path, encoding='utf-8') as fh:
        text = fh.read()
    data = yaml.safe_load(text)
    old = data['legs'].get(legs, {}) or {}
    if name in old and not str(old[name].get('source', '')).startswith('cpg design'):
        raise ValueError(f'{path}: legs {legs} already has {name!r} from '
                         f'{old[name].get("source") or "somewhere else"}; it is kept '
                         '(choose another name with --name)')
    return text, data


def write_gait(path, legs, name, fields):
    """Add gait ``name`` with ``fields`` under ``legs`` in the gaits file at ``path``.

    The file's text and comments are kept: the entry is inserted (or an earlier ``cpg
    design`` entry of that name replaced) as one flow mapping. The result is checked to
    parse to the old data plus this entry, and to validate as a library; otherwise the file
    is rewritten from the data with a header saying so. Returns 'inserted', 'replaced' or
    'rewritten'. Entries not written by ``cpg design`` (Table 5) are never replaced."""
    from cpg_ros.model.gaits import parse_library
    text, data = check_writable(path, legs, name)
    how = 'replaced' if name in data['legs'].get(legs, {}) else 'inserted'
    expected = copy.deepcopy(data)
    expected['legs'].setdefault(legs, {})[name] = fields
    new = _edit_text(text, legs, name, fields)
    try:
        ok = new is not None and yaml.safe_load(new) == expected
    except yaml.YAMLError:
        ok = False
    if not ok:
        new = HEADER + yaml.safe_dump(expected, sort_keys=False, width=99)
        how = 'rewritten'
    parse_library(yaml.safe_load(new), path)
    with open(path, 'w', encoding='utf-8') as fh:
        fh.write(new)
    return how
