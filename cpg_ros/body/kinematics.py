"""Leg kinematics of two leg kinds, in closed form and vectorised over legs and samples.

Every function takes arrays whose last two axes are (legs, 3): joint angles ``q`` in the
kinematic convention below (chain order: the first joint nearest the body), foot positions
``p`` in the body frame (x forward, y left, z up; metres). Leading axes (samples) broadcast.
A leg kind holds one set of parameters per leg (arrays of shape (legs,) or (legs, 3)).

``ik`` never returns NaN: a target outside the workspace is moved to the nearest reachable
point first (the returned flags say which), so ``fk(ik(p))`` is the clamped target.
``jacobian`` gives d p / d q, (..., legs, 3, 3), so that foot velocities map to joint
velocities by the chain rule (``joint_velocity``), not by differencing positions.

Mammal leg (a Go2-like quadruped leg): abduction ``q0`` about the body's x axis at the hip,
then, ``lateral`` metres further along the (rotated) y axis, hip pitch ``q1`` and knee pitch
``q2`` about y. With all angles 0 the leg hangs straight down; a positive pitch (right-hand
rule about +y) swings the foot backward; ``knee`` is the sign of q2 when the knee is bent
(-1 for the Go2: the calf angle is negative). A positive abduction moves the foot to +y.

Insect leg (hexapods, Ant-like and many-legged bodies): coxa yaw ``q0`` about the body's z
axis at the mount, the leg then points along the horizontal direction ``mount_yaw + q0``;
``coxa`` metres out along it, femur pitch ``q1`` and tibia pitch ``q2`` about the horizontal
axis normal to the leg's vertical plane, positive raising the link (with q1 = q2 = 0 the leg
is straight and horizontal); ``knee`` is the sign of q2 when bent (-1: the tibia points down
from a raised femur).

Yaw-pitch leg (two joints, Gymnasium's Ant): coxa yaw ``q0`` about z at the mount as for the
insect leg, ``coxa`` metres out a horizontal link, then one pitch joint ``q1`` (positive
raising the link) and a ``tibia`` to the foot. Two joints cannot reach every point: ``ik``
keeps the target's direction (yaw) and height (pitch, sin q1 = height / tibia), and lets the
horizontal reach follow; only a height beyond the tibia is clamped (and flagged). Its
``joint_velocity`` is the chain rule on that map (yaw rate from the horizontal velocity
across the leg, pitch rate from the vertical one), so that it agrees with ``ik``.
"""

import numpy as np

_EPS = 1e-9


def _legs(value, legs, name):
    a = np.asarray(value, dtype=float)
    if a.ndim == 0:
        a = np.full(legs, float(a))
    if a.shape != (legs,):
        raise ValueError(f'{name}: expected {legs} values, got shape {a.shape}')
    return a


def _positions(value, name):
    a = np.asarray(value, dtype=float)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f'{name}: expected (legs, 3) positions, got shape {a.shape}')
    return a


def _clamp_planar(a, b, d_min, d_max, down):
    """Scale the planar vectors (a, b) to a length within [d_min, d_max]; a zero vector
    becomes ``down`` (a unit direction) times d_min. Returns (a, b, clamped)."""
    d = np.hypot(a, b)
    dc = np.clip(d, d_min, d_max)
    clamped = (d < d_min - 1e-12) | (d > d_max + 1e-12)
    tiny = d < _EPS
    scale = np.where(tiny, 0.0, dc / np.where(tiny, 1.0, d))
    a2 = np.where(tiny, down[0] * dc, a * scale)
    b2 = np.where(tiny, down[1] * dc, b * scale)
    return a2, b2, clamped


def _two_link(l1, l2, knee, d):
    """Knee angle for a two-link chain of reach d (already within the links' range)."""
    cos2 = (d * d - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)
    return knee * np.arccos(np.clip(cos2, -1.0, 1.0))


def _knee(knee, knee_range, legs):
    """The knee's bend direction per leg (+1 or -1) and its (smallest, largest) bend."""
    sign = np.sign(_legs(knee, legs, 'knee'))
    if np.any(sign == 0.0):
        raise ValueError('knee: the bend direction must be +1 or -1')
    return sign, (_legs(knee_range[0], legs, 'knee_range'),
                  _legs(knee_range[1], legs, 'knee_range'))


def _reach_range(l1, l2, knee_range):
    """Reach (hip to foot distance) at the smallest and largest knee bend."""
    lo, hi = (np.asarray(k, dtype=float) for k in knee_range)
    d_max = np.sqrt(l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * np.cos(lo))
    d_min = np.sqrt(l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * np.cos(hi))
    return np.maximum(d_min, 1e-6), d_max


def _wrap(a):
    return np.mod(a + np.pi, 2.0 * np.pi) - np.pi


class LegKind:
    """What the leg kinds share: the velocity map."""

    legs = 0
    joints = 3

    def joint_velocity(self, q, v, damping=1e-4):
        """Joint velocities (..., legs, 3) giving foot velocities ``v`` at joint angles
        ``q``: damped least squares on ``jacobian(q)`` (exact away from singularities,
        bounded at a straight leg)."""
        jac = self.jacobian(q)
        jt = np.swapaxes(jac, -1, -2)
        a = jac @ jt
        a += (damping * damping) * np.eye(3)
        return (jt @ np.linalg.solve(a, np.asarray(v, dtype=float)[..., None]))[..., 0]


class MammalLeg(LegKind):
    """Abduction about x, then hip and knee pitch about y (see the module docstring).

    ``hip``: (legs, 3) abduction joint positions in the body frame; ``lateral``: (legs,)
    signed distance (+ left) from the abduction axis to the hip-pitch joint along y;
    ``thigh``, ``calf``: link lengths; ``knee``: the sign of a bent knee angle;
    ``knee_range``: the smallest and largest knee bend |q2| the joint allows, scalars or
    per leg (the workspace used to clamp targets)."""

    kind = 'mammal'

    def __init__(self, hip, lateral, thigh, calf, knee=-1.0, knee_range=(0.0, np.pi)):
        self.hip = _positions(hip, 'hip')
        self.legs = legs = self.hip.shape[0]
        self.lateral = _legs(lateral, legs, 'lateral')
        self.thigh = _legs(thigh, legs, 'thigh')
        self.calf = _legs(calf, legs, 'calf')
        self.knee, self.knee_range = _knee(knee, knee_range, legs)
        self.d_min, self.d_max = _reach_range(self.thigh, self.calf, self.knee_range)

    def fk(self, q):
        q = np.asarray(q, dtype=float)
        q0, q1, q2 = q[..., 0], q[..., 1], q[..., 2]
        l1, l2 = self.thigh, self.calf
        s1, c1 = np.sin(q1), np.cos(q1)
        s12, c12 = np.sin(q1 + q2), np.cos(q1 + q2)
        px = -l1 * s1 - l2 * s12
        pz = -l1 * c1 - l2 * c12
        s0, c0 = np.sin(q0), np.cos(q0)
        d = self.lateral
        out = np.empty(np.broadcast_shapes(q.shape, self.hip.shape))
        out[..., 0] = px
        out[..., 1] = d * c0 - pz * s0
        out[..., 2] = d * s0 + pz * c0
        out += self.hip
        return out

    def ik(self, p):
        """Joint angles reaching ``p`` (..., legs, 3), and a bool (..., legs): the target
        was outside the workspace and moved to its edge."""
        r = np.asarray(p, dtype=float) - self.hip
        x, y, z = r[..., 0], r[..., 1], r[..., 2]
        d = self.lateral
        rho2 = y * y + z * z
        inside = rho2 < d * d - 1e-12          # within the abduction offset's circle
        depth = -np.sqrt(np.maximum(rho2 - d * d, 0.0))    # the leg plane's z (down)
        q0 = _wrap(np.arctan2(z, y) - np.arctan2(depth, d))
        xs, zs, out = _clamp_planar(x, depth, self.d_min, self.d_max, (0.0, -1.0))
        l1, l2 = self.thigh, self.calf
        q2 = _two_link(l1, l2, self.knee, np.hypot(xs, zs))
        q1 = np.arctan2(-xs, -zs) - np.arctan2(l2 * np.sin(q2), l1 + l2 * np.cos(q2))
        q = np.stack(np.broadcast_arrays(q0, _wrap(q1), q2), axis=-1)
        return q, inside | out

    def jacobian(self, q):
        q = np.asarray(q, dtype=float)
        q0, q1, q2 = q[..., 0], q[..., 1], q[..., 2]
        l1, l2 = self.thigh, self.calf
        s1, c1 = np.sin(q1), np.cos(q1)
        s12, c12 = np.sin(q1 + q2), np.cos(q1 + q2)
        pz = -l1 * c1 - l2 * c12
        s0, c0 = np.sin(q0), np.cos(q0)
        d = self.lateral
        dx1, dx2 = -l1 * c1 - l2 * c12, -l2 * c12
        dz1, dz2 = l1 * s1 + l2 * s12, l2 * s12
        jac = np.zeros(np.broadcast_shapes(q.shape, self.hip.shape) + (3,))
        jac[..., 0, 1] = dx1
        jac[..., 0, 2] = dx2
        jac[..., 1, 0] = -d * s0 - pz * c0
        jac[..., 1, 1] = -s0 * dz1
        jac[..., 1, 2] = -s0 * dz2
        jac[..., 2, 0] = d * c0 - pz * s0
        jac[..., 2, 1] = c0 * dz1
        jac[..., 2, 2] = c0 * dz2
        return jac


class InsectLeg(LegKind):
    """Coxa yaw about z, then femur and tibia pitch (see the module docstring).

    ``mount``: (legs, 3) coxa joint positions in the body frame; ``mount_yaw``: (legs,)
    the horizontal direction the leg points at q0 = 0 (rad, from +x toward +y); ``coxa``,
    ``femur``, ``tibia``: link lengths; ``knee``: the sign of a bent tibia angle;
    ``knee_range``: the smallest and largest bend |q2|."""

    kind = 'insect'

    def __init__(self, mount, mount_yaw, coxa, femur, tibia, knee=-1.0,
                 knee_range=(0.0, np.pi)):
        self.mount = _positions(mount, 'mount')
        self.legs = legs = self.mount.shape[0]
        self.mount_yaw = _legs(mount_yaw, legs, 'mount_yaw')
        self.coxa = _legs(coxa, legs, 'coxa')
        self.femur = _legs(femur, legs, 'femur')
        self.tibia = _legs(tibia, legs, 'tibia')
        self.knee, self.knee_range = _knee(knee, knee_range, legs)
        self.d_min, self.d_max = _reach_range(self.femur, self.tibia, self.knee_range)

    def _planar(self, q1, q2):
        l1, l2 = self.femur, self.tibia
        return (self.coxa + l1 * np.cos(q1) + l2 * np.cos(q1 + q2),
                l1 * np.sin(q1) + l2 * np.sin(q1 + q2))

    def fk(self, q):
        q = np.asarray(q, dtype=float)
        a = self.mount_yaw + q[..., 0]
        r, h = self._planar(q[..., 1], q[..., 2])
        out = np.empty(np.broadcast_shapes(q.shape, self.mount.shape))
        out[..., 0] = r * np.cos(a)
        out[..., 1] = r * np.sin(a)
        out[..., 2] = h
        out += self.mount
        return out

    def ik(self, p):
        """Joint angles reaching ``p`` (..., legs, 3), and a bool (..., legs): the target
        was outside the workspace and moved to its edge. A target straight above or below
        the coxa axis keeps the leg at its mount direction; of the two yaws that put the foot in
        the leg's plane the one within a quarter turn of the mount direction is taken."""
        rel = np.asarray(p, dtype=float) - self.mount
        rho = np.hypot(rel[..., 0], rel[..., 1])
        on_axis = rho < _EPS
        a = np.where(on_axis, self.mount_yaw, np.arctan2(rel[..., 1], rel[..., 0]))
        q0 = _wrap(a - self.mount_yaw)
        # a foot behind the coxa axis (seen along the mount direction): the leg keeps
        # pointing out and folds back under, r < 0, rather than turning round
        back = np.abs(q0) > 0.5 * np.pi
        q0 = np.where(back, _wrap(q0 + np.pi), q0)
        r = np.where(back, -rho, rho) - self.coxa
        rs, hs, out = _clamp_planar(r, rel[..., 2], self.d_min, self.d_max, (0.0, -1.0))
        l1, l2 = self.femur, self.tibia
        q2 = _two_link(l1, l2, self.knee, np.hypot(rs, hs))
        q1 = np.arctan2(hs, rs) - np.arctan2(l2 * np.sin(q2), l1 + l2 * np.cos(q2))
        q = np.stack(np.broadcast_arrays(q0, _wrap(q1), q2), axis=-1)
        return q, out

    def jacobian(self, q):
        q = np.asarray(q, dtype=float)
        a = self.mount_yaw + q[..., 0]
        q1, q2 = q[..., 1], q[..., 2]
        l1, l2 = self.femur, self.tibia
        r, _ = self._planar(q1, q2)
        s1, c1 = np.sin(q1), np.cos(q1)
        s12, c12 = np.sin(q1 + q2), np.cos(q1 + q2)
        dr1, dr2 = -l1 * s1 - l2 * s12, -l2 * s12
        dh1, dh2 = l1 * c1 + l2 * c12, l2 * c12
        ca, sa = np.cos(a), np.sin(a)
        jac = np.zeros(np.broadcast_shapes(q.shape, self.mount.shape) + (3,))
        jac[..., 0, 0] = -r * sa
        jac[..., 1, 0] = r * ca
        jac[..., 0, 1] = dr1 * ca
        jac[..., 1, 1] = dr1 * sa
        jac[..., 2, 1] = dh1
        jac[..., 0, 2] = dr2 * ca
        jac[..., 1, 2] = dr2 * sa
        jac[..., 2, 2] = dh2
        return jac


class YawPitchLeg(LegKind):
    """Coxa yaw about z, then one pitch joint (see the module docstring): joint arrays are
    (..., legs, 2).

    ``mount``: (legs, 3) coxa joint positions; ``mount_yaw``: (legs,) the leg's direction at
    q0 = 0; ``coxa``: the horizontal link from the yaw to the pitch joint; ``tibia``: pitch
    joint to the foot."""

    kind = 'yaw_pitch'
    joints = 2

    def __init__(self, mount, mount_yaw, coxa, tibia):
        self.mount = _positions(mount, 'mount')
        self.legs = legs = self.mount.shape[0]
        self.mount_yaw = _legs(mount_yaw, legs, 'mount_yaw')
        self.coxa = _legs(coxa, legs, 'coxa')
        self.tibia = _legs(tibia, legs, 'tibia')

    def fk(self, q):
        q = np.asarray(q, dtype=float)
        a = self.mount_yaw + q[..., 0]
        r = self.coxa + self.tibia * np.cos(q[..., 1])
        out = np.empty(np.broadcast_shapes(q.shape[:-1] + (3,), self.mount.shape))
        out[..., 0] = r * np.cos(a)
        out[..., 1] = r * np.sin(a)
        out[..., 2] = self.tibia * np.sin(q[..., 1])
        out += self.mount
        return out

    def ik(self, p):
        """Joint angles (..., legs, 2) with the target's direction and height, and a bool
        (..., legs): the height was beyond the tibia's reach and clamped."""
        rel = np.asarray(p, dtype=float) - self.mount
        rho = np.hypot(rel[..., 0], rel[..., 1])
        a = np.where(rho < _EPS, self.mount_yaw, np.arctan2(rel[..., 1], rel[..., 0]))
        q0 = _wrap(a - self.mount_yaw)
        s = rel[..., 2] / self.tibia
        out = np.abs(s) > 1.0
        q1 = np.arcsin(np.clip(s, -1.0, 1.0))
        return np.stack(np.broadcast_arrays(q0, q1), axis=-1), out

    def jacobian(self, q):
        """d foot / d q, (..., legs, 3, 2)."""
        q = np.asarray(q, dtype=float)
        a = self.mount_yaw + q[..., 0]
        s1, c1 = np.sin(q[..., 1]), np.cos(q[..., 1])
        r = self.coxa + self.tibia * c1
        ca, sa = np.cos(a), np.sin(a)
        jac = np.zeros(np.broadcast_shapes(q.shape[:-1] + (3,), self.mount.shape) + (2,))
        jac[..., 0, 0] = -r * sa
        jac[..., 1, 0] = r * ca
        jac[..., 0, 1] = -self.tibia * s1 * ca
        jac[..., 1, 1] = -self.tibia * s1 * sa
        jac[..., 2, 1] = self.tibia * c1
        return jac

    def joint_velocity(self, q, v, damping=1e-4):
        """Joint velocities (..., legs, 2) of ``ik`` for foot velocities ``v``: the yaw
        follows the velocity across the leg, the pitch the vertical velocity."""
        q = np.asarray(q, dtype=float)
        v = np.asarray(v, dtype=float)
        a = self.mount_yaw + q[..., 0]
        c1 = np.cos(q[..., 1])
        r = self.coxa + self.tibia * c1
        across = -np.sin(a) * v[..., 0] + np.cos(a) * v[..., 1]
        dq0 = across * r / (r * r + damping * damping)
        ct = self.tibia * c1
        dq1 = v[..., 2] * ct / (ct * ct + damping * damping)
        return np.stack(np.broadcast_arrays(dq0, dq1), axis=-1)


LEG_KINDS = {'mammal': MammalLeg, 'insect': InsectLeg, 'yaw_pitch': YawPitchLeg}
