"""The offline physics loop: CPG engine -> output stage -> joint PD -> MuJoCo, and metrics.

``simulate`` builds the robot from its profile (``model``), stands it on the ground in the
stance pose, holds that for ``settle`` seconds, then runs ``Locomotion`` (the network on
the gait's limit cycle, the shaping blended in from the stand over ``start_strides``: a
standing start) and tracks its joint targets with a plain joint-space PD controller,

    tau = kp (q* - q) + kd (qd* - qd),   clipped to each joint's torque limit,

kp = 100 N m/rad, kd = 2 N m s/rad on every joint by default (not the profile's, so that
profiles are compared under one controller), one physics step of 2 ms per control step.
Targets are computed a batch at a time (``batch`` steps, as the node would). Gait switches
and a velocity command can be given; the run's ``RunMetrics`` (``sim/metrics.py``) are
measured against the profile's criteria (fall and acceptance limits). ``kp='profile'`` /
``kd='profile'`` take the profile's recommended gains instead (for bodies the Go2's gains
do not suit, e.g. Gymnasium's Ant).

``World`` is the step-by-step API (what a ROS node simulating the robot uses)::

    world = World(profile, kp='profile', kd='profile')   # gains: numbers or the profile's
    pose = world.reset_stance()          # on the ground in the stance pose (legs, joints)
    world.step(q_target, qd_target)      # one physics step of PD tracking (flat arrays,
                                         # the profile's joint order; ValueError if not
                                         # finite or of the wrong length)
    world.time                           # simulated seconds since the reset
    q, qd, effort = world.joint_states() # measured, flat, the profile's joint order
    pos, quat = world.base()             # trunk position (m), quaternion (w, x, y, z)
    lin, ang = world.base_twist()        # m/s, rad/s: world frame (frame='body': trunk's)
    world.contacts()                     # per leg in cell order: the foot touches
    world.foot_forces()                  # per leg in cell order: normal force (N)
    world.imu()                          # orientation against gravity, gyro, specific force
    world.push(forward, left)            # add a velocity (m/s) to the trunk
    world.fallen()                       # below the profile's fall height or beyond its
                                         # fall tilt
"""

import dataclasses
import functools
import math
import time

import numpy as np

from cpg_ros.body.leg_dynamics import leg_inertia
from cpg_ros.body.locomotion import Locomotion
from cpg_ros.body.tracking_estimator import TrackingEstimator
from cpg_ros.sim import metrics
from cpg_ros.sim import model as sim_model
from cpg_ros.sim import sensors
from cpg_ros.sim.metrics import euler
from cpg_ros.sim.terrain import GROUND_PREFIX

KP, KD = 100.0, 2.0


@functools.lru_cache(maxsize=8)
def _model_for(key, xml):
    import mujoco
    return mujoco.MjModel.from_xml_string(xml)


@functools.lru_cache(maxsize=4)
def _external_model(path, timestep):
    import mujoco
    m = mujoco.MjModel.from_xml_path(path)
    m.opt.timestep = timestep
    return m


def gains(profile, kp=KP, kd=KD):
    """PD gains per joint (flat, the profile's order): numbers, or ``'profile'`` for the
    profile's recommended ones."""
    n = profile.body.n_legs * profile.body.n_joints
    out = []
    for value, attr in ((kp, 'kp'), (kd, 'kd')):
        if isinstance(value, str):
            if value != 'profile':
                raise ValueError(f"gains: a number or 'profile', got {value!r}")
            out.append(getattr(profile.controller, attr).reshape(-1).astype(float))
        else:
            out.append(np.broadcast_to(np.asarray(value, dtype=float), (n,)).copy())
    return out[0], out[1]


def _level_quat(gravity):
    """The rotation (quaternion w, x, y, z) taking the floor frame to the level frame,
    whose z axis is against ``gravity``."""
    up = -np.asarray(gravity, dtype=float)
    norm = np.linalg.norm(up)
    if norm == 0.0:
        return np.array([1.0, 0.0, 0.0, 0.0])
    up /= norm
    axis = np.cross(up, (0.0, 0.0, 1.0))
    s, c = np.linalg.norm(axis), up[2]
    if s < 1e-12:
        return np.array([1.0, 0.0, 0.0, 0.0])
    angle = math.atan2(s, c)
    axis /= s
    return np.concatenate([[math.cos(0.5 * angle)], math.sin(0.5 * angle) * axis])


class World:
    """One robot on flat ground under PD control of its joints (see the module docstring).

    ``kp``, ``kd``: numbers (every joint), arrays (per joint, flat) or ``'profile'``;
    ``joint_dynamics``: the generated model's joint armature, damping and friction loss
    instead of the profile's (a mapping of any of them, every joint); ``terrain``: a
    ``terrain.Terrain`` (None: flat); ``payload``: kg on the trunk."""

    def __init__(self, profile, kp=KP, kd=KD, timestep=sim_model.TIMESTEP,
                 joint_dynamics=None, terrain=None, payload=0.0):
        import mujoco
        self.mujoco = mujoco
        self.profile = profile
        self.terrain = terrain
        path = sim_model.external_path(profile)
        self.external = path is not None
        if self.external:
            if joint_dynamics:
                raise ValueError(f'{profile.name}: its own model keeps its joint dynamics')
            if terrain is not None or payload:
                raise sim_model.ModelError(f'{profile.name}: terrain and payload need a '
                                           'generated model')
            self.model = _external_model(str(path), timestep)
        else:
            if joint_dynamics:
                profile = dataclasses.replace(
                    profile, controller=profile.controller.with_dynamics(**joint_dynamics))
            xml = sim_model.mjcf(profile, timestep=timestep, terrain=terrain,
                                 payload=payload)
            self.model = _model_for((profile.path, profile.name, timestep), xml)
        self.data = mujoco.MjData(self.model)
        m = self.model
        obj = mujoco.mjtObj
        names = profile.body.joint_names()
        jid = [self._id(obj.mjOBJ_JOINT, n, 'joint') for n in names]
        self.qadr = np.array([m.jnt_qposadr[j] for j in jid])
        self.vadr = np.array([m.jnt_dofadr[j] for j in jid])
        self.foot_geoms = np.array([self._id(obj.mjOBJ_GEOM, leg.foot_geom or
                                             f'{leg.name}_foot', 'foot geom')
                                    for leg in profile.body.legs])
        self.floor = self._id(obj.mjOBJ_GEOM, 'floor', 'geom')
        # the ground: the floor and the terrain's boxes
        self._ground = np.zeros(m.ngeom, dtype=bool)
        self._ground[self.floor] = True
        for g in range(m.ngeom):
            name = mujoco.mj_id2name(m, obj.mjOBJ_GEOM, g) or ''
            self._ground[g] |= name.startswith(GROUND_PREFIX)
        self.gravity = m.opt.gravity.copy()
        self._level = _level_quat(self.gravity)
        self._last_lin = np.zeros(3)
        free = [j for j in range(m.njnt) if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE]
        if not free:
            raise sim_model.ModelError(f'{profile.name}: the model has no free joint')
        self.root_q = int(m.jnt_qposadr[free[0]])
        self.root_v = int(m.jnt_dofadr[free[0]])
        # the actuator of every joint (a motor on it) and its gear: ctrl = torque / gear
        act = np.full(len(names), -1)
        for a in range(m.nu):
            if m.actuator_trntype[a] == mujoco.mjtTrn.mjTRN_JOINT:
                hit = np.flatnonzero(np.asarray(jid) == m.actuator_trnid[a, 0])
                act[hit] = a
        if np.any(act < 0):
            missing = [names[i] for i in np.flatnonzero(act < 0)]
            raise sim_model.ModelError(f'{profile.name}: no motor on joint(s) '
                                       f'{", ".join(missing)}')
        self.actuators = act
        self.gear = m.actuator_gear[act, 0].copy()
        self.kp, self.kd = gains(profile, kp, kd)
        self.torque = profile.controller.torque.reshape(-1)
        self.dt = m.opt.timestep
        self._force = np.zeros(6)

    def _id(self, kind, name, what):
        i = self.mujoco.mj_name2id(self.model, kind, name)
        if i < 0:
            raise sim_model.ModelError(f'{self.profile.name}: the model has no {what} '
                                       f'{name!r}')
        return i

    def reset(self, pose):
        """Stand the robot on the ground with joint angles ``pose`` (legs, joints)."""
        mj, m, d = self.mujoco, self.model, self.data
        mj.mj_resetData(m, d)
        pose = np.asarray(pose, dtype=float)
        d.qpos[self.qadr] = pose.reshape(-1)
        r = self.root_q
        d.qpos[r:r + 3] = (0.0, 0.0, 1.0)
        d.qpos[r + 3:r + 7] = (1.0, 0.0, 0.0, 0.0)
        mj.mj_kinematics(m, d)
        body = self.profile.body
        if self.external:      # the feet's lowest points from the profile's kinematics
            feet = body.kinematics().fk(body.to_kinematic(pose))
            lowest = 1.0 + np.min(feet[:, 2]) - body.foot_radius
        else:
            lowest = np.min(d.geom_xpos[self.foot_geoms, 2]) - body.foot_radius
        ground = 0.0 if self.terrain is None else self.terrain.start_height()
        d.qpos[r + 2] = 1.0 - lowest + 1e-4 + ground
        mj.mj_forward(m, d)
        self._last_lin = np.zeros(3)

    def reset_stance(self):
        """``reset`` in the profile's stance pose (its shaping defaults); returns the pose
        (legs, joints)."""
        pose = self.profile.body.stance_pose(self.profile.shaping.default)
        self.reset(pose)
        return pose

    def step(self, q_target, qd_target):
        """One physics step tracking the targets (flat, the profile's joint order):
        tau = kp (q* - q) + kd (qd* - qd), clipped to the torque limits. Refuses (ValueError)
        targets that are not finite or not one per joint: nothing non-finite reaches the
        physics."""
        d = self.data
        q_target = np.asarray(q_target, dtype=float)
        qd_target = np.asarray(qd_target, dtype=float)
        n = len(self.qadr)
        if q_target.shape != (n,) or qd_target.shape != (n,):
            raise ValueError(f'targets: expected {n} positions and velocities, got shapes '
                             f'{q_target.shape} and {qd_target.shape}')
        if not (np.isfinite(q_target).all() and np.isfinite(qd_target).all()):
            raise ValueError('targets: not finite')
        q, qd = d.qpos[self.qadr], d.qvel[self.vadr]
        tau = self.kp * (q_target - q) + self.kd * (qd_target - qd)
        np.clip(tau, -self.torque, self.torque, out=tau)
        d.ctrl[self.actuators] = tau / self.gear
        self._last_lin[:] = d.qvel[self.root_v:self.root_v + 3]
        self.mujoco.mj_step(self.model, d)

    @property
    def time(self):
        return float(self.data.time)

    def joint_states(self):
        """Measured joint positions (rad), velocities (rad/s) and actuator torques (N m),
        flat, the profile's joint order."""
        d = self.data
        return (d.qpos[self.qadr].copy(), d.qvel[self.vadr].copy(),
                d.qfrc_actuator[self.vadr].copy())

    def base_twist(self, frame='world'):
        """The trunk's linear (m/s) and angular (rad/s) velocity, in the world frame or
        (``frame='body'``) the trunk's own."""
        d = self.data
        v = d.qvel[self.root_v:self.root_v + 6]
        lin, ang_body = v[0:3].copy(), v[3:6].copy()      # MuJoCo: linear in the world,
        rot = np.empty(9)                                 # angular in the body frame
        self.mujoco.mju_quat2Mat(rot, d.qpos[self.root_q + 3:self.root_q + 7])
        rot = rot.reshape(3, 3)
        if frame == 'body':
            return rot.T @ lin, ang_body
        if frame != 'world':
            raise ValueError(f"frame: 'world' or 'body', got {frame!r}")
        return lin, rot @ ang_body

    def foot_forces(self):
        """Per leg in cell order: the ground's normal force on its foot (N)."""
        d = self.data
        out = np.zeros(len(self.foot_geoms))
        for c in range(d.ncon):
            g1, g2 = d.contact.geom[c]
            if self._ground[g1]:
                g1, g2 = g2, g1
            elif not self._ground[g2]:
                continue
            hit = np.flatnonzero(self.foot_geoms == g1)
            if hit.size:
                self.mujoco.mj_contactForce(self.model, d, c, self._force)
                out[hit[0]] += self._force[0]
        return out

    def fallen(self):
        """The trunk below the profile's fall height, or rolled or pitched beyond its fall
        tilt."""
        pos, quat = self.base()
        roll, pitch, _ = euler(quat)
        crit = self.profile.criteria
        return bool(pos[2] < crit.fall_height
                    or math.degrees(max(abs(roll), abs(pitch))) > crit.fall_tilt)

    def contacts(self):
        """Per leg: its foot touches the ground (the floor or a terrain box)."""
        d = self.data
        out = np.zeros(len(self.foot_geoms), dtype=bool)
        n = d.ncon
        if n:
            g = d.contact.geom[:n]
            on0, on1 = self._ground[g[:, 0]], self._ground[g[:, 1]]
            for i, fg in enumerate(self.foot_geoms):
                out[i] = bool(np.any(((g[:, 0] == fg) & on1) | ((g[:, 1] == fg) & on0)))
        return out

    def imu(self):
        """What an IMU on the trunk measures: the orientation against gravity (quaternion
        w, x, y, z: level when the trunk is level, whatever the ground's slope), the
        angular velocity (rad/s, trunk frame) and the specific force (m/s^2, trunk frame:
        the acceleration less gravity, over the last physics step)."""
        d = self.data
        quat = d.qpos[self.root_q + 3:self.root_q + 7]
        out = np.empty(4)
        self.mujoco.mju_mulQuat(out, self._level, quat)
        rot = np.empty(9)
        self.mujoco.mju_quat2Mat(rot, quat)
        lin = d.qvel[self.root_v:self.root_v + 3]
        acc = (lin - self._last_lin) / self.dt
        return (out, d.qvel[self.root_v + 3:self.root_v + 6].copy(),
                rot.reshape(3, 3).T @ (acc - self.gravity))

    def push(self, forward, left):
        """Add a velocity (m/s) to the trunk: ``forward`` along its heading, ``left``
        across it (in the floor's plane)."""
        d = self.data
        _, quat = self.base()
        yaw = euler(quat)[2]
        c, s = math.cos(yaw), math.sin(yaw)
        d.qvel[self.root_v] += c * forward - s * left
        d.qvel[self.root_v + 1] += s * forward + c * left

    def base(self):
        """The trunk's position (m, world) and orientation (quaternion w, x, y, z)."""
        d = self.data
        r = self.root_q
        return d.qpos[r:r + 3].copy(), d.qpos[r + 3:r + 7].copy()


def stand(world, pose, seconds):
    """Hold ``pose`` (legs, joints) for ``seconds``."""
    q_stand = pose.reshape(-1)
    zeros = np.zeros_like(q_stand)
    for _ in range(int(round(seconds / world.dt))):
        world.step(q_stand, zeros)


class OnlineDamping:
    """``simulate``'s online adaptation: each batch's targets and the joint states measured
    after each of its steps go to a ``TrackingEstimator`` at the batch's end, whose damping
    the compensation uses from the next batch on (``estimator``: its options)."""

    def __init__(self, loco, estimator=None):
        self.loco = loco
        self.estimator = TrackingEstimator.for_follow(loco.follow, **(estimator or {}))

    def batch(self, targets, q, qd, dt):
        """``targets`` (``Targets``, compensated) and the joint positions and velocities
        measured after each step (n, joints, flat)."""
        n = targets.q.shape[0]
        shape = targets.q.shape
        q, qd = q[:n].reshape(shape), qd[:n].reshape(shape)
        follow = self.loco.follow
        self.estimator.update(targets.q_cmd, targets.qd_cmd, q, qd, dt, swing=~targets.stance,
                              q_ref=targets.q,
                              mass=leg_inertia(follow.body, q, follow.armature))
        self.loco.set_joint_damping(self.estimator.damping)


def simulate(profile, gait, stride_frequency, seconds, switches=(), cmd_vel=None,
             settle=0.3, warmup=None, batch=12, kp=KP, kd=KD, library=None,
             start_strides=3.0, generator_options=None, record=False, stop_on_fall=True,
             snapshots=(), joint_dynamics=None, compensation=None, told=None,
             adaptation=False, estimator=None, terrain=None, payload=0.0, pushes=(),
             feedback=None, inputs=sensors.INPUTS):
    """Run ``gait`` at ``stride_frequency`` strides/s for ``seconds`` (after ``settle``
    seconds standing) and measure: a ``metrics.RunMetrics``.

    ``switches``: [(gait, t), ...] switch to ``gait`` at ``t`` seconds after the start;
    ``cmd_vel``: (vx, vy, wz) body velocity command (m/s, m/s, rad/s; None: the gait's own
    step length forward); ``warmup``: seconds at the start not measured (default: the
    standing start's blend and one stride more, at least 1 s); ``batch``: control steps
    whose targets are computed together;
    ``start_strides``: strides over which the gait's shaping grows from the stand;
    ``generator_options``: for the ``PatternGenerator`` (e.g. ``transition_strides``);
    ``kp``, ``kd``: numbers or ``'profile'`` (the profile's recommended gains);
    ``record``: keep the time series (``trace``); ``stop_on_fall``: end the run at a fall;
    ``snapshots``: times (s after the start) at which to keep the whole MuJoCo state
    (``qpos``, for pictures). ``joint_dynamics``: the model's joint armature, damping and
    friction loss instead of the profile's (a mapping of any of them; the physics only:
    the compensation is still told the profile's); ``compensation``: the output stage's
    joint compensation (None: ``Locomotion``'s default, on where the profile states its
    joints' dynamics), for the PD gains run here; ``told``: the dynamics the compensation
    is told instead of the profile's; ``adaptation``: the compensation's damping estimated
    online from the joint states measured (``OnlineDamping``, ``estimator``: its options).
    The tracking figures are the joints' distance from the path. ``terrain``: a
    ``terrain.Terrain``; ``payload``: kg on the trunk; ``pushes``: ((t, forward, left),
    ...) trunk velocity changes (m/s) at t s after the start; ``feedback``: a
    ``feedback.Feedback`` closing the loop (before each batch it is given the sensors'
    present readings, ``inputs`` of ``sensors.INPUTS``, as a node would from its topics).
    """
    wall0 = time.perf_counter()
    world = World(profile, kp, kd, joint_dynamics=joint_dynamics, terrain=terrain,
                  payload=payload)
    shape = profile.controller.kp.shape
    switches = sorted(((g, float(t)) for g, t in switches), key=lambda s: s[1])
    loco = Locomotion(profile, gait, stride_frequency, library=library, start='cycle',
                      start_strides=start_strides, generator_options=generator_options,
                      compensation=compensation, joint_dynamics=told,
                      gains=(world.kp.reshape(shape), world.kd.reshape(shape)),
                      feedback=feedback)
    if adaptation and not loco.compensated:
        raise ValueError('simulate: the adaptation needs the joint compensation')
    adapt = OnlineDamping(loco, estimator) if adaptation else None
    if cmd_vel is not None:
        loco.set_command(*cmd_vel, ramp=False)
    pose = loco.output.stance_pose()
    world.reset(pose)
    stand(world, pose, settle)
    dt = world.dt
    steps = int(round(seconds / dt))
    if warmup is None:
        warmup = max(1.0, (start_strides + 1.0) / stride_frequency)
    trace = metrics.RunTrace(world, steps, min(int(round(warmup / dt)), steps - 1))
    events = [(int(round(t / dt)), g) for g, t in switches]
    keep = {int(round(t / dt)): float(t) for t in snapshots if 0.0 <= t <= seconds}
    kicks = [(int(round(t / dt)), vx, vy) for t, vx, vy in sorted(pushes)]
    feed = None if feedback is None else (lambda: sensors.feed(world, feedback, inputs))
    done, fell_at, counts, kept = _walk(world, loco, trace, steps, (events, kicks), keep,
                                        batch, adapt, stop_on_fall, feed)
    gen = loco.generator
    run = metrics.Run(gait=gait, stride_frequency=stride_frequency, seconds=seconds,
                      cmd_vel=cmd_vel, switches=switches, dt=dt, steps=steps,
                      done=done if fell_at is not None and stop_on_fall else steps,
                      fell_at=fell_at, settle_strides=gen.transition_strides + gen.hold_strides,
                      clamped=counts[0], unreachable=counts[1])
    damping = None if loco.follow is None else loco.follow.damping.reshape(-1).tolist()
    return metrics.measure(profile, trace, run, time.perf_counter() - wall0,
                           snapshots=kept if keep else None, record=record,
                           joint_damping=damping)


def _walk(world, loco, trace, steps, timed, keep, batch, adapt, stop_on_fall, feed):
    """``simulate``'s loop: (steps run, fall time or None, (clamped, unreachable), the
    snapshots kept). ``timed``: the switches and the pushes, (step, ...) each; ``feed``:
    called before each batch (the sensors to the feedback) or None."""
    events, kicks = timed
    dt = world.dt
    criteria = world.profile.criteria
    kept = [(0.0, world.data.qpos.copy())] if 0 in keep else []
    clamped = unreachable = 0
    fell_at, i = None, 0
    q_meas, qd_meas = (np.empty((batch, len(world.qadr))) for _ in range(2))
    while i < steps:
        while events and events[0][0] <= i:
            loco.switch(events.pop(0)[1])
        while kicks and kicks[0][0] <= i:
            world.push(*kicks.pop(0)[1:])
        n = min(batch, steps - i)
        for pending in (events, kicks):
            if pending:
                n = max(1, min(n, pending[0][0] - i))
        if feed is not None:
            feed()
        b = loco.run(dt, n)
        q_t, _ = b.targets.flat()
        q_s, qd_s = b.targets.commanded()
        clamped += b.targets.clamped
        unreachable += b.targets.unreachable
        for k in range(n):
            world.step(q_s[k], qd_s[k])
            q_meas[k], qd_meas[k] = world.data.qpos[world.qadr], world.data.qvel[world.vadr]
            trace.sample(i + k + 1, world, q_t[k], b.targets.stance[k])
            if i + k + 1 in keep:
                kept.append((keep[i + k + 1], world.data.qpos.copy()))
        if adapt is not None:
            adapt.batch(b.targets, q_meas, qd_meas, dt)
        i += n
        fall = trace.first_fall(i - n + 1, i + 1, criteria) if fell_at is None else None
        if fall is not None:
            fell_at = fall * dt
            if stop_on_fall:
                break
    return i, fell_at, (clamped, unreachable), kept
