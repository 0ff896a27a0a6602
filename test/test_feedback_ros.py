"""The closed loop over ROS: cpg_node's feedback inputs (imu, odom, foot_contacts besides
joint_states), its parameters and diagnostics, and cpg_sim + cpg_node in one namespace,
in this process, the Go2 trotting with the loop closed."""

import math

import numpy as np
import pytest
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from rclpy.parameter import Parameter
from sensor_msgs.msg import Imu, JointState

from cpg_ros.body.robot_profile import load_profile
from cpg_ros.ros.cpg_node import CpgNode
from cpg_ros.ros.cpg_sim import CpgSim
from cpg_ros.ros.node_status import generator_status
from rosharness import Harness, all_cycles, started

pytestmark = pytest.mark.usefixtures('ros')  # conftest: rclpy for this module

GO2 = load_profile('unitree_go2')
_count = [0]


def make(**params):
    _count[0] += 1
    params = {'robot': 'unitree_go2', 'stride_frequency_hz': 2.0, 'gait': 'trot', **params}
    return CpgNode(node_name='cpg_node', namespace=f'/fb_{_count[0]}',
                   parameter_overrides=[Parameter(k, value=v) for k, v in params.items()])


def status_of(node):
    return {kv.key: kv.value for kv in generator_status(node).values}


@pytest.fixture
def rig():
    node = make()
    h = started(node)
    h.node, h.space = node, node.get_namespace()
    yield h
    h.close()


def imu_msg(w=1.0, x=0.0, y=0.0, z=0.0, gyro=(0.0, 0.0, 0.0)):
    m = Imu()
    m.orientation.w, m.orientation.x, m.orientation.y, m.orientation.z = w, x, y, z
    m.angular_velocity.x, m.angular_velocity.y, m.angular_velocity.z = gyro
    m.linear_acceleration.z = 9.81
    return m


def test_inputs_reach_the_feedback_and_bad_ones_are_dropped(rig):
    """imu, odom and foot_contacts reach the engine's feedback (fresh in the diagnostics);
    a non-finite message, or foot_contacts without every leg, is dropped and counted; once
    they stop, each goes stale after feedback_timeout and says so."""
    node = rig.node
    fb = node.source.locomotion.feedback
    assert fb is node.body_inputs.feedback and fb.enabled
    s = status_of(node)
    assert s['feedback'] == 'on' and s['feedback_imu'] == 'none: open loop'
    imu = rig.probe.create_publisher(Imu, rig.space + '/imu', 10)
    odom = rig.probe.create_publisher(Odometry, rig.space + '/odom', 10)
    feet = rig.probe.create_publisher(JointState, rig.space + '/foot_contacts', 10)
    tilt = 0.1                                    # rad of roll, left side up
    o = Odometry()
    o.twist.twist.linear.x = 0.3
    legs = GO2.body.leg_names()
    for _ in range(40):
        imu.publish(imu_msg(math.cos(tilt / 2), math.sin(tilt / 2)))
        odom.publish(o)
        feet.publish(JointState(name=legs[::-1], effort=[10.0, 20.0, 30.0, 40.0]))
        rig.spin_for(0.01)
    assert rig.spin_until(lambda: fb.state.roll is not None, 5.0)
    assert fb.inputs.forces.tolist() == [40.0, 30.0, 20.0, 10.0]   # by name, cell order
    assert fb.state.roll == pytest.approx(tilt, abs=0.01)
    assert fb.inputs.linear[0] == 0.3
    s = status_of(node)
    assert s['feedback_imu'] == s['feedback_odom'] == s['feedback_forces'] == 'fresh', s
    bad = Odometry()
    bad.twist.twist.linear.x = math.nan
    odom.publish(bad)
    imu.publish(imu_msg(gyro=(0.0, math.inf, 0.0)))
    feet.publish(JointState(name=legs[:3], effort=[1.0, 2.0, 3.0]))
    feet.publish(JointState(name=legs, effort=[1.0, math.nan, 3.0, 4.0]))
    inputs = node.body_inputs.inputs
    assert rig.spin_until(lambda: sum(sum(i.dropped.values()) for i in inputs) == 4, 5.0)
    assert fb.inputs.linear[0] == 0.3 and fb.inputs.forces[0] == 40.0   # the last good ones
    s = status_of(node)
    assert 'non_finite 1' in s['odom_dropped'] and 'non_finite 1' in s['imu_dropped']
    assert s['foot_contacts_dropped'] == 'legs 1, non_finite 1'
    rig.spin_for(0.3)                             # > feedback_timeout (0.1 s) of silence
    s = status_of(node)
    assert s['feedback_imu'] == s['feedback_odom'] == 'stale: open loop', s
    assert fb.state.roll is None


def test_feedback_false_is_the_open_loop_and_the_timeout_is_a_gain(rig):
    node = rig.node
    fb = node.source.locomotion.feedback
    assert node.set_parameters([Parameter('feedback', value=False)])[0].successful
    assert not fb.enabled and status_of(node)['feedback'] == 'off'
    assert node.set_parameters([Parameter('feedback_timeout', value=0.5)])[0].successful
    assert fb.gains.stale == 0.5
    assert not node.set_parameters([Parameter('feedback_timeout', value=0.0)])[0].successful


def test_cpg_sim_and_cpg_node_close_the_loop_in_one_namespace():
    """cpg_sim and cpg_node (feedback on, its default) in one namespace, spun together in
    this process in simulated time: cpg_node hears the simulated joint_states, imu, odom
    and foot_contacts without any remapping, and the Go2 trots forward at the commanded
    0.5 m/s (within 20 % over 4 simulated strides after the standing start and a stride;
    measured 0.51) without a fall."""
    space = '/closed_loop'
    sim = CpgSim(node_name='cpg_sim', namespace=space, parameter_overrides=[
        Parameter('robot', value='unitree_go2'), Parameter('lockstep_lead', value=0.007)])
    node = CpgNode(node_name='cpg_node', namespace=space, parameter_overrides=[
        Parameter(k, value=v) for k, v in {
            'robot': 'unitree_go2', 'gait': 'trot', 'stride_frequency_hz': 2.0,
            'use_sim_time': True, 'cmd_vel_timeout': 60.0}.items()])
    h = Harness(sim, node)
    try:
        assert h.spin_until(lambda: node.active and all_cycles(node), 120.0)
        cmd = h.probe.create_publisher(Twist, space + '/cmd_vel', 10)
        go = Twist()
        go.linear.x = 0.5
        cmd.publish(go)
        assert h.spin_until(lambda: node.commands.command is not None, 10.0)
        assert h.spin_until(lambda: sim.targets.accepted > 0, 60.0)
        start = sim.sim_time                    # the first setpoints, then the standing start
        assert h.spin_until(lambda: sim.sim_time > start + 2.0, 300.0)
        x0, t0 = sim.world.base()[0][0], sim.sim_time
        assert h.spin_until(lambda: sim.sim_time > t0 + 2.0, 300.0)
        x1, t1 = sim.world.base()[0][0], sim.sim_time
        s = status_of(node)
    finally:
        h.close()
    assert s['feedback'] == 'on'
    for name in ('joints', 'imu', 'odom', 'forces'):
        assert s[f'feedback_{name}'] == 'fresh', s
    assert sim.falls == 0
    speed = (x1 - x0) / (t1 - t0)
    assert speed == pytest.approx(0.5, rel=0.2), speed
    assert np.isfinite(speed)
