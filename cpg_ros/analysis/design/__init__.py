"""Design of parameter sets for a target primary pattern, any leg count (``cpg design``).

The paper gives parameters only for four legs (Table 5). For 2n legs this package searches
the FitzHugh–Nagumo parameter c and the coupling strengths (α, β, γ, δ) of eq. (15), and
optionally the strengths of extra Γ-orbits of connections (§3: "as many connections as
desired may be added", each with all its Γ-images), so that at the stand the target mode
U_jk, with the requested ± variant, is unstable with a Hopf eigenvalue and every other
eigenvalue is as damped as possible (``search``); then it simulates the candidates until one
reaches the pattern (``verification``). A Table 4 secondary gait (4 legs) is searched by
``secondary`` instead: no Hopf mode of the stand, it is found on its cycle's Floquet
multipliers. ``naming`` names the result, ``report`` prints it,
``library_file`` writes it into a gaits file. Every search budget is a count (samples,
refinements, candidates), not a wall-clock time, and runs are reproducible from the seed.
"""

import time
from dataclasses import dataclass

import numpy as np

from cpg_ros.analysis.design.library_file import check_writable, write_gait
from cpg_ros.analysis.design.naming import gait_name, resolve_target
from cpg_ros.analysis.design.report import (describe_start, note, report, secondary_note,
                                            secondary_report)
from cpg_ros.analysis.design.search import (AUTO_THRESHOLD, C_RANGE, COUPLING_BOUND,
                                            MIN_GROWTH, DesignError, block_spectra,
                                            from_vector, hopf_c, parse_extra, pronk_c_range,
                                            resonant_terms, scores, search, to_vector)
from cpg_ros.analysis.design.secondary import (DEFAULT_EXTRA, PHI_RANGE, SECONDARY_BOUND,
                                               SecondaryDesign, design_secondary,
                                               verify_secondary)
from cpg_ros.analysis.design.verification import (TOL, Verification, random_start,
                                                  run_start, seeded_start, verify)
from cpg_ros.model.gaits import ParameterSet
from cpg_ros.model.stability import modes
from cpg_ros.model.symmetry import Pattern

__all__ = ['AUTO_THRESHOLD', 'C_RANGE', 'COUPLING_BOUND', 'DEFAULT_EXTRA', 'MIN_GROWTH',
           'PHI_RANGE', 'SECONDARY_BOUND', 'TOL', 'DesignError', 'DesignResult',
           'SecondaryDesign', 'Verification',
           'block_spectra', 'check_writable', 'describe_start', 'design', 'design_secondary',
           'from_vector', 'gait_name', 'hopf_c', 'note', 'parse_extra', 'pronk_c_range',
           'random_start', 'report', 'resolve_target', 'resonant_terms', 'run_start',
           'scores', 'search', 'secondary_note', 'secondary_report', 'seeded_start',
           'to_vector', 'verify', 'verify_secondary', 'write_gait']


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
        net = ps.network_for(n_pairs)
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
