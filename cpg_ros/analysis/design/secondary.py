"""Design of parameter sets whose stable cycle is a secondary gait of Table 4 (``cpg design
--legs 4 --gait transverse_gallop``).

A secondary gait's family joins two primary patterns, its *parents*, at phi = 0 and 1/2
(``SecondaryPattern.parents``: the transverse gallop the bound and the trot, the rotary
gallop the bound and the pace, the canter the jump and the walk). At the stand the gait is
the mixed mode of the two: cell m of the transverse gallop is, to first order, the bound's
mode plus the trot's, x_3 = x_1(t + 1/2) and x_4 = x_2(t + 1/2) for any mix. So the search
looks where the two parents' blocks of the linearisation (``model.stability``) coincide: a
1:1 mode interaction. A coupling orbit of offset m and side change ``cross`` enters block
(j, k) with the factor zeta^(-j m) (-1)^(k cross) - 1; the parents' blocks agree when the
strengths weighted by the difference of the two factors sum to zero, which ``balance``
makes hold by solving for one orbit's strengths (the transverse gallop: the diagonal orbit
1x as strong as the contralateral one; the canters: the orbit 2x as the contralateral one;
the rotary gallop: alpha as gamma).

Two findings shape the rest (measured with ``cpg design`` on 4 legs):

* At an exact balance the mixed cycle has a symmetry more (the two waveforms are one,
  x_2(t) = x_1(t + 1/4)) and, with the paper's cell (a = 0.02), a Floquet multiplier within
  1e-3 of 1: every phi is nearly neutral. The reason: the FitzHugh-Nagumo cell with a = 0 is
  odd, (x, y) -> (-x, -y), so its waveform has no even harmonics; two waveforms half a
  period (or a quarter, twist 4) apart interact through the first harmonic only in a way
  that picks phi = 0 or 1/2, the parents, and an interior phi lives on the even harmonics.
  So the search frees the cell's ``a`` (the asymmetry; ``A_RANGE``).
* Away from the balance the family's phi moves from 1/4 to a parent, where the secondary
  branch bifurcates from it (the bound loses stability to the transverse gallop as the
  diagonal coupling approaches the contralateral one). The search asks for phi at a given
  distance from 0 (``phi_range``: gallop-like 0.1..0.2 for twist 2, §5.2 "when phi is
  small", 0.15..0.35 for the canters, "phi ~ 1/4"), so the stored cycle has two genuinely
  different waveforms and is at least 0.1 cycle from any primary gait (twice the monitor's
  naming tolerance).

Where the cells oscillate alone (c above the cell's Hopf point) the balanced mixed cycles
are stable with multipliers of 0.95 (as stable as Table 5's primary gaits); below it, near
the stand's double Hopf point, they stay within 1e-2 of neutral, so the stand's linear
modes (which the primary search scores) do not rank the candidates: the secondary cycle
itself does. Stages, every budget a count: (1) ``samples`` random balanced sets, each with
the secondary cycle Newton's method finds from a start with the pattern's phases
(``secondary_seed`` at phi = 1/4, 60 time units of settling), ranked by its largest
non-trivial Floquet multiplier; (2) from the ``refine`` best, Nelder-Mead on [c, a,
strengths] minimising that multiplier with phi kept in range, the cycle carried from one
set to the next (``evaluations`` per start); (3) ``verification``: the cycle the node computes
(``limit_cycle.compute`` from ``secondary_seed``: every cell on the uncoupled cell's cycle
at its phase; from near the stand these networks may settle to the pronk instead) must be
the refined one, and simulations from that seed and from perturbed states of the cycle
must stay on it. A candidate vector is [c, a, alpha, beta, gamma, delta, x_1, y_1, ...].
"""

from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize

from cpg_ros.analysis.design.search import PAPER_TERMS, hopf_c
from cpg_ros.model.cells import PAPER_CELL
from cpg_ros.model.gaits import ParameterSet
from cpg_ros.model import floquet
from cpg_ros.model.network import Coupling
from cpg_ros.model.stability import secondary_seed
from cpg_ros.model.symmetry import circular_distance

A_RANGE = (0.2, 0.6)             # the cell's a in the random stage (the paper's is 0.02)
C_SPAN = 0.6                     # c from the cell's Hopf point up to this much above it
BOX = {'c': (0.4, 1.5), 'a': (0.02, 0.8)}   # where Nelder-Mead may go
SECONDARY_BOUND = 0.05           # largest |strength| (the primary search's 0.03 is too tight)
FIT_TOL = 0.005                  # cycles: Table 4's relations on every cell, in the search
SEED_PHI = 0.25                  # the start of Newton's method: the balanced mixed mode
SEED_AMPLITUDE = 0.3             # its largest deviation from the stand (as limit_cycle's)
SETTLE = 150.0                   # time units before Newton in the verification (limit_cycle's)
DEFAULT_EXTRA = {                # orbits (offset, cross) a design adds unless told otherwise
    'transverse_gallop': ((1, True),),   # balances the contralateral orbit
    'rotary_gallop': ((1, True),),       # couples each waveform's cells among themselves
    'canter+': ((2, True),), 'canter-': ((2, True),),
}
PHI_RANGE = {'2': (0.1, 0.2), '4+': (0.15, 0.35), '4-': (0.15, 0.35), '0': (0.1, 0.4)}


def _terms(extra_terms):
    return list(PAPER_TERMS) + list(extra_terms)


def factor_differences(pattern, extra_terms):
    """Per orbit: its factor on the phi = 0 parent's block less its factor on the phi = 1/2
    parent's (complex). The blocks agree when sum_t s_t d_t = 0 for the x and y strengths."""
    p0, p1 = pattern.parents
    zeta = np.exp(1j * np.pi / pattern.n_pairs)

    def factor(p, m, cross):
        return zeta ** (-p.j * m * (p.sign or 1)) * (-1.0) ** (p.k * int(cross))
    return np.array([factor(p0, m, cr) - factor(p1, m, cr) for m, cr in _terms(extra_terms)])


def balance(pattern, vectors, extra_terms):
    """``vectors`` with one orbit's strengths (the last whose factors differ) set so that
    the parents' blocks coincide (least squares over the real strengths)."""
    d = factor_differences(pattern, extra_terms)
    live = np.flatnonzero(np.abs(d) > 1e-9)
    if live.size < 2:
        raise ValueError(f'{pattern.name}: no orbit pair balances the parents\' blocks; '
                         'add one with --extra')
    t = int(live[-1])
    v = np.array(vectors, dtype=float, copy=True)
    for var in (0, 1):
        s = v[:, 2 + var::2][:, :d.size]
        rest = s @ d - s[:, t] * d[t]
        s[:, t] = -np.real(rest * np.conj(d[t])) / abs(d[t]) ** 2
        v[:, 2 + var::2][:, :d.size] = s
    return v


def params_of(v, extra_terms, digits=6):
    """A search vector as a ``ParameterSet`` (rounded: the stored numbers are the ones
    scored and verified)."""
    v = [round(float(x), digits) + 0.0 for x in v]
    extra = tuple(Coupling(int(m), bool(cr), (v[6 + 2 * i], v[7 + 2 * i]))
                  for i, (m, cr) in enumerate(extra_terms))
    return ParameterSet(v[0], v[2], v[3], v[4], v[5], extra, a=v[1])


@dataclass
class CycleFit:
    """A secondary cycle found by Newton's method, and how well it is the target."""

    period: float
    z: np.ndarray             # its state on the section
    multiplier: float         # largest non-trivial Floquet multiplier (modulus)
    phi: float                # the second waveform's phase (cycles)
    fit: float                # largest distance of the cells from Table 4's relations
    separation: float         # phi's distance from 0 (the phi = 0 parent), cycles
    states: np.ndarray = None   # (samples, size): one period from z
    phases: np.ndarray = None   # every cell's phase relative to cell 1 (first harmonic)


def cycle_fit(network, pattern, z, period, samples=256):
    """Newton's method from (``z``, ``period``) and the cycle's figures, or None."""
    with np.errstate(divide='ignore', invalid='ignore'):
        found = floquet.newton_orbit(network, z, period, iterations=20)
        if found is None:
            return None
        period, z, mono = found
        states = floquet.orbit_table(network, z, period, samples)
        phases = floquet.cell_phases(states, network.cells, network.dim)
    if not np.all(np.isfinite(phases)):
        return None
    phi, fit = pattern.fit(phases)
    sep = float(circular_distance(phi, 0.0))
    return CycleFit(period, z, floquet.largest_multiplier(mono), phi, fit, sep, states,
                    phases)


def start_cycle(network, pattern, settle=60.0):
    """A first secondary cycle of ``network``: from ``secondary_seed`` at phi = 1/4, a
    short settling (onto the oscillation, not yet to its attractor), then Newton."""
    z0 = secondary_seed(network, pattern.at(SEED_PHI), SEED_AMPLITUDE)
    start = floquet.returns(network, z0, network.stand()[0], floquet.H_MAX, settle)
    if start is None:
        return None
    return cycle_fit(network, pattern, start[1], start[0])


def random_stage(pattern, rng, extra_terms, samples, bound):
    """``samples`` balanced random vectors (c above the single cell's Hopf point: cells that
    oscillate alone, a from ``A_RANGE``), each with the secondary cycle Newton finds from the
    pattern's phases: [(multiplier, vector, CycleFit)] of those that keep Table 4's
    relations, the most stable first."""
    width = 6 + 2 * len(extra_terms)
    v = np.empty((samples, width))
    v[:, 1] = rng.uniform(*A_RANGE, samples)
    v[:, 2:] = rng.uniform(-bound, bound, (samples, width - 2))
    v[:, 0] = [rng.uniform(c, c + C_SPAN) for c in (hopf_c(a, PAPER_CELL['b'])
                                                    for a in v[:, 1])]
    v = balance(pattern, v, extra_terms)
    out = []
    for row in v:
        r = start_cycle(params_of(row, extra_terms).network_for(pattern.n_pairs), pattern)
        if r is not None and r.fit <= FIT_TOL:
            out.append((r.multiplier, row, r))
    out.sort(key=lambda item: item[0])
    return out


def refine_set(pattern, v0, extra_terms, bound, phi_range, evaluations):
    """Nelder-Mead from ``v0``: the largest Floquet multiplier of the secondary cycle, plus
    4 x how far phi's distance from 0 leaves ``phi_range``; a set whose cycle
    breaks Table 4's relations scores 2. Returns (vector, CycleFit) of the best, or None."""
    lo = np.array([BOX['c'][0], BOX['a'][0]] + [-bound] * (v0.size - 2))
    hi = np.array([BOX['c'][1], BOX['a'][1]] + [bound] * (v0.size - 2))
    first = start_cycle(params_of(v0, extra_terms).network_for(pattern.n_pairs), pattern)
    if first is None or first.fit > FIT_TOL:
        return None
    state = {'at': first, 'best': (np.inf, None, None)}

    def cost(v):
        if np.any(v < lo) or np.any(v > hi):
            return 3.0
        net = params_of(v, extra_terms).network_for(pattern.n_pairs)
        at = state['at']
        r = cycle_fit(net, pattern, at.z, at.period)
        if r is None or r.fit > FIT_TOL:
            return 2.0
        state['at'] = r
        off = max(0.0, phi_range[0] - r.separation, r.separation - phi_range[1])
        value = r.multiplier + 4.0 * off
        if value < state['best'][0] and off == 0.0:
            state['best'] = (value, np.array(v, copy=True), r)
        return value
    minimize(cost, v0, method='Nelder-Mead',
             options={'maxfev': int(evaluations), 'xatol': 1e-6, 'fatol': 1e-7})
    _, v, r = state['best']
    return None if v is None else (v, r)


# --- verification and the driver -------------------------------------------------------

VERIFY_DURATION = 3000.0         # time units from every start (some 400 periods)
PERTURBATION = 0.05              # perturbed starts: the cycle + uniform(-0.05, 0.05)


@dataclass
class SecondaryVerification:
    """What the stored set does: its cycle (``node_cycle``: the node's), the starts."""

    pattern: object           # the SecondaryPattern at the cycle's phi
    cycle: CycleFit           # the node's cycle (``node_cycle``)
    multiplier: float         # its largest non-trivial Floquet multiplier
    fit: float                # its distance from Table 4's relations, every cell
    amplitude_ratio: float    # A_2: x swing of the first B cell over cell 1's
    waveform_difference: float   # RMS of x_2 - x_1 (shifted by phi) over x_1's
    seeded: object            # verification.StartResult
    random: list
    duration: float

    @property
    def random_reached(self):
        return sum(r.reached for r in self.random)

    @property
    def reached(self):
        return self.seeded.reached and self.random_reached == len(self.random)


def waveforms(fit, pattern):
    """(A_2, relative RMS difference) of the second waveform against the first (§5.2), from
    a ``CycleFit``."""
    from cpg_ros.analysis.gait_recognition import waveform_difference
    b = int(np.flatnonzero(pattern.uses)[0])
    x = fit.states[:, :pattern.offsets.size]
    t = np.arange(2 * x.shape[0]) * fit.period / x.shape[0]
    diff, ratio = waveform_difference(t, np.vstack([x, x]), fit.period, t[-1], 0, b,
                                      fit.phases[b])
    return ratio, diff


def node_cycle(network, pattern):
    """The secondary cycle as ``limit_cycle.compute`` finds it for ``pattern`` (the node's,
    the library's phi): from ``secondary_seed`` there, ``SETTLE`` time units, then Newton;
    None if that is not a stable cycle of the pattern's family."""
    z0 = secondary_seed(network, pattern, SEED_AMPLITUDE)
    start = floquet.returns(network, z0, network.stand()[0], floquet.H_MAX, SETTLE)
    if start is None:
        return None
    r = cycle_fit(network, pattern, start[1], start[0], samples=1024)
    ok = r is not None and r.multiplier < 1.0 - 1e-6 and r.fit <= FIT_TOL
    return r if ok else None


def verify_secondary(network, pattern, n_random=5, seed=0, duration=VERIFY_DURATION,
                     tol=None):
    """The gait's cycle as the node computes it for ``pattern`` (a ``SecondaryPattern`` at
    the phi stored, ``node_cycle``), then simulations of ``duration`` from that seed and
    from ``n_random`` perturbed states of the cycle: each must hold Table 4's relations at
    the cycle's phi within ``tol`` (0.01 cycle) on every cell, in two windows. None if the
    seed reaches no stable cycle of the family."""
    from cpg_ros.analysis.design.verification import TOL, run_start
    tol = TOL if tol is None else tol
    cyc = node_cycle(network, pattern)
    if cyc is None:
        return None
    seed_pattern, pattern = pattern, pattern.at(cyc.phi)
    ratio, diff = waveforms(cyc, pattern)
    rng = np.random.default_rng(seed)
    z0 = secondary_seed(network, seed_pattern, SEED_AMPLITUDE)
    seeded = run_start(network, z0 + rng.uniform(-1e-3, 1e-3, z0.size), pattern, 'seeded',
                       duration, tol=tol)
    starts = []
    for i in range(n_random):
        k = int(rng.integers(0, cyc.states.shape[0]))
        z = cyc.states[k] + rng.uniform(-PERTURBATION, PERTURBATION, network.size)
        starts.append(run_start(network, z, pattern, f'perturbed {i + 1}', duration,
                                tol=tol))
    return SecondaryVerification(pattern, cyc, cyc.multiplier, cyc.fit, ratio, diff, seeded,
                                 starts, duration)


@dataclass
class SecondaryDesign:
    pattern: object           # the SecondaryPattern at the phi stored (the cycle's, 4 digits)
    params: ParameterSet
    verification: SecondaryVerification
    settings: dict
    kept: int                 # random sets whose cycle kept Table 4's relations
    tried: int                # refined starts
    elapsed: float

    @property
    def n_pairs(self):
        return self.pattern.n_pairs


def design_secondary(family, seed=0, extra_terms=None, samples=100, refine=3,
                     evaluations=300, bound=SECONDARY_BOUND, phi_range=None, n_random=5,
                     duration=VERIFY_DURATION, log=None):
    """Search and verify a set for the secondary gait ``family`` (a ``SecondaryPattern``):
    the random stage, then Nelder-Mead from the best ``refine`` sets in turn until one's
    set verifies; ``DesignError`` if none does."""
    import time
    from cpg_ros.analysis.design.search import DesignError
    start = time.monotonic()
    extra_terms = tuple(DEFAULT_EXTRA.get(family.name, ()) if extra_terms is None
                        else extra_terms)
    phi_range = tuple(phi_range or PHI_RANGE[family.twist])
    rng = np.random.default_rng(seed)
    cands = random_stage(family, rng, extra_terms, samples, bound)
    if log:
        best = f'{cands[0][0]:.4f}' if cands else 'none'
        log(f'random stage: {len(cands)}/{samples} balanced sets keep Table 4\'s relations; '
            f'best multiplier {best}')
    settings = {'seed': seed, 'samples': samples, 'refine': refine,
                'evaluations': evaluations, 'bound': bound, 'phi_range': phi_range,
                'extra_terms': extra_terms}
    tried = 0
    for mult, v0, _ in cands[:refine]:
        tried += 1
        out = refine_set(family, v0, extra_terms, bound, phi_range, evaluations)
        if out is None:
            if log:
                log(f'start {tried} (multiplier {mult:.4f}): no cycle with phi in range')
            continue
        v, r = out
        params = params_of(v, extra_terms)
        stored = family.at(round(r.phi, 4))      # the library's phi: the node's seed
        ver = verify_secondary(params.network_for(family.n_pairs), stored, n_random, seed,
                               duration)
        if ver is None:
            if log:
                log(f'start {tried}: no stable cycle from the seed')
            continue
        if log:
            log(f'start {tried} (multiplier {mult:.4f}) -> multiplier {r.multiplier:.4f}, '
                f'phi {r.phi:.4f}; verification: seeded '
                f'{"reached" if ver.seeded.reached else "missed"}, '
                f'{ver.random_reached}/{len(ver.random)} perturbed starts')
        same = float(circular_distance(ver.pattern.phi, stored.phi)) < FIT_TOL
        if ver.reached and same:
            return SecondaryDesign(stored, params, ver, settings, len(cands), tried,
                                   time.monotonic() - start)
    raise DesignError(f'no verified set for {family.name}: {len(cands)}/{samples} random '
                      f'sets kept its relations, {tried} refined, none verified')
