"""The leg controller's targets (cpg_ros.sim.targets), without ROS or physics."""

import math

import numpy as np

from cpg_ros.sim.targets import REASONS, JointTargets

NAMES = ['a_hip', 'a_thigh', 'a_calf', 'b_hip', 'b_thigh', 'b_calf']
STANCE = np.array([0.0, 0.9, -1.8, 0.0, 0.9, -1.8])


def test_a_full_setpoint_in_another_order_is_matched_by_name():
    t = JointTargets(NAMES, STANCE, timeout=0.5)
    order = [3, 0, 5, 1, 4, 2]
    assert t.accept([NAMES[i] for i in order], [float(i) for i in order],
                    [10.0 + i for i in order], 1.0)
    q, qd = t.current(1.2)
    assert np.array_equal(q, np.arange(6.0)) and np.array_equal(qd, 10.0 + np.arange(6))


def test_a_partial_setpoint_moves_only_its_joints_and_no_velocity_is_zero():
    t = JointTargets(NAMES, STANCE)
    assert t.accept(['b_thigh'], [1.5], [], 0.0)
    q, qd = t.current(0.1)
    assert q[4] == 1.5 and np.array_equal(np.delete(q, 4), np.delete(STANCE, 4))
    assert np.all(qd == 0.0)


def test_the_stance_is_held_before_any_and_after_a_silence():
    t = JointTargets(NAMES, STANCE, timeout=0.5)
    assert t.holding(0.0) and np.array_equal(t.current(0.0)[0], STANCE)
    t.accept(NAMES, list(np.ones(6)), list(np.ones(6)), 1.0)
    assert not t.holding(1.4) and np.all(t.current(1.4)[0] == 1.0)
    assert t.holding(1.6)
    q, qd = t.current(1.6)
    assert np.array_equal(q, STANCE) and np.all(qd == 0.0)


def test_bad_setpoints_are_counted_and_change_nothing():
    t = JointTargets(NAMES, STANCE)
    t.accept(NAMES, list(np.ones(6)), [], 0.0)
    bad = [
        (NAMES + ['tail'], [0.0] * 7, [], 'unknown_names'),
        (NAMES, [0.0] * 5, [], 'length_mismatch'),
        (NAMES, [0.0] * 6, [0.0] * 3, 'length_mismatch'),
        ([], [], [], 'length_mismatch'),
        (NAMES, [math.nan] + [0.0] * 5, [], 'non_finite'),
        (NAMES, [0.0] * 6, [math.inf] * 6, 'non_finite'),
        (['a_hip', 'a_hip'], [0.0, 0.0], [], 'duplicate_names'),
        (NAMES, ['x'] * 6, [], 'unusable'),
        (None, None, None, 'unusable'),
    ]
    for names, pos, vel, reason in bad:
        assert not t.accept(names, pos, vel, 0.1), reason
    assert sum(t.dropped.values()) == len(bad)
    for reason in set(r for *_, r in bad):
        assert t.dropped[reason] >= 1
    assert set(t.dropped) <= set(REASONS)
    q, qd = t.current(0.2)
    assert np.all(q == 1.0) and np.all(qd == 0.0) and t.accepted == 1


def test_targets_are_clamped_to_the_joints_limits():
    t = JointTargets(NAMES, STANCE, lower=[-1.0] * 6, upper=[2.0] * 6, max_velocity=30.0)
    assert t.accept(NAMES, [5.0, -5.0, 1.0, 1e300, -1e300, 0.0],
                    [1e9, -1e9, 3.0, 0.0, 0.0, 0.0], 0.0)
    q, qd = t.current(0.0)
    assert q.tolist() == [2.0, -1.0, 1.0, 2.0, -1.0, 0.0]
    assert qd.tolist() == [30.0, -30.0, 3.0, 0.0, 0.0, 0.0]


def test_random_setpoints_never_put_a_non_finite_target():
    rng = np.random.default_rng(3)
    t = JointTargets(NAMES, STANCE, lower=[-3.0] * 6, upper=[3.0] * 6)
    pool = NAMES + ['x', '', 'a_hip']
    values = [0.1, -2.0, math.nan, math.inf, 1e300]
    for k in range(2000):
        n = int(rng.integers(0, 8))
        names = [pool[int(i)] for i in rng.integers(0, len(pool), n)]
        pos = [values[int(i)] for i in rng.integers(0, len(values), int(rng.integers(0, 8)))]
        vel = [values[int(i)] for i in rng.integers(0, len(values), int(rng.integers(0, 8)))]
        t.accept(names, pos, vel, 0.001 * k)
        q, qd = t.current(0.001 * k)
        assert np.all(np.abs(q) <= 3.0) and np.all(np.abs(qd) <= t.max_velocity)
    assert t.accepted + sum(t.dropped.values()) == 2000
