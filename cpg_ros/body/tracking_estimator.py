"""How the joints follow their targets, measured: each joint's damping and each leg's
tracking error, from the targets sent and the joint states measured after them.

Each joint obeys (``joint_follow``) tau = (M a)_j + b v + f sign(v) + (gravity, the trunk's
motion, a ground force). ``TrackingEstimator`` fits

    tau - (M a)_j - f sign(v) = b v + c

by exponentially weighted least squares per joint (tau: the measured effort, or the
controller's torque recomputed from the targets sent and the state measured before them;
a, v: the joint's acceleration and velocity over the step; c: what is left of gravity and
of the trunk's motion), both sides low-passed alike (``filter_time``). A sample counts only
while its leg swings (no ground force), ``settle`` seconds after a lift-off, with the joint
moving at ``min_speed`` rad/s at least (a joint that hardly moves, like the abduction in a
straight walk, says nothing about its damping and keeps its prior). ``memory``: seconds of
counted samples over which old ones fade (the last strides' swings). The estimate is the
ridge solution pulled toward the prior with ``prior_weight`` (in samples at 1 rad/s),
within ``damping_range``: bounded whatever the measurements. A non-finite input is
skipped; a non-finite state resets a joint.

The state is five weighted sums a joint (sufficient statistics), so ``update`` takes one
sample or a batch (n, legs, joints) at the same cost a call: O(1) a sample, no loop over
samples. Also the tracking error: an exponentially weighted (``memory``) mean square of the
reference (the path, or the targets sent) less the measured position, per joint and leg.
"""

import numpy as np

from cpg_ros.body.joint_follow import FRICTION_WIDTH, per_joint, smooth_sign

DAMPING_RANGE = (0.0, 10.0)      # N m s/rad


class TrackingEstimator:
    """Per joint (arrays (legs, joints)): the controller's ``kp``, ``kd`` and ``torque``
    limit, the joint's diagonal ``inertia`` (used when ``update`` is given no inertia), the
    ``damping`` prior and the ``friction`` loss (see the module docstring for the
    options)."""

    def __init__(self, kp, kd, torque, inertia, damping, friction=0.0,
                 friction_width=FRICTION_WIDTH, damping_range=DAMPING_RANGE, memory=2.0,
                 filter_time=0.01, settle=0.03, prior_weight=1.0, min_speed=0.5):
        self.kp = np.array(kp, dtype=float)
        shape = self.shape = self.kp.shape
        self.kd = per_joint(kd, shape, 'kd')
        self.torque = per_joint(torque, shape, 'torque')
        self.inertia = per_joint(inertia, shape, 'inertia')
        self.prior = per_joint(damping, shape, 'damping')
        self.friction = per_joint(friction, shape, 'friction')
        self.friction_width = float(friction_width)
        self.lo, self.hi = (float(x) for x in damping_range)
        if not self.lo <= self.hi:
            raise ValueError(f'damping_range: (low, high), got {damping_range!r}')
        self.memory, self.filter_time = float(memory), float(filter_time)
        self.settle, self.min_speed = float(settle), float(min_speed)
        self.prior_weight = float(prior_weight)
        self._kernel = None
        self.reset()

    @classmethod
    def for_follow(cls, follow, **options):
        """An estimator of the joints a ``joint_follow.JointFollow`` compensates for, its
        told damping the prior."""
        c = follow.comp
        return cls(c.kp, c.kd, c.torque, c.inertia, follow.told['damping'], c.friction,
                   c.friction_width, **options)

    def reset(self):
        shape = self.shape
        self.S = np.zeros((5,) + shape)          # sums of w v^2, w v, w, w v y, w y
        self.b = self.prior.copy()
        self.c = np.zeros(shape)
        self._prev = None                        # (q, qd, ok) measured before the next targets
        self._f = None                           # low-passed y, v (the last sample's)
        self._age = np.full(shape[:-1], -np.inf)  # seconds in the present swing
        self.err2 = np.zeros(shape)
        self.updates = np.zeros(shape, dtype=int)
        self.samples = 0

    @property
    def damping(self):
        return self.b.copy()

    def tracking_rms(self):
        """Per joint, the weighted RMS error (rad)."""
        return np.sqrt(self.err2)

    def leg_rms(self):
        """Per leg, the weighted RMS over its joints (rad)."""
        return np.sqrt(np.mean(self.err2, axis=-1))

    def _lowpass(self, x, f0, alpha):
        """First-order low-pass along axis 0 from the state f0: a lower-triangular kernel
        (n x n, kept for the batch length), no loop."""
        n = x.shape[0]
        if n == 1:
            return alpha * x + (1.0 - alpha) * f0[None]
        key = (n, alpha)
        if self._kernel is None or self._kernel[0] != key:
            k = np.arange(n)
            decay = (1.0 - alpha) ** np.maximum(k[:, None] - k[None, :], 0)
            kern = np.where(k[:, None] >= k[None, :], alpha * decay, 0.0)
            carry = ((1.0 - alpha) ** (k + 1)).reshape((n,) + (1,) * (x.ndim - 1))
            self._kernel = (key, kern, carry)
        _, kern, carry = self._kernel
        return (kern @ x.reshape(n, -1)).reshape(x.shape) + carry * f0

    def _track(self, e, n, dt):
        """The tracking error's weighted mean square (the first sample starts it)."""
        w = min(1.0, dt / self.memory) if dt > 0.0 else 0.0
        if self.samples == 0:
            self.err2 = e[0] * e[0]
        later = np.arange(n)[::-1].reshape((n,) + (1,) * len(self.shape))
        self.err2 = ((1.0 - w) ** n * self.err2
                     + np.sum(w * (1.0 - w) ** later * (e * e), axis=0))
        self.samples += n

    def _before(self, q1, v1, ok):
        """The state each target acted on: the previous measurement."""
        first = self._prev is None
        q0 = np.concatenate([(q1[:1] if first else self._prev[0][None]), q1[:-1]])
        v0 = np.concatenate([(v1[:1] if first else self._prev[1][None]), v1[:-1]])
        ok0 = np.concatenate([np.zeros_like(ok[:1]) if first else self._prev[2][None],
                              ok[:-1]])
        self._prev = (q1[-1].copy(), v1[-1].copy(), ok[-1].copy())
        return q0, v0, ok0

    def _swing_age(self, swing, n, dt):
        """(swinging, seconds in the present swing) at every sample: 0 at its first sample,
        -inf for a swing whose start was not seen, -dt in stance."""
        legs = self.shape[:-1]
        if swing is None:                        # no ground force ever: every sample
            return np.ones((n,) + legs, dtype=bool), np.full((n,) + legs, np.inf)
        sw = np.broadcast_to(np.asarray(swing, dtype=bool), (n,) + legs)
        idx = np.arange(n).reshape((n,) + (1,) * len(legs))
        last = np.maximum.accumulate(np.where(sw, -1, idx), axis=0)
        age = np.where(last >= 0, (idx - last - 1) * dt, self._age + (idx + 1) * dt)
        age = np.where(sw, age, -dt)
        self._age = age[-1].copy()
        return sw, age

    def _accumulate(self, count, vf, yf, dt):
        """Exponential forgetting over counted samples: a sample's weight is lam to the
        number of counted samples after it."""
        lam = max(1.0 - dt / self.memory, 0.5)
        later = np.cumsum(count[::-1], axis=0)[::-1] - count
        wts = np.where(count, lam ** later, 0.0)
        decay = lam ** np.sum(count, axis=0)
        stats = np.stack([vf * vf, vf, np.ones_like(vf), vf * yf, yf])
        self.S = decay * self.S + np.sum(wts * stats, axis=1)
        self.updates += np.sum(count, axis=0)

    def _solve(self):
        """The ridge solution toward (prior, 0), within the range."""
        svv, sv, s1, svy, sy = self.S
        rho = self.prior_weight
        a11, a12, a22 = svv + rho, sv, s1 + rho
        r1, r2 = svy + rho * self.prior, sy
        det = a11 * a22 - a12 * a12
        with np.errstate(divide='ignore', invalid='ignore'):
            b = (a22 * r1 - a12 * r2) / det
            c = (a11 * r2 - a12 * r1) / det
        fine = np.isfinite(b) & np.isfinite(c) & np.all(np.isfinite(self.S), axis=0)
        self.S = np.where(fine, self.S, 0.0)
        self.b = np.clip(np.where(fine, b, self.prior), self.lo, self.hi)
        self.c = np.clip(np.where(fine, c, 0.0), -self.torque, self.torque)

    def update(self, q_sent, qd_sent, q_meas, qd_meas, dt, swing=None, q_ref=None,
               effort=None, mass=None):
        """Samples of the targets sent (each held ``dt``) and the joint states measured
        after them: (legs, joints) or a batch (n, legs, joints), in order. ``swing``:
        (legs,) or (n, legs) bool, the leg swings (None: always); ``q_ref``: the path, for
        the tracking error (default ``q_sent``); ``effort``: the measured torque (default:
        the PD's, recomputed); ``mass``: the legs' joint-space inertia (legs, J, J) or
        (n, legs, J, J) (default: the diagonal ``inertia``). Returns the damping estimate
        (legs, joints)."""
        one = np.ndim(q_meas) == len(self.shape)
        arrs = [np.asarray(x, dtype=float) for x in (q_sent, qd_sent, q_meas, qd_meas)]
        if one:
            arrs = [x[None] for x in arrs]
        q_s, qd_s, q1, v1 = arrs
        n = q1.shape[0]
        ok = np.isfinite(q_s) & np.isfinite(qd_s) & np.isfinite(q1) & np.isfinite(v1)
        ref = q_s if q_ref is None else np.asarray(q_ref, dtype=float).reshape(q1.shape)
        self._track(np.where(ok & np.isfinite(ref), ref - q1, 0.0), n, dt)
        q1, v1 = np.where(ok, q1, 0.0), np.where(ok, v1, 0.0)
        q0, v0, ok0 = self._before(q1, v1, ok)
        if not dt > 0.0:
            return self.damping
        if effort is None:
            tau = np.clip(self.kp * (q_s - q0) + self.kd * (qd_s - v0),
                          -self.torque, self.torque)
        else:
            tau = np.asarray(effort, dtype=float).reshape(q1.shape)
        acc = (v1 - v0) / dt
        inert = (self.inertia * acc if mass is None
                 else np.einsum('...ij,...j->...i', np.asarray(mass, dtype=float), acc))
        y = tau - inert - self.friction * smooth_sign(v1, self.friction_width)
        valid = ok & ok0 & np.isfinite(y)
        y = np.where(valid, y, 0.0)
        alpha = min(1.0, dt / self.filter_time)       # the same low-pass on both sides
        if self._f is None:
            self._f = (y[0].copy(), v1[0].copy())
        yf = self._lowpass(y, self._f[0], alpha)
        vf = self._lowpass(v1, self._f[1], alpha)
        self._f = (yf[-1].copy(), vf[-1].copy())
        sw, age = self._swing_age(swing, n, dt)
        count = ((sw & (age >= self.settle))[..., None] & valid
                 & (np.abs(vf) >= self.min_speed))
        self._accumulate(count, vf, yf, dt)
        self._solve()
        return self.damping
