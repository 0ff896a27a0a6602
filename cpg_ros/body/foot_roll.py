"""The rolling foot: joint targets that let a stance foot's sphere roll and the body still
move as the foot path says (mammal legs).

The foot path (``foot_path``) holds the foot sphere's centre still on the ground through a
stance. But the sphere turns with the calf, whose pitch is phi = q1 + q2 (the kinematic
convention: about the body's y axis), and rolling without slip on the ground its centre
moves forward by r (phi - phi_td) (r the sphere's radius, phi_td the pitch at
touch-down): the body goes r phi' faster than the path says, about 8 % for the Go2's
22 mm feet. The correction moves the centre's target forward in the body frame by that
much through the stance, and in the swing by a cubic Hermite in the swing's progress from
the offset (and its slope) at lift-off to none (with the slope of the next stance) at
touch-down: positions and velocities stay continuous. Stateless: phi at the stance's ends
comes from the inverse kinematics of the stride's touch-down and lift-off points, so a
batch is the same drawn in one piece or sample by sample.
"""

import numpy as np


def _pitch(q):
    return q[..., 1] + q[..., 2]


def roll_inputs(kin, path):
    """The joint angles and d q / d psi (3n, legs, 3; kinematic convention) at the path's
    feet, then at its touch-down and its lift-off points (one inverse kinematics and one
    Jacobian for the three), and the foot targets' reachability (n, legs)."""
    n = path.foot.shape[0]
    q, bad = kin.ik(np.concatenate([path.foot, path.touchdown, path.liftoff]))
    dq = kin.joint_velocity(q, np.concatenate([path.dfoot, path.touchdown_velocity,
                                               path.liftoff_velocity]))
    return q, dq, bad[:n]


def roll_offsets(radius, q, dq, path, span):
    """The foot targets' forward offsets (n, legs) and their derivative by the phase, from
    ``roll_inputs``' ``q`` and ``dq`` (3n, legs, 3), the ``foot_path.FootPath`` ``path``
    (with its ends) and the swing's share of the stride ``span`` ((n, 1) or (n, legs))."""
    n = path.foot.shape[0]
    phi_td, phi_lo = _pitch(q[n:2 * n]), _pitch(q[2 * n:])
    m_td, m_lo = radius * _pitch(dq[n:2 * n]), radius * _pitch(dq[2 * n:])   # d dx / d psi
    dx_lo = radius * (phi_lo - phi_td)
    s = path.swing
    s2 = s * s
    s3 = s2 * s
    span = np.broadcast_to(span, s.shape)
    swing = (2 * s3 - 3 * s2 + 1) * dx_lo + ((s3 - 2 * s2 + s) * m_lo + (s3 - s2) * m_td) * span
    dswing = ((6 * s2 - 6 * s) * dx_lo / span + (3 * s2 - 4 * s + 1) * m_lo
              + (3 * s2 - 2 * s) * m_td)
    dx = np.where(path.stance, radius * (_pitch(q[:n]) - phi_td), swing)
    ddx = np.where(path.stance, radius * _pitch(dq[:n]), dswing)
    return dx, ddx
