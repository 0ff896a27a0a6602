"""Eq. (15) stepped by generated straight-line Python, for small networks.

For a network of at most ``PYTHON_MAX`` state variables, one RK4 step as a numpy matrix
product costs more in call overhead than in arithmetic. ``python_stepper`` writes the step
out as plain Python on lists of floats, every row of the network's matrix form as a sum of
its nonzero terms, and ``Network.rk4`` calls it. The coefficients are the arguments of an
outer function whose closure the step reads, so the source and its compilation (some
milliseconds, which a node pays before its first tick for every gait) depend only on which
terms are nonzero: the gaits of one leg count share one compiled function. Whether this
still pays is measured by ``bench/scaling.py --stepper`` (BENCHMARKS.md).
"""

import functools

import numpy as np

PYTHON_MAX = 48  # state size up to which RK4 runs as generated straight-line Python


def python_stepper(m, size, cells, feature_code):
    """Generate ``step(z, h, steps, k1) -> (z, field at z)`` for ``rk4``: classical RK4 on
    lists of floats, every row of the matrix form (``m`` over (z, phi, 1), dense) written out
    as one expression, the features from the cell's ``feature_code``. Rows are summed in
    column order; results agree with numpy's to rounding."""
    m = np.asarray(m)
    rows, cols = np.nonzero(m)                  # row-major: each row's terms in column order
    pattern = tuple(zip(rows.tolist(), cols.tolist()))
    make = _compiled(pattern, m.shape[1], size, cells, tuple(feature_code))
    return make(*(float(v) for v in m[rows, cols]))


@functools.lru_cache(maxsize=64)
def _compiled(pattern, width, size, cells, feature_code):
    """``make(w0, w1, ...) -> step`` for the nonzero terms ``pattern`` ((row, column) in
    row-major order; coefficient ``w<k>`` is term k's)."""
    dim = size // cells
    terms = [[] for _ in range(size)]
    for k, (i, j) in enumerate(pattern):
        terms[i].append((k, j))

    def row(i, s, q):
        out = []
        for k, j in terms[i]:
            if j < size:
                out.append(f'w{k} * {s}{j}')
            elif j < width - 1:
                out.append(f'w{k} * {q}{j - size}')
            else:
                out.append(f'w{k}')
        return ' + '.join(out) or '0.0'

    def field(s, out):
        lines = []
        for f, code in enumerate(feature_code):
            for c in range(cells):
                names = [f'{s}{p * cells + c}' for p in range(dim)]
                lines.append(f'q{f * cells + c} = ' + code.format(*names))
        lines += [f'{out}{i} = ' + row(i, s, 'q') for i in range(size)]
        return lines

    zs = ', '.join(f'z{i}' for i in range(size))
    body = [f'{zs}, = z', 'hh = 0.5 * h', 'h6 = h / 6.0', 'if k1 is None:']
    body += ['    ' + x for x in field('z', 'a')]
    body += ['else:', '    ' + ', '.join(f'a{i}' for i in range(size)) + ', = k1',
             'for _ in range(steps):']
    loop = []
    for src, fac, dst in (('a', 'hh', 'b'), ('b', 'hh', 'c'), ('c', 'h', 'd')):
        loop += [f's{i} = z{i} + {fac} * {src}{i}' for i in range(size)]
        loop += field('s', dst)
    loop += [f'z{i} = z{i} + h6 * (a{i} + 2.0 * (b{i} + c{i}) + d{i})' for i in range(size)]
    loop += field('z', 'a')
    body += ['    ' + x for x in loop]
    body.append(f'return [{zs}], [' + ', '.join(f'a{i}' for i in range(size)) + ']')
    args = ', '.join(f'w{k}' for k in range(len(pattern))) or '*_'
    src = (f'def make({args}):\n    def step(z, h, steps, k1):\n'
           + '\n'.join('        ' + x for x in body) + '\n    return step\n')
    namespace = {}
    exec(compile(src, f'<eq. 15 stepper, {size} states>', 'exec'), namespace)
    return namespace['make']
