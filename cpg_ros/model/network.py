"""The modular 4n-cell network (paper §3, Fig. 1; vector field eq. 15).

Cells are numbered 1..4n as in the paper; in code they are indexed 0..4n-1 (index = cell - 1).
Cell index ``i`` sits at *position* ``p = i // 2`` (0..2n-1, from the rear) on *side*
``s = i % 2`` (0 = left = odd cell, 1 = right = even cell). Only cells 1..2n (positions
0..n-1) drive legs: cell 2k-1 the left leg of pair k, cell 2k the right one.

A coupling term is one orbit of connections under Γ = Z_2n x Z_2 (paper §3: "if the schematic
is modified by introducing an additional connection, then all connections that are
symmetrically related to it by Γ must also be introduced"): cell (p, s) receives from cell
(p - offset mod 2n, s xor cross), diffusively and diagonally, with one strength per cell
variable. Eq. (15) has two terms:

* offset 1, same side, strengths (α, β): the one-way coupling i -> i+2;
* offset 0, other side, strengths (γ, δ): the two-way coupling 2i-1 <-> 2i.
"""

from dataclasses import dataclass

import numpy as np

from cpg_ros.model.rk4 import rk4

DENSE_MAX = 192  # state size up to which the linear part is a dense matrix (else sparse)


@dataclass(frozen=True)
class Coupling:
    """One Γ-orbit of diffusive connections; ``strength`` has one entry per cell variable."""

    offset: int
    cross: bool
    strength: tuple

    def source_indices(self, n_pairs):
        """Index of the cell each cell receives from, for a network of ``n_pairs``."""
        ring = 2 * n_pairs
        idx = np.arange(2 * ring)
        pos, side = idx // 2, idx % 2
        return ((pos - self.offset) % ring) * 2 + (side ^ int(self.cross))


def paper_couplings(alpha, beta, gamma, delta):
    """The two coupling terms of eq. (15)."""
    return [Coupling(1, False, (alpha, beta)), Coupling(0, True, (gamma, delta))]


class Network:
    """Eq. (15) for any number of leg pairs n >= 1 and any cell model (``cpg_ros.model.cells``).

    State vectors are flat, variable-major: ``z.reshape(cell.dim, 4n)``; for FitzHugh–Nagumo
    cells ``z = (x_1..x_4n, y_1..y_4n)``.
    """

    def __init__(self, n_pairs, cell, couplings):
        n_pairs = int(n_pairs)
        if n_pairs < 1:
            raise ValueError(f'a network needs n >= 1 leg pairs, got n={n_pairs}')
        self.n_pairs = n_pairs
        self.legs = 2 * n_pairs
        self.cells = 4 * n_pairs
        self.cell = cell
        self.dim = cell.dim
        self.size = self.dim * self.cells
        self.couplings = []
        for term in couplings:
            strength = np.asarray(term.strength, dtype=float)
            if strength.shape != (self.dim,):
                raise ValueError(
                    f'coupling {term} has {strength.size} strengths, the cell has {self.dim}')
            if term.offset % self.legs == 0 and not term.cross:
                raise ValueError(f'coupling {term} connects every cell to itself')
            self.couplings.append(term)
        self._sources = [t.source_indices(n_pairs) for t in self.couplings]
        self._strengths = [np.asarray(t.strength, dtype=float)[:, None] for t in self.couplings]
        self._shape = (self.dim, self.cells)
        self._split_key = None
        self._linear = None   # (matrix, dense, z view, phi view, features): _build_linear
        self._v = self._vz = None   # its work vector (z, phi, 1) and the z part of it

    def _build_linear(self, key):
        """Eq. (15) as one matrix over v = (z, phi, 1): the cell model's linear part and
        every coupling term act on the flat state z, the cell's nonlinear features phi
        (``linear_split``) enter linearly, the constant through the last column. Dense for
        small networks, CSR for large ones."""
        A, k, B, features = self.cell.linear_split()
        n, dim, size = self.cells, self.dim, self.size
        feats = B.shape[1]
        idx = np.arange(n)
        rows, cols, vals = [], [], []

        def add(r, c, value):
            rows.append(r)
            cols.append(c)
            vals.append(np.full(n, float(value)))
        for p in range(dim):
            for q in range(dim):
                if A[p, q] != 0.0:
                    add(p * n + idx, q * n + idx, A[p, q])
            for src, strength in zip(self._sources, self._strengths):
                s = float(strength[p, 0])
                if s != 0.0:
                    add(p * n + idx, p * n + src, s)
                    add(p * n + idx, p * n + idx, -s)
            for f in range(feats):
                if B[p, f] != 0.0:
                    add(p * n + idx, size + f * n + idx, B[p, f])
            if k[p] != 0.0:
                add(p * n + idx, np.full(n, size + feats * n), k[p])
        rows, cols, vals = (np.concatenate(v) for v in (rows, cols, vals))
        width = size + feats * n + 1
        if size <= DENSE_MAX:
            m = np.zeros((size, width))
            np.add.at(m, (rows, cols), vals)
        else:
            from scipy.sparse import csr_matrix
            m = csr_matrix((vals, (rows, cols)), shape=(size, width))
        v = np.zeros(width)
        v[-1] = 1.0
        self._v = v
        self._vz = v[:size]
        self._linear = (m, size <= DENSE_MAX, v[:size].reshape(self._shape),
                        v[size:size + feats * n].reshape(feats, n), features)
        self._split_key = key

    def _split(self):
        """The matrix form of ``_build_linear`` (rebuilt if the cell's parameters changed),
        or None if the cell model offers no split."""
        split = getattr(self.cell, 'split_key', None)
        if split is None:
            return None
        key = split()
        if key != self._split_key:
            self._build_linear(key)
        return self._linear

    def _eval(self, out=None):
        """The field at the state held in ``self._vz``."""
        m, dense, u, phi, features = self._linear
        features(u, phi)
        if dense:
            return np.matmul(m, self._v, out=out)
        if out is None:
            return m @ self._v
        out[:] = m @ self._v
        return out

    def rk4(self, z, h, steps, k1=None, field=False):
        """``steps`` classical Runge-Kutta steps of size ``h`` from ``z`` (``model.rk4``;
        ``k1``: the field at ``z`` if known). With ``field``, returns (new state, the field
        there)."""
        z = rk4(lambda i, stage, v: self.rhs(v), z, h, steps, k1)
        return (z, self.rhs(z)) if field else z

    def rk4_samples(self, z, h, steps, n, k1=None):
        """``n`` successive ``rk4(z, h, steps, k1, field=True)`` calls, each from the last
        one's state: (states, fields), each (n, size)."""
        states, fields = np.empty((n, self.size)), np.empty((n, self.size))
        for i in range(n):
            z, k1 = self.rk4(z, h, steps, k1, field=True)
            states[i], fields[i] = z, k1
        return states, fields

    def rhs_many(self, states):
        """Eq. (15) at every row of ``states`` (k, size) at once -> (k, size)."""
        split = self._split()
        if split is None:
            return np.array([self.rhs(z) for z in states])
        m, _, _, _, features = split
        k, size = states.shape[0], self.size
        width = m.shape[1]
        v = np.empty((width, k))
        v[:size] = states.T
        features(v[:size].reshape(self.dim, self.cells, k),
                 v[size:width - 1].reshape(-1, self.cells, k))
        v[-1] = 1.0
        return np.asarray(m @ v).T

    def rhs(self, z):
        """Eq. (15): the network vector field at the flat state ``z``."""
        if self._split() is not None:
            np.copyto(self._vz, z)
            return self._eval()
        u = z.reshape(self._shape)
        du = self.cell.rhs(u)
        for src, strength in zip(self._sources, self._strengths):
            du += strength * (u[:, src] - u)
        return du.reshape(-1)

    def __call__(self, t, z):
        return self.rhs(z)

    def adjacency(self, term_index):
        """Connection matrix of one coupling term: ``M[target, source] = 1``."""
        m = np.zeros((self.cells, self.cells))
        m[np.arange(self.cells), self._sources[term_index]] = 1.0
        return m

    def jacobian(self, z):
        """Analytic Jacobian of eq. (15), shape ``(size, size)``."""
        u = z.reshape(self._shape)
        cell_jac = self.cell.jacobian(u)
        n = self.cells
        jac = np.zeros((self.size, self.size))
        diag = np.arange(n)
        for p in range(self.dim):
            for q in range(self.dim):
                jac[p * n + diag, q * n + diag] = cell_jac[p, q]
        eye = np.eye(n)
        for k, strength in enumerate(self._strengths):
            lap = self.adjacency(k) - eye
            for p in range(self.dim):
                jac[p * n:(p + 1) * n, p * n:(p + 1) * n] += strength[p, 0] * lap
        return jac

    def stand(self):
        """The stand: every cell at the cell model's equilibrium (paper §6.1)."""
        return np.repeat(self.cell.equilibrium()[:, None], self.cells, axis=1).reshape(-1)

    def cell_signal(self, z, variable=0):
        """One variable (0 = x) of every cell, from a flat state or a (size, T) trajectory."""
        n = self.cells
        return z[variable * n:(variable + 1) * n]
