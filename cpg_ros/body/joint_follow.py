"""Joint targets that make the joints follow the foot paths through the leg controller.

The leg controller the targets are for is a joint PD (the profile's ``controller``),

    tau = clip(kp (q* - q) + kd (qd* - q'), -tau_max, tau_max),

and each joint obeys, as far as the profile knows,

    (M q'')_j + b q' + f sign(q') + load = tau

(M: the leg's joint-space inertia, the links' plus the motor's armature on the diagonal,
``leg_dynamics.leg_inertia``; b: viscous damping; f: friction loss; load: what the ground's
force on a stance foot asks of the joint, ``leg_dynamics.StanceLoad``). Sent as it is, a
path r(t) is followed with a lag and a sag: at r' = 10 rad/s a damping of 2 N m s/rad costs
20 N m, i.e. 0.2 rad of position error under kp = 100, and a stance leg carrying half of a
15 kg body bends its knee by about 0.1 rad. ``JointCompensation`` sends instead

    qd* = r',   q* = r + tau_ff / kp,   tau_ff = M r'' + b r' + f tanh(r' / w) + load,

with tau_ff limited to ``margin`` times the controller's torque limit: with the joint on the
path (q = r, q' = r') the controller gives exactly the torque the path needs, and an error
e = r - q decays as M e'' + (kd + b) e' + kp e = 0. (The feedforward goes in the position
field: kp is 50 times kd, so a torque costs the least target offset there.)

``JointFollow`` is the stage ``Locomotion`` applies to every batch: r'' from the batch's
velocities (``Differentiator``, its last sample carried to the next batch), M r'' with the
diagonal of M at the stance (the full, configuration-dependent M, ``coupled``, followed the
Go2's paths no better in MuJoCo and costs twice as much a batch), the stance load from the
batch's stance flags. Its damping can be
replaced while it runs (an online estimate, ``tracking_estimator``): the damping in use
moves to the one asked for at most ``damping_rate`` N m s/rad a second, so that no target
jumps. Both the differentiator's sample and the damping in use are state for
``save``/``restore`` (the node's lookahead rewinds the engine).
"""

import numpy as np

from cpg_ros.body.leg_dynamics import StanceLoad, inertial_torque, leg_inertia

MARGIN = 0.9            # share of the torque limit the feedforward may ask for
FRICTION_WIDTH = 0.5    # rad/s over which the friction's sign is smoothed
DAMPING_RATE = 5.0      # N m s/rad a second: how fast the damping in use may change


def per_joint(value, shape, name):
    """``value`` (a number or an array broadcasting to ``shape``) as a (legs, joints)
    array; ValueError naming ``name`` otherwise."""
    a = np.asarray(value, dtype=float)
    try:
        return np.broadcast_to(a, shape).copy()
    except ValueError:
        raise ValueError(f'{name}: expected a number or {shape} values, got shape '
                         f'{a.shape}') from None


def smooth_sign(v, width):
    return np.tanh(np.asarray(v, dtype=float) / width)


class JointCompensation:
    """Feedforward through a PD controller (see the module docstring).

    ``kp``, ``kd``, ``torque``: the controller's gains and torque limit, (legs, joints);
    ``inertia`` (the diagonal of M, used when ``apply`` is given no inertial torque),
    ``damping``, ``friction``: the joints', numbers or (legs, joints). ``margin``: the share
    of the torque limit the feedforward may ask for (the rest is the feedback's);
    ``friction_width``: rad/s over which the friction's sign is smoothed. ``damping`` may
    be replaced at any time."""

    def __init__(self, kp, kd, torque, inertia, damping, friction=0.0, margin=MARGIN,
                 friction_width=FRICTION_WIDTH):
        self.kp = np.array(kp, dtype=float)
        shape = self.kp.shape
        if np.any(~np.isfinite(self.kp)) or np.any(self.kp <= 0.0):
            raise ValueError('kp must be finite and > 0')
        self.kd = per_joint(kd, shape, 'kd')
        self.torque = per_joint(torque, shape, 'torque')
        self.inertia = per_joint(inertia, shape, 'inertia')
        self.damping = per_joint(damping, shape, 'damping')
        self.friction = per_joint(friction, shape, 'friction')
        if not (0.0 < margin <= 1.0):
            raise ValueError(f'margin: in (0, 1], got {margin!r}')
        self.margin = float(margin)
        self.friction_width = float(friction_width)

    def torque_needed(self, qd, qdd, load=None, inertial=None):
        """The torque (unlimited) a joint needs to move at ``qd``, ``qdd`` (``inertial``:
        M qdd if known, else the diagonal ``inertia`` times ``qdd``)."""
        tau = self.inertia * qdd if inertial is None else np.array(inertial, dtype=float)
        tau = tau + self.damping * qd + self.friction * smooth_sign(qd, self.friction_width)
        if load is not None:
            tau = tau + load
        return tau

    def apply(self, q, qd, qdd, load=None, inertial=None):
        """Position and velocity targets (..., legs, joints) for the path ``q``, ``qd``,
        ``qdd``; ``load``: a torque the joints must give besides (a stance leg's share of
        the weight); ``inertial``: M qdd (default: the diagonal ``inertia`` times qdd).
        Non-finite inputs give the path itself."""
        q = np.asarray(q, dtype=float)
        qd = np.asarray(qd, dtype=float)
        lim = self.margin * self.torque
        tau = np.clip(self.torque_needed(qd, qdd, load, inertial), -lim, lim)
        tau = np.where(np.isfinite(tau), tau, 0.0)
        return q + tau / self.kp, qd


class Differentiator:
    """Accelerations of a stream of velocity batches (n, ...), ``dt`` apart: backward
    differences, the previous batch's last sample kept (0 at the very first sample). A
    stream drawn in batches of any size gives the same accelerations (the node's lookahead
    changes its batches' size, and previews on its tick grid); they lag the velocities by
    half a sample (2.5 ms at 200 Hz)."""

    def __init__(self):
        self.last = None

    def __call__(self, qd, dt):
        qd = np.asarray(qd, dtype=float)
        prev = qd[:1] if self.last is None else self.last[None]
        acc = (np.diff(np.concatenate([prev, qd], axis=0), axis=0) / dt if dt > 0.0
               else np.zeros_like(qd))
        self.last = qd[-1].copy()
        return acc


def told_dynamics(controller, dynamics=None):
    """The joints' armature, damping and friction loss as the compensation is told them:
    the profile's ``controller``'s, with ``dynamics`` (a mapping of any of them: numbers or
    (legs, joints)) replacing. ValueError for another key or a negative value."""
    out = {'armature': controller.armature, 'damping': controller.damping,
           'friction_loss': controller.friction_loss}
    shape = out['damping'].shape
    for key, value in (dynamics or {}).items():
        if key not in out:
            raise ValueError(f'joint dynamics: {key!r} is not one of {", ".join(out)}')
        v = per_joint(value, shape, key)
        if not np.all(np.isfinite(v) & (v >= 0.0)):
            raise ValueError(f'joint dynamics: {key} must be >= 0, got {value!r}')
        out[key] = v
    return out


class JointFollow:
    """The compensation of a stream of ``leg_output.Targets`` batches for ``profile``'s
    leg controller (see the module docstring).

    ``dynamics``: the joints' armature, damping and friction loss replacing the profile's
    (``told_dynamics``); ``gains``: (kp, kd) of the controller the targets are for, numbers
    or (legs, joints) (default: the profile's); ``margin``: the share of the torque limit
    the feedforward may ask for; ``coupled``: the legs' full inertia at the path's angles
    (False: its diagonal at the stance); ``load``: the stance legs' weight share."""

    def __init__(self, profile, dynamics=None, gains=None, margin=MARGIN, coupled=False,
                 load=True, damping_rate=DAMPING_RATE):
        body, ctrl = profile.body, profile.controller
        self.body = body
        shape = (body.n_legs, body.n_joints)
        kp, kd = (ctrl.kp, ctrl.kd) if gains is None else gains
        self.told = told_dynamics(ctrl, dynamics)
        self.armature = self.told['armature']
        self.coupled = bool(coupled)
        diag = np.diagonal(leg_inertia(body, body.stance_pose(), self.armature),
                           axis1=-2, axis2=-1)
        self.comp = JointCompensation(per_joint(kp, shape, 'kp'), per_joint(kd, shape, 'kd'),
                                      ctrl.torque, diag, self.told['damping'],
                                      self.told['friction_loss'], margin)
        self.stance_load = StanceLoad(body) if load else None
        self.diff = Differentiator()
        self.damping_rate = float(damping_rate)
        self._asked = self.comp.damping.copy()

    @property
    def damping(self):
        """The damping (legs, joints) in use."""
        return self.comp.damping.copy()

    def set_damping(self, damping):
        """Use this damping (a number or (legs, joints); non-finite entries keep the one
        asked before), reached at ``damping_rate``."""
        b = per_joint(damping, self._asked.shape, 'damping')
        self._asked = np.where(np.isfinite(b), np.maximum(b, 0.0), self._asked)

    def reset_damping(self):
        """Back to the told damping (reached at ``damping_rate``)."""
        self._asked = self.told['damping'].copy()

    def inertial(self, q, acc):
        """M a at the joint angles ``q`` (..., legs, J)."""
        if not self.coupled:
            return self.comp.inertia * acc
        return inertial_torque(leg_inertia(self.body, q, self.armature), acc)

    def apply(self, targets, dt):
        """Position and velocity targets (n, legs, joints) for a batch's path (``Targets``,
        ``dt`` seconds apart), the positions within the joints' limits."""
        n = targets.q.shape[0]
        step = self.damping_rate * n * max(dt, 0.0)
        comp = self.comp
        comp.damping = comp.damping + np.clip(self._asked - comp.damping, -step, step)
        acc = self.diff(targets.qd, dt)
        if targets.limited is not None:      # a clamped target's velocity dropped to 0
            acc = np.where(targets.limited[:, None, None], 0.0, acc)
        load = (None if self.stance_load is None
                else self.stance_load(targets.q, targets.stance, targets.foot))
        q, qd = comp.apply(targets.q, targets.qd, acc, load, self.inertial(targets.q, acc))
        return np.clip(q, self.body.lower, self.body.upper), qd     # what drives accept

    def save(self):
        last = self.diff.last
        return (None if last is None else last.copy(), self.comp.damping.copy())

    def restore(self, saved):
        last, damping = saved
        self.diff.last = None if last is None else last.copy()
        self.comp.damping = damping.copy()
