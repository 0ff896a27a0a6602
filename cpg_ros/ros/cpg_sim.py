"""cpg_sim: a MuJoCo world in which a robot's joints track the setpoints on a topic.

It is a leg controller: it subscribes to the setpoints (``input``: ``sensor_msgs/JointState``,
by default ``cpg_node``'s; or what ros2_control's controllers take: ``forward_command``'s
``std_msgs/Float64MultiArray`` of positions in the order of ``command_joints``, or
``joint_trajectory``'s ``trajectory_msgs/JointTrajectory``, interpolated as
``joint_trajectory_controller`` does), matches joints by name (``sim.targets``) and drives
each joint with PD torque, tau = kp (q* - q) + kd (qd* - qd), clipped to the motor limits
(``sim.world``).
It publishes what a robot's drivers would: ``joint_states``, ``imu`` (``sensor_msgs/Imu``:
the trunk's orientation against gravity, angular velocity and specific force, trunk frame),
``odom`` (``nav_msgs/Odometry``, the twist in the body frame), ``foot_contacts``
(``sensor_msgs/JointState``: ``name`` the profile's legs, ``effort`` each foot's normal force
in N), all under relative names, so that ``cpg_node`` in the same namespace closes its loop
on them; ``~/odom`` and ``~/contacts`` (the foot forces as a ``Float64MultiArray``) as
before; and ``/clock`` (so that ``cpg_node`` with ``use_sim_time`` follows simulated time). Physics
runs at ``real_time_factor`` times the wall clock (0: as fast as the machine goes). The
robot starts in its profile's stance, on the ground; ``~/reset`` puts it back.
"""

import math
import sys
import time

from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from nav_msgs.msg import Odometry
from rcl_interfaces.msg import SetParametersResult
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rosgraph_msgs.msg import Clock as ClockMsg
from sensor_msgs.msg import Imu, JointState
from std_msgs.msg import Float64MultiArray, MultiArrayDimension
from std_srvs.srv import Trigger
from trajectory_msgs.msg import JointTrajectory

from cpg_ros.body.robot_profile import ProfileError, load_profile
from cpg_ros.ros.controller_outputs import OUTPUTS, command_index
from cpg_ros.ros.executor import run_node
from cpg_ros.ros.parameters import ConfigError, Spec, declare, refusal
from cpg_ros.ros.qos import sensor_data
from cpg_ros.sim.targets import REASONS, TrajectoryTargets

WALL_PERIOD = 0.005       # s of wall time between stepping callbacks
MAX_STEPS = 100           # physics steps in one callback at most (then the sim falls behind)

PARAMS = [
    Spec('robot', 'unitree_go2', 'robot profile: a name of the package\'s config/robots/ or '
         'a path', read_only=True),
    Spec('physics_step', 0.002, 'physics time step, s', 0.0005, 0.01, read_only=True),
    Spec('real_time_factor', 1.0, 'simulated seconds per wall second; 0 = as fast as '
         'possible', 0.0, 100.0),
    Spec('publish_clock', True, 'publish /clock (for nodes with use_sim_time)',
         read_only=True),
    Spec('input', 'joint_state', 'what the setpoints come as: joint_state (on '
         'setpoint_topic), forward_command (on forward_command_topic) or joint_trajectory (on '
         'trajectory_topic)', read_only=True, constraints='one of: ' + ', '.join(OUTPUTS),
         check=lambda v: '' if v in OUTPUTS else (
             f'parameter input={v!r} must be one of {", ".join(OUTPUTS)}')),
    Spec('setpoint_topic', 'cpg_node/joint_setpoints', 'the sensor_msgs/JointState '
         'setpoints to track (relative: under the node\'s namespace)', read_only=True),
    Spec('forward_command_topic', 'forward_position_controller/commands', 'the '
         'std_msgs/Float64MultiArray positions to track (input forward_command)',
         read_only=True),
    Spec('trajectory_topic', 'joint_trajectory_controller/joint_trajectory', 'the '
         'trajectory_msgs/JointTrajectory to follow (input joint_trajectory)', read_only=True),
    Spec('command_joints', [''], 'the joints of a forward command, in its order; [\'\'] = '
         'the profile\'s joint order', read_only=True),
    Spec('kp', 0.0, 'PD stiffness of every joint, N m/rad; 0 = the profile\'s', 0.0, 1e4),
    Spec('kd', 0.0, 'PD damping of every joint, N m s/rad; 0 = the profile\'s', 0.0, 1e3),
    Spec('setpoint_timeout', 0.5, 'simulated seconds without setpoints after which the '
         'stance is held', 0.01, 60.0),
    Spec('state_rate_hz', 200.0, 'rate of joint_states, ~/odom and ~/contacts, Hz of '
         'simulated time', 1.0, 1000.0),
    Spec('lockstep_lead', 0.0, 'once setpoints flow, simulated time runs at most this far '
         '(s) past the last one\'s arrival: it waits for a controller slower than the wall '
         'clock (a loaded machine), and runs on after 1 s of wall time without any; 0 = '
         'off', 0.0, 1.0, read_only=True),
]
# the ground and the load (``sim.terrain``: the stress suite's, as ``cpg sim`` has them)
PARAMS += [
    Spec('slope', 0.0, 'ground slope, deg, + uphill along the start heading (gravity '
         'tilted)', -45.0, 45.0, read_only=True),
    Spec('cross_slope', 0.0, 'ground slope across, deg, + the left side up', -45.0, 45.0,
         read_only=True),
    Spec('payload', 0.0, 'kg on the trunk', 0.0, 100.0, read_only=True),
    Spec('friction', 0.0, 'ground friction; 0 = the model\'s 0.8', 0.0, 5.0, read_only=True),
    Spec('blocks', 0.0, 'scattered blocks this high ahead of the start, m; 0 = none', 0.0, 0.3,
         read_only=True),
    Spec('step_down', 0.0, 'a platform ending 0.6 m ahead, the ground beyond this much '
         'lower, m; 0 = none', 0.0, 0.3, read_only=True),
]
LOCKSTEP_WAIT = 1.0       # s of wall time a lockstep waits for setpoints, then runs on


def _stamp(t):
    sec = math.floor(t)
    return Time(sec=int(sec), nanosec=min(int(round((t - sec) * 1e9)), 999_999_999))


def _ground(v):
    """World's terrain and payload from the parameters ``v``."""
    from cpg_ros.sim.terrain import Terrain
    terrain = Terrain(slope=v['slope'], cross_slope=v['cross_slope'],
                      blocks=(v['blocks'],) * 2 if v['blocks'] > 0 else None,
                      step_down=v['step_down'], friction=v['friction'] or None)
    changed = not terrain.flat or terrain.friction is not None
    return {'terrain': terrain if changed else None, 'payload': v['payload']}


class CpgSim(Node):

    def __init__(self, node_name='cpg_sim', **kwargs):
        super().__init__(node_name, **kwargs)
        v = declare(self, PARAMS)
        try:
            self.profile = load_profile(v['robot'])
        except ProfileError as exc:
            raise ConfigError(f'parameter robot={v["robot"]!r}: {exc}') from None
        from cpg_ros.sim.world import World        # imports mujoco
        from cpg_ros.sim.model import ModelError
        try:
            self.world = World(self.profile, timestep=v['physics_step'], **_ground(v))
        except ModelError as exc:
            raise ConfigError(str(exc)) from None
        self._gains(v['kp'], v['kd'])
        self.rtf = float(v['real_time_factor'])
        self.lockstep_lead, self._arrival_wall = float(v['lockstep_lead']), 0.0
        body = self.profile.body
        self.targets = TrajectoryTargets(body.joint_names(),
                                         body.stance_pose(self.profile.shaping.default),
                                         v['setpoint_timeout'], body.lower, body.upper)
        self.state_every = max(1, round(1.0 / (v['state_rate_hz'] * self.world.dt)))
        self.add_on_set_parameters_callback(lambda ps: self._refuse(ps))
        self.add_post_set_parameters_callback(self._after_set)
        self.sim_time, self.steps = 0.0, 0
        self.falls, self.fallen, self.resets = 0, False, 0
        self._holding_warned = False
        self._wall_anchor = self._sim_anchor = None
        self._diag = (time.monotonic(), 0.0)        # wall and sim time at the last status
        self.steady = Clock(clock_type=ClockType.STEADY_TIME)
        self.sub = self._subscribe(v)
        self.clock_pub = (self.create_publisher(ClockMsg, '/clock', 10)
                          if v['publish_clock'] else None)
        self.state_pub = self.create_publisher(JointState, 'joint_states', 10)
        self.odom_pub = self.create_publisher(Odometry, '~/odom', 10)
        self.body_odom_pub = self.create_publisher(Odometry, 'odom', 10)
        self.imu_pub = self.create_publisher(Imu, 'imu', 10)
        self.feet_pub = self.create_publisher(JointState, 'foot_contacts', 10)
        self.contact_pub = self.create_publisher(Float64MultiArray, '~/contacts', 10)
        self.diag_pub = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        self.reset_srv = self.create_service(Trigger, '~/reset', self._reset)
        self._messages()
        self._put_back()
        self.timer = self.create_timer(WALL_PERIOD, self._advance, clock=self.steady)
        self.diag_timer = self.create_timer(1.0, self._diagnostics, clock=self.steady)
        self.get_logger().info(
            f'{self.profile.name}: {len(self.targets.names)} joints, tracking '
            f'{self.sub.topic_name}, physics step {self.world.dt * 1e3:g} ms, real-time '
            f'factor {self.rtf:g}')

    # -- parameters ------------------------------------------------------------------

    def _gains(self, kp, kd):
        w = self.world
        w.kp[:] = kp if kp > 0 else self.profile.controller.kp.reshape(-1)
        w.kd[:] = kd if kd > 0 else self.profile.controller.kd.reshape(-1)

    def _refuse(self, params):
        reason = refusal(PARAMS, params)
        return SetParametersResult(successful=not reason, reason=reason)

    def _after_set(self, params):
        for p in params:
            if p.name == 'real_time_factor':
                self.rtf = float(p.value)
                self._wall_anchor = None
            elif p.name in ('kp', 'kd'):
                self._gains(self.get_parameter('kp').value, self.get_parameter('kd').value)
            elif p.name == 'setpoint_timeout':
                self.targets.timeout = float(p.value)
            elif p.name == 'state_rate_hz':
                self.state_every = max(1, round(1.0 / (p.value * self.world.dt)))

    # -- input -----------------------------------------------------------------------

    def _subscribe(self, v):
        """The input's subscription (sensor data: the latest setpoints matter)."""
        kind = v['input']
        if kind == 'forward_command':
            found, why = command_index(self.profile.body.joint_names(), v['command_joints'])
            if why:
                raise ConfigError(why)
            command = found[0]
            return self.create_subscription(
                Float64MultiArray, v['forward_command_topic'],
                lambda m: self._arrived(self.targets.accept(command, m.data, (),
                                                            self.sim_time)),
                sensor_data(depth=10))
        if kind == 'joint_trajectory':
            return self.create_subscription(JointTrajectory, v['trajectory_topic'],
                                            self._trajectory, 10)
        return self.create_subscription(JointState, v['setpoint_topic'], self._setpoint,
                                        sensor_data(depth=10))

    def _setpoint(self, msg):
        self._arrived(self.targets.accept(msg.name, msg.position, msg.velocity,
                                          self.sim_time))

    def _arrived(self, taken):
        if taken:
            self._arrival_wall = time.monotonic()

    def _trajectory(self, msg):
        s = msg.header.stamp
        pts = msg.points
        taken = self.targets.accept_trajectory(
            msg.joint_names, s.sec + 1e-9 * s.nanosec,
            [p.time_from_start.sec + 1e-9 * p.time_from_start.nanosec for p in pts],
            [p.positions for p in pts], [p.velocities for p in pts], self.sim_time)
        self._arrived(taken)

    def _reset(self, request, response):
        self._put_back()
        self.resets += 1
        response.success, response.message = True, f'{self.profile.name} back in its stance'
        return response

    def _put_back(self):
        self.world.reset_stance()
        self.targets.reset()
        self.fallen = False

    # -- the physics -----------------------------------------------------------------

    def _advance(self):
        """Step the physics to where the wall clock (times the real-time factor) says, at
        most ``MAX_STEPS`` a callback (then the simulation falls behind and re-anchors)."""
        wall = time.monotonic()
        if self.rtf > 0:
            if self._wall_anchor is None:
                self._wall_anchor, self._sim_anchor = wall, self.sim_time
            due = self._sim_anchor + (wall - self._wall_anchor) * self.rtf
            steps = int((due - self.sim_time) / self.world.dt)
            if steps > MAX_STEPS:
                steps, self._wall_anchor = MAX_STEPS, None
        else:
            steps = MAX_STEPS
        lead, last = self.lockstep_lead, self.targets.last
        if lead > 0 and last is not None and wall - self._arrival_wall < LOCKSTEP_WAIT:
            ahead = int((last + lead - self.sim_time) / self.world.dt)
            if ahead < steps:       # waiting for the controller: start the pace afresh
                steps, self._wall_anchor = ahead, None
        try:
            for _ in range(max(steps, 0)):
                self._step()
        except BaseException:  # noqa: BLE001 - KeyboardInterrupt too: see below
            if self.context.ok():
                raise
            # SIGINT or SIGTERM shut the context down while stepping (the publishers are
            # gone with it, or Python's KeyboardInterrupt lands in this callback, where the
            # physics spends its time): this is the normal way out

    def _step(self):
        w, dt = self.world, self.world.dt
        q, qd = self.targets.current(self.sim_time)
        w.step(q, qd)
        self.sim_time += dt
        self.steps += 1
        if self.clock_pub is not None:
            self.clock_msg.clock = _stamp(self.sim_time)
            self.clock_pub.publish(self.clock_msg)
        if self.steps % self.state_every == 0:
            self._publish_state()

    def _messages(self):
        self.clock_msg = ClockMsg()
        self.state_msg = JointState(name=list(self.targets.names))
        self.odom_msg = Odometry()
        self.odom_msg.header.frame_id, self.odom_msg.child_frame_id = 'odom', 'base_link'
        self.imu_msg = Imu()
        self.imu_msg.header.frame_id = 'base_link'
        self.feet_msg = JointState(name=self.profile.body.leg_names())
        self.contact_msg = Float64MultiArray()
        self.contact_msg.layout.dim = [MultiArrayDimension(
            label='legs', size=self.profile.body.n_legs,
            stride=self.profile.body.n_legs)]

    def _publish_state(self):
        w, stamp = self.world, _stamp(self.sim_time)
        q, qd, tau = w.joint_states()
        m = self.state_msg
        m.header.stamp = stamp
        m.position, m.velocity, m.effort = q.tolist(), qd.tolist(), tau.tolist()
        self.state_pub.publish(m)
        pos, quat = w.base()
        lin, ang = w.base_twist('body')        # nav_msgs: the twist in the child frame
        o = self.odom_msg
        o.header.stamp = stamp
        p, r = o.pose.pose.position, o.pose.pose.orientation
        p.x, p.y, p.z = (float(x) for x in pos)
        r.w, r.x, r.y, r.z = (float(x) for x in quat)
        t = o.twist.twist
        t.linear.x, t.linear.y, t.linear.z = (float(x) for x in lin)
        t.angular.x, t.angular.y, t.angular.z = (float(x) for x in ang)
        self.odom_pub.publish(o)
        self.body_odom_pub.publish(o)
        quat, gyro, acc = w.imu()
        i = self.imu_msg
        i.header.stamp = stamp
        r = i.orientation
        r.w, r.x, r.y, r.z = (float(x) for x in quat)
        g, a = i.angular_velocity, i.linear_acceleration
        g.x, g.y, g.z = (float(x) for x in gyro)
        a.x, a.y, a.z = (float(x) for x in acc)
        self.imu_pub.publish(i)
        forces = w.foot_forces().tolist()
        f = self.feet_msg
        f.header.stamp = stamp
        f.effort = forces
        self.feet_pub.publish(f)
        self.contact_msg.data = forces
        self.contact_pub.publish(self.contact_msg)
        down = w.fallen()
        if down and not self.fallen:
            self.falls += 1
            self.get_logger().warning(f'{self.profile.name} fell at {self.sim_time:.2f} s '
                                      '(call ~/reset to put it back)')
        self.fallen = down

    # -- status ----------------------------------------------------------------------

    def _diagnostics(self):
        wall, sim = time.monotonic(), self.sim_time
        w0, s0 = self._diag
        self._diag = (wall, sim)
        rtf = (sim - s0) / (wall - w0) if wall > w0 else 0.0
        holding = self.targets.holding(sim)
        dropped = self.targets.dropped
        values = {'robot': self.profile.name, 'simulated time (s)': f'{sim:.3f}',
                  'real-time factor': f'{rtf:.3f}', 'real-time factor asked': f'{self.rtf:g}',
                  'falls': str(self.falls), 'fallen': str(self.fallen).lower(),
                  'resets': str(self.resets), 'setpoints accepted': str(self.targets.accepted),
                  'holding stance': str(holding).lower()}
        values.update({f'dropped {r}': str(dropped[r]) for r in REASONS})
        st = DiagnosticStatus(name=f'{self.get_name()}: simulation',
                              hardware_id=self.get_fully_qualified_name(),
                              values=[KeyValue(key=k, value=v) for k, v in values.items()])
        if self.fallen:
            st.level, st.message = DiagnosticStatus.ERROR, 'fallen: call ~/reset'
        elif holding and self.targets.accepted:
            st.level, st.message = DiagnosticStatus.WARN, 'no setpoints: holding the stance'
        elif self.rtf > 0 and rtf < 0.9 * self.rtf:
            st.level = DiagnosticStatus.WARN
            st.message = f'real-time factor {rtf:.2f} of {self.rtf:g}'
        else:
            st.level, st.message = DiagnosticStatus.OK, 'running'
        lost = holding and self.targets.accepted > 0      # setpoints came, then stopped
        if lost and not self._holding_warned:
            self.get_logger().warning('no setpoints for the time-out: holding the stance')
        self._holding_warned = lost
        arr = DiagnosticArray(status=[st])
        arr.header.stamp = _stamp(sim)
        self.diag_pub.publish(arr)
        return st


def main(args=None):
    return run_node(CpgSim, 'cpg_sim', args)


if __name__ == '__main__':
    sys.exit(main())
