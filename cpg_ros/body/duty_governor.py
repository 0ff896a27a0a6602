"""The largest duty factor whose swing the joints' torque can follow.

A swing shorter than the joints can drive is followed late whatever the targets: at a
damping of 2 N m s/rad the Go2's hip pitch (23.7 N m) cannot swing a 0.75 m/s trot step
in 0.3 of a 2 strides/s stride, the foot lands late and behind, and the speed collapses.
A lower duty factor gives the swing more of the stride. The governor draws the gait
with the largest duty, from the gait's own down to ``LOWEST`` in steps of ``STEP``, whose
path the joints follow within ``MAX_LAG`` rad, and ``LegOutput.set_duty_limit`` blends to
it over a stride.

The lag of a path: the torque the compensation asks (``joint_follow``: inertia, damping,
friction and stance load) beyond ``margin`` of each joint's limit, integrated over a
stride, over the joint's damping and the controller's kd (a joint short of torque moves
at about the velocity its torque sustains against that damping: what it lacks in impulse
it lacks in position by about impulse / (b + kd)), for the foot path as drawn without the
rolling foot (which shortens the swing by a few millimetres). ``MAX_LAG`` is measured so:
in MuJoCo runs of the Go2 trot at damping 2 (the prototype's tracking bench), a 2
strides/s trot with a lag of 0.074 rad kept its speed, a 3 strides/s one with 0.084 rad
lost 8 %, and from 0.11 rad on every run lost 6 % or more.

Cheap by construction: in a steady gait a leg's path is a function of its phase, so per
candidate duty and tabulated stride length the table keeps M d2q/dpsi2, dq/dpsi and the
stance load over one stride (``DutyTable``); the torque at a stride frequency f and a
damping b is then f^2 M q_psipsi + f b q_psi + friction + load, a few thousand numbers.
A table is drawn once per gait shape (``prepare``: the node does it at configure, for a
gait that arrives later and after a shaping change; offline, at the first use), a choice
is a table lookup (and cached).
"""

import numpy as np

from cpg_ros.body.leg_dynamics import StanceLoad, inertial_torque, leg_inertia
from cpg_ros.body.leg_output import SHAPE_INDEX
from cpg_ros.body.joint_follow import smooth_sign
from cpg_ros.model.gaits import STAND

MAX_LAG = 0.07        # rad
LOWEST = 0.5          # the lowest duty factor chosen
STEP = 0.05
SAMPLES = 48          # samples a stride in a table
STRIDES = 9           # stride lengths tabulated, 0 .. the reach at the lowest duty


class DutyTable:
    """Per candidate duty (``duties``, largest first) and stride length (``strides``, m a
    stride, forward), the torque curves of one stride of a gait shape drawn by
    ``output`` (a ``LegOutput``) with the legs' phase ``offsets`` (legs,)."""

    def __init__(self, output, shape, offsets, duties, armature, samples=SAMPLES,
                 strides=STRIDES):
        body = output.profile.body
        self.duties = np.asarray(duties, dtype=float)
        reach = shape[SHAPE_INDEX['reach_x']]
        self.strides = np.linspace(0.0, 2.0 * reach / self.duties.min(), strides)
        n_d, n_s, k = len(self.duties), strides, samples
        psi = np.arange(k) / k
        shapes = np.repeat(shape[None, :], n_d * n_s * k, axis=0)
        shapes[:, SHAPE_INDEX['duty']] = np.repeat(self.duties, n_s * k)
        sx = np.minimum(self.strides[None, :], 2.0 * reach / self.duties[:, None])
        stride = np.zeros((n_d * n_s * k, 3))
        stride[:, 0] = np.repeat(sx.reshape(-1), k)
        phase = np.tile(psi, n_d * n_s)[:, None] + np.asarray(offsets)[None, :]
        t = output.draw(phase, np.ones_like(phase), shapes, stride, roll=False)
        full = (n_d, n_s, k) + t.q.shape[1:]
        dq = t.qd.reshape(full)                                   # d q / d psi
        ddq = (np.roll(dq, -1, axis=2) - np.roll(dq, 1, axis=2)) * (0.5 * k)
        mass = leg_inertia(body, t.q, armature)
        self.inertial = inertial_torque(mass, ddq.reshape(t.q.shape)).reshape(full)
        self.velocity = dq
        self.load = StanceLoad(body)(t.q, t.stance).reshape(full)

    def lags(self, stride, f, damping, kd, limit, friction, width):
        """The lag (rad) of each candidate duty at ``stride`` m a stride, ``f`` strides/s
        and ``damping`` (legs, joints): the worst joint's (the curves interpolated
        linearly between the tabulated strides, then the torque beyond the limit)."""
        pos = np.interp(stride, self.strides, np.arange(len(self.strides)))
        j = min(int(pos), len(self.strides) - 2)
        w = pos - j

        def at(a):
            return (1.0 - w) * a[:, j] + w * a[:, j + 1]

        v = f * at(self.velocity)
        tau = (f * f * at(self.inertial) + damping * v + friction * smooth_sign(v, width)
               + at(self.load))
        over = np.maximum(np.abs(tau) - limit, 0.0)               # (duties, k, legs, J)
        k = over.shape[1]
        lag = np.sum(over, axis=1) / (k * f) / np.maximum(damping + kd, 0.05)
        return np.max(lag.reshape(len(self.duties), -1), axis=1)


class DutyGovernor:
    """The duty limit of ``output`` (a ``LegOutput``) for the joints of ``follow`` (a
    ``joint_follow.JointFollow``: their gains, limits and the damping in use); ``offsets``:
    gait -> the legs' phase offsets in a steady gait (cycles, legs,), e.g. the limit
    cycles' ``phases``."""

    def __init__(self, output, follow, offsets, max_lag=MAX_LAG, lowest=LOWEST, step=STEP):
        self.output, self.follow = output, follow
        self.offsets = dict(offsets)
        self.max_lag, self.lowest, self.step = float(max_lag), float(lowest), float(step)
        body = output.profile.body
        self.radius = float(np.max(np.hypot(*body.stance_feet()[:, :2].T)))
        self.tables = {}
        self._chosen = {}

    def _key(self, gait):
        shape = self.output.shape_vector(gait)
        shape[SHAPE_INDEX['duty']] = self.output.profile.shaping.gait_shape(gait).duty
        return gait, tuple(np.round(shape, 9)), shape

    def prepare(self, gait=None):
        """The tables of ``gait`` (None: every gait with offsets) for the present shaping,
        drawn now if missing."""
        for name in ([gait] if gait is not None else list(self.offsets)):
            if name != STAND and name in self.offsets:
                self._table(name)

    def _table(self, gait):
        _, key, shape = self._key(gait)
        full = (gait, key)
        if full not in self.tables:
            own = shape[SHAPE_INDEX['duty']]
            duties = [own]
            while duties[-1] - self.step >= self.lowest - 1e-9:
                duties.append(round(duties[-1] - self.step, 6))
            self.tables[full] = DutyTable(self.output, shape, self.offsets[gait], duties,
                                          self.follow.armature)
        return full, self.tables[full]

    def duty(self, gait):
        """The duty factor for ``gait`` at the command and stride frequency the output
        stage goes to, with the damping in use."""
        out = self.output
        sx, sy, syaw = out.asked_stride()
        stride = float(np.hypot(sx, sy) + abs(syaw) * self.radius)
        f = float(out.target_frequency)
        comp = self.follow.comp
        key, table = self._table(gait)
        memo = (key, round(stride, 4), round(f, 4), tuple(np.round(comp.damping, 3).ravel()))
        if memo not in self._chosen:
            if len(self._chosen) > 256:
                self._chosen.clear()
            lags = table.lags(stride, f, comp.damping, comp.kd, comp.margin * comp.torque,
                              comp.friction, comp.friction_width)
            ok = np.flatnonzero(lags <= self.max_lag)
            self._chosen[memo] = float(table.duties[ok[0] if ok.size else -1])
        return self._chosen[memo]

    def update(self):
        """Set the output stage's duty limit for the gait it draws (or goes to)."""
        out = self.output
        gait = out.gait
        if gait == STAND or gait not in self.offsets:
            return
        d = self.duty(gait)
        own = out.profile.shaping.gait_shape(gait).duty
        out.set_duty_limit(None if d >= own - 1e-9 else d)
