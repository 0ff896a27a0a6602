"""What a joint-space leg controller tracks: the latest setpoints, matched by joint name.

``JointTargets`` keeps a target position and velocity for every joint of a robot profile.
A setpoint message (names, positions, velocities) may carry all joints or some of them
(a per-leg topic), in any order; it is taken only if every name is one of the robot's, the
lengths agree and every value is finite; otherwise it is dropped and counted by reason
(``REASONS``). Positions are clamped to the joints' limits and velocities to
``max_velocity``, as a drive's own limits would. After ``timeout`` seconds without a
setpoint the targets are the stance pose at rest (``holding``), until setpoints come again.
"""

from collections import Counter

import numpy as np

from cpg_ros.body.drive_spline import hermite

REASONS = ('unknown_names', 'length_mismatch', 'non_finite', 'duplicate_names', 'unusable')


class JointTargets:
    """Targets for the joints ``names`` (the profile's order); ``stance`` (joints,) the
    pose held before the first setpoint and after a silence of ``timeout`` seconds."""

    def __init__(self, names, stance, timeout=0.5, lower=None, upper=None,
                 max_velocity=100.0):
        self.names = list(names)
        self.index = {n: i for i, n in enumerate(self.names)}
        self.stance = np.asarray(stance, dtype=float).reshape(-1).copy()
        n = len(self.names)
        self.lower = np.full(n, -np.inf) if lower is None else np.asarray(lower, float).ravel()
        self.upper = np.full(n, np.inf) if upper is None else np.asarray(upper, float).ravel()
        self.max_velocity = float(max_velocity)
        self.timeout = float(timeout)
        self.q = self.stance.copy()
        self.qd = np.zeros_like(self.q)
        self.last = None            # time of the last accepted setpoint
        self.accepted = 0
        self.dropped = Counter()

    def accept(self, names, positions, velocities, now):
        """Take a setpoint at time ``now`` (seconds, any clock); True if taken."""
        try:
            return self._accept(names, positions, velocities, now)
        except Exception:  # noqa: BLE001 - a malformed message must never stop the control
            self.dropped['unusable'] += 1
            return False

    def _accept(self, names, positions, velocities, now):
        n = len(names)
        if len(positions) != n or len(velocities) not in (0, n) or n == 0:
            self.dropped['length_mismatch'] += 1
            return False
        idx = self._indices(names)
        if idx is None:
            return False
        q = np.asarray(positions, dtype=float)
        qd = np.asarray(velocities, dtype=float) if len(velocities) else np.zeros(n)
        if not (np.all(np.isfinite(q)) and np.all(np.isfinite(qd))):
            self.dropped['non_finite'] += 1
            return False
        self.q[idx] = np.clip(q, self.lower[idx], self.upper[idx])
        self.qd[idx] = np.clip(qd, -self.max_velocity, self.max_velocity)
        self.last = now
        self.accepted += 1
        return True

    def _indices(self, names):
        """The indices of ``names``, or None (counted) if one is unknown or twice."""
        idx = [self.index.get(nm) for nm in names]
        if any(i is None for i in idx):
            self.dropped['unknown_names'] += 1
            return None
        if len(set(idx)) != len(idx):
            self.dropped['duplicate_names'] += 1
            return None
        return idx

    def holding(self, now):
        """No setpoint yet, or none for ``timeout`` seconds: the stance is held."""
        return self.last is None or now - self.last > self.timeout

    def current(self, now):
        """(positions, velocities) to track at ``now``."""
        if self.holding(now):
            return self.stance, np.zeros_like(self.stance)
        return self.q, self.qd

    def reset(self):
        """Back to the stance (after the robot was put back)."""
        self.q[:] = self.stance
        self.qd[:] = 0.0
        self.last = None


class TrajectoryTargets(JointTargets):
    """What ``joint_trajectory_controller`` follows: the latest trajectory (joint names,
    a start time, points with ``time_from_start``, positions and velocities), by cubic
    Hermite interpolation between its points, from the target in force when it arrived to
    the first point, and holding the last point after the end. A trajectory is taken only
    if its names are the robot's, every point has a position (and a velocity, or none at
    all) per name, the times increase and every value is finite."""

    def __init__(self, names, stance, timeout=0.5, lower=None, upper=None,
                 max_velocity=100.0):
        super().__init__(names, stance, timeout, lower, upper, max_velocity)
        self._traj = None         # (indices, times (k,), positions (k, j), velocities)

    def accept_trajectory(self, names, start, times, positions, velocities, now):
        """A trajectory starting at ``start`` (seconds on the clock of ``now``; 0: now);
        True if taken."""
        try:
            return self._accept_trajectory(names, start, times, positions, velocities, now)
        except Exception:  # noqa: BLE001 - a malformed message must never stop the control
            self.dropped['unusable'] += 1
            return False

    def _accept_trajectory(self, names, start, times, positions, velocities, now):
        n = len(names)
        idx = self._indices(names)
        if idx is None:
            return False
        if not len(times) or any(len(p) != n for p in positions) or len(positions) != len(
                times) or any(len(v) not in (0, n) for v in velocities):
            self.dropped['length_mismatch'] += 1
            return False
        t = (start if start > 0 else now) + np.asarray(times, dtype=float)
        q = np.asarray(positions, dtype=float)
        qd = np.array([v if len(v) else np.zeros(n) for v in velocities], dtype=float)
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(q)) and np.all(np.isfinite(qd))
                and np.all(np.diff(t) > 0)):
            self.dropped['non_finite'] += 1
            return False
        q0, qd0 = self.current(now)
        # from the target in force now to the first point (when it lies ahead)
        if t[0] > now:
            t = np.concatenate([[now], t])
            q = np.vstack([q0[idx], q])
            qd = np.vstack([qd0[idx], qd])
        self._traj = (idx, t, np.clip(q, self.lower[idx], self.upper[idx]),
                      np.clip(qd, -self.max_velocity, self.max_velocity))
        self.last = now
        self.accepted += 1
        return True

    def holding(self, now):
        return self._traj is None and super().holding(now)

    def current(self, now):
        if self._traj is None:
            return super().current(now)
        idx, t, q, qd = self._traj
        self.q[idx], self.qd[idx] = hermite(now, t, q, qd)
        return self.q, self.qd

    def reset(self):
        super().reset()
        self._traj = None
