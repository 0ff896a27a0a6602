"""A prototype for the lead, not used by the node: multi-rate output of the steady gait.

``MultiRateGenerator`` integrates the steady gait's network on a fixed grid of model time,
one RK4 step of ``h_max`` at a time (as ``PatternGenerator`` does for one 200 Hz tick),
and serves each tick by cubic Hermite interpolation between the two grid states around
the tick's model time, from the states and the vector field at both (C1, error O(h^4),
below the RK4 step's own). At 1000 Hz and one stride per second one grid step serves
about 7 ticks. Transitions and the stand run the ordinary ``PatternGenerator`` path.

``python bench/multirate.py`` prints the largest difference from ``PatternGenerator`` over
a few strides and the cost per tick of both, in process.
"""

import math
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from cpg_ros.pattern_generator import STAND, PatternGenerator  # noqa: E402


class MultiRateGenerator(PatternGenerator):

    def _reset_grid(self):
        self._grid = None

    def advance(self, dt):
        if self.transition is not None or self.gait == STAND or not dt > 0.0:
            self._grid = None
            return super().advance(dt)
        tau = dt * self.stride_frequency * self.shape.period
        if tau > self.max_steps * self.h_max or getattr(self, '_grid', None) is None:
            if getattr(self, '_grid', None) is not None:
                self.z = self._grid_state(self._s)   # leave the grid where it is now
            self._grid = None
            super().advance(dt)
            if self.transition is None and self.gait != STAND:
                self._start_grid()
            return
        net, h = self.network, self.h_max
        self._s += tau
        self.theta += tau / self.shape.period
        g = self._grid
        with np.errstate(over='ignore', invalid='ignore'):
            while self._s > h:
                z1 = net.rk4(g[2], h, 1, g[3] / h)
                g[0], g[1] = g[2], g[3]
                g[2] = z1
                g[3] = h * net.rhs(z1)
                self._s -= h
        self.z = self._grid_state(self._s)
        self._guard()
        if self.gait == STAND:
            self._grid = None

    def _start_grid(self):
        net, h = self.network, self.h_max
        g = np.empty((4, self.z.size))
        g[0] = self.z
        g[1] = h * net.rhs(self.z)
        g[2] = net.rk4(self.z, h, 1, g[1] / h)
        g[3] = h * net.rhs(g[2])
        self._grid, self._s = g, 0.0

    def _grid_state(self, s):
        u = s / self.h_max
        u2, u3 = u * u, u * u * u
        w = np.array([2 * u3 - 3 * u2 + 1, u3 - 2 * u2 + u, -2 * u3 + 3 * u2, u3 - u2])
        return w @ self._grid

    def derivative(self):
        g = getattr(self, '_grid', None)
        if g is None or self.transition is not None:
            return super().derivative()
        u = self._s / self.h_max
        u2 = u * u
        w = np.array([6 * u2 - 6 * u, 3 * u2 - 4 * u + 1, -6 * u2 + 6 * u, 3 * u2 - 2 * u])
        return (w @ g) * (self.model_rate() / self.h_max)

    def switch(self, name):
        if getattr(self, '_grid', None) is not None:
            self._grid = None
        return super().switch(name)


def _compare():
    from cpg_ros.gaits import load_library
    from cpg_ros.limit_cycle import for_gait
    gaits = load_library().gaits(4)
    cycles = {n: for_gait(g) for n, g in gaits.items()}
    a = PatternGenerator(gaits, cycles, 'walk')
    b = MultiRateGenerator(gaits, cycles, 'walk')
    worst_v = worst_r = 0.0
    for _ in range(5000):
        a.advance(1e-3)
        b.advance(1e-3)
        (va, ra), (vb, rb) = a.output(), b.output()
        worst_v = max(worst_v, float(np.max(np.abs(va - vb))))
        worst_r = max(worst_r, float(np.max(np.abs(ra - rb)) / np.max(np.abs(ra))))
    print(f'5 strides at 1000 Hz: largest difference of the normalised signals {worst_v:.2e}, '
          f'of the rates {worst_r:.2e} (relative to the largest rate)')
    for name, g in (('PatternGenerator', a), ('MultiRateGenerator', b)):
        t0 = time.perf_counter()
        for _ in range(5000):
            g.advance(1e-3)
            g.output()
        print(f'{name}: {(time.perf_counter() - t0) / 5000 * 1e6:.1f} us per 1 kHz tick '
              '(advance + output, in process)')
    assert math.isfinite(worst_v)


if __name__ == '__main__':
    _compare()
