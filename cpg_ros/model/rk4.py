"""Classical fourth-order Runge–Kutta steps for any vector field: the one RK4 of the package
(``Network.rk4`` on eq. 15, the steering of ``cpg_ros.rhythm.steering``)."""


def rk4(f, z, h, steps=1, k1=None):
    """``steps`` classical RK4 steps from ``z``; returns the new state.

    ``f(i, stage, v)``: the field at state ``v`` in step ``i``, at stage 0 (the step's
    start), 1 (its middle) or 2 (its end), so that a field that changes in time (the
    steering of ``cpg_ros.rhythm.steering``) can be looked up per stage. ``h``: the step
    size, or a sequence of one per step. ``k1``: the field at ``z``, if known.
    """
    sizes = h if hasattr(h, '__len__') else [h] * steps
    for i in range(steps):
        hi = sizes[i]
        a = k1 if (i == 0 and k1 is not None) else f(i, 0, z)
        b = f(i, 1, z + (0.5 * hi) * a)
        c = f(i, 1, z + (0.5 * hi) * b)
        d = f(i, 2, z + hi * c)
        b += c
        b *= 2.0
        b += a
        b += d
        b *= hi / 6.0        # h/6 (k1 + 2 (k2 + k3) + k4)
        z = z + b
    return z
