"""Network structure (paper §3, eqs. 7, 8, 15) and its analytic Jacobian."""

import numpy as np
import pytest

from cpg_ros.model.cells import FitzHughNagumo
from cpg_ros.model.network import Coupling, Network, paper_couplings
from cpg_ros.model.symmetry import kappa, omega


def make(n, alpha=0.01, beta=0.02, gamma=-0.03, delta=0.04, c=0.44, extra=()):
    return Network(n, FitzHughNagumo(0.02, 0.2, c),
                   paper_couplings(alpha, beta, gamma, delta) + list(extra))


@pytest.mark.parametrize('n', [1, 2, 3, 5])
def test_connections_follow_section_3(n):
    net = make(n)
    one_way, two_way = net.adjacency(0), net.adjacency(1)
    cells = 4 * n
    for i in range(1, cells + 1):  # paper numbering
        # unidirectional: i -> i+2 (mod 4n), i.e. cell i+2 receives from cell i
        target = (i + 2 - 1) % cells
        assert one_way[target, i - 1] == 1
    assert one_way.sum() == cells
    for i in range(1, 2 * n + 1):  # bidirectional between 2i-1 and 2i
        assert two_way[2 * i - 1, 2 * i - 2] == 1 and two_way[2 * i - 2, 2 * i - 1] == 1
    assert two_way.sum() == cells
    if n > 1:  # for n = 1, 1 -> 3 and 3 -> 1 make the one-way ring symmetric
        assert not np.array_equal(one_way, one_way.T)
    assert np.array_equal(two_way, two_way.T)


@pytest.mark.parametrize('n', [1, 2, 3, 4, 10])
def test_coupling_invariant_under_omega_and_kappa(n):
    """Eq. (3): A[sigma(i), sigma(j)] = A[i, j] for sigma = omega (eq. 7) and kappa (eq. 8)."""
    extra = [Coupling(1, True, (0.3, 0.4))]
    if n > 1:
        extra.append(Coupling(2, False, (0.1, 0.2)))
    net = make(n, extra=extra)
    w, k = omega(n), kappa(n)
    assert sorted(w) == list(range(4 * n)) and sorted(k) == list(range(4 * n))
    # omega is (1 3 5 ... 4n-1)(2 4 ... 4n): cell 1 -> 3, 4n-1 -> 1
    assert w[0] == 2 and w[4 * n - 2] == 0 and w[1] == 3
    assert k[0] == 1 and k[1] == 0
    for term in range(len(net.couplings)):
        m = net.adjacency(term)
        for sigma in (w, k):
            permuted = np.zeros_like(m)
            permuted[np.ix_(sigma, sigma)] = m
            assert np.array_equal(permuted, m)
    assert np.array_equal(w[k], k[w])  # the generators commute: Γ is abelian


def test_rhs_matches_eq_15_written_out():
    rng = np.random.default_rng(1)
    a, b, c = 0.02, 0.2, 0.44
    al, be, ga, de = 0.011, -0.013, 0.017, -0.019
    net = make(2, al, be, ga, de, c)
    z = rng.normal(size=16)
    x, y = z[:8], z[8:]
    out = net.rhs(z)
    for i in range(8):  # paper index i + 1
        eps = 1 if (i + 1) % 2 else -1
        fx = c * (x[i] + y[i] - x[i] ** 3 / 3) + al * (x[(i - 2) % 8] - x[i]) + ga * (
            x[i + eps] - x[i])
        fy = -(x[i] - a + b * y[i]) / c + be * (y[(i - 2) % 8] - y[i]) + de * (
            y[i + eps] - y[i])
        assert out[i] == pytest.approx(fx, abs=1e-13)
        assert out[8 + i] == pytest.approx(fy, abs=1e-13)


@pytest.mark.parametrize('n', [1, 2, 3])
def test_jacobian_matches_finite_differences(n):
    rng = np.random.default_rng(n)
    net = make(n, *rng.uniform(-0.05, 0.05, 4), extra=[Coupling(1, True, (0.02, -0.01))])
    z = rng.normal(size=net.size)
    jac = net.jacobian(z)
    h = 1e-6
    num = np.empty_like(jac)
    for col in range(net.size):
        dz = np.zeros(net.size)
        dz[col] = h
        num[:, col] = (net.rhs(z + dz) - net.rhs(z - dz)) / (2 * h)
    assert np.allclose(jac, num, atol=1e-7)


def test_equivariance_of_the_vector_field():
    rng = np.random.default_rng(3)
    net = make(3)
    z = rng.normal(size=net.size)
    for sigma in (omega(3), kappa(3)):
        perm = np.concatenate([sigma, sigma + net.cells])

        def act(v):
            out = np.empty_like(v)
            out[perm] = v
            return out
        assert np.allclose(net.rhs(act(z)), act(net.rhs(z)))


def test_stand_is_an_equilibrium():
    net = make(4)
    assert np.allclose(net.rhs(net.stand()), 0.0, atol=1e-12)


def test_bad_networks_are_rejected():
    with pytest.raises(ValueError, match='n >= 1'):
        make(0)
    with pytest.raises(ValueError, match='itself'):
        make(2, extra=[Coupling(4, False, (0.1, 0.1))])
    with pytest.raises(ValueError, match='strengths'):
        make(2, extra=[Coupling(1, False, (0.1,))])
    with pytest.raises(ValueError, match='divides'):
        FitzHughNagumo(c=0.0)


def _plain_field(net, v):
    """Eq. (15) from the cell model and the coupling terms, no matrix form."""
    shape = (net.dim, net.cells)
    du = net.cell.rhs(v.reshape(shape))
    for term in net.couplings:
        src = term.source_indices(net.n_pairs)
        w = v.reshape(shape)
        du += np.asarray(term.strength)[:, None] * (w[:, src] - w)
    return du.reshape(-1)


def _plain_rk4(net, z, h, steps):
    def f(v):
        return _plain_field(net, v)
    for _ in range(steps):
        k1 = f(z)
        k2 = f(z + 0.5 * h * k1)
        k3 = f(z + 0.5 * h * k2)
        k4 = f(z + h * k3)
        z = z + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return z


@pytest.mark.parametrize('n', [2, 3, 20, 60])  # generated Python, numpy dense, CSR paths
def test_fast_rk4_paths_match_a_plain_rk4(n):
    rng = np.random.default_rng(n)
    net = make(n, *rng.uniform(-0.05, 0.05, 4), extra=[Coupling(1, True, (0.02, -0.01))])
    z = rng.normal(scale=0.5, size=net.size)
    ours = net.rk4(z, 0.05, 7)
    assert np.allclose(ours, _plain_rk4(net, z, 0.05, 7), rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize('n', [2, 20])  # generated Python and numpy paths
def test_rk4_samples_follow_a_plain_rk4_with_the_field_of_eq_15(n):
    """The lookahead's batch of steps: after each, the state of a plain RK4 written from the
    cell model (no matrix form), and the field there as eq. (15) written out."""
    rng = np.random.default_rng(n + 1)
    net = make(n, *rng.uniform(-0.05, 0.05, 4))
    z = rng.normal(scale=0.5, size=net.size)
    states, fields = net.rk4_samples(z, 0.03, 2, 5)
    assert states.shape == fields.shape == (5, net.size)
    for i in range(5):
        z = _plain_rk4(net, z, 0.03, 2)
        assert np.allclose(states[i], z, rtol=1e-12, atol=1e-12)
        assert np.allclose(fields[i], _plain_field(net, z), rtol=1e-12, atol=1e-13)
