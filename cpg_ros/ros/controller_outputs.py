"""The outputs for ros2_control's leg controllers (parameter ``outputs``).

- ``forward_command``: ``std_msgs/Float64MultiArray`` every tick, the positions of
  ``command_joints`` in that order: what ``forward_command_controller`` (and
  ``position_controllers/JointGroupPositionController``) takes on ``<controller>/commands``.
  A position interface has no velocity field: the drive's PD, tau = kp (q* - q) - kd q',
  would damp the motion the velocity target carries. So with a robot profile the position
  sent leads the sample by its velocity, q* = q + (kd / kp) q'* (the profile's gains): the
  same torque as kp (q - q_m) + kd (q'* - q'_m) with both fields;
- ``joint_trajectory``: ``trajectory_msgs/JointTrajectory`` at ``trajectory_rate_hz``, the
  next ``trajectory_horizon_s`` of samples (positions and velocities, ``time_from_start``
  from ``header.stamp``, the time of the last sample published), for
  ``joint_trajectory_controller``, which interpolates between the points itself; sent again
  at once after anything changed the engine (a switch, a command, a parameter), so that the
  controller never follows a stale future. With a robot profile the points are those whose
  spline gives the drive's PD the torque of the setpoints at every instant
  (``body/drive_spline.py``: P + (kd / kp) P' = q + (kd / kp) q'; P = q on a smooth path).

Both carry the samples of ``~/joint_setpoints`` (the lookahead's, on the same grid), as the
same PD torque.
"""

import numpy as np
from builtin_interfaces.msg import Duration
from std_msgs.msg import Float64MultiArray, MultiArrayDimension
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from cpg_ros.body.drive_spline import DriveSpline
from cpg_ros.ros.setpoint_topics import SetpointTopics

OUTPUTS = ('joint_state', 'forward_command', 'joint_trajectory')
POINT_SPACING_S = 0.01     # a trajectory point every 10 ms (at least one tick)


def command_index(joints, command_joints):
    """(names, indices into the node's joints, flat, leg by leg) of ``command_joints`` (in
    their order; ``['']``: every joint in the node's order), and '' or a one-line reason
    naming the joints the robot does not have."""
    if list(command_joints) == ['']:
        return (list(joints), list(range(len(joints)))), ''
    where = {name: i for i, name in enumerate(joints)}
    missing = [n for n in command_joints if n not in where]
    if missing:
        return None, (f'parameter command_joints: no joint {", ".join(map(repr, missing))} '
                      f'(the joints are {", ".join(joints)})')
    if len(set(command_joints)) != len(command_joints):
        return None, f'parameter command_joints={list(command_joints)!r} names a joint twice'
    return (list(command_joints), [where[n] for n in command_joints]), ''


class ForwardCommand:
    """A lifecycle publisher of the positions of the joints ``index`` (into a sample), each
    led by ``lead`` (s: kd / kp per joint, flat, the node's order; None: none) times its
    velocity."""

    def __init__(self, node, topic, index, lead=None):
        self.node = node
        self.pub = node.create_lifecycle_publisher(Float64MultiArray, topic, 10)
        self.index = list(index)
        self.lead = None if lead is None else [float(lead[i]) for i in self.index]
        self.msg = Float64MultiArray()
        self.msg.layout.dim = [MultiArrayDimension(label='joints', size=len(index),
                                                   stride=len(index))]

    def publish(self, pos, vel, t_ns, extra=None):
        idx, lead = self.index, self.lead
        if lead is None:
            self.msg.data = [pos[i] for i in idx]
        else:
            self.msg.data = [pos[i] + k * vel[i] for i, k in zip(idx, lead)]
        self.pub.publish(self.msg)

    def destroy(self):
        self.node.destroy_lifecycle_publisher(self.pub)


class TrajectoryOutput:
    """A lifecycle publisher of the lookahead's preview as a ``JointTrajectory``.

    ``names``/``index``: the command joints and their indices into a sample; ``rate_hz``,
    ``horizon_s``: how often and how far ahead; ``offset``: a callable giving the node
    clock's offset from the tick clock (ns); ``lead``: kd / kp of every joint (flat, the
    node's order) for points giving the PD torque of the setpoints (``DriveSpline``), or
    None: the samples as they are."""

    def __init__(self, node, topic, names, index, lookahead, rate_hz, horizon_s, offset,
                 lead=None):
        self.node, self.lookahead, self.offset = node, lookahead, offset
        self.spline = None if lead is None else DriveSpline([lead[i] for i in index])
        self.pub = node.create_lifecycle_publisher(JointTrajectory, topic, 10)
        self.names, self.index = list(names), list(index)
        self.interval_ns = int(round(1e9 / rate_hz))
        self.horizon_s = float(horizon_s)
        self.set_period(lookahead.period_ns)
        self.next_ns = None           # when the next one is due (tick clock)
        self.dirty = True             # the engine changed: send at the next tick
        self.sent = 0

    def set_period(self, period_ns):
        """The tick period changed: points every ``POINT_SPACING_S`` on the tick grid."""
        self.every = max(1, int(round(POINT_SPACING_S * 1e9 / period_ns)))
        step = self.every * period_ns * 1e-9
        self.points = max(1, int(round(self.horizon_s / step)))
        self.dirty = True

    def tick(self, now_ns):
        """After a tick has published: send if due (or the engine changed)."""
        if not self.dirty and self.next_ns is not None and now_ns < self.next_ns:
            return
        self.dirty = False
        self.next_ns = now_ns + self.interval_ns
        self.publish()

    def publish(self):
        la = self.lookahead
        start = la.stamp_ns
        if start is None:
            return
        idx = self.index
        if self.spline is None:
            pos, vel, times = la.preview(self.every, self.points)
            pos, vel, times = pos[:, idx], vel[:, idx], np.asarray(times)
        else:
            # the spline integrates every tick's setpoint where they depend on the grid (a
            # compensated robot's feedforward changes within a point spacing)
            fine = self.every if getattr(la.source, 'grid_bound', False) else 1
            pos, vel, times = la.preview(self.every // fine, self.points * fine)
            times, pos, vel = self.spline.points(start, times, pos[:, idx], vel[:, idx],
                                                 fine)
        msg = JointTrajectory(joint_names=self.names)
        stamp = msg.header.stamp
        stamp.sec, stamp.nanosec = divmod(start + self.offset(), 1_000_000_000)
        points = []
        for p, v, t in zip(pos.tolist(), vel.tolist(), times.tolist()):
            sec, nsec = divmod(t - start, 1_000_000_000)
            points.append(JointTrajectoryPoint(
                positions=p, velocities=v, time_from_start=Duration(sec=sec, nanosec=nsec)))
        msg.points = points
        self.pub.publish(msg)
        self.sent += 1

    def destroy(self):
        self.node.destroy_lifecycle_publisher(self.pub)


class Outputs:
    """Every output of a configured node: ``SetpointTopics`` (``~/joint_setpoints``,
    ``~/legs/<leg>`` with ``joint_state``; ``~/leg_phases`` with a robot) and the
    controllers' (see the module docstring). ``values``: the node's parameter values;
    ``command``: (names, indices) of the command joints (``command_joints``); ``profile``:
    the robot's (its gains lead a forward command) or None; ``record``: called with every
    sample published, or None (the joint feedback's ring of the samples sent)."""

    def __init__(self, node, values, leg_names, joints, lookahead, profile, command,
                 record=None):
        kinds = values['outputs']
        self.topics = SetpointTopics(node, leg_names, joints, per_leg=values['per_leg_topics'],
                                     phases=profile is not None,
                                     states='joint_state' in kinds)
        names, index = command
        lead = (None if profile is None else
                (profile.controller.kd / profile.controller.kp).reshape(-1))
        self.forward = (ForwardCommand(node, values['forward_command_topic'], index, lead)
                        if 'forward_command' in kinds else None)
        self.trajectory = (TrajectoryOutput(node, values['trajectory_topic'], names, index,
                                            lookahead, values['trajectory_rate_hz'],
                                            values['trajectory_horizon_s'],
                                            lambda: self.topics.offset_ns, lead)
                           if 'joint_trajectory' in kinds else None)
        sinks = [self.topics.publish]
        if self.forward is not None:
            sinks.append(self.forward.publish)
        if record is not None:
            sinks.append(record)
        if len(sinks) == 1:
            self.publish = sinks[0]       # the hot path: one call, no wrapper
        else:
            def publish(pos, vel, t_ns, extra, sinks=tuple(sinks)):
                for sink in sinks:
                    sink(pos, vel, t_ns, extra)
            self.publish = publish
        self.after = self.trajectory.tick if self.trajectory is not None else None

    def changed(self):
        """The engine changed: a trajectory goes out again at the next tick."""
        if self.trajectory is not None:
            self.trajectory.dirty = True

    def destroy(self):
        self.topics.destroy()
        for out in (self.forward, self.trajectory):
            if out is not None:
                out.destroy()
