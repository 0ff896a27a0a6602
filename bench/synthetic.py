"""Gaits for leg counts the library has none for, to measure the cost of bigger networks.

The network is eq. (15) with the quadruped walk's parameters (Table 5) for n leg pairs,
gait pattern U_1,1 (+), the walk's analogue. Its "limit cycle" is synthetic: every cell
follows the quadruped walk's tabulated cell-1 waveform, shifted to its phase in U_1,1 (eq. 12).
That is not a periodic solution of the bigger network, but the work per tick (the RK4 steps
of the same vector field, the normalisation, the messages) does not depend on the values.
"""

import numpy as np
import yaml

from cpg_ros.model.gaits import load_library
from cpg_ros.rhythm.limit_cycle import LimitCycle, for_gait
from cpg_ros.model.symmetry import Pattern

LIB = load_library()


def library_yaml(legs):
    """A gaits document with one gait, ``walk``, for ``legs`` legs."""
    base = LIB.get(4, 'walk')
    name = Pattern(legs // 2, 1, 1, 1).name if legs > 2 else 'walk'
    entry = {'pattern': name, 'c': base.c, 'alpha': base.alpha, 'beta': base.beta,
             'gamma': base.gamma, 'delta': base.delta, 'source': 'bench/synthetic.py'}
    return {'legs': {legs: {'walk': entry}}}


def write_library(legs, path):
    with open(path, 'w') as fh:
        yaml.safe_dump(library_yaml(legs), fh)
    return path


def synthetic_cycle(gait):
    """The quadruped walk's waveform placed on every cell at its phase of ``gait.pattern``."""
    if gait.legs in LIB.leg_counts() and gait.name in LIB.gaits(gait.legs):
        real = LIB.get(gait.legs, gait.name)
        if real == gait:
            return for_gait(gait)
    ref = for_gait(LIB.get(4, 'walk'))
    wave = ref.waveform()                      # (samples, dim)
    samples, dim = wave.shape
    cells = 2 * gait.legs
    phases = gait.pattern.phases
    grid = np.arange(samples) / samples
    idx = (np.round((grid[:, None] + phases[None, :]) * samples).astype(int)) % samples
    states = np.transpose(wave[idx], (0, 2, 1)).reshape(samples, dim * cells)
    return LimitCycle(ref.period, states, phases.copy(), ref.lo.copy(), ref.hi.copy(), cells)


def generator(legs, stride_frequency=1.0):
    """A PatternGenerator for ``legs`` legs: the library's gaits where it has them, else the
    synthetic walk."""
    from cpg_ros.model.gaits import parse_library
    from cpg_ros.rhythm.pattern_generator import PatternGenerator
    if legs in LIB.leg_counts():
        gaits = LIB.gaits(legs)
        cycles = {n: for_gait(g) for n, g in gaits.items()}
        first = 'walk' if 'walk' in gaits else next(iter(gaits))
        return PatternGenerator(gaits, cycles, first, stride_frequency=stride_frequency)
    gaits = parse_library(library_yaml(legs)).gaits(legs)
    return PatternGenerator(gaits, {'walk': synthetic_cycle(gaits['walk'])}, 'walk',
                            stride_frequency=stride_frequency)
