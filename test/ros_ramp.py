"""Issue 19's ramp over ROS, in one process (``bench/gait_speed_ros.py`` and
``test_speed_ramp_ros.py``): cpg_sim (the Go2, in lockstep with its controller) driven by
cpg_node with ``gait:=auto`` and ``use_sim_time``, a forward ``cmd_vel`` on simulated time
as ``sim/speed_ramp.py`` has it, and the ramp's measures (``speed_ramp._measure``) of
what the nodes publish. ``run`` needs rclpy initialised; its ``args``: ``low``, ``top``,
``seconds``, ``feedback`` ('on' or 'off'), ``gait``, ``stride_frequency``, ``rate``,
``lead`` (the bench's options)."""

import time

import numpy as np

from cpg_ros.sim import speed_ramp

GRID = 0.005          # s of simulated time between resampled samples
SEND = 0.1            # s of simulated time between cmd_vel messages


class Samples:
    """What the nodes publish, as it comes (simulated seconds)."""

    def __init__(self):
        self.pose, self.power, self.gait, self.freq = [], [], [], []

    def odom(self, m):
        s = m.header.stamp
        p, q = m.pose.pose.position, m.pose.pose.orientation
        self.pose.append((s.sec + 1e-9 * s.nanosec, p.x, p.y, p.z, q.w, q.x, q.y, q.z))

    def joints(self, m):
        s = m.header.stamp
        if len(m.effort) == len(m.velocity) and len(m.velocity):
            power = float(np.abs(np.asarray(m.effort) * np.asarray(m.velocity)).sum())
            self.power.append((s.sec + 1e-9 * s.nanosec, power))


class Trace:
    """A ``metrics.RunTrace`` look-alike on the ``GRID`` (what ``speed_ramp`` measures)."""

    def __init__(self, samples, t0, steps, mass, gravity):
        t = t0 + GRID * np.arange(steps + 1)
        pose = np.array(samples.pose)
        self.pos = np.stack([np.interp(t, pose[:, 0], pose[:, k]) for k in (1, 2, 3)], axis=1)
        quat = np.stack([np.interp(t, pose[:, 0], pose[:, k]) for k in (4, 5, 6, 7)], axis=1)
        self.quat = quat / np.linalg.norm(quat, axis=1, keepdims=True)
        pw = np.array(samples.power)
        self.power = np.interp(t, pw[:, 0], pw[:, 1])
        self.mass, self.gravity = mass, gravity


def run(args):
    """The ramp: (samples, start, end, falls, mass, gravity, wall seconds)."""
    from geometry_msgs.msg import Twist
    from nav_msgs.msg import Odometry
    from rclpy.parameter import Parameter
    from sensor_msgs.msg import JointState
    from std_msgs.msg import String
    from rosharness import Harness, all_cycles
    from cpg_ros.ros.cpg_node import CpgNode
    from cpg_ros.ros.cpg_sim import CpgSim
    space = '/ramp'
    sim = CpgSim(node_name='cpg_sim', namespace=space, parameter_overrides=[
        Parameter('robot', value='unitree_go2'), Parameter('lockstep_lead', value=args.lead)])
    node = CpgNode(node_name='cpg_node', namespace=space, parameter_overrides=[
        Parameter(k, value=v) for k, v in {
            'robot': 'unitree_go2', 'gait': args.gait, 'use_sim_time': True,
            'stride_frequency_hz': args.stride_frequency,
            'cmd_vel_timeout': 5.0, 'feedback': args.feedback == 'on',
            'rate_hz': args.rate}.items()])
    h = Harness(sim, node)
    got = Samples()
    wall = time.perf_counter()
    try:
        h.probe.create_subscription(Odometry, space + '/cpg_sim/odom', got.odom, 100)
        h.probe.create_subscription(JointState, space + '/joint_states', got.joints, 100)

        def gait(m):
            got.gait.append((sim.sim_time, m.data.split(': ')[-1]))
        h.probe.create_subscription(String, space + '/cpg_node/gait', gait, 10)
        assert h.spin_until(lambda: node.active and all_cycles(node), 300.0), 'no start'
        pub = h.probe.create_publisher(Twist, space + '/cmd_vel', 10)
        twist = Twist()
        twist.linear.x = args.low
        pub.publish(twist)
        assert h.spin_until(lambda: sim.targets.accepted > 0, 120.0), 'no setpoints'
        start = sim.sim_time
        hold, total = speed_ramp.HOLD_S, speed_ramp.HOLD_S + args.seconds
        sent = -1.0
        while sim.sim_time < start + total and not sim.falls:
            t = sim.sim_time - start
            if t - sent >= SEND:
                v = (speed_ramp.command_at(t - hold, args.low, args.top, args.seconds)
                     if t >= hold else args.low)
                twist.linear.x = float(v)
                pub.publish(twist)
                sent = t
                got.freq.append((sim.sim_time, node.stride_frequency(), v))
            h.executor.spin_once(timeout_sec=0.005)
        falls, end = sim.falls, sim.sim_time
        mass = float(np.sum(sim.world.model.body_mass))
        gravity = float(np.linalg.norm(sim.world.model.opt.gravity))
    finally:
        h.close()
    return got, start, end, falls, mass, gravity, time.perf_counter() - wall


def measure(args, got, start, end, falls, mass, gravity):
    """A ``speed_ramp.RampResult`` of the samples."""
    steps = int((end - start) / GRID) - 1
    trace = Trace(got, start, steps, mass, gravity)
    t = start + GRID * np.arange(steps + 1)
    f = np.array(got.freq)
    cmd = np.interp(t, f[:, 0], f[:, 2])
    freq = np.interp(t, f[:, 0], f[:, 1])
    g_t = [s for s, _ in got.gait]
    gait_at = [got.gait[max(0, int(np.searchsorted(g_t, x, side='right')) - 1)][1]
               for x in t]
    n_hold = int(round(speed_ramp.HOLD_S / GRID))
    ramp0 = start + speed_ramp.HOLD_S
    switches, last = [], gait_at[n_hold]
    for x, g in got.gait:
        if x > ramp0 and g != last:
            switches.append((x - ramp0, g))
            last = g
    res = speed_ramp.RampResult('unitree_go2', args.gait, args.low, args.top, args.seconds,
                                float('nan'))
    if falls:
        res.fell_at = end - ramp0
    speed_ramp._measure(res, trace, (cmd, gait_at, freq), steps, n_hold, GRID,
                        speed_ramp.WINDOW_S, (0.2, 0.5, 1.0), switches)
    return res
