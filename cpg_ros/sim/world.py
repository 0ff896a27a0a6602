"""The offline physics loop: CPG engine -> output stage -> joint PD -> MuJoCo, and metrics.

``simulate`` builds the robot from its profile (``model``), stands it on the ground in the
stance pose, holds that for ``settle`` seconds, then runs ``Locomotion`` (the network on
the gait's limit cycle, the shaping blended in from the stand over one stride: a standing
start) and tracks its joint targets with a plain joint-space PD controller,

    tau = kp (q* - q) + kd (qd* - qd),   clipped to each joint's torque limit,

kp = 100 N m/rad, kd = 2 N m s/rad on every joint by default (not the profile's, so that
profiles are compared under one controller), one physics step of 2 ms per control step.
Targets are computed a batch at a time (``batch`` steps, as the node would). Gait switches
and a velocity command can be given; metrics are measured over the run (see
``simulate``). ``kp='profile'`` / ``kd='profile'`` take the profile's recommended gains
instead (for bodies the Go2's gains do not suit, e.g. Gymnasium's Ant).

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
    world.fallen()                       # below the fall height, or tilt beyond 60 deg
"""

import functools
import math
import time

import numpy as np

from cpg_ros.body.locomotion import Locomotion
from cpg_ros.sim import model as sim_model

KP, KD = 100.0, 2.0
FALL_TILT = 60.0                      # degrees: beyond this the robot has fallen
ACCEPT_HEIGHT, ACCEPT_TILT = 0.16, 40.0   # the stricter acceptance limits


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
    n = profile.n_legs * profile.n_joints
    out = []
    for value, attr in ((kp, 'kp'), (kd, 'kd')):
        if isinstance(value, str):
            if value != 'profile':
                raise ValueError(f"gains: a number or 'profile', got {value!r}")
            out.append(getattr(profile, attr).reshape(-1).astype(float))
        else:
            out.append(np.broadcast_to(np.asarray(value, dtype=float), (n,)).copy())
    return out[0], out[1]


def euler(quat):
    """Roll, pitch, yaw (rad) of MuJoCo quaternions (w, x, y, z), (..., 4)."""
    w, x, y, z = (quat[..., i] for i in range(4))
    roll = np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = np.arcsin(np.clip(2 * (w * y - z * x), -1.0, 1.0))
    yaw = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return roll, pitch, yaw


class World:
    """One robot on flat ground under PD control of its joints (see the module docstring).

    ``kp``, ``kd``: numbers (every joint), arrays (per joint, flat) or ``'profile'``."""

    def __init__(self, profile, kp=KP, kd=KD, timestep=sim_model.TIMESTEP):
        import mujoco
        self.mujoco = mujoco
        self.profile = profile
        path = sim_model.external_path(profile)
        self.external = path is not None
        if self.external:
            self.model = _external_model(str(path), timestep)
        else:
            xml = sim_model.mjcf(profile, timestep=timestep)
            self.model = _model_for((profile.path, profile.name, timestep), xml)
        self.data = mujoco.MjData(self.model)
        m = self.model
        obj = mujoco.mjtObj
        names = profile.joint_names()
        jid = [self._id(obj.mjOBJ_JOINT, n, 'joint') for n in names]
        self.qadr = np.array([m.jnt_qposadr[j] for j in jid])
        self.vadr = np.array([m.jnt_dofadr[j] for j in jid])
        self.foot_geoms = np.array([self._id(obj.mjOBJ_GEOM, leg.foot_geom or
                                             f'{leg.name}_foot', 'foot geom')
                                    for leg in profile.legs])
        self.floor = self._id(obj.mjOBJ_GEOM, 'floor', 'geom')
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
        self.torque = profile.torque.reshape(-1)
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
        if self.external:      # the feet's lowest points from the profile's kinematics
            feet = self.profile.kinematics().fk(self.profile.to_kinematic(pose))
            lowest = 1.0 + np.min(feet[:, 2]) - self.profile.foot_radius
        else:
            lowest = np.min(d.geom_xpos[self.foot_geoms, 2]) - self.profile.foot_radius
        d.qpos[r + 2] = 1.0 - lowest + 1e-4
        mj.mj_forward(m, d)

    def reset_stance(self):
        """``reset`` in the profile's stance pose; returns the pose (legs, joints)."""
        pose = self.profile.stance_pose()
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
        """Per leg in cell order: the floor's normal force on its foot (N)."""
        d = self.data
        out = np.zeros(len(self.foot_geoms))
        for c in range(d.ncon):
            g1, g2 = d.contact.geom[c]
            if g1 == self.floor:
                g1, g2 = g2, g1
            elif g2 != self.floor:
                continue
            hit = np.flatnonzero(self.foot_geoms == g1)
            if hit.size:
                self.mujoco.mj_contactForce(self.model, d, c, self._force)
                out[hit[0]] += self._force[0]
        return out

    def fallen(self):
        """The trunk below the profile's fall height, or rolled or pitched beyond 60 deg."""
        pos, quat = self.base()
        roll, pitch, _ = euler(quat)
        return bool(pos[2] < self.profile.fall_height
                    or math.degrees(max(abs(roll), abs(pitch))) > FALL_TILT)

    def contacts(self):
        """Per leg: its foot touches the floor."""
        d = self.data
        out = np.zeros(len(self.foot_geoms), dtype=bool)
        n = d.ncon
        if n:
            g = d.contact.geom[:n]
            for i, fg in enumerate(self.foot_geoms):
                out[i] = bool(np.any(((g[:, 0] == fg) & (g[:, 1] == self.floor))
                                     | ((g[:, 1] == fg) & (g[:, 0] == self.floor))))
        return out

    def base(self):
        """The trunk's position (m, world) and orientation (quaternion w, x, y, z)."""
        d = self.data
        r = self.root_q
        return d.qpos[r:r + 3].copy(), d.qpos[r + 3:r + 7].copy()


def _path_speed(pos, a, b, dt, every=0.1):
    """Mean speed along the path (m/s) between steps a and b, from positions every 0.1 s
    (the stride's sway averaged out)."""
    k = max(1, int(round(every / dt)))
    p = pos[a:b + 1:k, :2]
    if len(p) < 2:
        return float('nan')
    return float(np.sum(np.hypot(*np.diff(p, axis=0).T)) / ((len(p) - 1) * k * dt))


def _wrap(a):
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def simulate(profile, gait, stride_frequency, seconds, switches=(), cmd_vel=None,
             settle=0.3, warmup=None, batch=12, kp=KP, kd=KD, library=None,
             start_strides=3.0, generator_options=None, record=False, stop_on_fall=True,
             snapshots=()):
    """Run ``gait`` at ``stride_frequency`` strides/s for ``seconds`` (after ``settle``
    seconds standing) and measure.

    ``switches``: [(gait, t), ...] switch to ``gait`` at ``t`` seconds after the start;
    ``cmd_vel``: (vx, vy, wz) body velocity command (m/s, m/s, rad/s; None: the gait's own
    step length forward); ``warmup``: seconds at the start not measured (default: the
    standing start's blend and one stride more, at least 1 s); ``batch``: control steps
    whose targets are computed together;
    ``start_strides``: strides over which the gait's shaping grows from the stand;
    ``generator_options``: for the ``PatternGenerator`` (e.g. ``transition_strides``);
    ``kp``, ``kd``: numbers or ``'profile'`` (the profile's recommended gains);
    ``snapshots``: times (s after the start) at which to keep the whole MuJoCo state
    (``qpos``, for pictures).

    Returns a dict: ``speed`` (m/s along the initial heading), ``bl_per_stride`` (speed /
    stride frequency / body length), ``lateral_speed`` (m/s, across the initial heading)
    and ``lateral_drift`` (m, across it over the measured time, from ``measured_from``
    s),
    ``heading_drift`` (deg, yaw at the end less at the start; with a command turning,
    ``yaw_rate`` rad/s tells the turn), ``path_speed`` (m/s along the path, for turns),
    ``max_roll``/``max_pitch`` (deg, after the warm-up), ``max_tilt`` (deg, all along),
    ``duty`` (per leg, the share of measured time its foot touches the ground),
    ``duty_commanded`` (the same from the output stage's stance flags),
    ``fell`` (base below the profile's fall height or tilt beyond 60 deg) and ``fell_at``
    (s), ``accepted`` (base above 0.16 m and tilt within 40 deg all along), ``min_height``,
    ``clamped`` (joint targets clamped to limits), ``unreachable`` (foot targets outside
    the workspace), ``tracking_rms`` / ``tracking_max`` (rad: the joints' distance from
    their position targets after each step, RMS and largest, after the warm-up),
    ``segments`` (per gait between switches, from the end of the switch: speed,
    BL/stride, heading drift), ``wall`` (s). With ``record`` also the time
    series (``trace``); with ``snapshots`` a list ``snapshots`` of (t, qpos).
    """
    wall0 = time.perf_counter()
    world = World(profile, kp, kd)
    switches = sorted(((g, float(t)) for g, t in switches), key=lambda s: s[1])
    loco = Locomotion(profile, gait, stride_frequency, library=library, start='cycle',
                      start_strides=start_strides, generator_options=generator_options)
    if cmd_vel is not None:
        loco.set_command(*cmd_vel, ramp=False)
    pose = loco.output.stance_pose()
    world.reset(pose)
    q_stand = pose.reshape(-1)
    zeros = np.zeros_like(q_stand)
    for _ in range(int(round(settle / world.dt))):
        world.step(q_stand, zeros)
    dt = world.dt
    steps = int(round(seconds / dt))
    if warmup is None:
        warmup = max(1.0, (start_strides + 1.0) / stride_frequency)
    warm = min(int(round(warmup / dt)), steps - 1)
    pos = np.empty((steps + 1, 3))
    quat = np.empty((steps + 1, 4))
    contact = np.zeros((steps + 1, profile.n_legs), dtype=bool)
    stance_cmd = np.zeros((steps + 1, profile.n_legs), dtype=bool)
    pos[0], quat[0] = world.base()
    contact[0] = world.contacts()
    events = [(int(round(t / dt)), g) for g, t in switches]
    keep = {int(round(t / dt)): float(t) for t in snapshots if 0.0 <= t <= seconds}
    kept = [(0.0, world.data.qpos.copy())] if 0 in keep else []
    clamped = unreachable = 0
    n_joints = len(world.qadr)
    err2, err_max, n_err = np.zeros(n_joints), np.zeros(n_joints), 0
    fell_at, done = None, steps
    i = 0
    while i < steps:
        while events and events[0][0] <= i:
            loco.switch(events.pop(0)[1])
        n = min(batch, steps - i)
        if events:
            n = max(1, min(n, events[0][0] - i))
        b = loco.run(dt, n)
        q_t, qd_t = b.targets.flat()
        clamped += b.targets.clamped
        unreachable += b.targets.unreachable
        for k in range(n):
            world.step(q_t[k], qd_t[k])
            j = i + k + 1
            if j > warm:
                e = q_t[k] - world.data.qpos[world.qadr]
                err2 += e * e
                err_max = np.maximum(err_max, np.abs(e))
                n_err += 1
            pos[j], quat[j] = world.base()
            contact[j] = world.contacts()
            stance_cmd[j] = b.targets.stance[k]
            if j in keep:
                kept.append((keep[j], world.data.qpos.copy()))
        roll, pitch, _ = euler(quat[i + 1:i + n + 1])
        bad = ((pos[i + 1:i + n + 1, 2] < profile.fall_height)
               | (np.degrees(np.maximum(np.abs(roll), np.abs(pitch))) > FALL_TILT))
        i += n
        if fell_at is None and np.any(bad):
            fell_at = (i - n + 1 + int(np.argmax(bad))) * dt
            if stop_on_fall:
                done = i
                break
    pos, quat, contact, stance_cmd = (a[:done + 1] for a in (pos, quat, contact, stance_cmd))
    roll, pitch, yaw = euler(quat)
    yaw_u = np.unwrap(yaw)
    t = np.arange(done + 1) * dt
    heading0 = yaw_u[0]

    def window(a, b):
        a, b = min(a, done), min(b, done)
        if b - a < 2:
            return None
        dpos = pos[b, :2] - pos[a, :2]
        c, s = math.cos(heading0), math.sin(heading0)
        fwd = (c * dpos[0] + s * dpos[1]) / ((b - a) * dt)
        lat = (-s * dpos[0] + c * dpos[1]) / ((b - a) * dt)
        return fwd, lat, (yaw_u[b] - yaw_u[a]) / ((b - a) * dt)

    meas = window(warm, done)
    f = stride_frequency
    bl = profile.body_length
    out = {'robot': profile.name, 'gait': gait, 'stride_frequency': f, 'seconds': seconds,
           'cmd_vel': cmd_vel, 'switches': switches}
    if meas is not None:
        fwd, lat, yaw_rate = meas
        out.update(speed=fwd, bl_per_stride=fwd / f / bl, lateral_speed=lat,
                   yaw_rate=yaw_rate, lateral_drift=lat * (min(done, steps) - warm) * dt)
    else:
        out.update(speed=float('nan'), bl_per_stride=float('nan'),
                   lateral_speed=float('nan'), yaw_rate=float('nan'),
                   lateral_drift=float('nan'))
    out['measured_from'] = min(warm, done) * dt
    after = slice(min(warm, done), done + 1)
    tilt = np.degrees(np.maximum(np.abs(roll), np.abs(pitch)))
    out.update(
        heading_drift=math.degrees(yaw_u[-1] - heading0),
        max_heading_drift=math.degrees(float(np.max(np.abs(yaw_u - heading0)))),
        max_roll=float(np.degrees(np.max(np.abs(roll[after])))),
        max_pitch=float(np.degrees(np.max(np.abs(pitch[after])))),
        duty={leg: float(np.mean(contact[after, k])) for k, leg in
              enumerate(profile.leg_names())},
        duty_commanded={leg: float(np.mean(stance_cmd[after, k])) for k, leg in
                        enumerate(profile.leg_names())},
        fell=fell_at is not None, fell_at=fell_at,
        min_height=float(np.min(pos[:, 2])),
        accepted=bool(fell_at is None and np.min(pos[:, 2]) > ACCEPT_HEIGHT
                      and np.max(tilt) <= ACCEPT_TILT),
        max_tilt=float(np.max(tilt)),
        distance=float(np.hypot(*(pos[-1, :2] - pos[0, :2]))),
        path_speed=_path_speed(pos, warm, done, dt),
        clamped=clamped, unreachable=unreachable,
        tracking_rms=float(np.sqrt(np.mean(err2) / n_err)) if n_err else float('nan'),
        tracking_max=float(np.max(err_max)) if n_err else float('nan'))
    # per segment between switches (the switch itself, transition and release, not
    # measured)
    bounds = [0] + [int(round(ts / dt)) for _, ts in switches] + [steps]
    settle_strides = loco.generator.transition_strides + loco.generator.hold_strides
    names = [gait] + [g for g, _ in switches]
    segs = []
    for k, name in enumerate(names):
        a = bounds[k] + (warm if k == 0 else int(round(settle_strides / f / dt)))
        w = window(a, bounds[k + 1])
        if w is None:
            segs.append({'gait': name, 'speed': float('nan'), 'bl_per_stride': float('nan'),
                         'heading_drift': float('nan')})
            continue
        segs.append({'gait': name, 'speed': w[0], 'bl_per_stride': w[0] / f / bl,
                     'heading_drift': math.degrees(yaw_u[min(bounds[k + 1], done)]
                                                   - yaw_u[min(a, done)])})
    out['segments'] = segs
    out['wall'] = time.perf_counter() - wall0
    if keep:
        out['snapshots'] = kept
    if record:
        out['trace'] = {'t': t, 'pos': pos, 'roll': roll, 'pitch': pitch, 'yaw': yaw_u,
                        'contact': contact, 'stance': stance_cmd}
    return out
