"""Trajectory points for a joint drive that follows a spline: the same torque as the setpoints.

``joint_trajectory_controller`` interpolates between the points it is sent with cubic
Hermite splines (positions and velocities at each point, ``hermite``) and hands the
spline's position q_s(t) and velocity q_s'(t) to the drive's PD,

    tau = kp (q_s - q) + kd (q_s' - q').

The setpoints of ``~/joint_setpoints`` (q*, qd*) ask for kp (q* - q) + kd (qd* - q'). On a
plain foot path q* is smooth and qd* = q*', and points sampled from it interpolate well.
The joint compensation (``joint_follow``) makes q* the path plus a feedforward offset
that changes in a few milliseconds at every touch-down and lift-off while qd* stays the
path's velocity: between two points the spline then leaves q* and its slope is far from
qd* (on the Go2 trot an interpolation between 10 ms points evaluated off the points cost a
quarter of the speed the same setpoints made through JointState, and points every 2 ms
did no better).

``DriveSpline`` sends instead the positions P with P + tau P' = u, u = q* + tau qd*,
tau = kd / kp, and velocities V = P' = (u - P) / tau: then kp (P - q) + kd (P' - q') =
kp (q* - q) + kd (qd* - q') at every instant, wherever the controller evaluates its spline,
and P is u through a first-order low pass of time constant tau (its lag is what the
velocity term makes up). On a smooth path with qd* = q*' this gives P = q*: the points are
the setpoints. P is integrated over the setpoints of every tick (the preview's) and starts
from the last points sent, evaluated at the new start, so that the controller's spline
stays continuous from one trajectory to the next.
"""

import numpy as np


def hermite(t, times, q, qd):
    """The cubic Hermite spline through points at ``times`` (k,) with positions ``q`` and
    velocities ``qd`` (k, j), at ``t``: (position, velocity) (j,); before the first point
    the first, after the last the last point held still."""
    k = int(np.searchsorted(times, t, side='right')) - 1
    if k < 0:
        return q[0].copy(), np.zeros_like(q[0])
    if k >= len(times) - 1:
        return q[-1].copy(), np.zeros_like(q[-1])
    h = times[k + 1] - times[k]
    s = (t - times[k]) / h
    s2, s3 = s * s, s * s * s
    h00, h10, h01, h11 = 2 * s3 - 3 * s2 + 1, s3 - 2 * s2 + s, 3 * s2 - 2 * s3, s3 - s2
    pos = h00 * q[k] + h10 * h * qd[k] + h01 * q[k + 1] + h11 * h * qd[k + 1]
    d00, d10, d01, d11 = 6 * s2 - 6 * s, 3 * s2 - 4 * s + 1, 6 * s - 6 * s2, 3 * s2 - 2 * s
    vel = (d00 * q[k] + d01 * q[k + 1]) / h + d10 * qd[k] + d11 * qd[k + 1]
    return pos, vel


class DriveSpline:
    """The points of a stream of trajectories for drives with ``lead`` = kd / kp (s, one per
    joint; 0: a drive without damping, sent the setpoints as they are)."""

    def __init__(self, lead):
        self.lead = np.asarray(lead, dtype=float).reshape(-1)
        if np.any(~np.isfinite(self.lead)) or np.any(self.lead < 0.0):
            raise ValueError(f'lead: kd / kp must be finite and >= 0, got {self.lead}')
        self.last = None          # (times ns (k,), P, V) of the points sent last

    def reset(self):
        self.last = None

    def points(self, start_ns, times_ns, q, qd, every=1):
        """The points (times ns, P, V) of a trajectory starting at ``start_ns`` for the
        setpoints ``q``, ``qd`` (n, j) at ``times_ns`` (n,), evenly spaced after the start:
        every ``every``-th of them (the last included), and remembered."""
        times_ns = np.asarray(times_ns, dtype=np.int64)
        q, qd = np.asarray(q, dtype=float), np.asarray(qd, dtype=float)
        tau = self.lead
        u = q + tau * qd
        h = (times_ns[-1] - start_ns) * 1e-9 / len(times_ns)
        if self.last is None:         # the first: the setpoints a tick before the first
            p0, v0 = q[0] - h * qd[0], qd[0]
        else:
            t, p, v = self.last
            p0, v0 = hermite(0.0, (t - start_ns) * 1e-9, p, v)
        # u linear between the ticks (the first interval's slope the second's): then each
        # tick's P is the exact solution, P_i = a P_i-1 + (1 - a) u_i + (a h - tau (1 - a)) m_i
        slope = np.diff(u, axis=0, prepend=(2.0 * u[0] - u[1])[None] if len(u) > 1
                        else u[:1]) / h
        moving = tau > 0.0
        a = np.exp(-h / np.where(moving, tau, 1.0))
        c = np.where(moving, a * h - tau * (1.0 - a), 0.0)
        a = np.where(moving, a, 0.0)              # no damping: P = u
        x = (1.0 - a) * u + c * slope
        P = np.empty_like(u)
        p = p0
        for k in range(len(u)):                   # (scipy.signal would cost 1.7 s to import)
            p = P[k] = a * p + x[k]
        V = np.where(tau > 0.0, (u - P) / np.where(tau > 0.0, tau, 1.0), qd)
        pick = slice(every - 1, None, every)
        out = (times_ns[pick], P[pick], V[pick])
        # what the controller follows: from where it was at the start to the points
        self.last = (np.concatenate([[start_ns], out[0]]), np.vstack([p0, out[1]]),
                     np.vstack([v0, out[2]]))
        return out
