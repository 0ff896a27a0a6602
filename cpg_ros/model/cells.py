"""Cell models: the internal dynamics of one CPG cell (paper §6, eq. 14).

A cell model is any object with

* ``dim``: the number of state variables of one cell (s in eq. 9),
* ``rhs(u)``: the vector field for cells stacked as ``u`` of shape ``(dim, N)``,
* ``jacobian(u)``: its derivative, shape ``(dim, dim, N)`` (``J[p, q, i]`` = d rhs_p / d u_q
  for cell i),
* ``equilibrium()``: a state of one cell, shape ``(dim,)``, with ``rhs = 0`` (the stand).

The parameters of a cell may be arrays of one shape (a batch of cells of different
parameters, one per column of ``u``): ``rhs`` and ``jacobian`` broadcast over them. The
design search (``cpg_ros.analysis.design``) evaluates the Jacobian at the stand of many
candidate sets at once this way.

Optionally, for speed (``Network.rhs`` then does one matrix product per call), a cell model
whose field is linear in its state and a few nonlinear features offers

* ``split_key()``: a cheap hashable of its parameters (the split is rebuilt when it changes),
* ``linear_split()``: ``(A, k, B, features)`` with ``rhs(u) = A @ u + k[:, None] +
  B @ phi(u)``, A (dim, dim), k (dim,), B (dim, m), where ``features(u, out)`` writes the m
  features phi(u) of cells ``u`` (dim, N) into ``out`` (m, N).

The network (``cpg_ros.model.network``) only uses this interface, so another cell type can be
added here without touching it.
"""

import numpy as np

PAPER_CELL = {'a': 0.02, 'b': 0.2}   # §6: "Setting a = 0.02 and b = 0.2"


class FitzHughNagumo:
    """FitzHugh–Nagumo cell, eq. (14) of the paper.

    x' = c (x + y - x^3 / 3),  y' = -(x - a + b y) / c.
    """

    dim = 2
    variables = ('x', 'y')

    def __init__(self, a=PAPER_CELL['a'], b=PAPER_CELL['b'], c=0.44):
        for name, value in (('a', a), ('b', b), ('c', c)):
            if not np.all(np.isfinite(value)):
                raise ValueError(f'FitzHugh-Nagumo parameter {name}={value!r} is not finite')
        if np.any(np.asarray(c) == 0.0):
            raise ValueError('FitzHugh-Nagumo parameter c=0 divides by zero in eq. (14)')
        self.a = float(a)
        self.b = float(b)
        self.c = float(c) if np.ndim(c) == 0 else np.asarray(c, dtype=float)

    def __repr__(self):
        return f'FitzHughNagumo(a={self.a}, b={self.b}, c={self.c})'

    def rhs(self, u):
        x, y = u[0], u[1]
        c = self.c
        out = np.empty_like(u)
        out[0] = c * (x + y - x * x * x / 3.0)
        out[1] = -(x - self.a + self.b * y) / c
        return out

    def split_key(self):
        return (self.a, self.b, self.c)

    def linear_split(self):
        """Eq. (14) as A u + k + B phi(u) with the one feature phi = x^3, B = (-c/3, 0)."""
        c, a, b = self.c, self.a, self.b
        A = np.array([[c, c], [-1.0 / c, -b / c]])
        k = np.array([0.0, a / c])
        B = np.array([[-c / 3.0], [0.0]])

        def features(u, out):
            x = u[0]
            np.multiply(x, x, out=out[0])
            out[0] *= x
        return A, k, B, features

    def jacobian(self, u):
        x = u[0]
        c = self.c
        jac = np.empty((2, 2) + np.broadcast_shapes(x.shape, np.shape(c)))
        jac[0, 0] = c * (1.0 - x * x)
        jac[0, 1] = c
        jac[1, 0] = -1.0 / c
        jac[1, 1] = -self.b / c
        return jac

    def equilibrium(self):
        """The stand: the real root of eq. (14) with x' = y' = 0 (it does not depend on c).

        y = (a - x) / b, so x solves -x^3/3 + (1 - 1/b) x + a/b = 0 (b != 0), or
        x = a (b = 0, then x^3/3 = x + y fixes y). Where several roots exist, the one
        nearest zero is taken.
        """
        a, b = self.a, self.b
        if b == 0.0:
            x = a
            y = x ** 3 / 3.0 - x
            return np.array([x, y])
        roots = np.roots([-1.0 / 3.0, 0.0, 1.0 - 1.0 / b, a / b])
        real = roots[np.abs(roots.imag) < 1e-9].real
        x = float(real[np.argmin(np.abs(real))])
        return np.array([x, (a - x) / b])


CELL_MODELS = {'fitzhugh_nagumo': FitzHughNagumo}
