"""The mechanical cost of transport of ``cpg sim`` (sim/metrics.py) against the same
quantity integrated here from ``World.joint_states`` over whole strides, and the cost
table of ``cpg sim --cost-table`` in the format ``body.gait_choice`` reads."""

import math

import numpy as np
import pytest

from cpg_ros.body.gait_choice import load_cost_table, parse_cost_table
from cpg_ros.body.locomotion import Locomotion
from cpg_ros.body.robot_profile import load_profile
from cpg_ros.sim import cost_sweep
from cpg_ros.sim.world import World, simulate

GO2 = load_profile('unitree_go2')
F, SECONDS, SETTLE = 2.0, 4.0, 0.3


def integrate_by_hand(gait):
    """Energy sum |tau q_dot| dt and forward distance over the whole strides after the
    warm-up, stepping the World as ``simulate`` does (same Locomotion, 12-step batches),
    read only through World.joint_states and World.base."""
    world = World(GO2)
    loco = Locomotion(GO2, gait, F, start='cycle', start_strides=3.0)
    pose = loco.output.stance_pose()
    world.reset(pose)
    for _ in range(int(round(SETTLE / world.dt))):
        world.step(pose.reshape(-1), np.zeros(pose.size))
    steps = int(round(SECONDS / world.dt))
    warm = int(round(max(1.0, 4.0 / F) / world.dt))
    strides = math.floor((steps - warm) * world.dt * F + 1e-9)
    end = warm + int(round(strides / F / world.dt))
    energy, x0, i = 0.0, None, 0
    while i < steps:
        n = min(12, steps - i)
        q_t, qd_t = loco.run(world.dt, n).targets.commanded()   # what the PD is sent
        for k in range(n):
            world.step(q_t[k], qd_t[k])
            j = i + k + 1
            _, qd, tau = world.joint_states()
            if warm < j <= end:
                energy += float(np.sum(np.abs(tau * qd))) * world.dt
            if j == warm:
                x0 = world.base()[0][0]
            if j == end:
                x1 = world.base()[0][0]
        i += n
    return energy, x1 - x0, strides, end - warm


@pytest.mark.parametrize('gait', ['trot', 'transverse_gallop'])
def test_cost_of_transport_against_an_independent_integration(gait):
    r = simulate(GO2, gait, F, SECONDS, kp=100.0, kd=2.0)
    energy, distance, strides, n = integrate_by_hand(gait)
    mass, g = 15.2, 9.81          # the profile's mass (the generated model sums to it)
    expected = energy / (mass * g * distance)
    assert r.cot_strides == strides == 4
    assert r.cost_of_transport == pytest.approx(expected, rel=2e-3)
    assert r.mechanical_power == pytest.approx(energy / (n * 0.002), rel=1e-9)
    assert 0.1 < r.cost_of_transport < 10.0


def test_a_run_shorter_than_a_stride_has_no_cost_of_transport():
    r = simulate(GO2, 'trot', 0.5, 1.2, warmup=1.0)
    assert r.cot_strides == 0 and math.isnan(r.cost_of_transport)


def test_sweep_document_reads_back_as_a_cost_table():
    res = {'trot': {'top_speed': 0.3, 'points': [
        {'gait': 'trot', 'stride_frequency': 1.5, 'command': 0.3, 'speed': 0.3, 'cot': 1.5,
         'power': 60.0, 'source': cost_sweep.command('unitree_go2', 'trot', 1.5, 0.3, 8)}],
        'runs': []}}
    doc = cost_sweep.table_document('unitree_go2', res, {'joint_damping': [0.1]}, 'cmd')
    t = parse_cost_table(doc)
    assert t.cost('trot', 0.3) == 1.5
    assert t.curves['trot'].points[0].source == (
        'cpg sim --robot unitree_go2 --gait trot --stride-frequency 1.5 --cmd-vel 0.3,0,0 '
        '--seconds 8')


def test_a_sweep_of_numpy_figures_is_written_and_read_back(tmp_path):
    """simulate's figures are numpy floats, and the command steps are sums of 0.1: the file
    holds plain numbers (yaml.safe_dump refuses numpy's) and reads back as written."""
    res = {'trot': {'top_speed': np.float64(0.569), 'points': [
        {'gait': 'trot', 'stride_frequency': 2.0, 'command': 0.1 + 0.1 + 0.1,
         'speed': np.float64(0.30012), 'cot': np.float64(3.25), 'power': 60.0,
         'source': 'x'}], 'runs': []}}
    path = tmp_path / 'go2.yaml'
    cost_sweep.write_table(str(path), cost_sweep.table_document('unitree_go2', res, {}, 's'))
    t = load_cost_table(str(path))
    p = t.curves['trot'].points[0]
    assert (p.speed, p.cot, p.command, t.curves['trot'].top_speed) == (0.3001, 3.25, 0.3, 0.569)


def test_the_sweep_keeps_the_cheapest_run_that_goes_the_speed_asked():
    """At a commanded 0.5 m/s: a cheap run at 0.44 m/s (88 %) and a dearer one at 0.47 m/s
    (94 %): the point is the dearer one, which holds 90 % of the command; with none holding
    it, the cheapest of those that gained speed; a fall or a run no faster than the last
    point is never kept."""
    def r(speed, cot, fell=False):
        return {'speed': speed, 'cot': cot, 'fell': fell, 'command': 0.5}
    cheap, held, fast_fall = r(0.44, 2.0), r(0.47, 2.6), r(0.50, 1.0, fell=True)
    assert cost_sweep._best([cheap, held, fast_fall], 0.3) is held
    assert cost_sweep._best([cheap, r(0.42, 2.4)], 0.3) is cheap
    assert cost_sweep._best([cheap, held], 0.455) is held      # the cheap one gained none
    assert cost_sweep._best([r(0.3, 1.0)], 0.3) is None
