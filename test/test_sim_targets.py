"""The leg controller's targets (cpg_ros.sim.targets), without ROS or physics."""

import math

import numpy as np

from cpg_ros.sim.targets import REASONS, JointTargets, TrajectoryTargets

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


def test_a_trajectory_is_followed_between_its_points_as_a_cubic():
    """Points of q(t) = sin t (positions and velocities) every 0.1 s: between them the
    targets are within the cubic Hermite error of sin t, and so are the velocities; from
    the target in force at arrival to the first point; the last point held after the end."""
    t = TrajectoryTargets(NAMES, STANCE)
    times = np.arange(1, 11) * 0.1
    pos = [[math.sin(s)] for s in times]
    vel = [[math.cos(s)] for s in times]
    assert t.accept_trajectory(['a_thigh'], 2.0, times, pos, vel, now=2.0)
    for s in np.linspace(0.1, 0.99, 37):
        q, qd = t.current(2.0 + s)
        assert abs(q[1] - math.sin(s)) < 1e-5 and abs(qd[1] - math.cos(s)) < 5e-4
        assert q[0] == STANCE[0]                      # the others hold
    q, _ = t.current(2.05)                          # on the way from the stance's 0.9
    assert min(STANCE[1], math.sin(0.1)) <= q[1] <= max(STANCE[1], math.sin(0.1))
    q, qd = t.current(5.0)
    assert q[1] == math.sin(1.0) and qd[1] == 0.0


def test_a_bad_trajectory_is_dropped_and_counted():
    t = TrajectoryTargets(NAMES, STANCE)
    ok = ([0.1, 0.2], [[0.0], [0.1]], [[0.0], [0.0]])
    assert not t.accept_trajectory(['knee'], 0.0, *ok, now=0.0)
    assert not t.accept_trajectory(['a_hip'], 0.0, [0.2, 0.1], *ok[1:], now=0.0)
    assert not t.accept_trajectory(['a_hip'], 0.0, ok[0], [[0.0], [math.nan]], ok[2], 0.0)
    assert not t.accept_trajectory(['a_hip'], 0.0, ok[0], [[0.0]], ok[2], now=0.0)
    assert t.dropped['unknown_names'] == 1 and t.dropped['non_finite'] == 2
    assert t.dropped['length_mismatch'] == 1 and t.accepted == 0
