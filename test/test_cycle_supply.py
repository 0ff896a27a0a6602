"""Limit cycles behind the first: the worker process, the supply's order and cache, and
the gaits designed for leg counts without stored sets (no ROS)."""

import os
import threading
import time

import numpy as np

from cpg_ros.cycles import gait_design
from cpg_ros.cycles.cycle_cache import CycleCache
from cpg_ros.cycles.cycle_supply import CycleJob, CycleSupply, first, gait_jobs
from cpg_ros.rhythm.limit_cycle import pattern_error
from cpg_ros.cycles.worker import Worker
from cpg_ros.model.gaits import load_library, parse_library
from cpg_ros.model.symmetry import circular_distance
from fakes import HeldWorker

LIB = load_library()


def answers(worker, count, timeout=120.0):
    """Wait (by the notify events, generous time-out) for ``count`` answers."""
    got = []
    end = time.monotonic() + timeout
    while len(got) < count and time.monotonic() < end:
        got += worker.results()
        time.sleep(0.01)
    return got


def test_the_worker_runs_calls_in_a_child_process_in_queue_order():
    woke = threading.Event()
    w = Worker(notify=woke.set)
    try:
        w.submit('a', 'os:getpid')
        w.submit('b', 'os:getcwd')
        w.submit('c', 'cpg_ros.cycles.worker:resolve', 'no_such_module_x:f')
        w.prioritize('c')     # queued behind the running one: now next
        got = answers(w, 3)
        assert woke.is_set()
        assert [k for k, _, _ in got] == ['a', 'c', 'b']
        (_, ok_a, pid), (_, ok_c, why), _ = got
        assert ok_a and pid != os.getpid()
        assert not ok_c and 'no_such_module_x' in why
    finally:
        w.close()


def test_the_worker_imports_this_package_whatever_the_working_directory(tmp_path):
    import cpg_ros
    fake = tmp_path / 'cpg_ros'          # a cpg_ros in the working directory is not taken
    fake.mkdir()
    (fake / '__init__.py').write_text('raise ImportError("the wrong cpg_ros")\n')
    old = os.getcwd()
    os.chdir(tmp_path)
    w = Worker()
    try:
        w.submit('where', 'os.path:dirname', cpg_ros.__file__)
        w.submit('imp', 'cpg_ros.cycles.worker:resolve', 'cpg_ros:__file__')
        got = dict((k, (ok, v)) for k, ok, v in answers(w, 2))
        assert got['imp'] == (True, cpg_ros.__file__)
    finally:
        os.chdir(old)
        w.close()


def test_close_ends_a_job_in_the_middle():
    w = Worker()
    w.submit('sleep', 'time:sleep', 600)
    deadline = time.monotonic() + 60
    while w._proc is None or w.busy != 'sleep':
        assert time.monotonic() < deadline
        time.sleep(0.01)
    proc = w._proc
    w.close()
    assert proc.poll() is not None        # ended, not left to sleep for 10 minutes


def four_legged(names):
    return [CycleJob(LIB.get(4, n)) for n in names]


def test_the_first_is_computed_here_the_rest_behind_it_then_all_from_the_cache(tmp_path):
    jobs = first(four_legged(['pronk', 'pace', 'walk', 'trot']), 'walk')
    assert [j.name for j in jobs] == ['walk', 'pronk', 'pace', 'trot']
    cache = CycleCache(tmp_path)
    s = CycleSupply(jobs, cache)
    try:
        s.start()
        assert s.sources['walk'] == 'computed here' and s.startable() == 'walk'
        assert not s.done
        end = time.monotonic() + 120
        seen = []
        while not s.done and time.monotonic() < end:
            seen += s.poll()
            time.sleep(0.02)
        assert seen[0] == 'walk' and sorted(seen[1:]) == ['pace', 'pronk', 'trot']
        assert {s.sources[n] for n in seen[1:]} == {'worker'}
        for name in ('walk', 'pronk', 'pace', 'trot'):
            gait, cycle = s.ready[name]
            assert pattern_error(cycle, gait.pattern) < 1e-3
        assert s.worker.closed and s.worker._proc.poll() is not None   # done: it ended
    finally:
        s.close()
    again = CycleSupply(first(four_legged(['pronk', 'pace', 'walk', 'trot']), 'walk'),
                        CycleCache(tmp_path))
    again.start()
    assert again.done and set(again.sources.values()) == {'cache'}
    assert again.worker._proc is None      # no process started for nothing
    assert np.array_equal(again.ready['trot'][1].states, s.ready['trot'][1].states)


def test_a_failed_first_gait_starts_the_next_ready_one(tmp_path):
    lib = parse_library({'legs': {4: {
        'dead': {'pattern': 'walk+', 'c': 0.40, 'alpha': -0.01, 'beta': 0.0102,
                 'gamma': -0.025, 'delta': 0.02},
        'trot': {k: v for k, v in LIB.get(4, 'trot').as_dict().items()
                 if k not in ('source', 'note')}}}})
    held = HeldWorker()
    jobs, designed = gait_jobs(lib, 4)
    assert not designed
    s = CycleSupply(jobs, CycleCache(tmp_path), worker=held)
    s.start()        # 'dead' is quick: computed here, and fails
    assert 'dead' in s.failed and s.startable() is None and held.order == ['trot']
    held.release('trot')
    assert s.poll() == ['dead', 'trot'] and s.startable() == 'trot'


def test_designed_gaits_for_a_leg_count_without_stored_ones():
    jobs, designed = gait_jobs(LIB, 14)
    assert designed
    assert [j.name for j in jobs] == ['wave_1', 'wave_2', 'wave_3', 'wave_4', 'wave_5',
                                      'wave_6', 'pronk', 'pace']
    assert [j.name for j in gait_jobs(LIB, 200)[0]][-3:] == ['wave_9', 'pronk', 'pace']
    assert gait_design.command(14, 'wave_3') == 'cpg design --legs 14 --gait wave_3 --seed 0 ' \
        '--write'


def test_a_designed_gait_reaches_its_pattern_and_is_cached(tmp_path):
    """14 legs, pronk: the cpg design search and its seeded verification, then the limit
    cycle, which has eq. (12)'s phases; both cached, so a second run designs nothing."""
    job = next(j for j in gait_jobs(LIB, 14)[0] if j.name == 'pronk')
    cache = CycleCache(tmp_path)
    assert job.cached(cache) is None
    gait, cycle = job.run(cache)
    assert gait.legs == 14 and gait.source.startswith('cpg design --legs 14 --gait pronk')
    assert np.max(circular_distance(cycle.phases, gait.pattern.phases)) < 0.01
    again = job.cached(CycleCache(tmp_path))
    assert again is not None and again[0] == gait
    assert np.array_equal(again[1].states, cycle.states)
