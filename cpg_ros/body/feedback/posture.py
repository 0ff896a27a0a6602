"""Posture: the trunk levelled on slopes by each leg's stance height.

The feet are drawn on a plane z = a x + b y (trunk frame) through the path's ground: a
proportional-integral loop on the trunk's roll and pitch against gravity (the IMU's,
low-passed; the pitch against the gait's drawn ``body_pitch``) turns the plane until
the trunk is level, a = -(kp pitch + ki int pitch),
b = kp roll + ki int roll (+ pitch nose down: the front feet drawn lower lift the nose; +
roll left side up: the left feet drawn higher lower it). On a slope the plane is then the
ground's slope in the trunk frame and the stance feet move along it. The slopes are
bounded by ``posture_pitch_max`` (a) and ``posture_max`` (b) (the integral stops growing
there) and each foot's height
change by ``posture_height``; they change linearly through a batch; without a fresh
IMU, or standing, the integral decays over 0.5 s and the loop gives way.
"""

import math

import numpy as np

RELEASE = 0.5          # s: an integral's decay without its input


class Posture:
    """The ground plane's slopes (a, b) (see the module docstring)."""

    def __init__(self):
        self.reset()

    def reset(self):
        self.integral = np.zeros(2)      # rad s of (pitch, roll)
        self.slopes = np.zeros(2)        # (a, b) now
        self._from = np.zeros(2)         # at the start of the batch

    def begin(self, roll, pitch, elapsed, gains, active, drawn_pitch=0.0):
        """The slopes from the measured ``roll``, ``pitch`` (or None), the pitch taken
        against the one the gait is drawn at (``drawn_pitch``, its ``body_pitch``)."""
        self._from = self.slopes.copy()
        if roll is None or not active:
            self.integral *= math.exp(-elapsed / RELEASE)
            tilt = np.zeros(2)
        else:
            tilt = np.array([pitch - drawn_pitch, roll])
            self.integral += tilt * elapsed
        lim = np.array([gains.posture_pitch_max, gains.posture_max])   # (a, b)
        if gains.posture_ki > 0.0:
            # anti-windup: the integral alone never asks beyond the bound
            cap = lim / gains.posture_ki
            self.integral = np.clip(self.integral, -cap, cap)
        u = gains.posture_kp * tilt + gains.posture_ki * self.integral
        self.slopes = np.clip(np.array([-u[0], u[1]]), -lim, lim)

    def apply(self, foot, velocity, gains):
        """Height changes and their rates (n, legs) for the feet (n, legs, 3) and their
        velocities."""
        n = foot.shape[0]
        w = (np.arange(1, n + 1) / n)[:, None]
        a = self._from[0] + w * (self.slopes[0] - self._from[0])
        b = self._from[1] + w * (self.slopes[1] - self._from[1])
        z = a * foot[..., 0] + b * foot[..., 1]
        zr = a * velocity[..., 0] + b * velocity[..., 1]
        lim = gains.posture_height
        inside = np.abs(z) < lim
        return np.clip(z, -lim, lim), np.where(inside, zr, 0.0)

    def save(self):
        return (self.integral.copy(), self.slopes.copy(), self._from.copy())

    def restore(self, saved):
        self.integral, self.slopes, self._from = (np.copy(x) for x in saved)
