"""Offline simulation: the Table 5 sets settle into their Table 1 patterns (paper §6)."""

import numpy as np
import pytest

from cpg_ros.model.gaits import load_library
from cpg_ros.analysis.phases import estimate
from cpg_ros.model.crossings import upward_crossings
from cpg_ros.analysis.simulation import paper_initial_condition, settle
from cpg_ros.model.symmetry import circular_distance

LIB = load_library()


@pytest.mark.parametrize('name', ['pronk', 'pace', 'bound', 'trot', 'jump', 'walk'])
def test_table_5_sets_reach_table_1_patterns(name):
    """§6: each Table 5 set, from (x1, y1) = (0.06, -0.04), reaches its Table 1 column;
    jump and walk as the + variants. Every one of the eight cells within 0.01 cycle."""
    gait = LIB.get(4, name)
    net = gait.network()
    z0 = paper_initial_condition(net)
    assert z0[0] == 0.06 and z0[8] == -0.04 and np.count_nonzero(z0) == 2
    res = settle(net, z0, duration=3000.0)
    assert res.oscillating
    assert res.distance(gait.pattern) < 0.01
    assert 6.8 < res.period < 7.4  # measured: between about 6.9 and 7.3 time units
    assert res.amplitudes.min() > 0.1


def test_phase_convention_of_table_4():
    """x_j(t) = x_1(t + phi_j): a signal that runs a quarter cycle ahead has phase 1/4."""
    t = np.linspace(0, 20, 4001)
    x1 = np.sin(2 * np.pi * t / 2.0)
    x2 = np.sin(2 * np.pi * (t + 0.5) / 2.0)   # phi = 0.25
    x3 = np.sin(2 * np.pi * (t - 0.3) / 2.0)   # phi = -0.15 = 0.85
    est = estimate(t, np.vstack([x1, x2, x3]))
    assert est.period == pytest.approx(2.0, rel=1e-4)
    assert np.max(circular_distance(est.phases, [0, 0.25, 0.85])) < 1e-3


def test_estimate_refuses_flat_or_short_signals():
    t = np.linspace(0, 10, 1001)
    assert estimate(t, np.vstack([np.sin(t), np.zeros_like(t)])) is None
    assert estimate(t[:50], np.vstack([np.sin(t[:50]), np.cos(t[:50])])) is None


def test_crossings_are_interpolated():
    t = np.array([0.0, 1.0, 2.0])
    assert upward_crossings(t, np.array([-1.0, 3.0, 4.0]), 0.0) == pytest.approx([0.25])
