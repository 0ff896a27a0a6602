"""cpg_monitor's input checking (cpg_ros.analysis.joint_stream), without ROS."""

import math

import numpy as np
import pytest

from cpg_ros.analysis import joint_stream
from cpg_ros.analysis.joint_stream import JointStream
from cpg_ros.model.symmetry import circular_distance

LEGS = ['left_hind', 'right_hind', 'left_fore', 'right_fore']
TROT = np.array([0.0, 0.5, 0.5, 0.0])    # Table 1


def sample(t, phases=TROT, freq=2.5, legs=LEGS):
    """Hip and knee names and positions of a sinusoidal gait at time t."""
    x = 0.3 * np.sin(2 * np.pi * (freq * t + phases))
    names, pos = [], []
    for leg, v in zip(legs, x):
        names += [f'{leg}_hip', f'{leg}_knee']
        pos += [float(v), float(-v)]
    return names, pos


def feed(stream, stamps, arrivals, **kw):
    for t, a in zip(stamps, arrivals):
        names, pos = sample(t, **kw)
        stream.add(names, pos, 0, 0, t, a)


def test_samples_are_timed_by_their_stamps_not_their_arrival():
    """Stamps at 200 Hz, arriving in bursts of 50 within a millisecond each (a stalled
    link): the estimate follows the stamps, the bursts are counted and handled. Timed by
    arrival, the stride would come out 4x too short or undefined."""
    s = JointStream('_hip')
    stamps = 100.0 + np.arange(1000) / 200.0
    arrivals = 5.0 + 0.25 * (np.arange(1000) // 50) + 1e-5 * (np.arange(1000) % 50)
    feed(s, stamps, arrivals)
    assert s.accepted == 1000 and s.counts['burst'] >= 1
    est = s.tracker.estimate()
    assert est.ok and est.frequency == pytest.approx(2.5, abs=1e-6)
    assert np.max(circular_distance(est.phases, TROT)) < 1e-3


def test_layout_from_the_first_message_and_legs_by_suffix():
    layouts = []
    s = JointStream('_hip', on_layout=layouts.append)
    names, pos = sample(0.0)
    assert s.add(names, pos, 8, 0, 0.0, 0.0)
    assert s.legs == LEGS and layouts == [LEGS]
    assert s.joint_names == [f'{leg}_hip' for leg in LEGS]


@pytest.mark.parametrize('change,reason', [
    (lambda n, p: (n, p[:-1], 0, 0), 'length_mismatch'),
    (lambda n, p: (n, p, 3, 0), 'length_mismatch'),
    (lambda n, p: (n, p, 0, 5), 'length_mismatch'),
    (lambda n, p: (n, [math.nan] + p[1:], 0, 0), 'non_finite'),
    (lambda n, p: (n, [2e6] + p[1:], 0, 0), 'non_finite'),
    (lambda n, p: (n[:-2] + [n[0]], p[:-1], 0, 0), 'duplicate_names'),
    (lambda n, p: ([x.replace('_hip', '_thigh') for x in n], p, 0, 0), 'missing_joints'),
    (lambda n, p: (n[2:], p[2:], 0, 0), 'missing_joints'),
    (lambda n, p: (n, None, 0, 0), 'unusable'),
])
def test_bad_samples_are_skipped_and_counted(change, reason):
    s = JointStream('_hip')
    feed(s, [0.0], [0.0])
    names, pos = sample(0.01)
    assert not s.add(*change(names, pos), 0.01, 0.01)
    assert s.counts[reason] == 1 and s.accepted == 1 and s.received == 2


def test_old_and_repeated_stamps_then_a_clock_reset():
    s = JointStream('_hip')
    feed(s, 50.0 + np.arange(100) / 100, np.arange(100) / 100)
    names, pos = sample(50.99)
    assert not s.add(names, pos, 0, 0, 50.99, 1.0)
    assert s.counts['duplicate_stamp'] == 1
    # the clock goes back 40 s and stays: BACKWARDS_RESET messages later it restarts
    back = 10.0 + np.arange(joint_stream.BACKWARDS_RESET) / 100
    feed(s, back, 2.0 + np.arange(back.size) / 100)
    assert s.counts['time_backwards'] == joint_stream.BACKWARDS_RESET - 1
    assert s.counts['time_reset'] == 1 and s.restarted
    assert len(s.tracker) == 1 and s.tracker.last_t == back[-1]


def test_non_finite_stamp_is_skipped():
    s = JointStream('_hip')
    names, pos = sample(0.0)
    assert not s.add(names, pos, 0, 0, math.inf, 0.0)
    assert s.counts['non_finite'] == 1


def test_reordered_joints_are_matched_by_name():
    s = JointStream('_hip')
    feed(s, [0.0], [0.0])
    names, pos = sample(0.01)
    perm = np.random.default_rng(1).permutation(len(names))
    assert s.add([names[i] for i in perm], [pos[i] for i in perm], 0, 0, 0.01, 0.01)
    assert s.counts['reordered'] == 1
    _, x = s.tracker.data()
    assert np.allclose(x[-1], [pos[0], pos[2], pos[4], pos[6]])


def test_a_new_set_of_legs_becomes_the_layout_after_a_run_of_it():
    layouts = []
    s = JointStream('_hip', on_layout=layouts.append)
    feed(s, [0.0], [0.0])
    six = ['left_hind', 'right_hind', 'left_middle', 'right_middle', 'left_fore',
           'right_fore']
    ph6 = np.zeros(6)
    n = joint_stream.LAYOUT_RESET
    feed(s, 1.0 + np.arange(n) / 100, 1.0 + np.arange(n) / 100, phases=ph6, legs=six)
    assert s.counts['layout_changed'] == n - 1 and s.resets == 1
    assert s.legs == six and layouts == [LEGS, six]
    assert s.tracker.legs == 6 and len(s.tracker) == 1


def test_staleness_by_arrival_time():
    s = JointStream('_hip')
    assert s.stale(0.0)
    feed(s, [0.0], [10.0])
    assert not s.stale(10.0 + joint_stream.STALE_S - 0.01)
    assert s.stale(10.0 + joint_stream.STALE_S + 0.01)


def test_random_garbage_never_raises():
    """Seeded fuzz: names of any type and length, positions of any kind; every message is
    counted as accepted or as exactly one reason."""
    rng = np.random.default_rng(7)
    s = JointStream('_hip')
    feed(s, [0.0], [0.0])
    pool = ['left_hind_hip', 'x_hip', '', None, 3, 'right_fore_knee', 'left_fore_hip']
    values = [0.1, math.nan, -math.inf, 1e300, 'a', None, 2]
    for k in range(3000):
        n = int(rng.integers(0, 9))
        names = [pool[int(i)] for i in rng.integers(0, len(pool), n)]
        pos = [values[int(i)] for i in rng.integers(0, len(values), int(rng.integers(0, 9)))]
        s.add(names, pos, int(rng.integers(0, 3)), 0, 1.0 + k * 1e-3, 1.0)
    skipped = sum(v for r, v in s.counts.items() if r not in joint_stream.HANDLED)
    assert s.received == 3001 and s.accepted + skipped == s.received
