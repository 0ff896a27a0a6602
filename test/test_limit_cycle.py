"""Tabulated limit cycles of the Table 5 gaits (and of other leg counts' small gaits)."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from cpg_ros.model.gaits import load_library
from cpg_ros.model.floquet import stable
from cpg_ros.rhythm.limit_cycle import (SEED_AMPLITUDE, NoLimitCycle, compute, newton,
                                        pattern_error, settle)
from cpg_ros.analysis import simulation
from cpg_ros.model.stability import eigenvector_seed
from cpg_ros.model.symmetry import Pattern, circular_distance

REPO = Path(__file__).resolve().parent.parent

LIB = load_library()


@pytest.mark.parametrize('name', ['pronk', 'trot', 'walk'])
def test_cycle_matches_long_simulation(name):
    gait = LIB.get(4, name)
    cyc = compute(gait.network(), gait.pattern)
    assert pattern_error(cyc, gait.pattern) < 1e-3  # Table 1 column
    res = simulation.settle(gait.network(), duration=3000.0)   # from the paper's start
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


@pytest.mark.parametrize('legs,name', [(4, 'walk'), (4, 'jump'), (6, 'tripod'), (8, 'pace')])
def test_newton_finds_the_orbit_that_settling_reaches(legs, name):
    """Small networks: Newton's method on the return map (RK4 at the node's step) lands on
    the orbit that a long DOP853 simulation settles into, and accepts it as stable."""
    gait = LIB.get(legs, name)
    net = gait.network()
    z0 = eigenvector_seed(net, gait.pattern, SEED_AMPLITUDE)
    found = newton(net, z0)
    assert found is not None
    fast, slow = compute(net, gait.pattern), settle(net, z0)
    assert fast.period == pytest.approx(slow.period, abs=1e-5)
    assert np.max(np.abs(fast.states - slow.states)) < 1e-4
    assert np.allclose(fast.lo, slow.lo, atol=1e-4)
    assert np.allclose(fast.hi, slow.hi, atol=1e-4)
    assert np.max(circular_distance(fast.phases, slow.phases)) < 1e-5


def test_an_orbit_with_a_multiplier_outside_the_unit_circle_is_not_stable():
    assert stable(np.diag([1.0, 0.96, 0.5]))
    assert not stable(np.diag([1.0, 1.02, 0.5]))       # grows a period
    assert not stable(np.diag([1.0, -1.01, 0.5]))      # period doubling


def test_a_small_gait_cycle_needs_no_scipy():
    """What a node computes at start for a small gait does not import scipy (0.4 s)."""
    code = ('import sys; from cpg_ros.model.gaits import load_library; '
            'from cpg_ros.rhythm.limit_cycle import compute; '
            'g = load_library().get(4, "walk"); compute(g.network(), g.pattern); '
            'print(sorted(m for m in sys.modules if m.startswith("scipy")))')
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                         check=True, cwd=REPO, env={**os.environ, 'PYTHONPATH': str(REPO)})
    assert out.stdout.strip() == '[]'
