"""The stable periodic solution of a gait, computed once and stored as a table.

The node needs, per gait: the period T (to map one cycle to one stride), the range of each
cell variable over the cycle (to normalise the published signal to [-1, 1]), and the
waveform of cell 1 over one cycle with the phase of every cell (to steer a switch into the
pattern). All three come from the periodic solution reached from near the stand in the
direction of the gait's own mode (its leading eigenvector at the stand, §6.1). A secondary
gait of Table 4 (``SecondaryPattern``) is no Hopf mode of the stand: its seed puts every cell
at its phase in the pattern, and its cycle is marked ``two_waveforms`` (its B cells follow
a second waveform, ``cell_waveforms``).

Two ways to it, the same orbit (periods agree to 1e-6, ``test/test_limit_cycle.py``):

* small networks (``NEWTON_MAX`` states): ``SETTLE`` time units of RK4 from the seed, then
  Newton's method on the return map to the Poincaré section (cell 1's x rising through the
  stand's), with the monodromy matrix by finite differences, all perturbed orbits in one
  batched RK4 (``Network.rhs_many``). The gaits' slowest Floquet multipliers are about 0.96
  a period, so settling alone takes some 300 periods; Newton takes 4-8 iterations of one
  period. The orbit is accepted if every multiplier but the trivial one lies inside the
  unit circle (stable in the whole state space, not only in the pattern's subspace);
  otherwise, or if Newton does not converge, the settling below decides. No scipy: a node
  that computes a small gait's cycle at start does not import it.
* otherwise: one long simulation (scipy's DOP853) until successive returns to the section
  agree.
"""

import functools
from dataclasses import dataclass

import numpy as np

from cpg_ros.model import floquet
from cpg_ros.model.crossings import upward_crossings
from cpg_ros.model.stability import eigenvector_seed, secondary_seed
from cpg_ros.model.symmetry import SecondaryPattern, circular_distance


SEED_AMPLITUDE = 0.3   # largest deviation of the start from the stand
NEWTON_MAX = 64        # state size up to which the cycle is found by Newton's method
SETTLE = 150.0         # time units of RK4 from the seed before Newton
H_MAX = floquet.H_MAX  # RK4 step of Newton's return map (the node's own step)
NEWTON_TOL = floquet.NEWTON_TOL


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
    two_waveforms: bool = False   # a Table 4 secondary gait: cells follow two waveforms

    @property
    def samples(self):
        return self.states.shape[0]

    def waveform(self):
        """Cell 1's trajectory over one cycle, (samples, dim)."""
        dim = self.states.shape[1] // self.cells
        return self.states.reshape(self.samples, dim, self.cells)[:, :, 0]

    def cell_waveforms(self):
        """Every cell's trajectory over one cycle in its own time, (samples, dim, cells):
        entry i of cell m is cell m at cycle phase i / samples - phases[m] (linearly
        interpolated), so that every cell follows it as the cells of a primary gait follow
        ``waveform()``: cell m at phase theta is its waveform at theta + phases[m]."""
        dim = self.states.shape[1] // self.cells
        u = self.states.reshape(self.samples, dim, self.cells)
        pos = (np.arange(self.samples)[:, None] / self.samples - self.phases[None, :]) % 1.0
        pos = pos * self.samples
        i0 = pos.astype(np.intp) % self.samples
        frac = (pos - np.floor(pos))[:, None, :]
        cells = np.arange(self.cells)[None, :]
        a = u[i0, :, cells]                  # (samples, cells, dim)
        b = u[(i0 + 1) % self.samples, :, cells]
        return np.swapaxes(a, 1, 2) * (1.0 - frac) + np.swapaxes(b, 1, 2) * frac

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
    """The periodic solution of ``network`` reached from ``z0`` (default: the stand plus the
    pattern's own mode, ``eigenvector_seed`` at ``SEED_AMPLITUDE``; for a Table 4 secondary
    gait every cell at its phase, ``secondary_seed``), tabulated at ``samples`` phases.
    Raises ``NoLimitCycle`` if it does not settle."""
    two = isinstance(pattern, SecondaryPattern)
    if z0 is None:
        z0 = (secondary_seed if two else eigenvector_seed)(network, pattern, SEED_AMPLITUDE)
    if network.size <= NEWTON_MAX:
        found = newton(network, np.asarray(z0, dtype=float))
        if found is not None:
            cycle = _tabulate(network, found[1], found[0], samples)
            if cycle.hi[0] - cycle.lo[0] >= 2 * min_amplitude:
                cycle.two_waveforms = two
                return cycle
    cycle = settle(network, z0, samples, max_time, tol, min_amplitude)
    cycle.two_waveforms = two
    return cycle


def settle(network, z0, samples=1024, max_time=6000.0, tol=1e-7, min_amplitude=0.02):
    """``compute`` by simulation alone (scipy's DOP853): from ``z0`` until successive
    returns to the section agree to ``tol``."""
    from scipy.integrate import solve_ivp   # here: only the settling needs scipy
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
    return LimitCycle(period, states, floquet.cell_phases(states, n, dim), lo, hi, n)


def newton(network, z0, settle_time=SETTLE, h_max=H_MAX, tol=NEWTON_TOL, iterations=12,
           eps=1e-7):
    """The stable periodic orbit near the end of ``settle_time`` units of RK4 from ``z0``:
    (period, state on the section), or None (no oscillation yet, no convergence, or not
    stable)."""
    level = network.stand()[0]
    start = floquet.returns(network, z0, level, h_max, settle_time)
    if start is None:
        return None
    found = floquet.newton_orbit(network, start[1], start[0], h_max, tol, iterations, eps)
    if found is None or not floquet.stable(found[2]):
        return None
    return found[0], found[1]


def _tabulate(network, z, period, samples):
    """The orbit through ``z`` (on the section) at ``samples`` phases of one RK4 step each,
    phase 0 where cell 1's x rises through the middle of its range."""
    h = period / samples
    states, fields = network.rk4_samples(z, h, 1, samples - 1)
    table = np.vstack([z[None, :], states])
    x1 = table[:, 0]
    mid = 0.5 * (x1.max() + x1.min())
    up = np.flatnonzero((x1 < mid) & (np.roll(x1, -1) >= mid))
    if up.size == 0:
        return _cycle(network, period, table)
    i = int(up[0])
    nxt = x1[(i + 1) % samples]
    frac = (mid - x1[i]) / (nxt - x1[i])
    zc = network.rk4(table[i], frac * h, 1)
    frac -= (zc[0] - mid) / (network.rhs(zc)[0] * h)   # one Newton step on the crossing
    zc = network.rk4(table[i], frac * h, 1)
    states, _ = network.rk4_samples(zc, h, 1, samples - 1)
    return _cycle(network, period, np.vstack([zc[None, :], states]))


def _cycle(network, period, states):
    u = states.reshape(states.shape[0], network.dim, network.cells)
    lo, hi = u.min(axis=(0, 2)), u.max(axis=(0, 2))
    return LimitCycle(float(period), states,
                      floquet.cell_phases(states, network.cells, network.dim),
                      lo, hi, network.cells)


def pattern_error(cycle, pattern):
    """Largest distance (cycles) of the cycle's phases from the pattern's, every cell."""
    return float(np.max(circular_distance(cycle.phases, pattern.phases)))


@functools.lru_cache(maxsize=256)
def for_gait(gait):
    """``compute`` for a library ``Gait`` (hashable), cached: a node that is configured
    again, or several nodes in one process, compute each cycle once."""
    return compute(gait.network(), gait.pattern)
