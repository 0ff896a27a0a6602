"""The stable periodic solution of a gait, computed once and stored as a table.

The node needs, per gait: the period T (to map one cycle to one stride), the range of each
cell variable over the cycle (to normalise the published signal to [-1, 1]), and the
waveform of cell 1 over one cycle with the phase of every cell (to steer a switch into the
pattern). All three come from one long simulation, started near the stand in the direction
of the gait's own mode (its leading eigenvector at the stand, §6.1), run until successive
returns to a Poincaré section agree.
"""

import functools
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from cpg_ros.analysis.phases import upward_crossings
from cpg_ros.model.stability import eigenvector_seed
from cpg_ros.model.symmetry import circular_distance


SEED_AMPLITUDE = 0.3   # largest deviation of the start from the stand


class NoLimitCycle(RuntimeError):
    """The gait does not settle into an oscillation (it decays, diverges or wanders)."""


@dataclass
class LimitCycle:
    """One period of a gait's periodic solution, starting where cell 1's x rises through
    the middle of its range (phase 0)."""

    period: float            # model time units
    states: np.ndarray       # (samples, size): the network state at phase i / samples
    phases: np.ndarray       # every cell's phase relative to cell 1 (cycles)
    lo: np.ndarray           # (dim,): smallest value of each cell variable over the cycle
    hi: np.ndarray           # (dim,): largest value
    cells: int

    @property
    def samples(self):
        return self.states.shape[0]

    def waveform(self):
        """Cell 1's trajectory over one cycle, (samples, dim)."""
        dim = self.states.shape[1] // self.cells
        return self.states.reshape(self.samples, dim, self.cells)[:, :, 0]

    def state_at(self, phase):
        """The network state at ``phase`` cycles of cell 1 (linear interpolation)."""
        pos = (phase % 1.0) * self.samples
        i0 = int(pos) % self.samples
        frac = pos - int(pos)
        return (1.0 - frac) * self.states[i0] + frac * self.states[(i0 + 1) % self.samples]

    def phase_of(self, z):
        """Phase (cycles) of the cycle point nearest to state ``z``."""
        d = np.sum((self.states - z[None, :]) ** 2, axis=1)
        return float(np.argmin(d)) / self.samples


def compute(network, pattern=None, z0=None, samples=1024, max_time=6000.0, tol=1e-7,
            min_amplitude=0.02):
    """Settle ``network`` from ``z0`` (default: the stand plus the pattern's own mode,
    ``eigenvector_seed`` at ``SEED_AMPLITUDE``) and tabulate its periodic solution. Raises
    ``NoLimitCycle`` if it does not settle."""
    if z0 is None:
        z0 = eigenvector_seed(network, pattern, SEED_AMPLITUDE)
    n = network.cells
    stand = network.stand()

    def section(t, z):  # cell 1's x rising through the stand value
        return z[0] - stand[0]
    section.direction = 1.0

    z = np.asarray(z0, dtype=float)
    t, returns = 0.0, []
    chunk = 200.0
    while t < max_time:
        sol = solve_ivp(network, (t, t + chunk), z, method='DOP853', rtol=1e-9, atol=1e-11,
                        events=section)
        if sol.status < 0 or not np.all(np.isfinite(sol.y[:, -1])):
            raise NoLimitCycle('integration failed or diverged')
        if np.max(np.abs(sol.y[:, -1])) > 1e3:
            raise NoLimitCycle('the state diverges')
        z, t = sol.y[:, -1], sol.t[-1]
        for te, ze in zip(sol.t_events[0], sol.y_events[0]):
            returns.append((te, ze))
        if len(returns) >= 3:
            (t1, z1), (t2, z2) = returns[-2], returns[-1]
            if np.max(np.abs(z2 - z1)) < tol:
                break
    else:
        if len(returns) < 3:
            raise NoLimitCycle(f'no oscillation within {max_time} time units')
        (t1, z1), (t2, z2) = returns[-2], returns[-1]
        if np.max(np.abs(z2 - z1)) > 1e-3:
            raise NoLimitCycle(f'not periodic after {max_time} time units '
                               f'(return map moves {np.max(np.abs(z2 - z1)):.2g})')
    period = t2 - t1
    # one more cycle from the section point, sampled at the phase grid
    grid = t2 + period * np.arange(samples) / samples
    sol = solve_ivp(network, (t2, t2 + period), z2, method='DOP853', rtol=1e-10, atol=1e-12,
                    t_eval=grid, dense_output=True)
    states = sol.y.T
    dim = network.dim
    u = states.reshape(samples, dim, n)
    lo, hi = u.min(axis=(0, 2)), u.max(axis=(0, 2))
    if hi[0] - lo[0] < 2 * min_amplitude:
        raise NoLimitCycle(f'the oscillation decays (x swing {hi[0] - lo[0]:.2g})')
    # shift phase 0 to cell 1's upward crossing of its mid level
    x1 = u[:, 0, 0]
    mid = 0.5 * (x1.max() + x1.min())
    fine = np.linspace(t2, t2 + period, 16 * samples + 1)
    t0 = upward_crossings(fine, sol.sol(fine)[0], mid)[0]
    grid = t0 + period * np.arange(samples) / samples
    grid = np.where(grid > t2 + period, grid - period, grid)  # wrap into the dense span
    states = sol.sol(grid).T
    return LimitCycle(period, states, _cell_phases(states, n, dim), lo, hi, n)


def _cell_phases(states, cells, dim):
    """Phase of every cell relative to cell 1 from the tabulated cycle (x variable)."""
    samples = states.shape[0]
    x = states.reshape(samples, dim, cells)[:, 0, :]
    spec = np.fft.rfft(x, axis=0)[1]  # first harmonic of each cell
    # x_m(t) = x_1(t + phi): the first harmonic of cell m leads by 2 pi phi
    phi = np.angle(spec / spec[0]) / (2 * np.pi)
    return np.mod(phi, 1.0)


def pattern_error(cycle, pattern):
    return float(np.max(circular_distance(cycle.phases, pattern.phases)))


@functools.lru_cache(maxsize=256)
def for_gait(gait):
    """``compute`` for a library ``Gait`` (hashable), cached: a node that is configured
    again, or several nodes in one process, compute each cycle once."""
    return compute(gait.network(), gait.pattern)
