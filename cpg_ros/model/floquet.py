"""Periodic orbits of the network and their Floquet multipliers (paper §6: the gaits are
stable periodic solutions of eq. 15).

``newton_orbit``: Newton's method on the return map to the Poincaré section where cell 1's x
rises through the stand's, with the monodromy matrix by finite differences, all perturbed
orbits in one batched RK4 (``Network.rhs_many``); stable or not. ``returns`` brings a start
onto the oscillation first; ``largest_multiplier`` says how stable the orbit is;
``cell_phases`` are every cell's phase relative to cell 1 from a tabulated orbit.
``rhythm.limit_cycle`` builds the node's cycles on these, ``analysis.design`` its searches.
No scipy.
"""

import math

import numpy as np

from cpg_ros.model.rk4 import rk4

H_MAX = 0.05           # RK4 step of the return map (the node's own step)
NEWTON_TOL = 1e-10     # largest residual of the return map


def flow_many(network, states, period, steps):
    """RK4 over ``period`` in ``steps`` equal steps from every row of ``states`` at once."""
    with np.errstate(over='ignore', invalid='ignore'):
        return rk4(lambda i, stage, v: network.rhs_many(v), states, period / steps, steps)


def returns(network, z, level, h, span):
    """RK4 for ``span`` from ``z``: the last two upward crossings of cell 1's x through
    ``level``, as (time between them, the state at the last one), or None."""
    states, _ = network.rk4_samples(z, h, 1, int(span / h))
    if not np.all(np.isfinite(states[-1])):
        return None
    x = states[:, 0]
    up = np.flatnonzero((x[:-1] < level) & (x[1:] >= level))
    if up.size < 3:
        return None
    times = []
    for i in up[-2:]:
        frac = (level - x[i]) / (x[i + 1] - x[i])
        times.append((i + 1 + frac) * h)
    i = up[-1]
    return times[1] - times[0], network.rk4(states[i], (times[1] / h - 1 - i) * h, 1)


def newton_orbit(network, z, period, h_max=H_MAX, tol=NEWTON_TOL, iterations=12, eps=1e-7):
    """Newton's method for the periodic orbit through (near) ``z`` on the section (cell 1's
    x at the stand's), stable or not: (period, state, monodromy matrix) or None. Unknowns:
    the period and the state but its cell-1 x (fixed on the section); equations: the
    return after one period equals the start."""
    steps = max(8, math.ceil(period / h_max))
    n = z.size
    eye = np.eye(n)
    for _ in range(iterations):
        ends = flow_many(network, np.vstack([z[None, :], z[None, :] + eps * eye]), period,
                         steps)
        res = ends[0] - z
        mono = (ends[1:] - ends[0]).T / eps          # d end / d start
        jac = mono - eye
        jac[:, 0] = network.rhs(ends[0])             # d end / d period
        if not np.all(np.isfinite(jac)):
            return None
        try:
            du = np.linalg.solve(jac, -res)
        except np.linalg.LinAlgError:
            return None
        if np.max(np.abs(res)) < tol:
            return period, z, mono
        period += du[0]
        z = z.copy()
        z[1:] += du[1:]
        if not (0.0 < period < 1e3 and np.max(np.abs(z)) < 1e3):
            return None
    return None


def largest_multiplier(mono):
    """The largest modulus of the Floquet multipliers but the trivial one (nearest 1): below
    1, the orbit is stable in the whole state space, and it is the factor by which the
    slowest perturbation shrinks in one period."""
    mu = np.linalg.eigvals(mono)
    return float(np.max(np.abs(np.delete(mu, np.argmin(np.abs(mu - 1.0))))))


def stable(mono, margin=1e-6):
    """Every Floquet multiplier but the trivial one (nearest 1) inside the unit circle."""
    return largest_multiplier(mono) < 1.0 - margin


def cell_phases(states, cells, dim):
    """Phase of every cell relative to cell 1 from the tabulated cycle (x variable)."""
    samples = states.shape[0]
    x = states.reshape(samples, dim, cells)[:, 0, :]
    spec = np.fft.rfft(x, axis=0)[1]  # first harmonic of each cell
    # x_m(t) = x_1(t + phi): the first harmonic of cell m leads by 2 pi phi
    phi = np.angle(spec / spec[0]) / (2 * np.pi)
    return np.mod(phi, 1.0)


def orbit_table(network, z, period, samples):
    """The orbit from ``z`` at ``samples`` equal steps of one period: (samples, size)."""
    h = period / samples
    states, _ = network.rk4_samples(z, h, 1, samples - 1)
    return np.vstack([z[None, :], states])
