"""What a leg's joints must give to move along a path: its inertia and a stance leg's load.

``leg_inertia``: the joint-space inertia M(q) of every leg, from the profile's link masses
and lengths, the trunk held still. ``StanceLoad``: the torques a stance leg gives to carry
its share of the body's weight. Both in the robot's joint convention (``q_robot = sign *
q_kin + zero``), arrays (..., legs, joints). Used by the output stage's compensation
(``joint_follow``), the duty governor and the damping estimate (``tracking_estimator``).
"""

import numpy as np

from cpg_ros.body.geometry import LINK_COM, THIGH_ROD

GRAVITY = 9.81


def _mammal(body, q, m, out):
    """M of mammal legs at kinematic angles: point masses at ``LINK_COM`` with the rod
    inertias of the calf and of ``THIGH_ROD`` of the thigh; the abduction decoupled from the
    pitch pair (its diagonal: every mass about the body's x axis through the hip)."""
    qk = body.to_kinematic(q)
    q1, q2 = qk[..., 1], qk[..., 2]
    l1 = np.array([leg.dims['thigh'] for leg in body.legs])
    l2 = np.array([leg.dims['calf'] for leg in body.legs])
    lat = np.abs(np.array([leg.lateral for leg in body.legs]))
    mt, mc = m['thigh'], m['calf'] + m.get('foot', 0.0)
    dt_, dc = LINK_COM['thigh'] * l1, LINK_COM['calf'] * l2
    ic = mc * l2 * l2 / 12.0                          # the calf's own (rod) inertia
    knee = mc * dc * dc + ic
    cross = mc * (dc * dc + l1 * dc * np.cos(q2)) + ic
    it = mt * (THIGH_ROD * l1) ** 2 / 12.0
    thigh = it + mt * dt_ * dt_ + mc * (l1 * l1 + dc * dc + 2.0 * l1 * dc * np.cos(q2)) + ic
    # about the abduction axis: distances in the leg's (y, z) plane
    z_t = dt_ * np.cos(q1)
    z_c = l1 * np.cos(q1) + dc * np.cos(q1 + q2)
    out[..., 0, 0] = (m['hip'] * (LINK_COM['hip'] * lat) ** 2 + mt * (lat * lat + z_t * z_t)
                      + mc * (lat * lat + z_c * z_c))
    out[..., 1, 1] = thigh
    out[..., 1, 2] = out[..., 2, 1] = cross
    out[..., 2, 2] = knee
    s = body.sign                  # q_robot = sign q_kin + zero: M_robot = S M S
    return out * s[..., :, None] * s[..., None, :]


def _straight(body, m, out):
    """Each joint's diagonal from the links beyond it as point masses at their midpoints
    along a straight leg (a rough estimate for insect and yaw-pitch legs)."""
    keys = [k for k in ('coxa', 'femur', 'tibia') if k in body.legs[0].dims]
    lengths = np.array([[leg.dims[k] for k in keys] for leg in body.legs])
    link_m = np.array([m.get(k, 0.0) for k in keys])
    link_m[-1] += m.get('foot', 0.0)
    for j in range(body.n_joints):
        reach = np.zeros(body.n_legs)
        total = np.zeros(body.n_legs)
        for k in range(j, len(keys)):
            mid = reach + 0.5 * lengths[:, k]
            total += link_m[k] * (mid * mid + lengths[:, k] ** 2 / 12.0)
            reach = reach + lengths[:, k]
        out[..., j, j] = total
    return out


def leg_inertia(body, q, armature=0.0):
    """The joint-space inertia (..., legs, J, J) of every leg of ``body`` (``BodyGeometry``)
    at the robot's joint angles ``q`` (..., legs, J), plus ``armature`` (a number or
    (legs, J)) on the diagonal. Mammal legs: configuration dependent (checked against
    MuJoCo's mass matrix of the generated model); other kinds: a straight-leg estimate."""
    q = np.asarray(q, dtype=float)
    n_j = body.n_joints
    out = np.zeros(q.shape + (n_j,))
    m = body.leg_link_masses()
    out = _mammal(body, q, m, out) if body.leg_kind == 'mammal' else _straight(body, m, out)
    idx = np.arange(n_j)
    out[..., idx, idx] += np.broadcast_to(np.asarray(armature, dtype=float), q.shape)
    return out


def inertial_torque(mass, acc):
    """M a for inertias (..., J, J) and accelerations (..., J)."""
    return np.einsum('...ij,...j->...i', mass, acc)


class StanceLoad:
    """The torque a stance leg's joints give to carry its share of the body's weight:
    -J^T (0, 0, F_i) in the robot's convention, with the feet's vertical forces F_i those
    that hold the weight ``share`` m g (m: the robot's mass, ``BodyGeometry.robot_mass``)
    and its moments about the centre of mass with the least squares (the statics of the
    feet in stance: with three feet, the exact solution; with two, the forces along the
    line through them; with more, the smallest), no foot pulling."""

    def __init__(self, body, share=1.0):
        self.body = body
        self.kin = body.kinematics()
        total = body.robot_mass()
        self.weight = float(share) * GRAVITY * total
        self.sign = body.sign
        leg = sum(body.leg_link_masses().values())
        hips = np.array([leg_.origin for leg_ in body.legs])[:, :2]
        trunk = total - body.n_legs * leg
        self.com = (trunk * np.array(body.trunk.com[:2]) + leg * hips.sum(axis=0)) / total
        self.scale = max(0.5 * body.body_length, 1e-3)     # the moments' rows in metres

    def forces(self, feet, stance):
        """The vertical forces (..., legs) on feet at ``feet`` (..., legs, >= 2: x, y in the
        body frame) with the stance flags (..., legs)."""
        stance = np.asarray(stance, dtype=bool)
        rel = (np.asarray(feet, dtype=float)[..., :2] - self.com) / self.scale
        a = np.stack([np.ones(stance.shape), rel[..., 0], rel[..., 1]], axis=-2)
        a = a * stance[..., None, :]                          # (..., 3, legs)
        m = a @ np.swapaxes(a, -1, -2) + 1e-9 * np.eye(3)
        b = np.zeros(stance.shape[:-1] + (3, 1))
        b[..., 0, 0] = self.weight
        f = np.maximum((np.swapaxes(a, -1, -2) @ np.linalg.solve(m, b))[..., 0], 0.0)
        total = np.sum(f, axis=-1, keepdims=True)
        return np.where(total > 0.0, f * self.weight / np.maximum(total, 1e-12), 0.0)

    def __call__(self, q, stance, feet=None):
        """Torques (..., legs, J) at joint angles ``q`` (..., legs, J) for the stance flags
        (..., legs); ``feet``: the feet's positions (..., legs, 3, body frame; default: by
        forward kinematics)."""
        q = np.asarray(q, dtype=float)
        qk = self.body.to_kinematic(q)
        jac = self.kin.jacobian(qk)                               # (..., legs, 3, J)
        if feet is None:
            feet = self.kin.fk(qk)
        fz = self.forces(feet, stance)
        return -jac[..., 2, :] * fz[..., None] * self.sign
