"""Many ticks of the pattern generator at once, for the node's lookahead.

``run(generator, dt, n)`` is ``n`` times ``advance(dt)``, each followed by ``output()``;
``resume`` puts the generator back after any one of them. A steady gait is integrated over
the whole span at once: rather than a step per tick, whatever the tick rate, the span is
integrated in steps of up to ``h_max`` and the samples are read between the steps by cubic
Hermite interpolation from the states and the field at both ends of each step (error
O(h^4), below the RK4 step's own), as one matrix product. The velocities are the vector
field at the sampled states.
"""

import functools
import math
from typing import NamedTuple, Optional, Tuple

import numpy as np

from cpg_ros.model.gaits import STAND


class Samples(NamedTuple):
    """What ``run`` gives: see there."""

    value: np.ndarray
    rate: np.ndarray
    theta: np.ndarray
    steady: Optional[Tuple[np.ndarray, np.ndarray]]   # states and fields at the samples
    steps: Optional[list]                             # save() after each step otherwise


def run(gen, dt, n):
    """``n`` times ``gen.advance(dt)``, each followed by ``gen.output()``. Returns
    ``Samples``: the outputs (value, rate), each (n, dim, legs), the reference phase
    (strides) after each step (n,), and what ``resume`` needs: for a steady gait the states
    and fields at the samples, otherwise ``gen.save()`` after each step. A steady gait is
    integrated over the whole span at once (``steady_samples``), so the work hardly depends
    on the tick rate; switches and the stand go step by step, exactly as ``advance``."""
    value = np.empty((n, gen.dim, gen.legs))
    rate = np.empty((n, gen.dim, gen.legs))
    theta = np.empty(n)
    if dt > 0.0 and n > 0:
        steady = _run_steady(gen, dt, n, value, rate, theta)
        if steady is not None:
            return Samples(value, rate, theta, steady, None)
    steps = []
    for i in range(n):
        gen.advance(dt)
        value[i], rate[i] = gen.output()
        theta[i] = gen.theta
        steps.append(gen.save())
    return Samples(value, rate, theta, None, steps)


def resume(gen, saved, samples, k):
    """Put ``gen`` back to where it was after the ``k``-th of ``samples``, which ``run``
    made from the state ``gen.save()`` gave as ``saved`` (counters keep their values)."""
    if k <= 0:
        gen.restore(saved)
        return
    if samples.steady is None:
        gen.restore(samples.steps[k - 1])
        return
    gen.restore(saved)
    states, fields = samples.steady
    gen.set_state(states[k - 1].copy(), fields[k - 1], samples.theta[k - 1])


def _run_steady(gen, dt, n, value, rate, theta):
    if gen.transition is not None or gen.gait == STAND:
        return None
    period, net = gen.shape.period, gen.network
    tau = dt * gen.stride_frequency * period
    if tau > gen.max_steps * gen.h_max:
        return None
    out = steady_samples(net, gen.z, gen.field(), n * tau, n, gen.h_max,
                         gen.divergence_bound)
    if out is None:
        return None
    states, fields = out
    np.multiply(np.arange(1, n + 1), tau / period, out=theta)
    theta += gen.theta
    gen.set_state(states[-1].copy(), fields[-1], float(theta[-1]))
    mid, half = gen.normalisation()
    legs, cells, dim = gen.legs, gen.cells, gen.dim
    np.subtract(states.reshape(n, dim, cells)[:, :, :legs], mid, out=value)
    value /= half
    np.multiply(fields.reshape(n, dim, cells)[:, :, :legs], gen.model_rate(), out=rate)
    rate /= half
    return states, fields


@functools.lru_cache(maxsize=64)
def hermite_weights(n, m):
    """Cubic Hermite interpolation of ``n`` equally spaced samples (at k m / n steps, k =
    1..n) from ``m`` steps, as a matrix over (the states at the m + 1 steps, h x the field
    there); the last sample is the last step."""
    w = np.zeros((n, 2 * m + 2))
    pos = np.arange(1, n + 1) * (m / n)
    i = np.minimum(pos.astype(np.intp), m - 1)
    u = pos - i
    u2, u3 = u * u, u * u * u
    rows = np.arange(n)
    w[rows, i] = 2.0 * u3 - 3.0 * u2 + 1.0
    w[rows, i + 1] = 3.0 * u2 - 2.0 * u3
    w[rows, m + 1 + i] = u3 - 2.0 * u2 + u
    w[rows, m + 2 + i] = u3 - u2
    w[-1] = 0.0
    w[-1, m] = 1.0
    w.setflags(write=False)
    return w


def steady_samples(network, z0, f0, span, n, h_max, bound):
    """The states and fields of ``network`` at ``n`` equally spaced times over ``span``
    model time units after ``z0`` (``f0``: the field there): (states, fields), each (n,
    size), the last row the end of the last step exactly. None if a step's state leaves
    ``|z| <= bound`` (the caller then goes step by step, so that its guard acts in time)."""
    m = max(1, math.ceil(span / h_max - 1e-9))
    h = span / m
    with np.errstate(over='ignore', invalid='ignore'):
        nodes, node_fields = network.rk4_samples(z0, h, 1, m, f0)
        if not np.maximum.reduce(np.abs(nodes), axis=None) <= bound:
            return None
    zs = np.empty((2 * m + 2, z0.size))   # states, then h x fields, at the steps
    zs[0], zs[1:m + 1], zs[m + 1] = z0, nodes, f0
    zs[m + 2:] = node_fields
    zs[m + 1:] *= h
    states = hermite_weights(n, m) @ zs
    fields = network.rhs_many(states)
    fields[-1] = node_fields[-1]
    return states, fields
