"""cpg_node's start-up and switches: the first gait first, the others behind it, a switch
to one not ready waits for it, callbacks leave their logging for after the tick, leg counts
without stored gaits are designed (in-process, with rclpy)."""

import gc

import numpy as np
import pytest
from rclpy.lifecycle import TransitionCallbackReturn
from rclpy.parameter import Parameter
from std_srvs.srv import Trigger

from cpg_ros.cycles.cycle_cache import CycleCache
from cpg_ros.cycles.cycle_supply import CycleSupply, first, gait_jobs
from cpg_ros.model.gaits import load_library
from cpg_ros.model.symmetry import circular_distance
from cpg_ros.ros.cpg_node import CpgNode
from fakes import HeldWorker, Log
from rosharness import LATCHED, Harness, JointState, String, joint_series, \
    measured_leg_phases

LIB = load_library()
pytestmark = pytest.mark.usefixtures('ros')
_count = [0]


def make_node(**params):
    _count[0] += 1
    return CpgNode(node_name=f'cpg_start_{_count[0]}',
                   parameter_overrides=[Parameter(k, value=v) for k, v in params.items()])


@pytest.fixture
def held(tmp_path):
    """A node (4 legs, walk) whose other cycles wait for ``worker.release``; configured
    and active."""
    node = make_node(autostart=False)
    worker = HeldWorker()
    jobs, _ = gait_jobs(LIB, 4)
    node.gaits.supply = CycleSupply(first(jobs, 'walk'), CycleCache(tmp_path), worker=worker)
    h = Harness(node)
    assert node.trigger_configure() == TransitionCallbackReturn.SUCCESS
    node.trigger_activate()
    h.node, h.worker, h.ns = node, worker, '/' + node.get_name()
    yield h
    h.close()


def test_it_starts_on_the_first_gait_while_the_others_are_computed(held):
    node = held.node
    msgs = held.collect(JointState, held.ns + '/joint_setpoints')
    assert held.spin_until(lambda: len(msgs) > 20)
    assert node.generator.gait == 'walk' and list(node.gaits.supply.ready) == ['walk']
    assert sorted(held.worker.order) == ['bound', 'canter', 'jump', 'pace', 'pronk',
                                         'rotary_gallop', 'transverse_gallop', 'trot']


def test_a_switch_to_a_gait_not_ready_waits_for_it_and_says_so(held):
    node = held.node
    gait = held.collect(String, held.ns + '/gait', LATCHED)
    res = held.call(Trigger, f'{held.ns}/set_gait/trot')
    assert res.success
    assert res.message == 'walk -> trot: waiting for its limit cycle (queued); walk until then'
    assert node.generator.gait == 'walk' and node.gaits.pending == 'trot'
    assert held.worker.order[0] == 'trot'          # computed next
    again = held.call(Trigger, f'{held.ns}/set_gait/trot')
    assert again.success and again.message == 'already trot'
    held.worker.release('trot')
    assert held.spin_until(lambda: node.generator.gait == 'trot')
    assert held.spin_until(lambda: gait and gait[-1].data == 'trot')
    assert node.gaits.pending is None and node.get_parameter('gait').value == 'trot'


def test_a_gait_that_fails_after_a_switch_waited_for_it_is_dropped(held):
    node = held.node
    held.worker.jobs['pace'] = (held.worker.jobs['pace'][0], '/nonexistent\0dir')
    res = held.call(Trigger, f'{held.ns}/set_gait/pace')
    assert res.success and 'waiting' in res.message
    held.worker.release('pace')       # fails: the cache directory cannot be opened
    assert held.spin_until(lambda: 'pace' in node.gaits.unavailable)
    assert held.spin_until(lambda: node.get_parameter('gait').value == 'walk')
    assert node.gaits.pending is None and node.generator.gait == 'walk'
    res = held.call(Trigger, f'{held.ns}/set_gait/pace')
    assert not res.success and 'cannot run' in res.message


def test_a_service_call_leaves_log_status_and_parameter_for_after_the_tick(held):
    """The callback switches the engine and answers; the parameter's update (its event),
    the log line and ~/gait are left for after the ticks, one a tick (the parameter's
    update queues ~/gait behind it)."""
    node = held.node
    held.worker.release('trot')
    assert held.spin_until(lambda: 'trot' in node.generator.cycles)
    node.later.warming.join(60.0)      # the logging warmed up in the background
    held.spin_until(lambda: not node.later)
    res = node.gait_io.service('trot')(Trigger.Request(), Trigger.Response())
    assert res.success and res.message == 'walk -> trot'
    assert node.generator.gait == 'trot' and node.generator.switching
    assert node.get_parameter('gait').value == 'walk' and len(node.later) == 2
    for left in (2, 1, 0):
        node.ticker.tick()
        assert len(node.later) == left
    assert node.get_parameter('gait').value == 'trot'


def test_first_use_work_is_done_before_the_first_tick_or_beside_the_ticks(held):
    node = held.node
    assert all(net._linear is not None for net in node.generator.networks.values())
    assert gc.get_freeze_count() > 0
    node.later.warming.join(60.0)      # inspect's module map, for rclpy's log calls
    import inspect
    import cpg_ros.scheduling.deferred as deferred
    assert deferred.__file__ in inspect.modulesbyfile


@pytest.mark.parametrize('legs', [14])
def test_a_leg_count_without_stored_gaits_is_designed_at_start(legs):
    """14 legs: wave_1 designed (cpg design search, seed 0) and run with eq. (12)'s leg
    phases; a service for every candidate gait."""
    node = make_node(legs=legs, stride_frequency_hz=4.0, rate_hz=400.0)
    h = Harness(node)
    try:
        msgs = h.collect(JointState, f'/{node.get_name()}/joint_setpoints', 1000)
        assert h.spin_until(lambda: node.active, 300.0)
        assert node.gaits.designed and node.generator.gait == 'wave_1'
        services = sorted(n.rsplit('/', 1)[1] for n, _ in h.probe.get_service_names_and_types()
                          if n.startswith(f'/{node.get_name()}/set_gait/'))
        names = [f'wave_{j}' for j in range(1, 7)] + ['pronk', 'pace', 'stand']
        assert services == sorted(names)
        h.spin_for(1.0)
        del msgs[:]
        assert h.spin_until(lambda: len(msgs) > 600, 60.0)
        ph, _ = measured_leg_phases(*joint_series(msgs))
        expected = node.generator.gaits['wave_1'].pattern.leg_phases
        assert np.max(circular_distance(ph, expected)) < 0.02, ph
        assert 'designed at start' in node.generator.gaits['wave_1'].source
    finally:
        h.close()


def test_without_autostart_a_design_that_cannot_finish_is_refused(tmp_path, monkeypatch):
    monkeypatch.setenv('CPG_ROS_CACHE_DIR', str(tmp_path))
    node = make_node(legs=16, autostart=False, design_timeout=0.0)
    try:
        assert node.trigger_configure() == TransitionCallbackReturn.FAILURE
        assert 'cpg design --legs 16 --gait wave_1 --seed 0 --write' in node.refusal
        assert node.generator is None
    finally:
        node.destroy_node()


def test_deferred_items_wait_for_a_tick_and_run_at_once_without_ticks():
    from cpg_ros.scheduling.deferred import Deferred
    log = Log()
    later = Deferred(log)
    later.info('now')                       # not ticking: at once
    assert log.lines == [('info', 'now')] and not later
    later.ticking = True
    later.warning('a')
    later.call(log.lines.append, 'b')
    later.error('c')
    assert len(later) == 3 and len(log.lines) == 1
    later.run_one()
    assert log.lines[-1] == ('warning', 'a') and len(later) == 2
    later.ticking = False
    later.run_all()                         # the timer stops: the rest at once, in order
    assert log.lines[-2:] == ['b', ('error', 'c')] and not later
