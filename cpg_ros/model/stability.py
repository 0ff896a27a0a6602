"""Linear stability of the stand (paper §6.1, Table 6).

At the stand every cell sits at the cell model's equilibrium z0. The linearisation of
eq. (15) there commutes with Γ, so it splits into one block per complex irreducible V_jk
(eq. 10, j = 0..2n-1, k = 0, 1). With A the cell Jacobian at z0 and a coupling term of
offset m, side change ``cross`` and strengths S = diag(s_x, s_y), the block is

    A + sum_terms S (zeta^(-j m) (-1)^(k cross) - 1),   zeta = exp(i pi / n).

For eq. (15) (terms (1, same side, B = diag(α, β)) and (0, other side, C = diag(γ, δ))) this
is A + B (zeta^(-j) - 1) + C ((-1)^k - 1): Table 6 for n = 2.

The real representation U_jk (eq. 11) collects the blocks j and 2n-j for 0 < j < n. An
eigenvalue of block j with positive imaginary part grows the '+' variant of eq. (12), one of
block 2n-j the '-' variant.
"""

from dataclasses import dataclass

import numpy as np

from cpg_ros.model.symmetry import Pattern


def block(network, j, k):
    """The complex ``dim x dim`` block of the linearisation at the stand on V_jk."""
    z0 = network.cell.equilibrium()
    a = network.cell.jacobian(z0[:, None])[:, :, 0].astype(complex)
    zeta = np.exp(1j * np.pi / network.n_pairs)
    out = a.copy()
    for term in network.couplings:
        factor = zeta ** (-j * term.offset) * ((-1) ** (k * int(term.cross))) - 1.0
        out += np.diag(np.asarray(term.strength, dtype=float)) * factor
    return out


def variant_eigenpair(network, pattern):
    """The eigenvalue of the pattern's block (j, k) that grows its variant, and its
    eigenvector (one cell's state, complex): of the two eigenvalues of block j, the one with
    positive imaginary part for '+' (and for patterns without variants, j = 0 or n, whose
    real block has a conjugate pair), negative for '-' (block 2n - j's, conjugated)."""
    lam, vec = np.linalg.eig(block(network, pattern.j, pattern.k))
    want = np.sign(lam.imag) == (pattern.sign or 1)
    i = int(np.argmax(np.where(want, lam.real, -np.inf)))
    return complex(lam[i]), vec[:, i]


def eigenvector_seed(network, pattern, amplitude):
    """The stand plus the pattern's own mode: the cell at position p, side s (``network``)
    is moved by Re(w zeta^(j p) (-1)^(k s)) (eq. 10), w from ``variant_eigenpair``, scaled
    so that no variable moves by more than ``amplitude``. The flow keeps this state's
    spatial symmetry, so it settles (if at all) into the pattern's periodic solution."""
    _, w = variant_eigenpair(network, pattern)
    zeta = np.exp(1j * np.pi / network.n_pairs)
    idx = np.arange(network.cells)
    shape = zeta ** (pattern.j * (idx // 2)) * (-1.0) ** (pattern.k * (idx % 2))
    dev = np.real(w[:, None] * shape[None, :])   # (dim, cells)
    dev *= amplitude / max(float(np.max(np.abs(dev))), 1e-300)
    return network.stand() + dev.reshape(-1)


def cell_cycle(cell, samples=1024, span=200.0, h=0.05, min_swing=0.04):
    """The uncoupled cell's own periodic orbit, (samples, dim) from where x rises through
    the stand's x, or None if the cell does not oscillate alone (FitzHugh-Nagumo below its
    Hopf point). RK4 for ``span`` from the stand plus 1 in x, then one period."""
    from cpg_ros.model.network import Network
    from cpg_ros.model import floquet
    one = Network(1, cell, [])     # four uncoupled cells; cell 0 is the one
    z0 = cell.equilibrium()
    start = np.repeat((z0 + np.eye(cell.dim)[0])[:, None], one.cells, axis=1).reshape(-1)
    found = floquet.returns(one, start, z0[0], h, span)
    if found is None:
        return None
    table = floquet.orbit_table(one, found[1], found[0], samples)[:, ::one.cells]
    return table if np.ptp(table[:, 0]) >= min_swing else None


def secondary_seed(network, pattern, amplitude):
    """A start near a secondary gait (``SecondaryPattern`` at its phi): where the cells
    oscillate alone, every cell on the uncoupled cell's cycle (``cell_cycle``) at its phase
    in the pattern (the weak-coupling picture: a start near the gait's own cycle, whatever
    else the network may settle to from near the stand, e.g. the pronk); else the stand plus
    Re(w exp(2 pi i phase_m)) on cell m, w the mode of the pattern's parent at phi = 0 (or
    1/2) as in ``eigenvector_seed``, scaled to ``amplitude``."""
    own = cell_cycle(network.cell)
    if own is not None:
        idx = np.round(pattern.phases * own.shape[0]).astype(int) % own.shape[0]
        return own[idx].T.reshape(-1).copy()
    parent = next(p for p in pattern.parents if p is not None)
    _, w = variant_eigenpair(network, parent)
    rot = np.exp(2j * np.pi * pattern.phases)
    dev = np.real(w[:, None] * rot[None, :])
    dev *= amplitude / max(float(np.max(np.abs(dev))), 1e-300)
    return network.stand() + dev.reshape(-1)


def block_eigenvalues(network):
    """Eigenvalues of every block, keyed (j, k) with 0 <= j < 2n."""
    return {(j, k): np.linalg.eigvals(block(network, j, k))
            for j in range(2 * network.n_pairs) for k in (0, 1)}


@dataclass(frozen=True)
class Mode:
    """One real irreducible U_jk at the stand: its leading eigenvalue and what it grows."""

    pattern: Pattern
    eigenvalue: complex

    @property
    def growth_rate(self):
        return float(self.eigenvalue.real)

    @property
    def angular_frequency(self):
        return float(abs(self.eigenvalue.imag))

    @property
    def frequency(self):
        """Cycles per model time unit."""
        return self.angular_frequency / (2.0 * np.pi)


def modes(network):
    """Every U_jk (0 <= j <= n, k = 0, 1) with its leading eigenvalue, sorted by growth
    rate, largest first. ``pattern.sign`` is the variant the leading eigenvalue grows."""
    n = network.n_pairs
    eig = block_eigenvalues(network)
    out = []
    for j in range(n + 1):
        for k in (0, 1):
            if 0 < j < n:
                cands = [(lam, +1 if lam.imag >= 0 else -1) for lam in eig[(j, k)]]
                cands += [(lam, -1 if lam.imag >= 0 else +1) for lam in eig[(2 * n - j, k)]]
                lam, sign = max(cands, key=lambda c: (c[0].real, abs(c[0].imag)))
            else:
                lam, sign = max(eig[(j, k)], key=lambda v: (v.real, abs(v.imag))), 0
            out.append(Mode(Pattern(n, j, k, sign), complex(lam)))
    out.sort(key=lambda m: -m.growth_rate)
    return out


def leading_mode(network):
    return modes(network)[0]
