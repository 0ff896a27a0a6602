"""Eq. (15) stepped by generated straight-line Python, for small networks.

For a network of at most ``PYTHON_MAX`` state variables, one RK4 step as a numpy matrix
product costs more in call overhead than in arithmetic. ``python_stepper`` writes the step
out as plain Python on lists of floats, every row of the network's matrix form with its
coefficients as literals, compiles it once, and ``Network.rk4`` calls it. Whether this
still pays is measured by ``bench/scaling.py --stepper`` (BENCHMARKS.md).
"""

import numpy as np

PYTHON_MAX = 48  # state size up to which RK4 runs as generated straight-line Python


def python_stepper(m, size, cells, feature_code):
    """Generate ``step(z, h, steps, k1) -> (z, field at z)`` for ``rk4``: classical RK4 on
    lists of floats, every row of the matrix form (``m`` over (z, phi, 1), dense) written out
    as one expression with its coefficients as literals, the features from the cell's
    ``feature_code``. Rows are summed in column order; results agree with numpy's to
    rounding."""
    m = np.asarray(m)
    width = m.shape[1]
    dim = size // cells

    def row(i, s, q):
        terms = []
        for j in np.flatnonzero(m[i]):
            c = repr(float(m[i, j]))
            if j < size:
                terms.append(f'{c} * {s}{j}')
            elif j < width - 1:
                terms.append(f'{c} * {q}{j - size}')
            else:
                terms.append(c)
        return ' + '.join(terms) or '0.0'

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
    src = 'def step(z, h, steps, k1):\n' + '\n'.join('    ' + x for x in body) + '\n'
    namespace = {}
    exec(compile(src, f'<eq. 15 stepper, {size} states>', 'exec'), namespace)
    return namespace['step']
