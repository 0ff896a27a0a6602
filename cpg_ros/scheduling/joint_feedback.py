"""The node's joint-state feedback, free of ROS: how the joints follow what it sent.

``SentSamples`` keeps the last samples the node sent (their times on the tick clock, the
positions and velocities sent, the path's positions, the legs' stance flags) in a fixed
ring: the tick records one in O(1), without allocating. ``JointFeedback`` takes each
measured joint state (the ROS adapter, ``ros/body_inputs.py``, matched its joints by name
and dropped the non-finite), finds the sample in force at the measurement's time and
keeps both; every ``BATCH`` measurements go together to a
``body.tracking_estimator.TrackingEstimator`` (the subscription's callback copies two
rows, and every ``BATCH``-th runs the estimator once for all of them: one at a time it
cost about 0.9 ms a message, a fifth of a core at cpg_sim's 200 Hz): the legs' tracking
error against the path, and each joint's damping. With the adaptation on, the estimate goes
to the engine's compensation (``Locomotion.set_joint_damping``: it takes effect from the
next batch computed, reached at the compensation's rate, so no rewind is needed). A stream
older than ``timeout`` seconds (no message, or only stale ones) adapts nothing, and says
so.
"""

import numpy as np

from cpg_ros.body.leg_dynamics import leg_inertia
from cpg_ros.body.tracking_estimator import TrackingEstimator

RING = 256        # samples sent kept (at 1 kHz, a quarter of a second)
BATCH = 8         # measurements the estimator takes at once (40 ms at 200 Hz)
SLACK_NS = 100_000    # a stamp's error through the clock offset (its read: < 20 us)


class SentSamples:
    """The last ``size`` samples sent for ``joints`` joints of ``legs`` legs."""

    def __init__(self, joints, legs, size=RING):
        self.size, self.legs, self.joints = int(size), int(legs), int(joints)
        self.t = np.full(self.size, np.iinfo(np.int64).min, dtype=np.int64)
        self.q = np.zeros((self.size, joints))
        self.qd = np.zeros((self.size, joints))
        self.path = np.zeros((self.size, joints))
        self.stance = np.zeros((self.size, legs), dtype=bool)
        self.next = 0

    def record(self, pos, vel, t_ns, extra):
        """One tick's sample: the positions and velocities sent (``array('d')`` rows), its
        time (ns) and the robot source's extra row (phase and stance flag per leg, then the
        path's positions)."""
        i = self.next
        e = np.frombuffer(extra, dtype=float)
        self.t[i] = t_ns
        self.q[i] = pos
        self.qd[i] = vel
        self.path[i] = e[2 * self.legs:2 * self.legs + self.joints]
        self.stance[i] = e[1:2 * self.legs:2]
        self.next = (i + 1) % self.size

    def find(self, t_ns):
        """The index of the latest sample sent at or before ``t_ns`` (``SLACK_NS`` later
        included: a stamp brought back through the clock offset may differ by the offset's
        read), or None (none yet, or all later, or older than the ring)."""
        order = (np.arange(self.size) + self.next) % self.size       # oldest first
        times = self.t[order]
        k = int(np.searchsorted(times, t_ns + SLACK_NS, side='right')) - 1
        if k < 0 or times[k] == np.iinfo(np.int64).min:
            return None
        return int(order[k])


class JointFeedback:
    """For the engine ``locomotion`` (a ``body.locomotion.Locomotion``): the samples sent,
    the estimator (of its compensation's joints, or of the profile's controller without
    one), ``adapt`` (the estimate used by the compensation) and the stream's ``timeout``
    (s)."""

    def __init__(self, locomotion, adapt=True, timeout=0.1, ring=RING):
        self.locomotion = locomotion
        profile = locomotion.profile
        self.body = profile.body
        self.shape = (self.body.n_legs, self.body.n_joints)
        self.sent = SentSamples(self.shape[0] * self.shape[1], self.shape[0], ring)
        follow = locomotion.follow
        if follow is not None:
            self.estimator = TrackingEstimator.for_follow(follow)
            self.armature = follow.armature
        else:
            c = profile.controller
            self.estimator = TrackingEstimator(c.kp, c.kd, c.torque, 0.0, c.damping,
                                               c.friction_loss)
            self.armature = c.armature
        self.adapt = bool(adapt) and follow is not None
        self.timeout_ns = int(timeout * 1e9)
        self.last_ns = None          # tick-clock arrival of the last sample used
        self._last_meas = None       # its measurement time
        self.used = 0
        self.stale = 0               # measurements older than the timeout at arrival
        self.unmatched = 0           # no sample sent for their time
        j = self.shape[0] * self.shape[1]
        # the measurements waiting for the estimator, with the samples in force at them
        names = ('q_s', 'qd_s', 'path', 'q', 'qd', 'effort')
        self._buf = {k: np.zeros((BATCH, j)) for k in names}
        self._buf['stance'] = np.zeros((BATCH, self.shape[0]), dtype=bool)
        self._t = np.zeros(BATCH, dtype=np.int64)
        self._n = 0
        self._efforts = None         # whether the waiting ones carry efforts
        self._since = None           # the measurement time before the first waiting one

    @property
    def timeout(self):
        return self.timeout_ns * 1e-9

    @timeout.setter
    def timeout(self, seconds):
        self.timeout_ns = int(float(seconds) * 1e9)

    def record(self, pos, vel, t_ns, extra):
        """The tick's hook (after publishing a sample: its arguments)."""
        self.sent.record(pos, vel, t_ns, extra)

    def fresh(self, now_ns):
        return self.last_ns is not None and now_ns - self.last_ns <= self.timeout_ns

    def set_adapt(self, on):
        """Adaptation on or off (off: the compensation goes back to the told damping)."""
        self.adapt = bool(on) and self.locomotion.follow is not None
        if not self.adapt:
            self.locomotion.set_joint_damping(None)

    def measure(self, t_ns, now_ns, q, qd, effort=None):
        """A joint state measured at ``t_ns`` (the tick clock's ns; it arrived at
        ``now_ns``): positions and velocities (joints,) in the profile's order, finite;
        ``effort``: the measured torques, or None. True if it was used."""
        if now_ns - t_ns > self.timeout_ns:
            self.stale += 1
            return False
        i = self.sent.find(t_ns)
        if i is None:
            self.unmatched += 1
            return False
        prev = self._last_meas
        if prev is not None and t_ns <= prev:
            return False                 # a repeat, or out of order
        efforts = effort is not None
        if self._n and (t_ns - prev > self.timeout_ns or efforts != self._efforts):
            self.flush()
        if self._n == 0:
            # after a gap the last measurement is too old to difference against
            self._since = None if prev is None or t_ns - prev > self.timeout_ns else prev
            self._efforts = efforts
        self._last_meas = t_ns
        b, k, s = self._buf, self._n, self.sent
        b['q_s'][k], b['qd_s'][k], b['path'][k] = s.q[i], s.qd[i], s.path[i]
        b['stance'][k] = s.stance[i]
        b['q'][k], b['qd'][k] = q, qd
        self._t[k] = t_ns
        if efforts:
            b['effort'][k] = effort
        self._n = k + 1
        self.last_ns = now_ns
        if self._n == BATCH:
            self.flush()
        return True

    def flush(self):
        """Give the waiting measurements to the estimator (and its estimate to the
        compensation, with the adaptation on)."""
        n = self._n
        if not n:
            return
        self._n = 0
        b, t = self._buf, self._t
        start, since = 0, self._since
        if since is None:                # the first after a gap: a start, nothing to
            self._update(b, 0, 1, 0.0)   # difference against
            start, since = 1, int(t[0])
        if n > start:                    # their mean interval (the stream's jitter aside)
            self._update(b, start, n, (int(t[n - 1]) - since) * 1e-9 / (n - start))
        self.used += n
        if self.adapt:
            self.locomotion.set_joint_damping(self.estimator.damping)

    def _update(self, b, a, z, dt):
        shape = (z - a,) + self.shape
        q = b['q'][a:z].reshape(shape)
        self.estimator.update(b['q_s'][a:z].reshape(shape), b['qd_s'][a:z].reshape(shape),
                              q, b['qd'][a:z].reshape(shape), dt, swing=~b['stance'][a:z],
                              q_ref=b['path'][a:z].reshape(shape),
                              effort=b['effort'][a:z].reshape(shape) if self._efforts
                              else None, mass=leg_inertia(self.body, q, self.armature))

    def status(self, now_ns):
        """Key-value pairs for the node's diagnostics."""
        if self.last_ns is None:
            stream = 'none received'
        elif self.fresh(now_ns):
            stream = 'fresh'
        else:
            stream = f'stale ({(now_ns - self.last_ns) * 1e-9:.2f} s since the last)'
        follow = self.locomotion.follow
        if follow is None:
            adapt = 'off (no compensation)'
        elif not self.adapt:
            adapt = 'off'
        else:
            adapt = 'on' if self.fresh(now_ns) else 'paused: no fresh joint_states'
        out = {'joint_states': stream, 'joint_adaptation': adapt,
               'joint_states_used': str(self.used),
               'joint_states_stale': str(self.stale),
               'joint_states_unmatched': str(self.unmatched)}
        rms = self.estimator.leg_rms()
        for name, value in zip(self.body.leg_names(), rms):
            out[f'tracking_rms_{name}'] = f'{value:.4f}' if self.used else 'n/a'
        if follow is not None:
            out['joint_damping'] = _per_chain(follow.damping)
            out['joint_damping_estimate'] = _per_chain(self.estimator.damping)
        return out


def _per_chain(values):
    """(legs, joints) -> 'a / b / c N m s/rad': the mean over the legs per chain joint."""
    return ' / '.join(f'{x:.3f}' for x in np.mean(values, axis=0)) + ' N m s/rad'
