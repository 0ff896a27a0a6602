"""The node's gait controller and its tick, without ROS: one owner of which gait runs, which
is waited for and which is asked for; the tick's counting, batching and divergence check."""

import numpy as np
import pytest

from cpg_ros.body.locomotion import Locomotion
from cpg_ros.body.robot_profile import load_profile
from cpg_ros.cycles.cycle_cache import CycleCache
from cpg_ros.cycles.cycle_supply import CycleSupply, first, gait_jobs
from cpg_ros.model.gaits import STAND, load_library
from cpg_ros.rhythm.pattern_generator import PatternGenerator
from cpg_ros.rhythm.setpoints import SetpointMap
from cpg_ros.scheduling.deferred import Deferred
from cpg_ros.scheduling.gait_control import GaitController
from cpg_ros.scheduling.lookahead import Lookahead
from cpg_ros.scheduling.sources import RobotSource, SignalSource
from cpg_ros.scheduling.ticker import REFRESH_NS, Ticker
from fakes import HeldWorker, Log

LIB = load_library()
PERIOD_NS = 5_000_000


class Clock:
    """A tick clock the test moves (``now().nanoseconds``)."""

    def __init__(self):
        self.nanoseconds = 0

    def now(self):
        return self


def controller(tmp_path, robot=False):
    """A controller over the 4-leg gaits, walk computed, the others held back by the
    worker until released; the engine attached (walk), with its lookahead."""
    jobs, designed = gait_jobs(LIB, 4)
    worker = HeldWorker()
    supply = CycleSupply(first(jobs, 'walk'), CycleCache(tmp_path), worker=worker)
    log = Log()
    changes = []
    gc = GaitController(supply, LIB, 4, designed, 'walk', 60.0, Deferred(log),
                        changed=lambda: changes.append(gc.target))
    gait, why = gc.start_gait()
    assert (gait, why) == ('walk', '')
    gaits = {n: g for n, (g, _) in supply.ready.items()}
    cycles = {n: c for n, (_, c) in supply.ready.items()}
    if robot:
        source = RobotSource(Locomotion(load_profile('unitree_go2'), 'walk', 2.0,
                                        gaits=gaits, cycles=cycles))
    else:
        source = SignalSource(PatternGenerator(gaits, cycles, 'walk', stride_frequency=2.0),
                              SetpointMap(4))
    la = Lookahead(source, PERIOD_NS)
    gc.attach(source, la.rewind)
    return gc, worker, log, changes, la


def test_the_target_is_the_gait_asked_for_until_the_engine_plays(tmp_path):
    gc, *_ = controller(tmp_path)
    gc.detach()
    gc.asked = 'trot'
    assert gc.running is None and gc.target == 'trot'


def test_a_ready_gait_is_switched_to_at_once(tmp_path):
    gc, worker, log, changes, _ = controller(tmp_path)
    worker.release('trot')
    gc.poll()
    assert gc.request('trot') == 'walk -> trot'
    assert gc.running == gc.target == 'trot' and gc.source.generator.switching
    assert changes == ['trot'] and ('info', 'gait walk -> trot') in log.lines
    assert gc.request('trot') == 'already trot'


def test_a_gait_not_ready_is_waited_for_then_switched_to(tmp_path):
    gc, worker, log, changes, _ = controller(tmp_path)
    answer = gc.request('pace')
    assert answer == 'walk -> pace: waiting for its limit cycle (queued); walk until then'
    assert gc.running == 'walk' and gc.pending == gc.target == 'pace'
    assert worker.order[0] == 'pace'            # computed next
    worker.release('pace')
    gc.poll()
    assert gc.running == gc.target == 'pace' and gc.pending is None


def test_a_gait_that_fails_while_waited_for_is_dropped(tmp_path):
    gc, worker, log, changes, _ = controller(tmp_path)
    worker.jobs['pace'] = (worker.jobs['pace'][0], '/nonexistent\0dir')
    gc.request('pace')
    worker.release('pace')                      # fails: the cache cannot be opened
    gc.poll()
    assert gc.pending is None and gc.target == 'walk' and 'pace' in gc.unavailable
    assert gc.refusal('pace').startswith("gait 'pace' cannot run")
    assert changes[-1] == 'walk' and log.lines[-1][0] == 'error'


@pytest.mark.parametrize('robot', [False, True])
def test_a_divergence_switches_the_whole_engine_to_the_stand(tmp_path, robot):
    gc, worker, log, changes, la = controller(tmp_path, robot)
    worker.release('trot')
    gc.poll()
    gc.request('trot')
    la.sample(PERIOD_NS)
    gc.source.generator.z[:] = np.inf
    la.sample(20 * PERIOD_NS)                     # the engine computes on, and resets
    assert gc.check_divergence()
    assert gc.running == gc.target == STAND and changes[-1] == STAND
    if robot:       # the shaping and the leg phases follow the network into the stand
        loco = gc.source.locomotion
        assert loco.output.gait == STAND and loco.phases.gait == STAND
    assert not gc.check_divergence()              # once


def ticker(tmp_path, robot=False):
    gc, worker, log, changes, la = controller(tmp_path, robot)
    sent, refreshed = [], []
    clock = Clock()
    t = Ticker(clock, la, lambda *a: sent.append(a), gc, refreshed.append, gc.say,
               robot=robot)
    la.anchor(0)
    return t, clock, sent, refreshed


def test_each_tick_publishes_its_own_sample_and_counts_late_ones(tmp_path):
    t, clock, sent, refreshed = ticker(tmp_path)
    for k in range(1, 6):
        clock.nanoseconds = k * PERIOD_NS
        t.tick()
    clock.nanoseconds = 8 * PERIOD_NS            # two periods skipped
    t.tick()
    stamps = [s[2] for s in sent]
    assert stamps == [k * PERIOD_NS for k in (1, 2, 3, 4, 5, 8)]
    assert t.counters.ticks == 6 and t.counters.late == 1
    # at the first batch, then at a new batch at most every 25 ms
    assert refreshed[0] == PERIOD_NS and np.all(np.diff(refreshed) >= REFRESH_NS)
    clock.nanoseconds = 2 * PERIOD_NS             # the clock jumped back
    t.tick()
    assert t.counters.clock_resets == 1


def test_the_tick_takes_the_robot_row_and_counts_limited_samples(tmp_path):
    t, clock, sent, _ = ticker(tmp_path, robot=True)
    for k in range(1, 4):
        clock.nanoseconds = k * PERIOD_NS
        t.tick()
    pos, vel, stamp, extra = sent[-1]
    assert len(pos) == len(vel) == 12 and len(extra) == 2 * 4 + 12 + 1
    assert t.counters.limited == sum(1 for s in sent if s[3][-1])
