"""The search for a parameter set that makes one primary pattern the leading mode at the stand.

The linearisation at the stand splits into one block per V_jk (``cpg_ros.model.stability``);
the search works on those blocks only, for many candidate sets at once. The score of a set
is ``min(g_target - θ, θ - g_other)``: g the growth rates (real parts) of the target's
eigenvalue and of the fastest other eigenvalue, θ a threshold. θ = 0 asks for the target to
be the only unstable mode, the others as damped as possible. For many legs neighbouring j
differ little (the blocks vary smoothly with ζ^j), so that margin is small and the target
grows slowly; then θ = ``AUTO_THRESHOLD`` lets other modes grow too, slower than the target
by the margin. The (0, 0) block is A alone (Table 6: pronk), so c must rise above the single
cell's Hopf point (``hopf_c``, 0.447 for a = 0.02, b = 0.2) for U00; other targets search c
in ``C_RANGE``.

A candidate is a vector [c, α, β, γ, δ, x_1, y_1, ...] (the strengths of the extra orbits
after the four of eq. 15); ``to_vector`` and ``from_vector`` convert to ``ParameterSet``.
"""

import numpy as np
from scipy.optimize import minimize

from cpg_ros.errors import CpgError
from cpg_ros.model.cells import PAPER_CELL, FitzHughNagumo
from cpg_ros.model.gaits import ParameterSet
from cpg_ros.model.network import Coupling

PAPER_TERMS = ((1, False), (0, True))   # eq. (15): (α, β) one-way i -> i+2; (γ, δ) 2i-1 <-> 2i
C_RANGE = (0.40, 0.50)                  # around the cell's Hopf point c = 0.447
COUPLING_BOUND = 0.03                   # the scale of Table 5's strengths
MIN_FREQUENCY = 0.05                    # |Im| of a Hopf eigenvalue, rad per time unit
MIN_GROWTH = 0.002                      # slower targets take > 2000 time units to grow
AUTO_THRESHOLD = 0.004                  # the threshold used then


class DesignError(CpgError, RuntimeError):
    """The search found no verified set within its budget."""


def hopf_c(a=PAPER_CELL['a'], b=PAPER_CELL['b']):
    """The c at which a single cell's stand loses stability: trace A = c (1 - x0^2) - b / c
    = 0 (0.4474 for a = 0.02, b = 0.2). U00's block is A alone, so pronk needs c above it."""
    x0 = FitzHughNagumo(a, b, 0.44).equilibrium()[0]
    return float(np.sqrt(b / (1.0 - x0 * x0)))


def pronk_c_range(a=PAPER_CELL['a'], b=PAPER_CELL['b']):
    c0 = hopf_c(a, b)
    return (round(c0 + 0.0005, 4), round(c0 + 0.1, 4))


def to_vector(params):
    """A ``ParameterSet`` as a search vector."""
    v = [params.c, params.alpha, params.beta, params.gamma, params.delta]
    for t in params.extra_couplings:
        v += list(t.strength)
    return np.array(v, dtype=float)


def from_vector(v, extra_terms=(), a=PAPER_CELL['a'], b=PAPER_CELL['b'], digits=6):
    """A search vector as a ``ParameterSet``, rounded to ``digits`` decimals (the stored
    numbers are the ones scored and verified); ``extra_terms``: (offset, cross) of the extra
    orbits, in the vector's order."""
    v = [round(float(x), digits) + 0.0 for x in v]
    extra = tuple(Coupling(int(m), bool(cr), (v[5 + 2 * i], v[6 + 2 * i]))
                  for i, (m, cr) in enumerate(extra_terms))
    return ParameterSet(v[0], v[1], v[2], v[3], v[4], extra, a, b)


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
                raise CpgError(f'--extra: {item!r} is not M, Mx or resonant')
            m = int(digits) % (2 * pattern.n_pairs)
            if not cross and m == 0:
                raise CpgError(f'--extra: offset {digits} on the same side connects each '
                               'cell to itself')
            terms = [(m, cross)]
        for term in terms:
            if term in PAPER_TERMS:
                raise CpgError(f'--extra: {item!r} is already a term of eq. (15)')
            if term not in out:
                out.append(term)
    return tuple(out)


def _term_factors(n_pairs, terms):
    """ζ^(-j m) (-1)^(k cross) - 1 for blocks j = 0..n, k = 0, 1: shape (terms, n+1, 2)."""
    zeta = np.exp(1j * np.pi / n_pairs)
    j = np.arange(n_pairs + 1)[:, None]
    k = np.arange(2)[None, :]
    return np.array([zeta ** (-j * m) * (-1.0) ** (k * int(cr)) - 1.0 for m, cr in terms])


def block_spectra(n_pairs, vectors, extra_terms=(), a=PAPER_CELL['a'], b=PAPER_CELL['b']):
    """Both eigenvalues of every block (j, k), j = 0..n, for each parameter vector
    [c, α, β, γ, δ, x_1, y_1, ...]: complex array of shape (sets, n+1, 2, 2).

    The cell Jacobian A at the stand comes from the cell model, for all the sets' c at once
    (``FitzHughNagumo`` takes an array of c); each block is A + sum S (factor - 1) with the
    diagonal strengths S of every term, and its eigenvalues those of a 2 x 2 matrix."""
    p = np.atleast_2d(np.asarray(vectors, dtype=float))
    terms = list(PAPER_TERMS) + list(extra_terms)
    fac = _term_factors(n_pairs, terms)                    # (terms, n+1, 2)
    cell = FitzHughNagumo(a, b, p[:, 0])
    z0 = cell.equilibrium()                                # the stand does not depend on c
    jac = cell.jacobian(np.repeat(z0[:, None], p.shape[0], axis=1))   # (2, 2, sets)
    fx = np.tensordot(p[:, 1::2][:, :len(terms)], fac, axes=(1, 0))   # (sets, n+1, 2)
    fy = np.tensordot(p[:, 2::2][:, :len(terms)], fac, axes=(1, 0))
    d11 = jac[0, 0][:, None, None] + fx
    d22 = jac[1, 1][:, None, None] + fy
    det = d11 * d22 - (jac[0, 1] * jac[1, 0])[:, None, None]
    half = 0.5 * (d11 + d22)
    disc = np.sqrt(half * half - det)
    return np.stack([half + disc, half - disc], axis=-1)


def _signs(n_pairs, lam):
    """The ± variant each eigenvalue grows: +1 for Im >= 0 in blocks 0 < j < n, else 0."""
    j = np.arange(n_pairs + 1)[None, :, None, None]
    inner = (j > 0) & (j < n_pairs)
    return np.where(inner, np.where(lam.imag >= 0, 1, -1), 0)


def scores(pattern, vectors, extra_terms=(), threshold=0.0, a=PAPER_CELL['a'],
           b=PAPER_CELL['b']):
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
        ps = from_vector(best, extra_terms, digits=digits)
        sc = scores(pattern, to_vector(ps)[None, :], extra_terms, threshold)
        out.append((ps, float(sc[0][0]), float(sc[1][0]), float(sc[2][0])))
    out.sort(key=lambda r: -r[1])
    unique = []
    for row in out:
        if all(np.max(np.abs(to_vector(row[0]) - to_vector(u[0]))) > 1e-4 for u in unique):
            unique.append(row)
    return unique
