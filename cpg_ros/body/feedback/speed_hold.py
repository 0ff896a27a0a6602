"""Speed hold: the measured body velocity against the command corrects the step.

A proportional-integral loop per axis, forward (``speed_*``), sideways (``lateral_*``)
and yaw (``yaw_*``): the correction u (m/s, m/s, rad/s) is added to the commanded
velocity the stride is drawn from (S = (v + u) / f), before the output stage bounds the
stride by the legs' reach. e = v_cmd - v, v the trunk's velocity low-passed over
``velocity_strides`` along the ground (the posture's plane: (vx + a vz) / sqrt(1 + a^2)),
u = kp e + ki int e, each bounded (``*_max``). The integral stops where the stride is at
its reach in the direction it would push (anti-windup), and while the gait is not moving
steadily (standing, a switch, the standing start); without the measurement it decays over
0.5 s. The yaw's integral is the heading lost against the command, so it goes on
integrating through a switch and the standing start (``moving``), where only its
proportional part stops: a heading lost there is won back after (the Go2's ramp of
issue 19 ended 16 deg off its heading when it decayed there, 4 deg with this).
"""

import math

import numpy as np

RELEASE = 0.5          # s


class SpeedHold:
    """The velocity correction (see the module docstring)."""

    def __init__(self):
        self.reset()

    def reset(self):
        self.integral = np.zeros(3)
        self.correction = np.zeros(3)
        self.saturated = np.zeros(3, dtype=np.int8)   # +1/-1: the stride at its bound
        self.best = None            # (speed, correction): the fastest forward seen lately

    def begin(self, velocity, yaw_rate, command, slopes, elapsed, gains, active,
              moving=False):
        """``velocity`` (3,) or None, ``yaw_rate`` or None, ``command`` (vx, vy, wz),
        ``slopes`` the posture's (a, b); ``active``: the gait moves steadily, ``moving``:
        it moves at all (a switch, the standing start)."""
        err = np.zeros(3)
        known = np.zeros(3, dtype=bool)
        ceiling = math.inf
        if velocity is not None:
            a, b = slopes
            forward = (velocity[0] + a * velocity[2]) / math.sqrt(1.0 + a * a)
            err[0] = command[0] - forward
            ceiling = self._ceiling(forward, command[0], elapsed, gains, active)
            err[1] = command[1] - (velocity[1] + b * velocity[2]) / math.sqrt(1.0 + b * b)
            known[:2] = True
        if yaw_rate is not None:
            err[2] = command[2] - yaw_rate
            known[2] = True
        kp = np.array([gains.speed_kp, gains.lateral_kp, gains.yaw_kp])
        ki = np.array([gains.speed_ki, gains.lateral_ki, gains.yaw_ki])
        lim = np.array([gains.speed_max, gains.lateral_max, gains.yaw_max])
        on = known & np.array([active, active, active or moving])
        grow = on & ~(np.sign(err) == self.saturated)
        self.integral = np.where(grow, self.integral + err * elapsed,
                                 np.where(on, self.integral,
                                          self.integral * math.exp(-elapsed / RELEASE)))
        cap = np.where(ki > 0.0, lim / np.maximum(ki, 1e-12), 0.0)
        self.integral = np.clip(self.integral, -cap, cap)
        p = np.where(known & active, kp * err, 0.0)
        self.correction = np.clip(p + ki * self.integral, -lim, lim)
        if self.correction[0] > ceiling:
            # lengthening the step no longer made the body faster: no further than this
            self.correction[0] = ceiling
            if ki[0] > 0.0:
                self.integral[0] = min(self.integral[0], (ceiling - p[0]) / ki[0])

    def _ceiling(self, forward, command, elapsed, gains, active):
        """The largest forward correction worth asking for: ``speed_probe`` above the one
        at which the body went fastest lately (that speed forgotten over
        ``speed_memory`` s); infinite while the speed still grows with the step, or with
        the probe off. Forward commands only."""
        if gains.speed_probe <= 0.0 or not active or command <= 0.0:
            self.best = None
            return math.inf
        if self.best is None or forward >= self.best[0]:
            self.best = (forward, float(self.correction[0]))
            return math.inf
        speed, at = self.best
        speed -= (1.0 - math.exp(-elapsed / gains.speed_memory)) * (speed - forward)
        self.best = (speed, at)
        return at + gains.speed_probe

    def limited(self, requested, drawn):
        """The stride the correction asked for and the one drawn (3,): where they differ
        the stride is at its bound in that direction."""
        diff = np.asarray(requested) - np.asarray(drawn)
        self.saturated = np.where(np.abs(diff) > 1e-9, np.sign(diff), 0).astype(np.int8)

    def save(self):
        return (self.integral.copy(), self.correction.copy(), self.saturated.copy(),
                self.best)

    def restore(self, saved):
        integral, correction, saturated, self.best = saved
        self.integral, self.correction, self.saturated = (np.copy(x) for x in
                                                          (integral, correction, saturated))
