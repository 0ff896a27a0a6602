"""Name a gait from measured leg phases: the primary patterns (paper §4, eq. 12, Tables 1-2)
and, for quadrupeds, the secondary gaits of Table 4 (§5.2).

Distances are the largest circular distance over the legs, in cycles. A primary pattern
within the tolerance names the gait; else, for 4 legs, a secondary gait whose phase
relations hold for some free phase phi within the tolerance; else ``unknown``, with the
nearest of all of them reported. Below the stand amplitude on every leg the gait is
``stand`` (§6.1: the trivial steady state).

Secondary gaits (Table 4, with x_j(t) = x_1(t + phi_j), legs in the order left hind, right
hind, left fore, right fore; phi is the phase of the second waveform, carried by the legs
marked B; the others carry x_1's waveform, A):

=================  =====  ===================================  =========
name               twist  phases (LH, RH, LF, RF)              waveforms
=================  =====  ===================================  =========
loping_trot        0      0, phi, phi, 0                       A B B A
rotary_gallop      2      0, phi, phi + 1/2, 1/2               A B B A
rotary_canter+     4+     0, phi, phi + 1/4, 1/4               A B B A
rotary_canter-     4-     0, phi, phi - 1/4, -1/4              A B B A
loping_rack        0      0, phi, 0, phi                       A B A B
transverse_gallop  2      0, phi, 1/2, phi + 1/2               A B A B
canter+            4+     0, phi, 1/4, phi + 1/4               A B A B
canter-            4-     0, phi, -1/4, phi - 1/4              A B A B
loping_bound       0      0, 0, phi, phi                       A A B B
running_walk       2      0, 1/2, phi, phi + 1/2               A A B B
=================  =====  ===================================  =========

(The rotary gallop, transverse gallop and canter rows are the ones the paper writes out in
§5.2; the others follow from the same rows of Table 4.) The table is
``cpg_ros.model.symmetry.SECONDARY_PATTERNS``, which derives every cell's phase from the
pair's spatio-temporal symmetries. Every family passes through primary patterns (e.g. the
transverse gallop is the bound at phi = 0 and the trot at phi = 1/2); those are named as
the primary gait, which is checked first.
"""

from dataclasses import dataclass, field

import numpy as np

from cpg_ros.model.gaits import STAND
from cpg_ros.model.symmetry import (circular_distance, primary_patterns,
                                    secondary_patterns)

UNKNOWN = 'unknown'
DEFAULT_TOLERANCE = 0.05


@dataclass
class Recognition:
    name: str                 # the gait: a pattern name, a secondary gait, stand, unknown
    kind: str                 # 'primary', 'secondary', 'stand' or 'unknown'
    distance: float           # distance of the phases from the named gait (0 for stand)
    nearest: str              # the nearest pattern or secondary gait
    nearest_distance: float
    phi: float = 0.0          # free phase of a secondary gait
    library_gaits: list = field(default_factory=list)  # library gaits with this pattern
    waveform: tuple = ()      # A/B per leg for a secondary gait


class GaitRecognizer:
    """Match leg phases of ``legs`` legs against the predicted patterns.

    ``library``: an optional ``GaitLibrary``; the names of its gaits for this leg count
    whose pattern matches are reported in ``library_gaits``.
    """

    def __init__(self, legs, tolerance=DEFAULT_TOLERANCE, library=None):
        legs = int(legs)
        if legs < 2 or legs % 2:
            raise ValueError(f'legs must be even and >= 2, got {legs}')
        self.legs = legs
        self.tolerance = float(tolerance)
        self.patterns = primary_patterns(legs // 2)
        self._table = np.array([p.leg_phases for p in self.patterns])
        self.secondary = tuple(secondary_patterns(legs // 2))
        self.library_names = {}
        if library is not None:
            for name, gait in library.gaits(legs).items():
                self.library_names.setdefault(gait.pattern.name, []).append(name)

    def primary_distances(self, phases):
        p = np.asarray(phases, dtype=float)
        return np.max(circular_distance(self._table, p[None, :]), axis=1)

    def recognize(self, phases, swings=None, stand_amplitude=0.0):
        """``phases``: leg phases relative to leg 1 (cycles); ``swings``: peak-to-peak swing
        of every leg (the gait is ``stand`` when all are below ``stand_amplitude``)."""
        if swings is not None and np.all(np.asarray(swings) < stand_amplitude):
            return Recognition(STAND, 'stand', 0.0, STAND, 0.0)
        p = np.asarray(phases, dtype=float)
        if p.shape != (self.legs,) or not np.all(np.isfinite(p)):
            raise ValueError(f'expected {self.legs} finite phases, got {phases!r}')
        d = self.primary_distances(p)
        order = np.argsort(d, kind='stable')
        best = int(order[0])
        cands = [(float(d[best]), self.patterns[best].name, 'primary', 0.0, ())]
        for g in self.secondary:
            phi, dist = g.fit(p)
            cands.append((dist, g.name, 'secondary', phi, g.waveform))
        prim = cands[0]
        if prim[0] <= self.tolerance:
            chosen = prim
        else:
            chosen = min(cands, key=lambda c: c[0])
        dist, name, kind, phi, wave = chosen
        if dist > self.tolerance:
            return Recognition(UNKNOWN, 'unknown', dist, name, dist, phi=phi, waveform=wave)
        return Recognition(name, kind, dist, name, dist, phi=phi,
                           library_gaits=list(self.library_names.get(name, [])),
                           waveform=wave)


def waveform_difference(t, x, period, t_end, a, b, phase_b):
    """How much the waveforms of legs ``a`` and ``b`` differ over the newest stride, once
    leg ``b`` is shifted by its phase ``phase_b`` relative to leg ``a`` (cycles):
    (RMS of the difference of the mean-free waveforms / RMS of leg a's, ratio of their RMS).
    ``x`` has shape (samples, legs). Table 4's secondary gaits carry two waveforms; for the
    primary gaits both numbers are near 0 and 1."""
    grid = t_end - period + period * (np.arange(64) + 0.5) / 64
    xa = np.interp(grid, t, x[:, a])
    xb = np.interp(grid - phase_b * period, t, x[:, b])
    xa, xb = xa - xa.mean(), xb - xb.mean()
    ra = float(np.sqrt(np.mean(xa * xa)))
    rb = float(np.sqrt(np.mean(xb * xb)))
    if not ra > 0:
        return 0.0, 0.0
    return float(np.sqrt(np.mean((xb - xa) ** 2)) / ra), rb / ra
