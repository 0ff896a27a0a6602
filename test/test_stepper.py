"""The generated straight-line RK4 of small networks (cpg_ros.model.stepper)."""

import numpy as np
import pytest

from cpg_ros.model.cells import FitzHughNagumo
from cpg_ros.model.network import Network, paper_couplings
from cpg_ros.model.stepper import PYTHON_MAX, python_stepper


def network(n, seed):
    rng = np.random.default_rng(seed)
    return Network(n, FitzHughNagumo(0.02, 0.2, 0.44),
                   paper_couplings(*rng.uniform(-0.05, 0.05, 4)))


def rk4_written_out(net, z, h, steps):
    """RK4 on eq. (15) with the network's field (checked against eq. 15 written out in
    test_network), one stage at a time."""
    for _ in range(steps):
        k1 = net.rhs(z)
        k2 = net.rhs(z + 0.5 * h * k1)
        k3 = net.rhs(z + 0.5 * h * k2)
        k4 = net.rhs(z + h * k3)
        z = z + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return z


@pytest.mark.parametrize('n', [1, 2, 3, 6])
def test_generated_step_is_rk4_and_returns_the_field(n):
    net = network(n, n)
    assert net.size <= PYTHON_MAX
    net.rhs(net.stand())                        # builds the matrix form
    m = net._linear[0]
    step = python_stepper(m, net.size, net.cells, net.cell.feature_code())
    z = np.random.default_rng(n).normal(scale=0.5, size=net.size)
    zl, fl = step(z.tolist(), 0.04, 5, None)
    want = rk4_written_out(net, z, 0.04, 5)
    assert np.allclose(zl, want, rtol=1e-12, atol=1e-13)
    assert np.allclose(fl, net.rhs(want), rtol=1e-12, atol=1e-13)
    k1 = net.rhs(z)                             # a known first field changes nothing
    assert np.allclose(step(z.tolist(), 0.04, 5, k1.tolist())[0], zl, rtol=0, atol=1e-15)


def test_small_networks_use_it_and_large_ones_do_not():
    small, large = network(2, 0), network(20, 0)
    small.rhs(small.stand())
    large.rhs(large.stand())
    assert small._stepper is not None and large._stepper is None
