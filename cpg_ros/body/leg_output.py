"""The output stage: leg phases -> foot paths -> joint targets of a robot profile.

Each leg's phase psi (cycles; 0 = touch-down, from ``leg_phase``) is warped by the gait's
duty factor D: the leg is in stance for psi mod 1 in [0, D) and in swing for [D, 1).

Stance: the foot moves with the ground, straight back (an arc when turning) at constant
speed; swing: a lifted curve meeting the ground at its speed at both ends (``foot_path``).

The whole path is in units of strides: the stride frequency only enters through a
commanded velocity (S = v / f). Then inverse kinematics (``kinematics``), the robot's joint
convention (sign, zero) and its limits (targets clamped, counted); joint velocities from the
foot velocity dp/dpsi * dpsi/dt by the Jacobian (chain rule).

Changes never jump: a gait switch blends every shaping number (duty factor, step, swing
height, body height, stance width, ...) with a smoothstep over ``window`` strides, the
window of the generator's steered switch; a command or stride frequency change ramps
linearly over ``ramp_strides`` strides. ``stand`` is a shape with no step and no lift:
every foot at its stance point. The stride vector is limited so that no foot leaves its
``reach`` about the stance point (a stance sweeps D times the stride).

During a switch the legs' phases run off the beat (a leg shifting by half a cycle over the
window runs at down to a quarter of the stride frequency): with ``rate_compensation`` a
leg's stride is scaled by (reference rate / its rate), clipped to the given range, so that
its stance foot still moves with the ground; the reference is the stride frequency, or
the fastest leg's rate if that is slower (legs slowing together into the stand keep their
strides). In a steady gait every factor is 1. The velocity targets leave out the (small)
rate of change of this factor and of the blends and ramps.

Two corrections for how a robot follows the path (``Locomotion`` turns them on with its
joint compensation, ``body/joint_follow.py``): ``foot_roll`` lets a mammal's stance foot
sphere roll (``foot_roll``: without it the body walks about 8 % faster than the path says),
and ``set_duty_limit`` draws every gait with at most a given duty factor, blended like the
overrides (``duty_governor``: a swing shorter than the joints' torque can drive is followed
late whatever the targets, so it gets more of the stride).
"""

from dataclasses import dataclass

import numpy as np

from cpg_ros.model.gaits import STAND

from cpg_ros.body.foot_path import foot_path
from cpg_ros.body.foot_roll import roll_inputs, roll_offsets
from cpg_ros.rhythm.ramp import Ramp

PARAMS = ('duty', 'swing_height', 'body_height', 'stance_width', 'foot_forward', 'reach_x',
          'reach_y', 'max_yaw_step', 'step_length', 'moving', 'swing_apex', 'body_pitch')
SHAPE_INDEX = {name: i for i, name in enumerate(PARAMS)}   # a shaping vector's entries
OVERRIDES = ('step_length', 'swing_height', 'body_height')   # settable on the node


@dataclass
class Targets:
    """One batch of joint targets, n samples."""

    q: np.ndarray          # (n, legs, 3) joint positions, the robot's convention (rad)
    qd: np.ndarray         # (n, legs, 3) joint velocities (rad/s)
    foot: np.ndarray       # (n, legs, 3) foot targets in the body frame (m)
    foot_velocity: np.ndarray   # (n, legs, 3) (m/s, body frame)
    stance: np.ndarray     # (n, legs) bool: the leg is in stance
    stride: np.ndarray     # (n, 3) the stride vector (Sx, Sy m, Syaw rad a stride)
    clamped: int           # joint values clamped to their limits in this batch
    unreachable: int       # foot targets outside the workspace in this batch
    limited: np.ndarray = None   # (n,) bool: some target of the sample clamped or out of reach
    # what the leg controller is sent for the path q, qd: the joint compensation's targets
    # (``joint_follow``), or None: the path itself
    q_cmd: np.ndarray = None     # (n, legs, 3)
    qd_cmd: np.ndarray = None

    def flat(self):
        """The path's positions and velocities (n, legs * 3), joints in the profile's
        order."""
        n = self.q.shape[0]
        return self.q.reshape(n, -1), self.qd.reshape(n, -1)

    def commanded(self):
        """What the leg controller is sent (n, legs * 3): the compensated targets, or
        (without compensation) the path."""
        if self.q_cmd is None:
            return self.flat()
        n = self.q.shape[0]
        return self.q_cmd.reshape(n, -1), self.qd_cmd.reshape(n, -1)


def stand_vector(like, body_height=None):
    """The stand's shaping vector: that of ``like`` (its duty factor, heights and widths) at
    ``body_height`` (None: ``like``'s), neither stepping nor lifting."""
    v = np.array(like)
    if body_height is not None:
        v[SHAPE_INDEX['body_height']] = body_height
    v[SHAPE_INDEX['swing_height']] = 0.0
    v[SHAPE_INDEX['step_length']] = 0.0
    v[SHAPE_INDEX['moving']] = 0.0
    return v


def stride_scale(rate, f, lo, hi):
    """Per-leg stride factors (n, legs) for leg phase rates ``rate`` (n, legs) at stride
    frequencies ``f`` (n,), within [lo, hi]: a leg whose phase runs off the beat during a
    switch strides longer (slow) or shorter (fast), so that every stance foot moves with the
    ground at the speed of the stride frequency; legs slowing down together (into the
    stand) keep their strides: the reference is the fastest leg's rate if that is slower."""
    ref = np.minimum(f[:, None], np.max(rate, axis=1, keepdims=True))
    moving = ref > 0.05 * f[:, None]
    return np.where(moving, np.clip(ref / np.maximum(rate, 1e-9), lo, hi), 1.0)


class LegOutput:
    """Joint targets for ``profile`` from leg phases (see the module docstring).

    ``gait``: the starting gait (or ``stand``); ``stride_frequency``: strides a second (for
    a commanded velocity and the ramps); ``window``: strides of a gait switch's blend (the
    generator's ``transition_strides``); ``ramp_strides``: strides of a command ramp;
    ``rate_compensation``: (lowest, highest) stride factor for legs off the beat, or None;
    ``foot_roll``: let a mammal's stance foot sphere roll (see the module docstring).
    """

    def __init__(self, profile, gait=STAND, stride_frequency=1.0, window=1.0,
                 ramp_strides=1.0, rate_compensation=(0.5, 2.0), foot_roll=False):
        self.profile = profile
        self.rate_compensation = rate_compensation
        body = profile.body
        self.foot_roll = bool(foot_roll) and body.leg_kind == 'mammal'
        self.duty_limit = None                       # the largest duty factor drawn
        self.kin = body.kinematics()
        self.legs = body.n_legs
        self.window, self.ramp_strides = float(window), float(ramp_strides)
        self._feet0 = body.stance_feet()   # at the stance's height, no width, no shift
        self._side = np.array([1.0 if leg.left else -1.0 for leg in body.legs])
        self._lower, self._upper = body.lower, body.upper
        self._sign, self._zero = body.sign, body.zero
        self.gait = gait
        self.overrides = {}                          # OVERRIDES name -> value (> 0)
        # the ramps, in strides: the shaping, the stride frequency and the command (None:
        # the gait's own step forward)
        self._shape = Ramp.held(self.shape_vector(gait), self.window, smooth=True)
        self._freq = Ramp.held(float(stride_frequency), self.ramp_strides)
        self._cmd = Ramp.held(None, self.ramp_strides)
        self.step_gain = 1.0          # the forward command's step drawn this much longer
        self.clamped_total = 0
        self.unreachable_total = 0

    # -- shaping ---------------------------------------------------------------------

    def shape_vector(self, gait, like=None):
        """The shaping numbers of ``gait`` as a vector (``PARAMS``), with the
        ``overrides``; ``stand`` keeps the duty factor, heights and widths of ``like`` (a
        vector) but neither steps nor lifts."""
        if gait == STAND:
            return stand_vector(self._vector(self.profile.shaping.default) if like is None
                                else like, self.overrides.get('body_height'))
        v = self._vector(self.profile.shaping.gait_shape(gait))
        for name, value in self.overrides.items():
            v[SHAPE_INDEX[name]] = value
        if self.duty_limit is not None:
            v[SHAPE_INDEX['duty']] = min(v[SHAPE_INDEX['duty']], self.duty_limit)
        return v

    def set_overrides(self, **values):
        """Replace the profile's ``step_length``, ``swing_height`` or ``body_height`` (m) for
        every gait (a value of 0 or None: the profile's own again), blending from the
        present shape over ``ramp_strides`` strides (or what is left of a switch, if
        longer)."""
        for name, value in values.items():
            if name not in OVERRIDES:
                raise ValueError(f'{name!r} is not one of {", ".join(OVERRIDES)}')
            if value and not (np.isfinite(value) and value > 0.0):
                raise ValueError(f'{name} must be a positive number of metres, got {value!r}')
            if value:
                self.overrides[name] = float(value)
            else:
                self.overrides.pop(name, None)
        self._reshape()

    def set_duty_limit(self, limit):
        """Draw every gait with a duty factor of at most ``limit`` (None: the gaits' own),
        blending like ``set_overrides``. Returns False if it is the limit already."""
        if limit is not None:
            limit = float(limit)
            if not 0.05 <= limit <= 0.95:
                raise ValueError(f'duty limit must be in 0.05..0.95, got {limit!r}')
        if limit == self.duty_limit:
            return False
        self.duty_limit = limit
        self._reshape()
        return True

    def _reshape(self):
        """Blend from the present shape to the gait's as now overridden, over
        ``ramp_strides`` strides (or what is left of a switch, if longer)."""
        now = self.current_shape()
        self._shape.retarget(self.shape_vector(self.gait, like=now),
                             max(self._shape.remaining, self.ramp_strides), start=now)

    def _vector(self, s):
        height = (s.body_height if s.body_height is not None
                  else self.profile.body.stance.body_height)
        return np.array([s.duty, s.swing_height, height, s.stance_width, s.foot_forward,
                         s.reach[0], s.reach[1], s.max_yaw_step, s.step_length, 1.0,
                         s.swing_apex, s.body_pitch])

    def current_shape(self):
        return self._shape.value

    def switch(self, gait, window=None):
        """Blend to ``gait``'s shaping over ``window`` strides (default: the ``window``
        given at construction), from wherever a blend in progress is. Returns False if it
        is already the target."""
        if gait == self.gait:
            return False
        now = self.current_shape()
        self._shape.retarget(self.shape_vector(gait, like=now),
                             window if window is not None else self.window, start=now)
        self.gait = gait
        return True

    @property
    def switching(self):
        return not self._shape.done

    def set_command(self, vx=None, vy=0.0, wz=0.0, ramp=True):
        """Command a body velocity (m/s, m/s, rad/s); ``vx=None``: the gait's own step
        length forward. Ramps from the present command over ``ramp_strides`` (at once
        with ``ramp=False``: only for a start, it may jump)."""
        cmd = None if vx is None else (float(vx), float(vy), float(wz))
        if cmd is not None and not np.all(np.isfinite(cmd)):
            raise ValueError(f'command velocity must be finite, got {cmd!r}')
        now = command_now(self._cmd, self.stride_frequency,
                          self.current_shape()[SHAPE_INDEX['step_length']])
        self._cmd = (Ramp(now, cmd, self.ramp_strides) if ramp else
                     Ramp.held(cmd, self.ramp_strides))

    def set_step_gain(self, gain):
        """Draw the commanded forward step ``gain`` times longer (``gait:=auto``: the cost
        table's command over its measured speed, ``CostCurve.step_gain``); the command the
        feedback holds the body to stays the one given."""
        if not (np.isfinite(gain) and gain > 0.0):
            raise ValueError(f'step gain must be > 0, got {gain!r}')
        self.step_gain = float(gain)

    @property
    def stride_frequency(self):
        return self._freq.value

    def set_stride_frequency(self, f):
        if not (np.isfinite(f) and f > 0.0):
            raise ValueError(f'stride frequency must be > 0, got {f!r}')
        self._freq.retarget(float(f))

    @property
    def target_frequency(self):
        """The stride frequency a ramp in progress goes to."""
        return self._freq.end

    def command_velocity(self):
        """The present command (vx, vy, wz); none: the gait's own step forward."""
        f, step = self.stride_frequency, float(self.current_shape()[SHAPE_INDEX['step_length']])
        cmd = command_now(self._cmd, f, step)
        return (step * f, 0.0, 0.0) if cmd is None else tuple(float(c) for c in cmd)

    def asked_stride(self):
        """The stride vector (Sx, Sy, Syaw) a stride that the command a ramp in progress
        goes to asks at the target stride frequency (the target shape's own step forward
        without a command; none when it does not move), before the reach's limit."""
        shape = self._shape.end
        if self._cmd.end is None:
            out = np.array([shape[SHAPE_INDEX['step_length']], 0.0, 0.0])
        else:
            out = np.asarray(gained(self._cmd.end, self.step_gain), dtype=float) / self._freq.end
        return out * shape[SHAPE_INDEX['moving']]

    # -- the batch ----------------------------------------------------------------------

    def run(self, phase, phase_rate=None, dt=0.0, adjust=None):
        """Targets for n samples, ``dt`` seconds apart, the first ``dt`` after the present
        (the ramps advance by ``dt`` a sample first, like ``PatternGenerator.run``).
        ``phase``: (n, legs) leg phases in cycles (any real: taken mod 1); ``phase_rate``:
        (n, legs) in 1/s (None: no velocities). Never NaN: a non-finite phase is read
        as 0. ``adjust``: a ``feedback.Feedback`` acting on the stride and the feet (its
        ``network_rate``, the phase rates before it acted, sets the rate compensation)."""
        phase = np.atleast_2d(np.asarray(phase, dtype=float))
        n = phase.shape[0]
        phase = np.where(np.isfinite(phase), phase, 0.0)
        rate = (np.zeros_like(phase) if phase_rate is None else
                np.where(np.isfinite(phase_rate), np.asarray(phase_rate, dtype=float), 0.0))
        # the ramps: the stride frequency's (in strides at its target frequency), then the
        # shaping's and the command's, in the strides the samples take
        f_prog = self._freq.progress + np.arange(1, n + 1) * dt * self._freq.end
        f = self._freq.value_at(f_prog)
        adv = np.cumsum(dt * f)
        shapes = self._shape.value_at(self._shape.progress + adv)
        strides = stride_vectors(shapes, f, gained(self._cmd.start, self.step_gain),
                                 gained(self._cmd.end, self.step_gain),
                                 self._cmd.weight_at(self._cmd.progress + adv), adjust)
        self._freq.move_to(f_prog[-1])
        self._shape.advance(adv[-1])
        self._cmd.advance(adv[-1])
        scale = None
        if self.rate_compensation and phase_rate is not None:
            # (the reference: the network's rate, before the feedback's events)
            base = rate if adjust is None or adjust.network_rate is None else np.where(
                np.isfinite(adjust.network_rate), adjust.network_rate, 0.0)
            scale = stride_scale(base, f, *self.rate_compensation)
        return self.targets(phase, rate, shapes, strides, scale, adjust=adjust)

    def targets(self, phase, rate, shapes, strides, scale=None, adjust=None):
        """Targets for given shaping vectors (n, len(PARAMS)), stride vectors (n, 3) and
        per-leg stride factors (n, legs) or None (``run`` computes them); the clamped
        targets and the feet out of reach counted. ``adjust``: a ``Feedback`` moving the
        feet."""
        out = self.draw(phase, rate, shapes, strides, scale, adjust=adjust)
        self.clamped_total += out.clamped
        self.unreachable_total += out.unreachable
        return out

    def draw(self, phase, rate, shapes, strides, scale=None, roll=None, adjust=None):
        """``targets`` without counting (the output stage's state untouched); ``roll``:
        with the rolling foot or not (None: ``foot_roll``); ``adjust``: a ``Feedback``
        moving the feet."""
        roll = self.foot_roll if roll is None else roll
        n, legs = phase.shape
        col = {name: shapes[:, i, None] for name, i in SHAPE_INDEX.items()}
        sx, sy, syaw = (strides[:, i, None] for i in range(3))
        if scale is not None:
            sx, sy, syaw = sx * scale, sy * scale, syaw * scale
        # stance points of this sample's shape
        px = self._feet0[:, 0] + col['foot_forward']
        py = self._feet0[:, 1] + self._side * col['stance_width']
        radius = self.profile.body.foot_radius
        path = foot_path(phase, col, px, py, radius, (sx, sy, syaw), ends=roll)
        foot, dfoot, stance = path.foot, path.dfoot, path.stance
        if roll:
            q3, dq3, _ = roll_inputs(self.kin, path)
            dx, ddx = roll_offsets(radius, q3, dq3, path, 1.0 - col['duty'])
            foot, dfoot = foot.copy(), dfoot.copy()
            foot[..., 0] += dx
            dfoot[..., 0] += ddx
        vel = dfoot * rate[..., None]
        if adjust is not None:
            foot, vel = adjust.feet(phase, rate, col, px, foot, vel, radius)
        q_kin, unreachable = self.kin.ik(foot)
        qd_kin = self.kin.joint_velocity(q_kin, vel)
        q = self._sign * q_kin + self._zero
        qd = self._sign * qd_kin
        lo, hi = self._lower, self._upper
        out = (q < lo) | (q > hi)
        q = np.clip(q, lo, hi)
        qd = np.where(out | unreachable[..., None], 0.0, qd)   # not following: no speed
        clamped, unreach = int(np.count_nonzero(out)), int(np.count_nonzero(unreachable))
        limited = np.any(out, axis=(1, 2)) | np.any(unreachable, axis=1)
        return Targets(q, qd, foot, vel, stance, strides, clamped, unreach, limited)

    def stance_pose(self):
        """The joint targets (legs, 3) of the present shape with every foot at its stance
        point (what ``stand`` converges to)."""
        shapes = self.current_shape()[None, :]
        zeros = np.zeros((1, self.legs))
        return self.targets(zeros, zeros, shapes, np.zeros((1, 3))).q[0]

    def save(self):
        return (self._shape.save(), self._freq.save(), self._cmd.save(), self.gait,
                dict(self.overrides), self.duty_limit, self.step_gain)

    def restore(self, saved):
        shape, freq, cmd, self.gait, overrides, self.duty_limit, self.step_gain = saved
        self._shape.restore(shape)
        self._freq.restore(freq)
        self._cmd.restore(cmd)
        self.overrides = dict(overrides)


def gained(cmd, gain):
    """A command triple with its forward velocity times ``gain`` (None stays None)."""
    if cmd is None or gain == 1.0:
        return cmd
    return (cmd[0] * gain,) + tuple(cmd[1:])


def command_now(ramp, f, step):
    """A command ramp's present value as a velocity triple or None (``f``: the stride
    frequency, ``step``: the shape's own step, for a ramp from or to None)."""
    r = ramp.weight
    if r >= 1.0 or ramp.start == ramp.end:
        return ramp.end
    if ramp.start is None or ramp.end is None:
        # mixing the gait's own step with a velocity: freeze the mix as a velocity
        a = (step * f, 0.0, 0.0) if ramp.start is None else ramp.start
        b = (step * f, 0.0, 0.0) if ramp.end is None else ramp.end
    else:
        a, b = ramp.start, ramp.end
    return tuple((1.0 - r) * x + r * y for x, y in zip(a, b))


def stride_limit(reach, duty):
    """The longest stride (m) a leg draws with its foot at most ``reach`` either way of its
    stance point over a stance share ``duty`` of the stride (scalars or arrays)."""
    return 2.0 * reach / duty


def stride_vectors(shapes, f, start, end, weight, adjust=None):
    """Stride vectors (n, 3): (Sx, Sy, Syaw) a stride for shaping vectors (n, len(PARAMS)) at
    stride frequencies ``f`` (n,), the command ramp from ``start`` to ``end`` (velocity
    triples, or None: the shape's own step forward) at ``weight`` (n,), limited by the
    reach; with ``adjust`` (a ``Feedback``) its velocity correction added before the
    limit."""
    n = shapes.shape[0]
    step = shapes[:, SHAPE_INDEX['step_length']]

    def of(cmd):
        if cmd is None:
            return np.stack([step, np.zeros(n), np.zeros(n)], axis=1)
        return np.asarray(cmd)[None, :] / f[:, None]

    s = (1.0 - weight)[:, None] * of(start) + weight[:, None] * of(end)
    duty = shapes[:, SHAPE_INDEX['duty']]
    lim_x = stride_limit(shapes[:, SHAPE_INDEX['reach_x']], duty)
    lim_y = stride_limit(shapes[:, SHAPE_INDEX['reach_y']], duty)
    if adjust is not None:
        s = adjust.correct_strides(s, f, np.stack([lim_x, lim_y], axis=1))
    s[:, 0] = np.clip(s[:, 0], -lim_x, lim_x)
    s[:, 1] = np.clip(s[:, 1], -lim_y, lim_y)
    lim = shapes[:, SHAPE_INDEX['max_yaw_step']]
    s[:, 2] = np.clip(s[:, 2], -lim, lim)
    s *= shapes[:, SHAPE_INDEX['moving'], None]
    return s
