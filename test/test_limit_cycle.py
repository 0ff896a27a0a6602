"""Tabulated limit cycles of the Table 5 gaits."""

import numpy as np
import pytest

from cpg_ros.model.gaits import load_library
from cpg_ros.engine.limit_cycle import NoLimitCycle, compute, pattern_error
from cpg_ros.analysis.simulation import settle
from cpg_ros.model.symmetry import Pattern

LIB = load_library()


@pytest.mark.parametrize('name', ['pronk', 'trot', 'walk'])
def test_cycle_matches_long_simulation(name):
    gait = LIB.get(4, name)
    cyc = compute(gait.network(), gait.pattern)
    assert pattern_error(cyc, gait.pattern) < 1e-3  # Table 1 column
    res = settle(gait.network(), duration=3000.0)   # from the paper's start
    assert cyc.period == pytest.approx(res.period, rel=1e-3)
    assert cyc.hi[0] - cyc.lo[0] == pytest.approx(2 * res.amplitudes[0], rel=1e-2)
    # the table closes on itself and starts at cell 1's upward mid-level crossing
    x1 = cyc.waveform()[:, 0]
    assert abs(x1[0] - 0.5 * (x1.max() + x1.min())) < 0.02 * (x1.max() - x1.min())
    assert x1[1] > x1[0]
    step = np.max(np.abs(np.diff(cyc.states, axis=0)))
    assert np.max(np.abs(cyc.states[0] - cyc.states[-1])) < 2 * step


def test_phase_of_inverts_state_at():
    gait = LIB.get(4, 'bound')
    cyc = compute(gait.network(), gait.pattern)
    for ph in (0.0, 0.123, 0.5, 0.9):
        assert cyc.phase_of(cyc.state_at(ph)) == pytest.approx(ph, abs=1.5 / cyc.samples)


def test_decaying_gait_has_no_cycle():
    # walk's couplings at c = 0.40: every mode at the stand is damped
    gait = LIB.get(4, 'walk')
    net = gait.network()
    net.cell.c = 0.40
    with pytest.raises(NoLimitCycle):
        compute(net, Pattern(2, 1, 1, 1), max_time=1500.0)
