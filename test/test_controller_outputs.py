"""cpg_node as ros2_control users have it: the outputs for the leg controllers, forward_command
(Float64MultiArray in the order of command_joints) and joint_trajectory (the lookahead's
future as a JointTrajectory), carrying the samples of ~/joint_setpoints; and the robot from
its URDF (in-process)."""

import time
from pathlib import Path

import numpy as np
import pytest
import rclpy
from rclpy.parameter import Parameter
from std_msgs.msg import Float64MultiArray, String
from std_srvs.srv import Trigger
from trajectory_msgs.msg import JointTrajectory

from cpg_ros.body.robot_profile import load_profile
from cpg_ros.ros.cpg_node import CpgNode
from cpg_ros.ros.parameters import ConfigError
from cpg_ros.ros.robot_description import LATCHED_DESCRIPTION
from rosharness import JointState, started

pytestmark = pytest.mark.usefixtures('ros')

GO2 = load_profile('unitree_go2')
ALL = ['joint_state', 'forward_command', 'joint_trajectory']
_count = [0]


def make(**params):
    _count[0] += 1
    params = {'robot': 'unitree_go2', 'stride_frequency_hz': 2.0, 'gait': 'trot',
              'outputs': ALL, **params}
    return CpgNode(namespace=f'/ctl_{_count[0]}',
                   parameter_overrides=[Parameter(k, value=v) for k, v in params.items()])


@pytest.fixture
def rig(request):
    node = make(**getattr(request, 'param', {}))
    h = started(node)
    h.node, h.space = node, node.get_namespace()
    yield h
    h.close()


def ns(m):
    return m.header.stamp.sec * 1_000_000_000 + m.header.stamp.nanosec


class ByStamp:
    """Setpoint rows by their stamps; ``at(t)`` the row stamped within 0.1 ms of ``t`` (a
    tenth of a tick: the node reads its clock offset anew now and then, so two messages'
    stamps of one sample may differ by microseconds), or None."""

    def __init__(self, stamps, rows):
        order = np.argsort(stamps)
        self.t = np.asarray(stamps, dtype=np.int64)[order]
        self.rows = [rows[i] for i in order]

    def at(self, t):
        k = int(np.searchsorted(self.t, t))
        near = [j for j in (k - 1, k) if 0 <= j < len(self.t) and abs(self.t[j] - t) < 100_000]
        return self.rows[near[0]] if near else None


def outputs(rig):
    """What the node sends on its three outputs (the default topics), as it comes."""
    return (rig.collect(JointState, rig.space + '/cpg_node/joint_setpoints', 1000),
            rig.collect(Float64MultiArray,
                        rig.space + '/forward_position_controller/commands', 1000),
            rig.collect(JointTrajectory,
                        rig.space + '/joint_trajectory_controller/joint_trajectory', 100))


def test_the_three_outputs_carry_the_same_samples(rig):
    sp, fc, jt = outputs(rig)
    assert rig.spin_until(lambda: len(sp) > 400 and len(fc) > 300 and len(jt) > 5, 30.0)
    # every forward command is one tick's positions (the profile's joint order), led by
    # its velocities times kd / kp (a position interface has no velocity field): the PD
    # torque kp (q* - q) + kd (qd* - q') of the sample as kp (q* + (kd / kp) qd* - q) - kd q'
    lead = (GO2.controller.kd / GO2.controller.kp).reshape(-1)
    rows = np.array([np.array(m.position) + lead * np.array(m.velocity) for m in sp])
    for m in fc[-100:]:
        assert len(m.data) == 12
        assert np.min(np.max(np.abs(rows - np.array(m.data)), axis=1)) < 1e-12
    # every trajectory point asks the PD for the torque of the sample the node publishes at
    # that time (its positions P and velocities V: P + (kd / kp) V = q* + (kd / kp) qd*)
    by_stamp = ByStamp([ns(m) for m in sp], list(rows))
    matched = 0
    for m in jt[:-2]:
        assert list(m.joint_names) == GO2.body.joint_names()
        t0 = ns(m)
        for p in m.points:
            t = t0 + p.time_from_start.sec * 1_000_000_000 + p.time_from_start.nanosec
            row = by_stamp.at(t)
            if row is not None:
                torque_row = np.array(p.positions) + lead * np.array(p.velocities)
                assert np.allclose(torque_row, row, atol=1e-5)
                matched += 1
        steps = np.diff([p.time_from_start.nanosec for p in m.points])
        assert np.all(steps == 10_000_000)           # a point every 10 ms
        assert m.points[-1].time_from_start.nanosec == 100_000_000   # 0.1 s ahead
    assert matched > 20


@pytest.mark.parametrize('rig', [{'trajectory_rate_hz': 1.0,
                                  'command_joints': ['FL_calf_joint', 'RL_hip_joint']}],
                         indirect=True)
def test_a_trajectory_goes_out_at_once_after_a_switch_in_the_command_joints_order(rig):
    sp, fc, jt = outputs(rig)
    assert rig.spin_until(lambda: len(jt) >= 1 and len(fc) > 50, 30.0)
    names = GO2.body.joint_names()
    order = [names.index('FL_calf_joint'), names.index('RL_hip_joint')]
    lead = (GO2.controller.kd / GO2.controller.kp).reshape(-1)[order]
    rows = np.array([np.array(m.position)[order] + lead * np.array(m.velocity)[order]
                     for m in sp])
    assert np.min(np.max(np.abs(rows - np.array(fc[-1].data)), axis=1)) < 1e-12
    before = len(jt)
    asked = time.monotonic()
    assert rig.call(Trigger, f'{rig.space}/cpg_node/set_gait/walk').success
    assert rig.spin_until(lambda: len(jt) > before, 5.0)
    assert time.monotonic() - asked < 0.9          # not the 1 Hz schedule: at once
    m = jt[-1]
    assert list(m.joint_names) == ['FL_calf_joint', 'RL_hip_joint']
    rig.spin_for(0.3)          # the samples its points are at (matched by their stamps)
    by_stamp = ByStamp([ns(s) for s in sp], [np.array(s.position)[order] + lead
                                             * np.array(s.velocity)[order] for s in sp])
    t0 = ns(m)
    hits = [(np.array(p.positions) + lead * np.array(p.velocities),
             by_stamp.at(t0 + p.time_from_start.nanosec)) for p in m.points]
    hits = [(row, q) for row, q in hits if q is not None]
    assert hits and all(np.allclose(row, q, atol=1e-5) for row, q in hits)


def test_without_joint_state_no_setpoint_topics():
    node = make(outputs=['forward_command'])
    h = started(node)
    try:
        names = {n for n, _ in node.get_topic_names_and_types()}
        assert not {n for n in names if n.endswith(('/joint_setpoints', '/legs/FL'))}
        assert node.get_namespace() + '/forward_position_controller/commands' in names
    finally:
        h.close()


@pytest.mark.parametrize('params,words', [
    ({'command_joints': ['FL_calf_joint', 'knee']}, "no joint 'knee'"),
    ({'command_joints': ['FL_calf_joint', 'FL_calf_joint']}, 'names a joint twice'),
    ({'outputs': ['joint_state', 'effort']}, r"outputs=\['joint_state', 'effort'\]"),
    ({'outputs': []}, 'outputs'),
])
def test_bad_outputs_are_refused_with_one_line(params, words):
    with pytest.raises(ConfigError, match=words):
        make(**params)


GO2_URDF = Path(__file__).resolve().parent.parent / 'config' / 'urdf' / 'unitree_go2.urdf'


def test_a_robot_from_its_urdf_parameter_or_the_latched_topic():
    """robot:=robot_description: the profile from the robot_description parameter's URDF,
    else from the latched robot_description topic of the node's namespace (as
    robot_state_publisher serves it); the robot's joints as in its hand-written profile."""
    text = GO2_URDF.read_text(encoding='utf-8')
    node = CpgNode(namespace='/urdf_param', parameter_overrides=[
        Parameter('robot', value='robot_description'),
        Parameter('robot_description', value=text), Parameter('autostart', value=False)])
    try:
        assert node.profile.body.joint_names() == GO2.body.joint_names()
        assert node.leg_names == ['RL', 'RR', 'FL', 'FR']
    finally:
        node.destroy_node()
    pub_node = rclpy.create_node('state_publisher', namespace='/urdf_topic')
    pub = pub_node.create_publisher(String, 'robot_description', LATCHED_DESCRIPTION)
    pub.publish(String(data=text))
    try:
        node = CpgNode(namespace='/urdf_topic', parameter_overrides=[
            Parameter('robot', value='robot_description'), Parameter('autostart', value=False)])
        assert node.profile.body.joint_names() == GO2.body.joint_names()
        node.destroy_node()
    finally:
        pub_node.destroy_node()
    with pytest.raises(ConfigError, match='no URDF on /nobody/robot_description within '
                       'robot_description_timeout=0.5 s'):
        CpgNode(namespace='/nobody', parameter_overrides=[
            Parameter('robot', value='robot_description'),
            Parameter('robot_description_timeout', value=0.5)])
