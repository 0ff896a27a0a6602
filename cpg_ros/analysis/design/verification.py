"""Verification of a candidate set by simulation: does the pattern it predicts appear?

A linear prediction is not a stable gait, so every candidate is simulated from the stand
plus a small perturbation along the target's eigenvector (the *seeded start*) and from
random small starts. A pattern is *reached* when every cell's phase is within ``tol``
(0.01 cycle) of eq. (12) in two consecutive measurement windows. Random numbers come from
``numpy.random.default_rng(seed)``, so runs are reproducible.
"""

from dataclasses import dataclass, field

import numpy as np

from cpg_ros.analysis import phases as phase_mod
from cpg_ros.analysis.simulation import integrate
from cpg_ros.model.stability import eigenvector_seed, variant_eigenpair
from cpg_ros.model.symmetry import Pattern, circular_distance, primary_patterns

TOL = 0.01                              # cycles, issue 5: "every leg within 0.01 cycle"
SEED_AMPLITUDE = 0.02                   # largest |x|, |y| offset of the seeded start
SEED_NOISE = 0.001                      # and the generic noise added to it
RANDOM_AMPLITUDE = 0.05                 # random starts: stand + uniform(-0.05, 0.05)


def seeded_start(network, pattern, rng, amplitude=SEED_AMPLITUDE, noise=SEED_NOISE):
    """``eigenvector_seed`` (the stand plus the target's mode, eq. 10) at ``amplitude``,
    plus uniform noise of size ``noise`` on every variable. Without the noise the start
    would keep the pattern's spatial symmetry exactly (the flow preserves it), and could not
    show an instability of the wave to other modes."""
    return eigenvector_seed(network, pattern, amplitude) + rng.uniform(-noise, noise,
                                                                       network.size)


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
        duration = default_duration(variant_eigenpair(network, pattern)[0].real)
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
