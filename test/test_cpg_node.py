"""cpg_node in-process: setpoints, gait phases (Table 1), services, parameters, lifecycle,
safety."""

import math
import time

import numpy as np
import pytest
import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rcl_interfaces.srv import GetParameters, SetParameters
from rclpy.lifecycle import TransitionCallbackReturn
from rclpy.parameter import Parameter
from std_srvs.srv import Trigger

from cpg_ros.ros.cpg_node import CpgNode
from cpg_ros.ros.parameters import ConfigError
from cpg_ros.body.leg_phase import PhaseMap, cell_angle
from cpg_ros.model.gaits import load_library
from cpg_ros.model.symmetry import circular_distance
from cpg_ros.rhythm.limit_cycle import for_gait
from rosharness import LATCHED, Harness, JointState, String, joint_series, \
    measured_leg_phases

LIB = load_library()
QUAD = ['pronk', 'pace', 'bound', 'trot', 'jump', 'walk']     # Table 5
SECONDARY = ['transverse_gallop', 'rotary_gallop', 'canter']   # Table 4, config/gaits.yaml


pytestmark = pytest.mark.usefixtures('ros')  # conftest: rclpy for this module


_count = [0]


def make_node(**params):
    _count[0] += 1
    overrides = [Parameter(k, value=v) for k, v in params.items()]
    return CpgNode(node_name=f'cpg_node_{_count[0]}', parameter_overrides=overrides)


@pytest.fixture
def rig(request):
    params = getattr(request, 'param', {})
    node = make_node(**params)
    h = Harness(node)
    h.node = node
    h.ns = '/' + node.get_name()
    if params.get('autostart', True):     # it configures and activates once spun
        assert h.spin_until(lambda: node.active, 60.0)
        # and every limit cycle has arrived (test_cycle_supply.py: before they have)
        assert h.spin_until(lambda: node.gaits.supply.done, 120.0)
    yield h
    h.close()


def test_defaults_publish_all_legs_at_once(rig):
    msgs = rig.collect(JointState, rig.ns + '/joint_setpoints')
    legs = {leg: rig.collect(JointState, f'{rig.ns}/legs/{leg}')
            for leg in ('left_hind', 'right_hind', 'left_fore', 'right_fore')}
    gait = rig.collect(String, rig.ns + '/gait', LATCHED)
    assert rig.spin_until(lambda: len(msgs) > 460 and all(len(v) > 5 for v in legs.values()))
    m = msgs[-1]
    assert list(m.name) == ['left_hind_hip', 'left_hind_knee', 'right_hind_hip',
                            'right_hind_knee', 'left_fore_hip', 'left_fore_knee',
                            'right_fore_hip', 'right_fore_knee']
    assert len(m.position) == len(m.velocity) == 8
    assert all(math.isfinite(v) for v in list(m.position) + list(m.velocity))
    assert max(abs(v) for v in m.position) <= 0.3 + 1e-6  # amplitude 0.3, offset 0
    stamps = [x.header.stamp.sec + 1e-9 * x.header.stamp.nanosec for x in msgs]
    assert np.all(np.diff(stamps) > 0)
    lh = legs['left_hind'][-1]
    assert list(lh.name) == ['left_hind_hip', 'left_hind_knee']
    assert gait and gait[-1].data == 'walk'
    t, pos = joint_series(msgs)
    ph, period = measured_leg_phases(t, pos)
    assert period == pytest.approx(1.0, rel=0.02)
    assert np.max(circular_distance(ph, LIB.get(4, 'walk').pattern.leg_phases)) < 0.02


@pytest.mark.parametrize('rig', [{'autostart': False}], indirect=True)
def test_the_first_stride_has_the_walks_pattern_at_full_amplitude(rig):
    """Heard from the first sample on (the subscriber matched before the node activates):
    the start is on the limit cycle, so the first stride swings the whole amplitude and
    the legs keep the walk's phases from it."""
    node = rig.node
    msgs = rig.collect(JointState, rig.ns + '/joint_setpoints', 1000)
    assert node.trigger_configure() == TransitionCallbackReturn.SUCCESS
    assert rig.spin_until(lambda: node.outputs.topics.all.get_subscription_count() > 0)
    node.trigger_activate()
    assert rig.spin_until(lambda: len(msgs) >= 400, 30.0)
    t, pos = joint_series(msgs[:200])          # the first stride: 200 ticks at 1 stride/s
    assert np.ptp(pos[0]) > 0.59               # swing 2 x 0.3 (the amplitude)
    ph, _ = measured_leg_phases(*joint_series(msgs[:400]))
    assert np.max(circular_distance(ph, LIB.get(4, 'walk').pattern.leg_phases)) < 0.02


def test_parameters_declared_with_descriptors(rig):
    node = rig.node
    for name in ('legs', 'gait', 'gaits_file', 'rate_hz', 'stride_frequency_hz',
                 'leg_names', 'hip_amplitude', 'hip_offset', 'knee_amplitude',
                 'knee_offset', 'autostart'):
        d = node.describe_parameter(name)
        assert d.description, name
    assert node.describe_parameter('legs').read_only
    assert node.describe_parameter('legs').integer_range[0].to_value == 200
    rng = node.describe_parameter('rate_hz').floating_point_range[0]
    assert (rng.from_value, rng.to_value) == (1.0, 2000.0)
    assert node.get_parameter('gait').value == 'walk'
    assert node.get_parameter('rate_hz').value == 200.0


@pytest.mark.parametrize('rig', [{'stride_frequency_hz': 4.0, 'rate_hz': 400.0}],
                         indirect=True)
def test_every_table_5_gait_shows_its_table_1_phases(rig):
    """The phases of ~/joint_setpoints for each Table 5 gait match Table 1 (leg order
    left hind, right hind, left fore, right fore = cells 1, 2, 3, 4)."""
    msgs = rig.collect(JointState, rig.ns + '/joint_setpoints', 1000)
    assert rig.spin_until(lambda: len(msgs) > 10)
    for name in QUAD:
        res = rig.call(Trigger, f'{rig.ns}/set_gait/{name}')
        assert res.success, res.message
        rig.spin_for(2.0 / 4.0 + 0.1)   # the switch: within 2 strides
        del msgs[:]
        rig.spin_for(4.0 / 4.0)        # 4 strides
        t, pos = joint_series(msgs)
        ph, period = measured_leg_phases(t, pos)
        expected = LIB.get(4, name).pattern.leg_phases
        assert np.max(circular_distance(ph, expected)) < 0.02, (name, ph)
        assert period == pytest.approx(0.25, rel=0.03)


def test_services_for_every_gait_and_stand(rig):
    names = [n for n, _ in rig.probe.get_service_names_and_types()
             if n.startswith(rig.ns + '/set_gait/')]
    assert rig.spin_until(lambda: len([n for n, _ in rig.probe.get_service_names_and_types()
                                       if n.startswith(rig.ns + '/set_gait/')]) == 10)
    names = sorted(n.rsplit('/', 1)[1] for n, _ in rig.probe.get_service_names_and_types()
                   if n.startswith(rig.ns + '/set_gait/'))
    assert names == sorted(QUAD + SECONDARY + ['stand'])
    gait = rig.collect(String, rig.ns + '/gait', LATCHED)
    res = rig.call(Trigger, f'{rig.ns}/set_gait/trot')
    assert res.success and res.message == 'walk -> trot'
    assert rig.spin_until(lambda: gait and gait[-1].data == 'trot')
    assert rig.node.get_parameter('gait').value == 'trot'
    again = rig.call(Trigger, f'{rig.ns}/set_gait/trot')
    assert again.success and 'already trot' in again.message
    res = rig.call(Trigger, f'{rig.ns}/set_gait/stand')
    assert res.success and res.message == 'trot -> stand'


def set_remote(rig, **values):
    req = SetParameters.Request(parameters=[Parameter(k, value=v).to_parameter_msg()
                                            for k, v in values.items()])
    return rig.call(SetParameters, rig.ns + '/set_parameters', req).results


def test_parameter_rules(rig):
    bad = set_remote(rig, gait='gallop')[0]
    assert not bad.successful and 'gallop' in bad.reason and 'trot' in bad.reason
    for name, value in (('rate_hz', 0.5), ('rate_hz', 5000.0), ('stride_frequency_hz', 20.0),
                        ('hip_amplitude', -1.0)):
        res = set_remote(rig, **{name: value})[0]
        assert not res.successful and str(value) in res.reason, (name, res.reason)
    for name, value in (('legs', 6), ('leg_names', ['a', 'b', 'c', 'd']),
                        ('gaits_file', '/x.yaml')):
        res = set_remote(rig, **{name: value})[0]
        assert not res.successful, name
    ok = set_remote(rig, gait='pace')[0]
    assert ok.successful and rig.node.generator.gait == 'pace'
    req = GetParameters.Request(names=['gait'])
    assert rig.call(GetParameters, rig.ns + '/get_parameters', req).values[0].string_value \
        == 'pace'


def test_rate_and_stride_frequency_at_run_time(rig):
    msgs = rig.collect(JointState, rig.ns + '/joint_setpoints', 1000)
    assert set_remote(rig, rate_hz=100.0, stride_frequency_hz=2.0)[0].successful
    rig.spin_for(0.5)
    del msgs[:]
    assert rig.spin_until(lambda: len(msgs) > 150, 30.0)
    t, pos = joint_series(msgs)
    # the samples lie on the new grid of 10 ms (a late tick skips whole periods)
    steps = np.diff(t) / 0.01
    assert np.all(np.round(steps) >= 1) and np.allclose(steps, np.round(steps), atol=0.01)
    _, period = measured_leg_phases(t, pos)
    assert period == pytest.approx(0.5, rel=0.03)


def test_amplitude_and_offset_change_without_a_jump(rig):
    """No jump: the setpoints' largest rate of change (per sample, over the samples' stamp
    interval, so that a late tick under load does not count as a jump) while amplitude and
    offset ramp stays within 2x the steady one at the new settings (twice the swing)."""
    msgs = rig.collect(JointState, rig.ns + '/joint_setpoints', 1000)

    def max_rate(t, pos):
        return np.max(np.abs(np.diff(pos, axis=1)) / np.diff(t))
    rig.spin_for(1.2)
    steady = max_rate(*joint_series(msgs))
    del msgs[:]
    assert set_remote(rig, hip_amplitude=0.6, hip_offset=0.2)[0].successful
    rig.spin_for(2.5)
    t, pos = joint_series(msgs)
    assert max_rate(t, pos) <= 2.0 * 2.0 * steady
    late = pos[:, t > t[-1] - 1.0]
    assert np.max(late) == pytest.approx(0.8, abs=0.03)
    assert np.min(late) == pytest.approx(-0.4, abs=0.03)


@pytest.mark.parametrize('rig', [{'autostart': False}], indirect=True)
def test_lifecycle(rig):
    msgs = rig.collect(JointState, rig.ns + '/joint_setpoints')
    rig.spin_for(0.5)
    assert msgs == []
    assert rig.node.trigger_configure() == TransitionCallbackReturn.SUCCESS
    rig.spin_for(0.3)
    assert msgs == []
    rig.node.trigger_activate()
    assert rig.spin_until(lambda: len(msgs) > 20)
    rig.node.trigger_deactivate()
    rig.spin_for(0.2)
    n = len(msgs)
    rig.spin_for(0.5)
    assert len(msgs) == n
    rig.node.trigger_activate()
    assert rig.spin_until(lambda: len(msgs) > n + 20)


def test_stamps_are_the_node_clock_on_a_grid_of_one_period(rig):
    """Each sample is stamped with its time on the node clock (ROS time): close to the
    time it arrives, and the stamps one period apart (5 ms at the default 200 Hz), or a
    whole number of periods where a late tick skipped samples."""
    got = []
    clock = rig.node.get_clock()
    rig.probe.create_subscription(
        JointState, rig.ns + '/joint_setpoints',
        lambda m: got.append((m.header.stamp.sec * 10**9 + m.header.stamp.nanosec,
                              clock.now().nanoseconds)), 10)
    assert rig.spin_until(lambda: len(got) > 100)
    stamps, arrived = np.array(got).T
    lag = (arrived - stamps) * 1e-9
    # on the node clock, of this run (not of another epoch): a tick takes the next sample
    # of the grid, never one served before, so a stamp is at most one period (5 ms) ahead
    # of the tick that sends it (and 0.5 ms for the clock offset, read every 25 ms)
    assert lag.min() > -0.0055 and np.median(lag) < 60.0
    steps = np.diff(stamps) / 5_000_000   # to 50 us: the offset from the steady clock
    whole = np.round(steps)               # is measured again every 25 ms
    assert np.all(whole >= 1) and np.allclose(steps, whole, rtol=0, atol=0.01)


def test_divergence_resets_to_stand_with_error(rig):
    msgs = rig.collect(JointState, rig.ns + '/joint_setpoints', 1000)
    diags = rig.collect(DiagnosticArray, '/diagnostics')
    gait = rig.collect(String, rig.ns + '/gait', LATCHED)
    assert rig.spin_until(lambda: len(msgs) > 5)
    rig.node.generator.z[:] = np.inf
    assert rig.spin_until(lambda: gait and gait[-1].data == 'stand')
    del msgs[:]
    rig.spin_for(0.3)
    assert msgs and all(math.isfinite(v) for m in msgs for v in list(m.position) + list(
        m.velocity))
    mine = rig.node.get_name()

    def error_seen():
        return any(s.level == DiagnosticStatus.ERROR and 'diverged' in s.message and mine in s.name
                   for d in diags for s in d.status)
    assert rig.spin_until(error_seen, 20.0)
    assert rig.node.get_parameter('gait').value == 'stand'


def test_diagnostics_report_rate_and_gait(rig):
    diags = rig.collect(DiagnosticArray, '/diagnostics')
    mine = rig.node.get_name()

    def values():
        for d in reversed(diags):
            for s in d.status:
                if mine in s.name:
                    kv = {v.key: v.value for v in s.values}
                    if kv.get('achieved_rate_hz', '0.0') != '0.0':
                        return kv
        return None
    assert rig.spin_until(lambda: values() is not None, 20.0)
    kv = values()
    assert kv['gait'] == 'walk' and kv['transition_in_progress'] == 'false'
    assert kv['rate_hz'] == '200' and kv['active'] == 'true' and kv['legs'] == '4'
    assert float(kv['achieved_rate_hz']) > 0.0           # speed is measured in bench/
    assert {'late_ticks', 'divergence_resets', 'clock_resets'} <= set(kv)


def test_stall_lands_where_the_clock_says(rig):
    """After the executor stalls for 0.5 s, the next sample is the one of its tick's time:
    the walk's phase read from the setpoints themselves (leg 1's hip and knee, the cell's
    x and y, through the walk's limit cycle) has moved on by the time between the two
    samples' stamps (1 stride a second), which spans the stall."""
    pmap = PhaseMap.from_cycle(for_gait(LIB.get(4, 'walk')))

    def phase(m):                 # amplitude 0.3, offset 0: the normalised cell state
        u, v = np.array([m.position[0]]) / 0.3, np.array([m.position[1]]) / 0.3
        return float(pmap.lookup(cell_angle(u, v))[0][0])

    def stamp(m):
        return m.header.stamp.sec * 1_000_000_000 + m.header.stamp.nanosec
    msgs = rig.collect(JointState, rig.ns + '/joint_setpoints', 1000)
    assert rig.spin_until(lambda: len(msgs) > 40)
    before = msgs[-1]
    time.sleep(0.5)                  # the executor stalls
    assert rig.spin_until(lambda: stamp(msgs[-1]) > stamp(before))
    after = next(m for m in msgs if stamp(m) > stamp(before))
    elapsed = (stamp(after) - stamp(before)) * 1e-9
    assert elapsed >= 0.5 - 0.005        # the grid point nearest to the late tick
    moved = phase(after) - phase(before)
    assert circular_distance(np.array([moved]), np.array([elapsed]))[0] < 0.005


@pytest.mark.parametrize('params,words', [
    ({'legs': 5}, 'legs'),
    ({'legs': 202}, 'legs=202 is outside 2..200'),
    ({'leg_names': ['a', 'b']}, 'leg_names'),
    ({'gait': 'gallop'}, 'gallop'),
    ({'legs': 14, 'gait': 'trot'}, 'not available for 14 legs'),
])
def test_bad_start_values_name_the_value(params, words):
    with pytest.raises((ConfigError, rclpy.exceptions.InvalidParameterValueException),
                       match=words):
        make_node(**params)


def test_bad_gaits_file_names_file_and_field(tmp_path):
    p = tmp_path / 'bad.yaml'
    p.write_text('legs: {4: {trot: {pattern: trot, c: 0.44, alpha: x, beta: 0, gamma: 0, '
                 'delta: 0}}}\n')
    with pytest.raises(ConfigError, match="bad.yaml.*'alpha'"):
        make_node(gaits_file=str(p))


def test_gait_without_oscillation_cannot_be_selected(tmp_path):
    p = tmp_path / 'g.yaml'
    p.write_text('legs:\n  4:\n'
                 '    trot: {pattern: trot, c: 0.44, alpha: -0.02, beta: -0.002, '
                 'gamma: -0.025, delta: 0.015}\n'
                 '    dead: {pattern: walk+, c: 0.40, alpha: -0.01, beta: 0.0102, '
                 'gamma: -0.025, delta: 0.02}\n')
    node = make_node(gaits_file=str(p), gait='trot')
    h = Harness(node)
    try:
        assert h.spin_until(lambda: node.active, 60.0)
        assert node.generator.gait == 'trot'
        # its limit cycle is computed behind trot's, and found not to exist
        assert h.spin_until(lambda: 'dead' in node.gaits.unavailable, 120.0)
        res = h.call(Trigger, f'/{node.get_name()}/set_gait/dead')
        assert not res.success and 'cannot run' in res.message
    finally:
        h.close()


@pytest.mark.parametrize('rig', [{'legs': 6, 'stride_frequency_hz': 4.0, 'rate_hz': 400.0}],
                         indirect=True)
def test_hexapod_defaults_to_tripod_with_table_2_phases(rig):
    msgs = rig.collect(JointState, rig.ns + '/joint_setpoints', 1000)
    assert rig.node.get_parameter('gait').value == 'tripod'
    assert rig.spin_until(lambda: len(msgs) > 600)
    assert [n for n in msgs[-1].name if n.endswith('_hip')] == [
        'left_hind_hip', 'right_hind_hip', 'left_middle_hip', 'right_middle_hip',
        'left_fore_hip', 'right_fore_hip']
    for name in ('tripod', 'metachronal'):
        assert rig.call(Trigger, f'{rig.ns}/set_gait/{name}').success
        rig.spin_for(1.0)  # 4 strides
        del msgs[:]
        rig.spin_for(1.0)
        ph, _ = measured_leg_phases(*joint_series(msgs))
        expected = LIB.get(6, name).pattern.leg_phases  # Table 2, cells 1..6
        assert np.max(circular_distance(ph, expected)) < 0.02, (name, ph)
    services = [n for n, _ in rig.probe.get_service_names_and_types()
                if n.startswith(rig.ns + '/set_gait/')]
    assert len(services) == 9  # the eight Table 2 gaits and stand


@pytest.mark.parametrize('rig', [{'legs': 40, 'stride_frequency_hz': 4.0, 'rate_hz': 400.0}],
                         indirect=True)
def test_centipede_runs_its_waves(rig):
    """40 legs: the default wave and, after a switch, wave_3, each with the leg phases of
    its pattern (eq. 12: 3/2 waves along the 20 pairs, left and right half a cycle apart)."""
    msgs = rig.collect(JointState, rig.ns + '/joint_setpoints', 1000)
    first = LIB.names(40)[0]
    assert rig.node.get_parameter('gait').value == first
    assert rig.spin_until(lambda: len(msgs) > 20)
    assert len(msgs[-1].position) == 80
    for name in (first, 'wave_3'):
        if name != first:
            assert rig.call(Trigger, f'{rig.ns}/set_gait/{name}').success
        rig.spin_for(1.0)   # 4 strides: the switch lands within 2
        del msgs[:]
        assert rig.spin_until(lambda: len(msgs) > 600, 30.0)
        ph, _ = measured_leg_phases(*joint_series(msgs))
        expected = LIB.get(40, name).pattern.leg_phases
        assert np.max(circular_distance(ph, expected)) < 0.02, (name, ph)


def test_autostart_configures_and_activates_once_spinning():
    """Construction does not block on the limit cycles: the node is unconfigured until the
    executor spins, then configures and activates itself."""
    node = make_node()
    try:
        assert node.generator is None and not node.active
        assert node._state_machine.current_state[1] == 'unconfigured'
        h = Harness(node)
        assert h.spin_until(lambda: node.active, 60.0)
        assert node._state_machine.current_state[1] == 'active'
    finally:
        h.close()


@pytest.mark.parametrize('rig', [{'autostart': False}], indirect=True)
def test_gait_services_refuse_while_not_active(rig):
    mine = rig.node.get_name()
    res = rig.call(Trigger, f'{rig.ns}/set_gait/trot')
    assert not res.success and res.message == f'{mine} is not active'
    assert rig.node.trigger_configure() == TransitionCallbackReturn.SUCCESS
    res = rig.call(Trigger, f'{rig.ns}/set_gait/trot')
    assert not res.success and res.message == f'{mine} is not active'   # inactive
    rig.node.trigger_activate()
    res = rig.call(Trigger, f'{rig.ns}/set_gait/trot')
    assert res.success and res.message == 'walk -> trot'
