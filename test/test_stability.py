"""Linearisation at the stand (§6.1): isotypic blocks, Table 6, and the Table 5 modes."""

import numpy as np
import pytest

from cpg_ros.model.cells import FitzHughNagumo
from cpg_ros.model.gaits import load_library
from cpg_ros.model.network import Coupling, Network, paper_couplings
from cpg_ros.model.stability import block, block_eigenvalues, modes


def sorted_eigs(values):
    values = np.asarray(values)
    return values[np.lexsort((values.imag.round(9), values.real.round(9)))]


@pytest.mark.parametrize('n', [1, 2, 3, 5])
@pytest.mark.parametrize('seed', [0, 1])
def test_full_jacobian_spectrum_is_union_of_blocks(n, seed):
    rng = np.random.default_rng(seed * 100 + n)
    extra = [Coupling(2 if n > 1 else 1, n == 1, tuple(rng.uniform(-.05, .05, 2)))] if seed else []
    net = Network(n, FitzHughNagumo(0.02, 0.2, rng.uniform(0.3, 0.6)),
                  paper_couplings(*rng.uniform(-0.05, 0.05, 4)) + extra)
    full = np.linalg.eigvals(net.jacobian(net.stand()))
    blocks = np.concatenate(list(block_eigenvalues(net).values()))
    assert full.size == blocks.size == 8 * n
    assert np.allclose(sorted_eigs(full), sorted_eigs(blocks), atol=1e-9)


def test_table_6_blocks_for_the_quadruped():
    al, be, ga, de = 0.011, -0.013, 0.017, -0.019
    net = Network(2, FitzHughNagumo(0.02, 0.2, 0.44), paper_couplings(al, be, ga, de))
    a = net.cell.jacobian(net.cell.equilibrium()[:, None])[:, :, 0]
    b, c = np.diag([al, be]), np.diag([ga, de])
    # Table 6: pronk A, pace A - 2C, bound A - 2B, trot A - 2B - 2C
    assert np.allclose(block(net, 0, 0), a)
    assert np.allclose(block(net, 0, 1), a - 2 * c)
    assert np.allclose(block(net, 2, 0), a - 2 * b)
    assert np.allclose(block(net, 2, 1), a - 2 * b - 2 * c)
    # jump: [[A - B, -B], [B, A - B]] has the eigenvalues of A - B +- iB (blocks j = 1, 3)
    for k, extra in ((0, 0 * c), (1, -2 * c)):
        real = np.block([[a - b + extra, -b], [b, a - b + extra]])
        ours = np.concatenate([np.linalg.eigvals(block(net, 1, k)),
                               np.linalg.eigvals(block(net, 3, k))])
        assert np.allclose(sorted_eigs(np.linalg.eigvals(real)), sorted_eigs(ours))


def test_each_table_5_set_makes_its_mode_lead():
    """Measured fact: at every Table 5 set the intended mode grows fastest at the stand."""
    lib = load_library()
    for name, gait in lib.gaits(4).items():
        if gait.source != 'Table 5':   # the secondary gaits are no modes of the stand
            continue
        ms = modes(gait.network())
        assert ms[0].pattern == gait.pattern, (name, ms[0].pattern.name)
        assert ms[0].growth_rate > 0 and ms[0].frequency > 0


def test_walk_grows_slowly():
    """The walk's leading growth rate is about 0.0034 per model time unit."""
    walk = load_library().get(4, 'walk')
    assert modes(walk.network())[0].growth_rate == pytest.approx(0.0034, abs=0.0002)
