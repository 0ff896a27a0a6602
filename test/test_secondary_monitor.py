"""cpg_monitor names the Table 4 secondary gaits on cpg_node's real output, in one process
(rclpy, real time), as test_monitor_e2e.py checks the primary ones: cpg_node switched
through the gallops and the canter with its ~/set_gait services at 5 strides/s, the monitor
watching ~/joint_setpoints."""

import numpy as np
import pytest

from cpg_ros.model.symmetry import SecondaryPattern, circular_distance

from test_monitor_e2e import FREQ, cycle_phases, drive, expected, segments

SEQUENCE = ['trot', 'transverse_gallop', 'bound', 'rotary_gallop', 'walk', 'canter', 'trot']


@pytest.fixture(scope='module')
def run():
    return drive(SEQUENCE)


def test_library_gaits_are_the_secondary_ones(run):
    for g in ('transverse_gallop', 'rotary_gallop', 'canter'):
        assert isinstance(run['lib'].get(4, g).pattern, SecondaryPattern)


def test_each_gait_named_as_table_4_and_phases_within_0_02(run):
    """Each gait named by its Table 4 (or Table 1) name at the end of its dwell, the last
    stride's phases within 0.02 cycle of the pattern at the library's phi (the hip
    setpoints' crossings, not the cells' first harmonics, hence not 0.005 as for the
    primary gaits: a second waveform crosses its mid level off its harmonic's phase)."""
    lib = run['lib']
    for t0, t1, gait in segments(run):
        name, phases = expected(lib, gait)
        names = [n for t, n in run['named'] if t0 <= t < t1]
        assert names and names[-1] == name, (gait, names)
        steady = [p for t, p in run['phases'] if t1 - 1.0 / FREQ <= t < t1]
        err = max(float(np.max(circular_distance(p, phases))) for p in steady)
        print(f'{gait:>17} -> {name:<17} largest phase error in the last stride {err:.5f}')
        assert err < 0.02, (gait, err)
    assert run['node_gait'][-len(SEQUENCE):] == SEQUENCE


def test_named_within_two_strides_of_reaching_the_pattern(run):
    lib = run['lib']
    for t0, t1, gait in segments(run)[1:]:
        name, phases = expected(lib, gait)
        first = next((t for t, n in run['named'] if t0 <= t < t1 and n == name), None)
        assert first is not None, gait
        cyc = cycle_phases(run['setpoints'], t0, t1)
        ok = [float(np.max(circular_distance(p, phases))) <= 0.03 for _, p in cyc]
        k = len(ok)
        while k > 0 and ok[k - 1]:
            k -= 1
        assert k < len(ok), (gait, 'setpoints never reached the pattern')
        lag = (first - cyc[k][0]) * FREQ
        print(f'{gait:>17}: setpoints within 0.03 after {(cyc[k][0] - t0) * FREQ:.2f} '
              f'strides, named {lag:+.2f} strides after that')
        assert lag <= 2.0, (gait, lag)
