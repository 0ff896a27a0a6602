"""What the robot's body tells ``cpg_node``: its feedback inputs (with a robot profile).

``BodyInput`` is one such input: a subscription (``sensor_data`` QoS, a relative topic) whose
messages a ROS-free consumer takes, its counts for the diagnostics, and its teardown.
``JointStatesInput``: ``joint_states`` (``sensor_msgs/JointState``, what a robot's drivers
or ``cpg_sim`` publish), matched by joint name (other joints are ignored; a message without
every joint of the robot is dropped), non-finite values dropped with a WARN (throttled);
each message goes to a ``scheduling.joint_feedback.JointFeedback`` with its stamp on the
node's tick clock (the stamp less the setpoint topics' clock offset; an unstamped message:
its arrival), and to the closed loop (``body.feedback.Feedback``) if there is one.

The closed loop's other inputs, each to the ``Feedback`` as it arrives (its age counted on
the engine's clock from then: an input that stops goes stale after the ``feedback_timeout``
and its terms fall back to open loop), a message with a non-finite value dropped whole
with a WARN: ``ImuInput`` (``imu``, ``sensor_msgs/Imu``: the orientation against gravity,
unknown when its covariance's first entry is -1, the angular velocity and the linear
acceleration in the trunk frame), ``OdomInput`` (``odom``, ``nav_msgs/Odometry``: the
twist, in the child frame, the body's), ``FootContactsInput`` (``foot_contacts``,
``sensor_msgs/JointState``: ``name`` the profile's leg names, ``effort`` each foot's
normal force in N; a message without every leg is dropped).
"""

import numpy as np
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu, JointState

from cpg_ros.body.feedback.feedback import Feedback
from cpg_ros.ros.qos import sensor_data
from cpg_ros.scheduling.joint_feedback import JointFeedback

WARN_S = 5.0           # throttle of the WARN about dropped messages


class BodyInput:
    """A subscription of ``node`` to ``topic`` (``msg_type``) calling ``on_message``; its
    diagnostics are ``<key>_received`` and ``<key>_dropped`` (by reason)."""

    def __init__(self, node, msg_type, topic, key, depth=5):
        self.node, self.key = node, key
        self.dropped = {}
        self.received = 0
        self._orders = {}       # a message's names -> the indices of the wanted names in it
        self.sub = node.create_subscription(msg_type, topic, self.on_message,
                                            sensor_data(depth))

    def on_message(self, msg):
        raise NotImplementedError

    def order(self, names, wanted):
        """The indices of ``wanted`` in a message's ``names``, or False if one is missing
        (kept for up to 16 different name lists)."""
        key = tuple(names)
        order = self._orders.get(key)
        if order is None:
            at = {n: i for i, n in enumerate(key)}
            order = (np.array([at[n] for n in wanted]) if all(n in at for n in wanted)
                     else False)
            if len(self._orders) < 16:
                self._orders[key] = order
        return order

    def drop(self, reason, text):
        self.dropped[reason] = self.dropped.get(reason, 0) + 1
        self.node.get_logger().warning(f'{self.sub.topic_name} dropped: {text}',
                                       throttle_duration_sec=WARN_S)

    def status(self):
        """Key-value pairs for the node's diagnostics."""
        return {f'{self.key}_received': str(self.received),
                f'{self.key}_dropped': ', '.join(
                    f'{k} {v}' for k, v in sorted(self.dropped.items())) or 'none'}

    def destroy(self):
        self.node.destroy_subscription(self.sub)


class JointStatesInput(BodyInput):
    """``joint_states`` for ``feedback`` (a ``JointFeedback``) of the robot's joints
    ``names`` (the profile's order); ``clock``: the tick clock (``now().nanoseconds``),
    ``offset``: a callable giving the node clock's offset from it (ns)."""

    def __init__(self, node, feedback, names, clock, offset):
        super().__init__(node, JointState, 'joint_states', 'joint_states')
        self.feedback, self.clock, self.offset = feedback, clock, offset
        self.names = list(names)
        self.body = None        # the closed loop (a ``Feedback``), if any

    @classmethod
    def for_node(cls, node, locomotion, adapt, timeout):
        """The input of a configured ``CpgNode`` (its engine ``locomotion``)."""
        feedback = JointFeedback(locomotion, adapt=adapt, timeout=timeout)
        return cls(node, feedback, locomotion.profile.body.joint_names(),
                   lambda: node.ticker.clock, lambda: node.outputs.topics.offset_ns)

    def on_message(self, msg):
        order = self.order(msg.name, self.names)
        n = len(msg.name)
        if order is False:
            have = set(msg.name)
            missing = [j for j in self.names if j not in have]
            return self.drop('missing_joints', f'no {", ".join(missing[:3])}'
                             f'{" ..." if len(missing) > 3 else ""}')
        if len(msg.position) != n or len(msg.velocity) != n or len(msg.effort) not in (0, n):
            return self.drop('length_mismatch', 'positions, velocities and efforts must '
                             'match the names')
        q = np.asarray(msg.position, dtype=float)[order]
        qd = np.asarray(msg.velocity, dtype=float)[order]
        effort = np.asarray(msg.effort, dtype=float)[order] if len(msg.effort) else None
        if not (np.all(np.isfinite(q)) and np.all(np.isfinite(qd))
                and (effort is None or np.all(np.isfinite(effort)))):
            return self.drop('non_finite', 'a non-finite position, velocity or effort')
        self.received += 1
        now = self.clock().now().nanoseconds
        stamp = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
        t = stamp - self.offset() if stamp else now
        self.feedback.measure(t, now, q, qd, effort)
        if self.body is not None:
            self.body.joint_states(q, qd, effort)

    def status(self):
        out = self.feedback.status(self.clock().now().nanoseconds)
        out.update(super().status())
        return out


class ImuInput(BodyInput):
    """``imu`` for ``feedback`` (a ``body.feedback.Feedback``)."""

    def __init__(self, node, feedback):
        super().__init__(node, Imu, 'imu', 'imu')
        self.feedback = feedback

    def on_message(self, msg):
        o, w, a = msg.orientation, msg.angular_velocity, msg.linear_acceleration
        quat = None if msg.orientation_covariance[0] == -1.0 else (o.w, o.x, o.y, o.z)
        gyro, acc = (w.x, w.y, w.z), (a.x, a.y, a.z)
        if not np.all(np.isfinite(gyro + acc + (quat or ()))):
            return self.drop('non_finite', 'a non-finite orientation, angular velocity or '
                             'acceleration')
        self.received += 1
        self.feedback.imu(quat, gyro, acc)


class OdomInput(BodyInput):
    """``odom`` for ``feedback``: the body's twist."""

    def __init__(self, node, feedback):
        super().__init__(node, Odometry, 'odom', 'odom')
        self.feedback = feedback

    def on_message(self, msg):
        lin, ang = msg.twist.twist.linear, msg.twist.twist.angular
        v, w = (lin.x, lin.y, lin.z), (ang.x, ang.y, ang.z)
        if not np.all(np.isfinite(v + w)):
            return self.drop('non_finite', 'a non-finite twist')
        self.received += 1
        self.feedback.odom(v, w)


class FootContactsInput(BodyInput):
    """``foot_contacts`` for ``feedback``, by the profile's leg ``names`` (cell order)."""

    def __init__(self, node, feedback, names):
        super().__init__(node, JointState, 'foot_contacts', 'foot_contacts')
        self.feedback = feedback
        self.names = list(names)

    def on_message(self, msg):
        order = self.order(msg.name, self.names)
        if order is False or len(msg.effort) != len(msg.name):
            return self.drop('legs', f'expected the efforts (N) of the legs '
                             f'{", ".join(self.names)} by name')
        force = np.asarray(msg.effort, dtype=float)[order]
        if not np.all(np.isfinite(force)):
            return self.drop('non_finite', 'a non-finite foot force')
        self.received += 1
        self.feedback.foot_forces(force)


FEEDBACK_PARAMS = ('feedback', 'feedback_timeout')     # the node's, in this order


def make_feedback(profile, enabled, timeout):
    """The closed loop of a node with ``profile``: its ``feedback`` (on or off) and
    ``feedback_timeout`` parameters."""
    return Feedback(profile, profile.feedback.replace(stale=float(timeout)),
                    enabled=bool(enabled))


class FeedbackInputs:
    """The closed loop's subscriptions of ``node`` for ``feedback`` (a ``Feedback``; the
    joint states come through the node's ``JointStatesInput``, ``joints``), and its
    diagnostics."""

    def __init__(self, node, feedback, joints):
        self.feedback = feedback
        self.joints = joints
        joints.body = feedback
        self.inputs = [ImuInput(node, feedback), OdomInput(node, feedback),
                       FootContactsInput(node, feedback, feedback.profile.body.leg_names())]

    def set(self, name, value, rewind):
        """A ``FEEDBACK_PARAMS`` parameter changed; ``rewind``: the node's, before the
        switch changes the targets."""
        if name == 'feedback':
            rewind()
            self.feedback.enabled = bool(value)
        else:
            self.feedback.set_gains(stale=float(value))

    def status(self):
        fb = self.feedback
        out = {'feedback': 'on' if fb.enabled else 'off'}
        if fb.enabled:
            out.update({f'feedback_{k}': v for k, v in fb.input_status().items()})
        for i in self.inputs:
            out.update(i.status())
        return out

    def destroy(self):
        self.joints.body = None
        for i in self.inputs:
            i.destroy()
