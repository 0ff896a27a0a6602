"""Offline simulation of the network (paper §6) with scipy's solve_ivp."""

from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from cpg_ros.analysis import phases as phase_mod
from cpg_ros.model.symmetry import circular_distance

PAPER_INITIAL = (0.06, -0.04)  # §6: (x1, y1) = (0.06, -0.04), every other cell (0, 0)


def paper_initial_condition(network):
    """§6's start: cell 1 at (x, y) = (0.06, -0.04), all other cells at (0, 0)."""
    z = np.zeros(network.size)
    z[0] = PAPER_INITIAL[0]
    z[network.cells] = PAPER_INITIAL[1]
    return z


def integrate(network, z0, duration, samples_per_unit=50.0, keep_from=0.0, rtol=1e-8,
              atol=1e-10, method='DOP853'):
    """Integrate eq. (15) from ``z0`` for ``duration`` model time units.

    Returns ``(t, z)`` sampled uniformly on [keep_from, duration], ``z`` of shape
    (size, len(t)).
    """
    n = max(2, int(round((duration - keep_from) * samples_per_unit)) + 1)
    t_eval = np.linspace(keep_from, duration, n)
    stiff = method in ('Radau', 'BDF', 'LSODA')
    kwargs = {'jac': lambda t, z: network.jacobian(z)} if stiff else {}
    sol = solve_ivp(network, (0.0, duration), np.asarray(z0, dtype=float), method=method,
                    t_eval=t_eval, rtol=rtol, atol=atol, **kwargs)
    if sol.status < 0:
        raise RuntimeError(f'integration failed: {sol.message}')
    return sol.t, sol.y


@dataclass
class GaitResult:
    """What a simulation settled into, measured over its last ``window`` time units."""

    period: float
    phases: np.ndarray      # every cell relative to cell 1 (cycles)
    amplitudes: np.ndarray  # x amplitude of every cell
    final_state: np.ndarray
    oscillating: bool

    def distance(self, pattern, cells=None):
        """Largest circular distance of the phases from ``pattern`` (cycles), over the
        first ``cells`` cells (default all)."""
        ref = pattern.phases
        m = len(ref) if cells is None else cells
        return float(np.max(circular_distance(self.phases[:m], ref[:m])))


def settle(network, z0=None, duration=3000.0, window=70.0, min_amplitude=0.1):
    """Simulate from ``z0`` (default the paper's start) and measure the gait it settles to."""
    if z0 is None:
        z0 = paper_initial_condition(network)
    t, z = integrate(network, z0, duration, keep_from=max(0.0, duration - window))
    x = network.cell_signal(z)
    est = phase_mod.estimate(t, x, min_amplitude=min_amplitude)
    if est is None:
        amps = 0.5 * (x.max(axis=1) - x.min(axis=1))
        return GaitResult(float('nan'), np.full(network.cells, np.nan), amps, z[:, -1], False)
    return GaitResult(est.period, est.phases, est.amplitudes, z[:, -1], True)
