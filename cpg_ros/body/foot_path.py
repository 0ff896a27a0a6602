"""A foot's path through a stride, in the body frame, as a function of its phase.

Stance (phase in [0, D), D the duty factor): the foot stays on the ground while the body
moves by the stride vector (Sx, Sy metres, Syaw radians a stride): it moves along the path
of a ground point, p' = -(S + Syaw z x p) per stride, from its touch-down point to its
lift-off point, centred on the stance point (straight back along the ground for a straight
stride, an arc about the turning centre otherwise), at constant speed. The ground seen
from the body lies at the body height, rising toward the front by the body pitch.

Swing ([D, 1)): a cubic Hermite curve from lift-off to the next touch-down whose end
velocities equal the stance's, i.e. zero velocity relative to the ground at lift-off and
touch-down (for a straight stride the ground-frame cubic Bezier 0, 0, 1, 1 of the MIT
Cheetah's swing, seen from the moving body), lifted by the swing height times a bump that
is 0 with zero slope at both ends and 1 with zero slope at the apex.
"""

from typing import NamedTuple

import numpy as np

from cpg_ros.rhythm.ramp import smoothstep, smoothstep_slope


class FootPath(NamedTuple):
    """``foot_path``'s samples (n, legs): positions, d/dpsi, stance flags, the swing's
    progress (0 at lift-off, 1 at touch-down; 0 in stance), and (if asked) the stance's
    ends, the touch-down and lift-off points (n, legs, 3) of the stride each sample belongs
    to, with the ground's velocity there (d/dpsi)."""

    foot: np.ndarray
    dfoot: np.ndarray
    stance: np.ndarray
    swing: np.ndarray
    touchdown: np.ndarray = None
    liftoff: np.ndarray = None
    touchdown_velocity: np.ndarray = None
    liftoff_velocity: np.ndarray = None


def _bump(s, apex):
    """Swing lift profile: 0 at s = 0 and 1 with zero slope, 1 at s = apex with zero
    slope. Returns the value and d/ds."""
    a = np.clip(apex, 0.05, 0.95)
    up = s < a
    t = np.where(up, s / a, (1.0 - s) / (1.0 - a))
    val = smoothstep(t)
    slope = smoothstep_slope(t) * np.where(up, 1.0 / a, -1.0 / (1.0 - a))
    return val, slope


def _rot(angle, x, y):
    """Rotate (x, y) by ``angle`` (arrays broadcast)."""
    c, s = np.cos(angle), np.sin(angle)
    return c * x - s * y, s * x + c * y


def _ground_point(px, py, sx, sy, syaw, sigma):
    """Body-frame position (x, y), sigma strides after passing (px, py) at mid-stance, of
    a ground point while the body moves by (sx, sy) and turns syaw a stride (the solution
    of p' = -(S + syaw z x p)), and its derivative d/dsigma. Arrays broadcast."""
    if not np.any(syaw):                   # a straight stride: a straight line
        x, y = px - sx * sigma, py - sy * sigma
        return x, y, -sx + 0.0 * x, -sy + 0.0 * y
    a = -syaw * sigma
    rx, ry = _rot(a, px, py)
    # int_0^sigma R(-syaw u) du S, in closed form with sinc (smooth at syaw = 0)
    si = sigma * np.sinc(a / np.pi)                          # sin(|a|) / syaw, signed
    co = sigma * np.sin(0.5 * a) * np.sinc(0.5 * a / np.pi)  # (1 - cos a) / syaw, signed
    ix = si * sx - co * sy
    iy = co * sx + si * sy
    x, y = rx - ix, ry - iy
    return x, y, -(sx - syaw * y), -(sy + syaw * x)


def foot_path(phase, col, px, py, foot_radius, strides, ends=False):
    """Foot positions (n, legs, 3) and their derivative by the phase, d foot / d psi, the
    stance flags (n, legs) and the stance's ends (a ``FootPath``), for leg phases
    ``phase`` (n, legs; cycles, any real) with the shaping columns ``col`` (name -> (n, 1):
    duty, body_height, body_pitch, swing_height, swing_apex), stance points (``px``,
    ``py``), the foot sphere's radius and the stride vectors (Sx, Sy, Syaw), each (n, 1) or
    (n, legs); ``ends``: with the stance's ends."""
    duty = col['duty']
    sx, sy, syaw = strides
    n, legs = phase.shape
    # the ground seen from the body: at the body height, rising toward the front by
    # the body pitch (nose down positive)
    pz = (-col['body_height'] + foot_radius
          + np.tan(col['body_pitch']) * px)
    psi = np.mod(phase, 1.0)
    stance = psi < duty
    half = 0.5 * duty
    # the ground path at three points at once: this sample's (sigma = psi - D/2
    # strides from mid-stance), lift-off (D/2) and touch-down (-D/2)
    sig = np.stack(np.broadcast_arrays(np.where(stance, psi - half, 0.0), half, -half))
    x, y, dx, dy = _ground_point(px, py, sx, sy, syaw, sig)
    # swing: Hermite from lift-off to touch-down with the ground's velocity at both
    span = 1.0 - duty
    s = np.where(stance, 0.0, (psi - duty) / span)
    s2 = s * s
    s3 = s2 * s
    h = (2 * s3 - 3 * s2 + 1, (s3 - 2 * s2 + s) * span, 3 * s2 - 2 * s3,
         (s3 - s2) * span)
    g = (6 * s2 - 6 * s, (3 * s2 - 4 * s + 1) * span, 6 * s - 6 * s2,
         (3 * s2 - 2 * s) * span)
    wx = h[0] * x[1] + h[1] * dx[1] + h[2] * x[2] + h[3] * dx[2]
    wy = h[0] * y[1] + h[1] * dy[1] + h[2] * y[2] + h[3] * dy[2]
    wdx = (g[0] * x[1] + g[1] * dx[1] + g[2] * x[2] + g[3] * dx[2]) / span
    wdy = (g[0] * y[1] + g[1] * dy[1] + g[2] * y[2] + g[3] * dy[2]) / span
    lift, dlift = _bump(s, col['swing_apex'])
    foot = np.empty((n, legs, 3))
    dfoot = np.empty((n, legs, 3))         # d foot / d psi
    foot[..., 0] = np.where(stance, x[0], wx)
    foot[..., 1] = np.where(stance, y[0], wy)
    foot[..., 2] = pz + np.where(stance, 0.0, col['swing_height'] * lift)
    dfoot[..., 0] = np.where(stance, dx[0], wdx)
    dfoot[..., 1] = np.where(stance, dy[0], wdy)
    dfoot[..., 2] = np.where(stance, 0.0, col['swing_height'] * dlift / span)
    if not ends:
        return FootPath(foot, dfoot, stance, s)
    ground = np.broadcast_to(pz, (n, legs))
    at = [np.stack(np.broadcast_arrays(x[i], y[i], ground), axis=-1) for i in (2, 1)]
    slopes = [np.stack(np.broadcast_arrays(dx[i], dy[i], 0.0 * ground), axis=-1)
              for i in (2, 1)]
    return FootPath(foot, dfoot, stance, s, at[0], at[1], slopes[0], slopes[1])
