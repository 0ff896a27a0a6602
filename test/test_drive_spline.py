"""The trajectory points for a drive that follows a spline (body/drive_spline.py): the PD
torque of the setpoints wherever the spline is evaluated, continuous from one trajectory
to the next, and the Go2 trotting through them as far as through the setpoints."""

import numpy as np
import pytest

from cpg_ros.body.drive_spline import DriveSpline, hermite
from cpg_ros.body.locomotion import Locomotion
from cpg_ros.body.robot_profile import load_profile
from cpg_ros.sim.targets import TrajectoryTargets
from cpg_ros.sim.world import World, stand

TAU = 0.02            # kd / kp of the Go2's drives (kp 100, kd 2)
TICK = 1_000_000      # ns


def test_hermite_passes_its_points_and_holds_outside():
    t = np.array([0.0, 0.01, 0.02])
    q = np.array([[0.0], [1.0], [1.5]])
    v = np.array([[0.0], [100.0], [0.0]])
    for k in range(3):
        p, d = hermite(t[k] + (1e-12 if k < 2 else 0.0), t, q, v)
        assert p[0] == pytest.approx(q[k, 0], abs=1e-6)
    p, d = hermite(0.005, t, q, v)
    # the cubic between (0, 0, 0) and (0.01, 1, 100): 0.5 - 0.25 at the middle
    assert p[0] == pytest.approx(0.5 - 0.125 * 0.01 * 100.0, abs=1e-12)
    assert hermite(-1.0, t, q, v)[0][0] == 0.0
    p, d = hermite(1.0, t, q, v)
    assert (p[0], d[0]) == (1.5, 0.0)


def _stream(n, f):
    """Setpoints at ticks 1..n: a smooth path q = sin(2 pi f t) with qd = q'."""
    t = np.arange(1, n + 1) * 1e-3
    w = 2 * np.pi * f
    return t, np.sin(w * t)[:, None], (w * np.cos(w * t))[:, None]


def test_on_a_smooth_path_the_points_are_the_setpoints():
    t, q, qd = _stream(100, 2.0)
    spline = DriveSpline([TAU])
    times, P, V = spline.points(0, (t * 1e9).astype(np.int64), q, qd, every=10)
    assert list(times) == [10 * TICK * k for k in range(1, 11)]
    # P + tau P' = q + tau q' is solved by P = q: only the start (P = q there) matters
    assert np.max(np.abs(P - q[9::10])) < 2e-4
    assert np.max(np.abs(V - qd[9::10])) < 2e-2


def test_a_step_of_the_setpoint_keeps_its_torque_between_the_points():
    """A feedforward offset that steps by 0.1 rad between two points, velocities zero: a
    spline through the setpoints themselves swings its slope to 15 rad/s off them halfway;
    the drive spline gives kp (P - q) + kd P' = kp u everywhere, u = q* + tau qd*."""
    n = 100
    q = np.zeros((n, 1))
    q[44:] = 0.1
    qd = np.zeros((n, 1))
    times = np.arange(1, n + 1) * TICK
    spline = DriveSpline([TAU])
    tp, P, V = spline.points(0, times, q, qd, every=10)
    ts = np.concatenate([[0.0], tp * 1e-9])
    P, V = np.vstack([[0.0], P]), np.vstack([[0.0], V])
    worst = worst_plain = 0.0
    for t_ms in np.arange(1.0, 100.0, 0.5):
        t = t_ms * 1e-3
        u = q[min(int(np.ceil(t_ms)) - 1, n - 1), 0]       # the setpoint held over its tick
        p, d = hermite(t, ts, P, V)
        ps, ds = hermite(t, ts, np.vstack([[0.0], q[9::10]]), np.vstack([[0.0], qd[9::10]]))
        if abs(t_ms - 44.5) > 6.0:        # away from the step (a low pass of tau there)
            worst = max(worst, abs(p[0] + TAU * d[0] - u))
        worst_plain = max(worst_plain, abs(ps[0] + TAU * ds[0] - u))
    assert worst < 0.1 * 0.1 * np.exp(-5.0 / 20.0) + 0.01
    assert worst_plain > 0.25          # the plain spline: more than twice the step


def test_the_next_trajectory_goes_on_from_the_last_one():
    """A trajectory sent 20 ms after the last goes on from where the last one's spline is:
    its first point (21 ms) where the last one's spline is at 21 ms, although the setpoints
    stepped by 0.1 rad at 45 ms and the low pass lags them; a spline started afresh from
    the setpoints would jump."""
    t, q, qd = _stream(300, 2.0)
    q = q + np.where(t > 0.015, 0.1, 0.0)[:, None]
    ns = (t * 1e9).astype(np.int64)
    spline = DriveSpline([TAU])
    spline.points(0, ns[:100], q[:100], qd[:100], every=10)
    last = spline.last
    was, _ = hermite(0.021, last[0] * 1e-9, last[1], last[2])
    _, P2, _ = spline.points(20 * TICK, ns[20:120], q[20:120], qd[20:120], every=1)
    _, fresh, _ = DriveSpline([TAU]).points(20 * TICK, ns[20:120], q[20:120], qd[20:120])
    assert abs(P2[0, 0] - was[0]) < 2e-3
    assert abs(fresh[0, 0] - was[0]) > 0.02


def test_bad_leads_are_refused():
    for lead in ([-0.1], [np.nan]):
        with pytest.raises(ValueError, match='kd / kp'):
            DriveSpline(lead)


def _trot_distance(profile, feed):
    """The Go2 trotting 4 s at 2 strides/s (compensated, damping 2, kp 100 kd 2, 2 ms
    physics), its joints driven by ``feed(world, Q, QD, k)`` -> (q, qd) at step k."""
    world = World(profile, kp='profile', kd='profile')
    shape = profile.controller.kp.shape
    loco = Locomotion(profile, 'trot', 2.0, start='cycle',
                      gains=(world.kp.reshape(shape), world.kd.reshape(shape)))
    assert loco.compensated
    pose = loco.output.stance_pose()
    world.reset(pose)
    stand(world, pose, 0.3)
    steps = int(4.0 / world.dt)
    Q, QD = [], []
    for _ in range(0, steps + 100, 10):
        q, qd = loco.run(world.dt, 10).targets.commanded()
        Q.append(q)
        QD.append(qd)
    Q, QD = np.concatenate(Q), np.concatenate(QD)
    x0 = world.base()[0][0]
    for k in range(steps):
        world.step(*feed(world, Q, QD, k))
    return world.base()[0][0] - x0


def test_the_go2_trots_through_the_drive_spline_as_through_the_setpoints():
    """The joint_trajectory path offline: a trajectory every 20 ms of 10 points 10 ms apart
    (the node's defaults), interpolated as joint_trajectory_controller does and evaluated
    between its points (1 ms off them): the drive spline's points make the distance the
    setpoints make sent every step; the setpoints themselves as points fall short."""
    go2 = load_profile('unitree_go2')
    names = go2.body.joint_names()
    lead = (go2.controller.kd / go2.controller.kp).reshape(-1)
    dt = 0.002

    def through(points):
        targets = TrajectoryTargets(names, go2.body.stance_pose().reshape(-1))
        spline = DriveSpline(lead)

        def feed(world, Q, QD, k):
            if k % 10 == 0:       # every 20 ms: ticks k+1 .. k+50 ahead, every 5th a point
                ticks = np.arange(k, k + 50)
                times = ((k + 1 + np.arange(50)) * dt * 1e9).astype(np.int64)
                start = int(round(k * dt * 1e9))
                if points == 'spline':
                    tp, P, V = spline.points(start, times, Q[ticks], QD[ticks], every=5)
                else:
                    tp, P, V = times[4::5], Q[ticks][4::5], QD[ticks][4::5]
                targets.accept_trajectory(names, k * dt, (tp - start) * 1e-9, P, V, k * dt)
            return targets.current((k + 0.5) * dt)
        return feed

    direct = _trot_distance(go2, lambda world, Q, QD, k: (Q[k], QD[k]))
    spline = _trot_distance(go2, through('spline'))
    plain = _trot_distance(go2, through('setpoints'))
    assert direct > 1.5                  # about 0.5 m/s over 4 s less the start
    assert spline > 0.97 * direct
    assert plain < 0.9 * direct
