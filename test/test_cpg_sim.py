"""cpg_sim: the MuJoCo leg controller as a ROS 2 node.

In process: its topics, the stance it starts in, bad setpoints (fuzzed names, lengths,
NaN) counted and dropped with nothing non-finite reaching the physics, and ~/reset. As
processes, in simulated time: cpg_node (robot unitree_go2, trot, use_sim_time) drives
cpg_sim (publish_clock) and the quadruped walks (issue 12's end-to-end test).
"""

import math
import os
import signal
import subprocess
import sys

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import Odometry
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray
from std_srvs.srv import Trigger

from cpg_ros.body.robot_profile import load_profile
from cpg_ros.ros.cpg_sim import CpgSim
from cpg_ros.ros.parameters import ConfigError
from rosharness import Harness

pytestmark = pytest.mark.usefixtures('ros')  # conftest: rclpy for this module

GO2 = load_profile('unitree_go2')
# the runs of cpg_node and cpg_sim as processes: simulated time waits for cpg_node's
# setpoints, so that a loaded machine slows the run down instead of feeding the robot stale
# targets: at most 7 ms of it past the last one's arrival (a tick is 5 ms at 200 Hz); a
# trajectory (50 Hz) carries its own future: 25 ms
LOCKSTEP = {'joint_state': 0.007, 'forward_command': 0.007, 'joint_trajectory': 0.025}


@pytest.fixture
def sim():
    node = CpgSim(node_name='cpg_sim_test', parameter_overrides=[
        Parameter('setpoint_topic', value='/fuzz/joint_setpoints'),
        Parameter('real_time_factor', value=2.0)])
    h = Harness(node)
    h.node = node
    yield h
    h.close()


def test_it_starts_in_the_stance_on_the_ground_and_publishes(sim):
    js = sim.collect(JointState, '/joint_states', 100)
    od = sim.collect(Odometry, '/cpg_sim_test/odom', 100)
    ct = sim.collect(Float64MultiArray, '/cpg_sim_test/contacts', 100)
    clock = sim.collect(Clock, '/clock', 100)
    assert sim.spin_until(lambda: len(js) > 20 and len(od) > 20 and len(ct) > 20, 30.0)
    assert sim.spin_until(lambda: sim.node.sim_time > 1.5, 60.0)    # settled on its feet
    assert clock and list(js[-1].name) == GO2.body.joint_names()
    # the stance, sagging under the robot's weight by what kp 100 allows (about 0.05 rad)
    assert np.allclose(js[-1].position, GO2.body.stance_pose().reshape(-1), atol=0.1)
    z = od[-1].pose.pose.position.z
    assert abs(z - GO2.body.stance.body_height) < 0.03     # standing at the profile's height
    forces = np.array(ct[-1].data)
    assert forces.shape == (4,) and np.all(forces > 0.1 * GO2.body.mass * 9.81 / 4)
    assert forces.sum() == pytest.approx(GO2.body.mass * 9.81, rel=0.15)   # carrying its weight
    assert not sim.node.fallen and sim.node.targets.holding(sim.node.sim_time)


def test_bad_setpoints_are_dropped_and_the_physics_stays_finite(sim):
    """Fuzzed setpoints on the wire: unknown and duplicate names, wrong lengths, NaN and
    inf. Every one is counted and dropped, no joint state is non-finite, and the node goes
    on stepping; then a good setpoint is taken."""
    pub = sim.probe.create_publisher(JointState, '/fuzz/joint_setpoints', 10)
    rng = np.random.default_rng(11)
    names = GO2.body.joint_names()
    sent = 0
    for k in range(300):
        m = JointState()
        kind = k % 5
        m.name = list(names)
        m.position = list(GO2.body.stance_pose().reshape(-1))
        if kind == 0:
            m.name[int(rng.integers(12))] = 'tail_joint'
        elif kind == 1:
            m.position = m.position[:int(rng.integers(0, 12))]
        elif kind == 2:
            m.position[int(rng.integers(12))] = [math.nan, math.inf, -math.inf][k % 3]
        elif kind == 3:
            m.velocity = [0.0] * int(rng.integers(1, 12))
        else:
            m.name = m.name[:6] + m.name[:6]
        pub.publish(m)
        sent += 1
        sim.spin_for(0.002)
    node = sim.node
    sim.spin_for(1.0)
    # best effort, depth 10: the middleware may lose some of the burst; all that came
    # were dropped
    assert sum(node.targets.dropped.values()) > 0.5 * sent
    assert node.targets.accepted == 0
    for reason in ('unknown_names', 'length_mismatch', 'non_finite', 'duplicate_names'):
        assert node.targets.dropped[reason] > 0
    d = node.world.data
    q, qd, tau = np.array(d.qpos), np.array(d.qvel), np.array(d.ctrl)
    assert np.all(np.isfinite(q)) and np.all(np.isfinite(qd)) and np.all(np.isfinite(tau))
    t0 = node.sim_time
    assert sim.spin_until(lambda: node.sim_time > t0 + 0.2, 30.0)       # still stepping
    good = JointState(name=names, position=list(GO2.body.stance_pose().reshape(-1)))
    pub.publish(good)
    assert sim.spin_until(lambda: node.targets.accepted == 1, 30.0)


def test_reset_puts_it_back(sim):
    node = sim.node
    assert sim.spin_until(lambda: node.sim_time > 0.2, 30.0)
    d = node.world.data
    d.qpos[0] += 1.0                              # shove it a metre along
    d.qpos[3:7] = (0.0, 1.0, 0.0, 0.0)            # and onto its back: it stays there
    assert sim.spin_until(lambda: node.fallen, 30.0) and node.falls == 1
    res = sim.call(Trigger, '/cpg_sim_test/reset')
    assert res.success and not node.fallen and node.resets == 1
    pos, _ = node.world.base()
    assert abs(pos[0]) < 1e-3 and pos[2] > GO2.criteria.fall_height     # back at the origin


def start(argv):
    return subprocess.Popen([str(a) for a in argv], stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True, env=os.environ.copy())


def stop(proc):
    proc.send_signal(signal.SIGINT)
    try:
        _, err = proc.communicate(timeout=20)
    except subprocess.TimeoutExpired:
        proc.kill()
        _, err = proc.communicate()
    return proc.returncode, err


def test_cpg_node_walks_the_simulated_go2_in_simulated_time():
    """cpg_node (robot unitree_go2, trot at 2 strides/s, use_sim_time) and cpg_sim
    (publish_clock), each as its own process: over 10 simulated strides after the
    standing start, ~/odom shows the body moved forward by more than one body length
    (0.387 m) without a fall; cpg_node hears /joint_states and its diagnostics give each
    leg's tracking error against the foot paths (the compensated setpoints lead the paths
    by the torque each joint needs over kp) and the damping it estimates, that of the
    model's joints (2 N m s/rad: the profile's)."""
    node = start([sys.executable, '-m', 'cpg_ros.ros.cpg_node', '--ros-args', '-p',
                  'robot:=unitree_go2', '-p', 'gait:=trot', '-p', 'stride_frequency_hz:=2.0',
                  '-p', 'use_sim_time:=true'])
    sim = start([sys.executable, '-m', 'cpg_ros.ros.cpg_sim', '--ros-args', '-p',
                 'robot:=unitree_go2', '-p', f'lockstep_lead:={LOCKSTEP["joint_state"]}'])
    h = Harness()
    try:
        od = h.collect(Odometry, '/cpg_sim/odom', 1000)
        sp = h.collect(JointState, '/cpg_node/joint_setpoints', 1000)
        diags = h.collect(DiagnosticArray, '/diagnostics', 100)

        def sim_time(msgs):
            s = msgs[-1].header.stamp
            return s.sec + 1e-9 * s.nanosec
        # the setpoints flow (cpg_node configured and follows /clock), then the start
        assert h.spin_until(lambda: len(sp) > 50 and len(od) > 50, 120.0), \
            sim.stderr.read() if sim.poll() is not None else 'no setpoints or odometry'
        h.spin_for(1.5 / 2.0 + 1.0)             # the standing start: over 2 strides
        t0 = sim_time(od)
        x0 = od[-1].pose.pose.position.x
        assert h.spin_until(lambda: sim_time(od) >= t0 + 10 / 2.0, 120.0)
        x1 = od[-1].pose.pose.position.x
        zs = [m.pose.pose.position.z for m in od if sim_time([m]) >= t0]
        del diags[:]
        assert h.spin_until(lambda: node_status(diags) is not None, 10.0)
        status = node_status(diags)
    finally:
        h.close()
        codes = [stop(p) for p in (sim, node)]
    assert x1 - x0 > GO2.body.body_length, (x0, x1)
    assert min(zs) > GO2.criteria.fall_height
    assert status['joint_states'] == 'fresh' and status['joint_adaptation'] == 'on', status
    rms = [float(status[f'tracking_rms_{leg}']) for leg in GO2.body.leg_names()]
    assert all(r < 0.15 for r in rms), (rms, sorted(status.items()))
    estimate = [float(x) for x in status['joint_damping_estimate'].split(' N')[0].split(' / ')]
    assert estimate[1] == pytest.approx(2.0, abs=0.3), status    # hip pitch
    assert estimate[2] == pytest.approx(2.0, abs=0.3), status    # knee
    for code, err_text in codes:
        assert code == 0, err_text[-2000:]
        assert 'Exception in' not in err_text, err_text[-2000:]   # a clean stop on SIGINT


def node_status(diags):
    """cpg_node's status values from the last /diagnostics, or None."""
    for d in reversed(diags):
        for st in d.status:
            if st.name.startswith('cpg_node'):
                return {kv.key: kv.value for kv in st.values}
    return None


def forward_distance(outputs, sim_input, strides=6, feedback=False):
    """cpg_node (Go2, trot at 2 strides/s, ``outputs``, ``feedback``) and cpg_sim
    (``input``) as processes in one namespace of their own: the body's forward travel over
    ``strides`` simulated strides after the standing start (m), and whether it stayed up."""
    space = f'/via_{sim_input}'
    node = start([sys.executable, '-m', 'cpg_ros.ros.cpg_node', '--ros-args', '-r',
                  f'__ns:={space}', '-p', 'robot:=unitree_go2', '-p', 'gait:=trot', '-p',
                  'stride_frequency_hz:=2.0', '-p', 'use_sim_time:=true', '-p',
                  f'feedback:={str(feedback).lower()}', '-p',
                  f'outputs:=[{",".join(outputs)}]'])
    sim = start([sys.executable, '-m', 'cpg_ros.ros.cpg_sim', '--ros-args', '-r',
                 f'__ns:={space}', '-p', 'robot:=unitree_go2', '-p', f'input:={sim_input}',
                 '-p', f'lockstep_lead:={LOCKSTEP[sim_input]}'])
    h = Harness()
    try:
        od = h.collect(Odometry, f'{space}/cpg_sim/odom', 1000)

        def sim_time():
            s = od[-1].header.stamp
            return s.sec + 1e-9 * s.nanosec
        assert h.spin_until(lambda: len(od) > 50, 120.0)
        assert h.spin_until(lambda: sim_time() > 2.0, 120.0)     # the standing start
        x0, t0 = od[-1].pose.pose.position.x, sim_time()
        assert h.spin_until(lambda: sim_time() >= t0 + strides / 2.0, 120.0)
        x1 = od[-1].pose.pose.position.x
        up = min(m.pose.pose.position.z for m in od) > GO2.criteria.fall_height
    finally:
        h.close()
        for p in (sim, node):
            stop(p)
    return x1 - x0, up


@pytest.mark.parametrize('feedback', [False, True])
def test_the_go2_trots_through_each_controller_input(feedback):
    """Through ros2_control's forward command and joint trajectory the Go2 trots at least
    90 % as far as through JointState, without a fall (issue 20), open loop (the outputs
    compared as such) and closed loop (the trajectory carries the feedback up to 20 ms
    late). Measured 2026-12-21: open loop 1.735 and 1.746 m against 1.733; closed loop
    1.757 and 1.760 against 1.789."""
    ref, up = forward_distance(['joint_state'], 'joint_state', feedback=feedback)
    assert up and ref > 0.5 * GO2.body.body_length * 6
    for sim_input in ('forward_command', 'joint_trajectory'):
        d, up = forward_distance([sim_input], sim_input, feedback=feedback)
        print(f'{sim_input}: {d:.3f} m against {ref:.3f} m through joint_state')
        assert up and d >= 0.9 * ref, (sim_input, d, ref)


def test_an_unknown_command_joint_is_refused_at_start():
    with pytest.raises(ConfigError, match="no joint 'FL_knee'"):
        CpgSim(node_name='cpg_sim_bad_joints', parameter_overrides=[
            Parameter('input', value='forward_command'),
            Parameter('command_joints', value=['FL_calf_joint', 'FL_knee'])])
