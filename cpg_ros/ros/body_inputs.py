"""What the robot's body tells ``cpg_node``: its feedback inputs (with a robot profile).

``BodyInput`` is one such input: a subscription (``sensor_data`` QoS, a relative topic) whose
messages a ROS-free consumer takes, its counts for the diagnostics, and its teardown;
imu, odometry or foot contacts would be further subclasses. ``JointStatesInput``:
``joint_states`` (``sensor_msgs/JointState``, what a robot's drivers or ``cpg_sim``
publish), matched by joint name (other joints are ignored; a message without every joint of
the robot is dropped), non-finite values dropped with a WARN (throttled); each message goes
to a ``scheduling.joint_feedback.JointFeedback`` with its stamp on the node's tick clock
(the stamp less the setpoint topics' clock offset; an unstamped message: its arrival).
"""

import numpy as np
from sensor_msgs.msg import JointState

from cpg_ros.ros.qos import sensor_data
from cpg_ros.scheduling.joint_feedback import JointFeedback

WARN_S = 5.0           # throttle of the WARN about dropped messages


class BodyInput:
    """A subscription of ``node`` to ``topic`` (``msg_type``) calling ``on_message``."""

    def __init__(self, node, msg_type, topic, depth=5):
        self.node = node
        self.dropped = {}
        self.sub = node.create_subscription(msg_type, topic, self.on_message,
                                            sensor_data(depth))

    def on_message(self, msg):
        raise NotImplementedError

    def drop(self, reason, text):
        self.dropped[reason] = self.dropped.get(reason, 0) + 1
        self.node.get_logger().warning(f'{self.sub.topic_name} dropped: {text}',
                                       throttle_duration_sec=WARN_S)

    def status(self):
        """Key-value pairs for the node's diagnostics."""
        return {}

    def destroy(self):
        self.node.destroy_subscription(self.sub)


class JointStatesInput(BodyInput):
    """``joint_states`` for ``feedback`` (a ``JointFeedback``) of the robot's joints
    ``names`` (the profile's order); ``clock``: the tick clock (``now().nanoseconds``),
    ``offset``: a callable giving the node clock's offset from it (ns)."""

    def __init__(self, node, feedback, names, clock, offset):
        super().__init__(node, JointState, 'joint_states')
        self.feedback, self.clock, self.offset = feedback, clock, offset
        self.names = list(names)
        self.where = {n: i for i, n in enumerate(self.names)}
        self._orders = {}       # the message's names -> indices of the robot's joints in it

    @classmethod
    def for_node(cls, node, locomotion, adapt, timeout):
        """The input of a configured ``CpgNode`` (its engine ``locomotion``)."""
        feedback = JointFeedback(locomotion, adapt=adapt, timeout=timeout)
        return cls(node, feedback, locomotion.profile.body.joint_names(),
                   lambda: node.ticker.clock, lambda: node.outputs.topics.offset_ns)

    def _order(self, names):
        key = tuple(names)
        order = self._orders.get(key)
        if order is None:
            at = {n: i for i, n in enumerate(key)}
            order = (np.array([at[n] for n in self.names]) if all(n in at for n in self.names)
                     else False)
            if len(self._orders) < 16:
                self._orders[key] = order
        return order

    def on_message(self, msg):
        order = self._order(msg.name)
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
        now = self.clock().now().nanoseconds
        stamp = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
        t = stamp - self.offset() if stamp else now
        self.feedback.measure(t, now, q, qd, effort)

    def status(self):
        out = self.feedback.status(self.clock().now().nanoseconds)
        out['joint_states_dropped'] = (', '.join(f'{k} {v}' for k, v in sorted(
            self.dropped.items())) or 'none')
        return out
