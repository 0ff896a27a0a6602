"""The measured state the feedback acts on, from the node's inputs as they arrive.

``Inputs`` keeps the latest of each input, checked: ``joint_states`` (positions,
velocities, efforts, the profile's joint order), ``imu`` (orientation quaternion w, x, y, z
against gravity, angular velocity and linear acceleration in the trunk frame), ``odom``
(the trunk's twist in its own frame), ``foot_forces`` (each foot's normal force, N, cell
order). A non-finite value is dropped (that joint, that component, that foot: the rest is
kept); a quaternion that is not finite or not of unit length (within 10 %) is dropped
whole. Each input carries the time it was measured on the feedback's clock; one older
than ``Gains.stale`` counts as missing.

``StateEstimate.update`` turns them into what the controllers read, once a batch:

- ``roll``, ``pitch`` (rad, + left side up, + nose down; the trunk against gravity, from
  the IMU quaternion), low-passed over ``tilt_strides``; None without a fresh IMU.
- ``velocity`` (m/s, trunk frame), low-passed over ``velocity_strides`` for the speed
  loop and over ``placement_strides`` for the foot placement (``velocity_fast``);
  ``yaw_rate`` (rad/s, about gravity) from the IMU's gyro, else the odometry's,
  low-passed like the speed loop's velocity; None when missing.
- ``load`` (legs,): each foot's normal force as a share of its standing weight
  (m g / legs), from the foot forces if fresh, else from the efforts through the leg
  Jacobians: the ground's force on a foot F balances the joints, tau = -J^T F (statics),
  so F = -J^-T (tau - b qd - f tanh(qd / 0.05)), the joints' own damping b and friction
  f (the profile's leg controller's) taken out first; the normal is F's component
  along gravity when the tilt is known, the leg's inertia times the joints' accelerations
  (differenced between messages) taken out too. NaN where unknown. ``contact`` (legs,): 1
  landed, 0 lifted (hysteresis between ``contact_off`` and ``contact_on``, or
  ``effort_contact_on`` for loads from the efforts), -1 unknown.
- ``feet`` (legs, 3): the feet's positions in the trunk frame from the measured joint
  angles (forward kinematics), NaN rows where unknown; None without fresh joint states.
"""

import math

import numpy as np

from cpg_ros.body.leg_dynamics import inertial_torque, leg_inertia

GRAVITY = 9.81
INPUTS = ('joints', 'imu', 'odom', 'forces')
ACC_SPAN = 0.05        # s: the longest interval the joint accelerations are differenced over


def _vector(value, size, name):
    a = np.asarray(value, dtype=float).reshape(-1)
    if a.size != size:
        raise ValueError(f'{name}: expected {size} values, got {a.size}')
    return a


class Inputs:
    """The latest of each input (see the module docstring). ``now`` is the feedback's
    clock (s); ``age``: how long before ``now`` the values were measured."""

    def __init__(self, profile):
        self.joints = profile.body.n_legs * profile.body.n_joints
        self.legs = profile.body.n_legs
        self.clear()

    def clear(self):
        nan3 = np.full(3, np.nan)
        self.q = np.full(self.joints, np.nan)
        self.qd = np.full(self.joints, np.nan)
        self.qdd = np.zeros(self.joints)
        self.effort = np.full(self.joints, np.nan)
        self.quat = None
        self.gyro, self.accel = nan3.copy(), nan3.copy()
        self.linear, self.angular = nan3.copy(), nan3.copy()
        self.forces = np.full(self.legs, np.nan)
        self.stamp = {k: -math.inf for k in INPUTS}

    @staticmethod
    def _when(now, age):
        age = float(age)
        return now - age if math.isfinite(age) and age >= 0.0 else -math.inf

    def joint_states(self, now, position, velocity=None, effort=None, age=0.0):
        self.q = _vector(position, self.joints, 'joint positions')
        nan = np.full(self.joints, np.nan)
        qd = nan if velocity is None else _vector(velocity, self.joints, 'joint velocities')
        self.effort = nan.copy() if effort is None else _vector(effort, self.joints,
                                                                'joint efforts')
        when = self._when(now, age)
        # the joints' accelerations: the velocities' difference from the last message
        # measured at another time (within ACC_SPAN s), else those of before
        span = when - self.stamp['joints']
        if 1e-6 < span <= ACC_SPAN:
            self.qdd = np.zeros(self.joints)
            np.subtract(qd, self.qd, out=self.qdd,
                        where=np.isfinite(qd) & np.isfinite(self.qd))
            self.qdd /= span
        elif not span > 0.0:
            return self._keep(qd, when)
        else:
            self.qdd = np.zeros(self.joints)
        self.qd = qd
        self.stamp['joints'] = when

    def _keep(self, qd, when):
        """A message at the same time as the last: its values, the accelerations kept."""
        self.qd = qd
        self.stamp['joints'] = max(self.stamp['joints'], when)

    def imu(self, now, orientation=None, angular_velocity=None, linear_acceleration=None,
            age=0.0):
        quat = None
        if orientation is not None:
            quat = _vector(orientation, 4, 'orientation')
            norm = float(np.sqrt(np.sum(quat * quat)))
            quat = quat / norm if math.isfinite(norm) and abs(norm - 1.0) < 0.1 else None
        self.quat = quat
        nan3 = np.full(3, np.nan)
        self.gyro = nan3 if angular_velocity is None else _vector(angular_velocity, 3,
                                                                  'angular velocity')
        self.accel = nan3.copy() if linear_acceleration is None else _vector(
            linear_acceleration, 3, 'linear acceleration')
        self.stamp['imu'] = self._when(now, age)

    def odom(self, now, linear, angular=None, age=0.0):
        self.linear = _vector(linear, 3, 'odometry linear velocity')
        self.angular = (np.full(3, np.nan) if angular is None else
                        _vector(angular, 3, 'odometry angular velocity'))
        self.stamp['odom'] = self._when(now, age)

    def foot_forces(self, now, forces, age=0.0):
        self.forces = _vector(forces, self.legs, 'foot forces')
        self.stamp['forces'] = self._when(now, age)

    def fresh(self, name, now, stale):
        return now - self.stamp[name] <= stale


def tilt(quat):
    """Roll and pitch (rad) of a quaternion (w, x, y, z)."""
    w, x, y, z = quat
    roll = math.atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))
    pitch = math.asin(min(max(2.0 * (w * y - z * x), -1.0), 1.0))
    return roll, pitch


class _LowPass:
    """First-order low-pass per component; a component never seen, or missing, holds
    None/NaN; ``tau`` seconds."""

    def __init__(self, size):
        self.value = np.full(size, np.nan)

    def update(self, x, dt, tau):
        x = np.asarray(x, dtype=float)
        a = 1.0 - math.exp(-dt / tau) if tau > 0.0 else 1.0
        seen = np.isfinite(self.value)
        self.value = np.where(np.isfinite(x), np.where(seen, self.value + a * (x - self.value),
                                                       x), np.nan)
        return self.value


class StateEstimate:
    """What the controllers read (see the module docstring)."""

    def __init__(self, profile):
        self.body = body = profile.body
        self.kin = body.kinematics()
        self.legs, self.n_joints = body.n_legs, body.n_joints
        self.weight = max(body.robot_mass(), 1e-3) * GRAVITY / body.n_legs
        # the joints' own losses (the profile's leg controller), taken out of the efforts
        self.damping = profile.controller.damping
        self.friction = profile.controller.friction_loss
        self.armature = profile.controller.armature
        self._tilt = _LowPass(2)
        self._vel = _LowPass(3)
        self._fast = _LowPass(3)
        self._yaw = _LowPass(1)
        self.reset()

    def reset(self):
        self._tilt.value[:] = np.nan
        self._vel.value[:] = np.nan
        self._fast.value[:] = np.nan
        self._yaw.value[:] = np.nan
        self.roll = self.pitch = None
        self.velocity = self.velocity_fast = None
        self.yaw_rate = None
        self.load = np.full(self.legs, np.nan)
        self.contact = np.full(self.legs, -1, dtype=np.int8)
        self.feet = None

    def update(self, inputs, now, elapsed, stride_frequency, gains):
        """The estimate at ``now`` from ``inputs``, ``elapsed`` s after the last update."""
        f = max(stride_frequency, 1e-3)
        fresh = {k: inputs.fresh(k, now, gains.stale) for k in inputs.stamp}
        if fresh['imu'] and inputs.quat is not None:
            r, p = self._tilt.update(tilt(inputs.quat), elapsed, gains.tilt_strides / f)
            self.roll, self.pitch = float(r), float(p)
        else:
            self._tilt.value[:] = np.nan
            self.roll = self.pitch = None
        lin = inputs.linear if fresh['odom'] else np.full(3, np.nan)
        v = self._vel.update(lin, elapsed, gains.velocity_strides / f)
        vf = self._fast.update(lin, elapsed, gains.placement_strides / f)
        self.velocity = v if np.all(np.isfinite(v[:2])) else None
        self.velocity_fast = vf if np.all(np.isfinite(vf[:2])) else None
        wz = math.nan
        if fresh['imu'] and self.roll is not None:
            # the turn about gravity, not about the tilted trunk's z axis
            wz = float(self.up() @ inputs.gyro)
        elif fresh['imu']:
            wz = inputs.gyro[2]
        if not math.isfinite(wz) and fresh['odom']:
            wz = inputs.angular[2]
        wz = self._yaw.update([wz], elapsed, gains.velocity_strides / f)[0]
        self.yaw_rate = float(wz) if math.isfinite(wz) else None
        self.feet = self._feet(inputs) if fresh['joints'] else None
        contact_on = gains.contact_on
        if fresh['forces']:
            load = inputs.forces / self.weight
        elif fresh['joints']:
            load = self._load_from_efforts(inputs, gains)
            contact_on = gains.effort_contact_on
        else:
            load = np.full(self.legs, np.nan)
        self.load = np.where(np.isfinite(load), load, np.nan)
        known = np.isfinite(self.load)
        on = self.load > contact_on
        off = self.load < gains.contact_off
        prev = self.contact
        held = np.where(prev < 0, self.load > 0.5 * (contact_on + gains.contact_off),
                        prev == 1)
        self.contact = np.where(known, np.where(on, 1, np.where(off, 0, held)),
                                -1).astype(np.int8)
        return self

    def up(self):
        """The direction against gravity in the trunk frame (from roll and pitch)."""
        cr, sr = math.cos(self.roll), math.sin(self.roll)
        cp, sp = math.cos(self.pitch), math.sin(self.pitch)
        return np.array([-sp, sr * cp, cr * cp])

    def _feet(self, inputs):
        q = self.body.to_kinematic(inputs.q.reshape(self.legs, self.n_joints))
        ok = np.all(np.isfinite(q), axis=1)
        feet = self.kin.fk(np.where(ok[:, None], q, 0.0))
        return np.where(ok[:, None], feet, np.nan)

    def _load_from_efforts(self, inputs, gains):
        p = self.body
        shape = (self.legs, self.n_joints)
        q_robot = inputs.q.reshape(shape)
        q = p.to_kinematic(q_robot)
        qd = np.nan_to_num(inputs.qd.reshape(shape))      # a missing velocity: 0
        # the joints' own losses and the leg's inertia taken out (the robot's convention)
        tau = (inputs.effort.reshape(shape) - self.damping * qd
               - self.friction * np.tanh(qd / 0.05))
        mass = leg_inertia(p, np.nan_to_num(q_robot), self.armature)
        tau = (tau - inertial_torque(mass, inputs.qdd.reshape(shape))) * p.sign
        ok = np.all(np.isfinite(q), axis=1) & np.all(np.isfinite(tau), axis=1)
        q = np.where(ok[:, None], q, 0.0)
        tau = np.where(ok[:, None], tau, 0.0)
        jt = np.swapaxes(self.kin.jacobian(q), -1, -2)          # (legs, J, 3)
        if self.n_joints == 3:
            try:
                force = -np.linalg.solve(jt, tau[..., None])[..., 0]
            except np.linalg.LinAlgError:
                force = -(np.linalg.pinv(jt) @ tau[..., None])[..., 0]
        else:
            force = -(np.linalg.pinv(jt) @ tau[..., None])[..., 0]
        normal = force[:, 2] if self.roll is None else force @ self.up()
        return np.where(ok, normal / self.weight, np.nan)
