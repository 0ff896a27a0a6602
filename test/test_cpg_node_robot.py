"""cpg_node with a robot profile (unitree_go2): the robot's joints, ~/leg_phases, cmd_vel,
the shaping parameters, the stand, joint_states and the adaptation, and the refusals
(in-process, rclpy). The tests of the foot paths' geometry run without the joint
compensation (joint_compensation false: the setpoints are the paths' joint angles)."""

import math

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Twist
from rclpy.parameter import Parameter
from std_msgs.msg import Float64MultiArray
from std_srvs.srv import Trigger

from cpg_ros.body.robot_profile import load_profile
from cpg_ros.ros.cpg_node import CpgNode
from cpg_ros.ros.parameters import ConfigError
from rosharness import JointState, started

pytestmark = pytest.mark.usefixtures('ros')  # conftest: rclpy for this module

GO2 = load_profile('unitree_go2')
FREQ = 2.0
_count = [0]


def make(**params):
    _count[0] += 1
    params = {'robot': 'unitree_go2', 'stride_frequency_hz': FREQ, 'gait': 'trot', **params}
    return CpgNode(node_name='cpg_node', namespace=f'/robot_{_count[0]}',
                   parameter_overrides=[Parameter(k, value=v) for k, v in params.items()])


@pytest.fixture
def rig(request):
    node = make(**getattr(request, 'param', {}))
    h = started(node)
    # ns: the node's private names; space: its namespace (cmd_vel, as teleop sends it)
    h.node, h.ns, h.space = node, node.get_fully_qualified_name(), node.get_namespace()
    yield h
    h.close()


def phases(msgs):
    """(phase (samples, legs), stance (samples, legs)) from ~/leg_phases."""
    data = np.array([list(m.data) for m in msgs]).reshape(len(msgs), -1, 2)
    return data[:, :, 0], data[:, :, 1]


def thigh(msgs, leg=0):
    """A leg's thigh (hip pitch) target over the messages."""
    return np.array([m.position[3 * leg + 1] for m in msgs])


def stance_of(gait):
    """Where the profile says the feet stand in ``gait``'s shape (body frame): its stance
    points, on the ground as drawn from the body, at the body height and rising toward the
    front by the body pitch (README: the profile format)."""
    shape = GO2.shaping.gait_shape(gait)
    feet = GO2.body.stance_feet(shape)
    feet[:, 2] += np.tan(shape.body_pitch) * feet[:, 0]
    return feet


def feet_of(q):
    """The feet (legs, 3) where the robot's joint angles ``q`` (flat) put them."""
    return GO2.body.kinematics().fk(GO2.body.to_kinematic(np.reshape(q, (4, 3))))


def test_the_robots_joints_and_legs(rig):
    sp = rig.collect(JointState, rig.ns + '/joint_setpoints', 100)
    fl = rig.collect(JointState, rig.ns + '/legs/FL', 100)
    ph = rig.collect(Float64MultiArray, rig.ns + '/leg_phases', 100)
    assert rig.spin_until(lambda: len(sp) > 50 and len(fl) > 10 and len(ph) > 50, 30.0)
    assert list(sp[-1].name) == GO2.body.joint_names()
    assert list(fl[-1].name) == ['FL_hip_joint', 'FL_thigh_joint', 'FL_calf_joint']
    assert len(sp[-1].position) == len(sp[-1].velocity) == 12
    lo, hi = GO2.body.lower.reshape(-1), GO2.body.upper.reshape(-1)
    for m in sp:
        q = np.array(m.position)
        assert np.all(np.isfinite(q)) and np.all(q >= lo - 1e-12) and np.all(q <= hi + 1e-12)
    dims = ph[-1].layout.dim
    assert [(d.label, d.size) for d in dims] == [('legs', 4), ('phase_stance', 2)]
    p, s = phases(ph)
    assert np.all((p >= 0) & (p < 1)) and set(np.unique(s)) <= {0.0, 1.0}
    assert rig.node.describe_parameter('robot').read_only
    assert rig.node.get_parameter('legs').value == 4
    assert rig.node.get_parameter('leg_names').value == ['RL', 'RR', 'FL', 'FR']


def test_no_robot_no_robot_topics():
    node = CpgNode(node_name='cpg_plain_robotless')
    h = started(node)
    try:
        names = {n for n, _ in node.get_topic_names_and_types()}
        assert '/cpg_plain_robotless/joint_setpoints' in names
        assert not {n for n in names if n.endswith(('/leg_phases', '/cmd_vel'))}
        assert not node.has_parameter('step_length') and node.has_parameter('hip_amplitude')
    finally:
        h.close()


def unwrap(p):
    return np.unwrap(2 * np.pi * p, axis=0) / (2 * np.pi)


@pytest.mark.parametrize('rig', [{'rate_hz': 400.0, 'joint_compensation': False}],
                         indirect=True)
def test_leg_phases_run_on_through_a_switch_and_give_the_profiles_duty_factors(rig):
    """~/leg_phases: every leg's phase grows, never steps back and never jumps, through a
    switch trot -> walk; and the share of the samples a foot target is on the ground
    equals the profile's duty factor of the gait (trot 0.7, walk 0.8) within 0.02."""
    ph = rig.collect(Float64MultiArray, rig.ns + '/leg_phases', 1000)
    sp = rig.collect(JointState, rig.ns + '/joint_setpoints', 1000)

    def duty_over(strides, gait):
        """Per leg, the share of the stride its foot is down, from the foot targets alone
        (not the stance flag, not the samples' timing): the body travels the step a stride
        and a foot on the ground (on the ground as drawn) moves back by the body's travel,
        so its sweep on the ground over the stride's step is the duty factor (the sweep's
        ends are the touch-down and lift-off samples: 200 a stride, 0.005 of it apart)."""
        del ph[:], sp[:]
        assert rig.spin_until(lambda: len(sp) >= strides * 400 / FREQ, 60.0)
        feet = np.array([feet_of(m.position) for m in sp])
        down = np.abs(feet[..., 2] - stance_of(gait)[:, 2]) < 1e-6
        sweep = [np.ptp(feet[down[:, k], k, 0]) for k in range(4)]
        return np.array(sweep) / GO2.shaping.gait_shape(gait).step_length

    rig.spin_for(1.5)                       # the standing start's blend
    assert np.allclose(duty_over(5, 'trot'), GO2.shaping.gait_shape('trot').duty, atol=0.02)
    assert rig.call(Trigger, f'{rig.ns}/set_gait/walk').success
    del ph[:]
    assert rig.spin_until(lambda: len(ph) >= 3 * 400 / FREQ, 60.0)   # through the switch
    steps = np.diff(unwrap(phases(ph)[0]), axis=0)
    assert np.all(steps >= -1e-9)                    # never backward
    # continuous: a sample moves each leg by about 0.005 cycle (2 strides/s, 400 Hz); a
    # tick skipped on a loaded machine moves every leg on together, so a jump is a leg
    # leaving the others: at most 0.02 cycle more than their median, per tick elapsed
    median = np.median(steps, axis=1, keepdims=True)
    elapsed = np.maximum(1.0, median / (FREQ / 400))
    assert np.max((steps - median) / elapsed) < 0.02
    assert np.mean(steps) > 0.25 * FREQ / 400        # and it runs on
    rig.spin_for(1.0)
    assert np.allclose(duty_over(5, 'walk'), GO2.shaping.gait_shape('walk').duty, atol=0.02)


def test_cmd_vel_steers_ramps_and_times_out(rig):
    """With no command the Go2 walks at its step (the thigh sweeps); cmd_vel 0 steps in
    place (it hardly sweeps); backward, the stance foot moves forward (on the Go2 a foot
    moving back in stance makes the thigh angle grow, so backward it shrinks); silence for
    cmd_vel_timeout steps in place again."""
    sp = rig.collect(JointState, rig.ns + '/joint_setpoints', 1000)
    ph = rig.collect(Float64MultiArray, rig.ns + '/leg_phases', 1000)
    pub = rig.probe.create_publisher(Twist, rig.space + '/cmd_vel', 10)
    rig.spin_for(2.0)

    def stride(before=None):
        del sp[:], ph[:]
        for _ in range(int(2 * 200 / FREQ)):      # two strides, commanding all along
            if before is not None:
                pub.publish(before)
            rig.spin_for(1.0 / 200)
        assert rig.spin_until(lambda: len(sp) > 100 and len(ph) > 100, 30.0)
        n = min(len(sp), len(ph))
        q, s = thigh(sp[:n]), phases(ph[:n])[1][:, 0]
        return np.ptp(q), float(np.mean(np.diff(q)[s[1:] > 0]))  # sweep, stance rate

    walking, rate_fwd = stride()
    assert rate_fwd > 0                            # forward: the thigh grows in stance
    still = Twist()
    stride(still)                                   # the ramp over a stride
    in_place, _ = stride(still)
    assert in_place < 0.5 * walking
    back = Twist()
    back.linear.x = -0.2
    stride(back)
    _, rate_back = stride(back)
    assert rate_back < 0
    diags = rig.collect(DiagnosticArray, '/diagnostics')
    mine = rig.node.get_name()

    def value(key):
        for d in reversed(diags):
            for st in d.status:
                if mine in st.name:
                    return {kv.key: kv.value for kv in st.values}.get(key)
    assert rig.spin_until(lambda: (value('cmd_vel') or '').startswith('timed out'), 30.0)
    timed_out, _ = stride()
    assert timed_out < 0.5 * walking


def test_bad_commands_are_dropped(rig):
    pub = rig.probe.create_publisher(Twist, rig.space + '/cmd_vel', 10)
    rig.spin_for(0.5)
    for vx, wz in ((math.nan, 0.0), (100.0, 0.0), (0.1, math.inf), (0.0, 50.0)):
        m = Twist()
        m.linear.x, m.angular.z = vx, wz
        pub.publish(m)
    assert rig.spin_until(lambda: rig.node.commands.dropped == 4, 30.0)
    assert rig.node.commands.command is None      # none taken: still the step forward
    sp = rig.collect(JointState, rig.ns + '/joint_setpoints', 100)
    assert rig.spin_until(lambda: len(sp) > 20, 30.0)
    assert all(np.all(np.isfinite(m.position)) for m in sp)


def test_shaping_parameters_ramp_and_are_bounded_by_the_profile(rig):
    node = rig.node
    d = node.describe_parameter('body_height').floating_point_range[0]
    assert d.from_value == 0.0 and d.to_value == pytest.approx(GO2.body.leg_reach(), abs=1e-3)
    bad = node.set_parameters([Parameter('body_height', value=2.0)])[0]
    assert not bad.successful and 'body_height' in bad.reason and '2.0' in bad.reason
    sp = rig.collect(JointState, rig.ns + '/joint_setpoints', 1000)
    rig.spin_for(2.0)
    del sp[:]
    rig.spin_for(1.0)
    before = np.ptp(thigh(sp))
    assert node.set_parameters([Parameter('step_length', value=0.1)])[0].successful
    rig.spin_for(1.0)                     # the ramp: one stride
    del sp[:]
    rig.spin_for(1.0)
    assert np.ptp(thigh(sp)) < 0.6 * before     # a third of the step: a smaller sweep


@pytest.mark.parametrize('rig', [{'gait': 'walk', 'joint_compensation': False}],
                         indirect=True)
def test_stand_holds_the_stance_pose(rig):
    sp = rig.collect(JointState, rig.ns + '/joint_setpoints', 1000)
    rig.spin_for(1.5)                     # past the standing start's blend (two strides)
    assert rig.call(Trigger, f'{rig.ns}/set_gait/stand').success
    rig.spin_for(2.5)                     # the switch: two strides at 2 strides/s
    del sp[:]
    assert rig.spin_until(lambda: len(sp) > 50, 30.0)
    q = np.array([m.position for m in sp])
    assert np.ptp(q, axis=0).max() < 1e-6                  # it holds
    assert np.allclose(feet_of(q[-1]), stance_of('walk'), atol=1e-3)
    assert np.allclose([m.velocity for m in sp], 0.0, atol=1e-9)


@pytest.mark.parametrize('rig', [{'joint_compensation': False}], indirect=True)
def test_a_divergence_puts_the_whole_robot_in_the_stand(rig):
    """The network diverges (its state made infinite): the node resets it to the stand,
    and the output stage follows: no foot stays lifted or swept by the trot's stride, the
    targets come to rest in the trot's stance pose, as a commanded stand does."""
    sp = rig.collect(JointState, rig.ns + '/joint_setpoints', 1000)
    assert rig.spin_until(lambda: len(sp) > 50, 30.0)
    rig.spin_for(1.5)                     # past the standing start's blend (two strides)
    rig.node.generator.z[:] = np.inf
    assert rig.spin_until(lambda: rig.node.get_parameter('gait').value == 'stand', 30.0)
    rig.spin_for(2.5)                     # the switch: two strides at 2 strides/s
    del sp[:]
    assert rig.spin_until(lambda: len(sp) > 50, 30.0)
    q = np.array([m.position for m in sp])
    assert np.all(np.isfinite(q)) and np.ptp(q, axis=0).max() < 1e-6
    assert np.allclose(feet_of(q[-1]), stance_of('trot'), atol=1e-3)


@pytest.mark.parametrize('params,words', [
    ({'robot': 'no_such_robot'}, "robot='no_such_robot'"),
    ({'legs': 6}, 'legs=6'),
    ({'leg_names': ['a', 'b', 'c', 'd']}, "with robot 'unitree_go2'"),
])
def test_bad_robot_configuration_names_the_value(params, words):
    with pytest.raises(ConfigError, match=words):
        make(**params)


# -- joint_states: how the joints follow ---------------------------------------------------


class Joints:
    """Joints that follow the node's setpoints, published on the node's ``joint_states``:
    for every setpoint, the positions less ``offset`` (per leg, rad), its velocities and the
    efforts of joints of damping ``damping`` (M a + b v + f tanh(v / 0.5), the profile's
    friction loss f: what an effort sensor measures), stamped as the setpoint, or ``age``
    seconds before it. ``every``-th message a NaN position (0: none)."""

    def __init__(self, rig, damping=0.5, offset=(0.0, 0.0, 0.0, 0.0), age=0.0, every=0):
        from cpg_ros.body.leg_dynamics import leg_inertia
        self.inertia = leg_inertia
        self.pub = rig.probe.create_publisher(JointState, rig.space + '/joint_states', 10)
        self.sub = rig.probe.create_subscription(JointState, rig.ns + '/joint_setpoints',
                                                 self.on_setpoint, 10)
        self.b, self.age, self.every = damping, age, every
        self.offset = np.repeat(np.asarray(offset, dtype=float), 3)
        self.prev, self.sent, self.on = None, 0, True

    def on_setpoint(self, m):
        if not self.on:
            return
        t = m.header.stamp.sec + 1e-9 * m.header.stamp.nanosec
        q, v = np.array(m.position) - self.offset, np.array(m.velocity)
        a = np.zeros(12) if self.prev is None else (v - self.prev[1]) / (t - self.prev[0])
        self.prev = (t, v)
        mass = self.inertia(GO2.body, q.reshape(4, 3), GO2.controller.armature)
        effort = (np.einsum('lij,lj->li', mass, a.reshape(4, 3)).reshape(-1) + self.b * v
                  + 0.2 * np.tanh(v / 0.5))
        msg = JointState(name=list(m.name), position=q.tolist(), velocity=v.tolist(),
                         effort=effort.tolist())
        self.sent += 1
        if self.every and self.sent % self.every == 0:
            msg.position[4] = math.nan
        stamp = t - self.age
        msg.header.stamp.sec = int(stamp)
        msg.header.stamp.nanosec = int(round((stamp - int(stamp)) * 1e9)) % 1_000_000_000
        self.pub.publish(msg)


def chain(text):
    """'a / b / c N m s/rad' -> [a, b, c]."""
    return [float(x) for x in text.split(' N m')[0].split(' / ')]


def status_of(node):
    from cpg_ros.ros.node_status import generator_status
    return {kv.key: kv.value for kv in generator_status(node).values}


# a loaded machine delays the probe's joint_states by up to ~0.2 s: the stream's timeout
# (0.1 s by default) is longer here
@pytest.mark.parametrize('rig', [{'joint_states_timeout': 0.5}], indirect=True)
def test_joint_states_adapt_the_damping_and_the_diagnostics_say_so(rig):
    """The profile tells damping 2, the joints have 0.5: from their joint_states (effort
    included) the node's estimate of the hip pitch and knee damping comes to 0.5 and the
    compensation uses it; when the stream stops the adaptation pauses and the estimate
    stays; with joint_adaptation false the compensation goes back to the profile's."""
    node = rig.node
    follow = node.source.locomotion.follow
    np.testing.assert_array_equal(follow.damping, 2.0)
    diags = rig.collect(DiagnosticArray, '/diagnostics')
    joints = Joints(rig, damping=0.5)
    rig.spin_for(1.5)                                   # the standing start
    assert rig.spin_until(lambda: chain(status_of(node)['joint_damping_estimate'])[1] < 0.6,
                          30.0)
    rig.spin_for(2.0)
    s = status_of(node)
    est = chain(s['joint_damping_estimate'])
    assert est[0] == pytest.approx(2.0)                 # the abduction hardly moves: its prior
    assert est[1] == pytest.approx(0.5, rel=0.15) and est[2] == pytest.approx(0.5, rel=0.15)
    assert np.all(follow.damping[:, 1:] < 0.7)          # in use
    assert s['joint_states'] == 'fresh' and s['joint_adaptation'] == 'on'
    assert all(float(s[f'tracking_rms_{leg}']) >= 0.0 for leg in GO2.body.leg_names())
    assert 0 < int(s['joint_states_used']) <= joints.sent
    assert rig.spin_until(lambda: any('joint_damping' in {kv.key for kv in st.values}
                                      for d in diags for st in d.status), 5.0)
    joints.on = False                                   # the stream stops
    rig.spin_for(0.8)
    s = status_of(node)
    assert s['joint_adaptation'] == 'paused: no fresh joint_states'
    assert s['joint_states'].startswith('stale')
    assert chain(s['joint_damping_estimate']) == est or np.allclose(
        chain(s['joint_damping_estimate']), est, atol=2e-3)
    assert node.set_parameters([Parameter('joint_adaptation', value=False)])[0].successful
    rig.spin_for(0.6)                                   # back to the told at 5 N m s/rad/s
    np.testing.assert_allclose(follow.damping, 2.0)
    assert status_of(node)['joint_adaptation'] == 'off'


@pytest.mark.parametrize('rig', [{'joint_compensation': False, 'joint_states_timeout': 0.5}],
                         indirect=True)
def test_joint_states_give_the_tracking_error_per_leg_and_bad_ones_are_dropped(rig):
    """Joints that stay a known distance behind the setpoints (without the compensation the
    setpoints are the path): the tracking error per leg is that distance. Non-finite
    messages are dropped with a WARN; stale ones (stamped 1 s ago) are not used."""
    node = rig.node
    offset = (0.01, 0.02, 0.0, 0.03)
    joints = Joints(rig, offset=offset, every=10)
    rig.spin_for(3.0)
    s = status_of(node)
    for leg, want in zip(GO2.body.leg_names(), offset):
        assert float(s[f'tracking_rms_{leg}']) == pytest.approx(want, abs=5e-4), leg
    assert s['joint_adaptation'] == 'off (no compensation)'
    dropped = node.joint_states.dropped['non_finite']
    assert dropped > 0 and dropped == pytest.approx(joints.sent / 10, abs=2)
    assert 'non_finite' in s['joint_states_dropped']
    joints.on = False
    rig.spin_for(0.3)
    used = int(status_of(node)['joint_states_used'])
    Joints(rig, offset=offset, age=1.0)
    rig.spin_for(1.0)
    s = status_of(node)
    assert int(s['joint_states_used']) == used and int(s['joint_states_stale']) > 50
    assert s['joint_states'].startswith('stale')


def test_compensated_setpoints_are_the_path_plus_the_torque_it_needs_over_kp():
    """With the compensation (the Go2's default) the node sends what Locomotion gives the
    controller (Targets.commanded), not the path."""
    from cpg_ros.body.locomotion import Locomotion
    node = make()
    try:
        assert node.values['joint_compensation'] is True
    finally:
        node.destroy_node()     # its latched ~/gait would be heard by later tests
    loco = Locomotion(GO2, 'trot', FREQ)
    t = loco.run(0.005, 400).targets
    sent, path = t.commanded()[0], t.flat()[0]
    assert np.max(np.abs(sent - path)) > 0.05            # the stance load alone: ~0.1 rad


@pytest.mark.parametrize('rig', [{'gait': 'auto'}], indirect=True)
def test_auto_chooses_the_gait_and_its_stride_frequency_from_the_commanded_speed(rig):
    """gait:=auto on the Go2 with its cost table (config/cost_tables/unitree_go2.yaml, read
    here as a file): the table's cover (0.15) keeps the rotary gallop and the trot, and at
    rest the chooser takes the cheaper first point of those two (the rotary gallop, 2.348,
    against the trot's 3.786; the canter's 2.079 is not among them); at 1.1 m/s only the
    trot's curve reaches (top 1.136 m/s; the next fastest, the rotary gallop, 1.009), and
    the stride frequency becomes the trot's points' interpolated at 1.1 m/s (2.25) raised
    for the step to fit the leg's reach (1.1 / 0.4 m = 2.75 strides/s), to no more than
    the trot's fastest point's 2.5;
    ~/gait says 'auto: <gait>', the diagnostics why; setting a gait ends auto,
    ~/set_gait/auto takes it up again (from the gait running if the chooser has it; the
    pace is not among the covering gaits: the trot at once)."""
    import yaml
    from std_msgs.msg import String
    from cpg_ros.ros.qos import LATCHED
    from cpg_ros.share import config_path
    with open(config_path('cost_tables', 'unitree_go2.yaml'), encoding='utf-8') as fh:
        trot = yaml.safe_load(fh)['gaits']['trot']['points']
    fastest = max(p['stride_frequency'] for p in trot)
    said = rig.collect(String, rig.ns + '/gait', LATCHED)
    pub = rig.probe.create_publisher(Twist, rig.space + '/cmd_vel', 10)
    assert rig.spin_until(lambda: said and said[-1].data == 'auto: rotary_gallop', 30.0)
    assert rig.node.get_parameter('gait').value == 'auto'
    fast = Twist()

    def command_until(cond, seconds):
        for _ in range(int(seconds * 20)):
            pub.publish(fast)
            rig.spin_for(0.05)
            if cond():
                return True
        return False
    # 0.7 m/s, the rotary gallop's: its points commanded 0.7 and 0.8 m/s made 0.639 and
    # 0.735, so the step is drawn 9 % longer than commanded, bounded at 5 % (STEP_GAIN)
    fast.linear.x = 0.7
    assert command_until(lambda: rig.node.source.step_gain != 1.0, 2.0)
    assert rig.node.source.step_gain == pytest.approx(1.05)
    assert said[-1].data == 'auto: rotary_gallop'
    fast.linear.x = 1.1
    assert command_until(lambda: said[-1].data == 'auto: trot', 3.0)
    assert rig.node.gaits.running == 'trot'
    # 1.1 m/s is past the trot's reach (0.96 m/s): the step as commanded
    assert command_until(lambda: rig.node.source.step_gain == 1.0, 1.0)
    # the step's limit 2 reach_x / duty = 2 x 0.14 / 0.7 m (config/robots/unitree_go2.yaml)
    assert 1.1 / 0.4 > fastest == 2.5
    hz = rig.node.get_parameter('stride_frequency_hz').value
    assert hz == pytest.approx(fastest, rel=0.05)
    why = status_of(rig.node)['gait_choice']
    assert why.startswith('auto: trot at 1.10 m/s: cost of transport trot '), why
    # the trot's points of the table up to its reach (0.85 of its top speed 1.136 m/s):
    # 0.101 m/s at 1 stride/s (the shortest step) to 0.9207 m/s at 2 (0.460 m)
    assert status_of(rig.node)['gait_usable'] == \
        'trot: 0.10-0.97 m/s, 1-2 strides/s, steps 0.101-0.460 m'
    rig.node.set_parameters([Parameter('gait', value='pace')])
    assert command_until(lambda: said[-1].data == 'pace', 2.0)
    assert 'gait_choice' not in status_of(rig.node)
    answer = rig.call(Trigger, rig.ns + '/set_gait/auto')
    assert answer.success and answer.message == 'pace -> auto: trot', answer.message
    assert command_until(lambda: said[-1].data == 'auto: trot', 2.0)
    assert rig.node.get_parameter('gait').value == 'auto'


def test_auto_holds_its_choice_for_a_stride_of_simulated_time():
    """With use_sim_time the chooser's hold (a whole stride: 1 s at rest's 1 stride/s, the
    table's first point) is simulated time: with /clock at a tenth of the wall clock, 3 s
    of wall time at 1.1 m/s (0.3 simulated s) leave the rotary gallop in place; at the
    wall clock's pace again the trot takes over. (Timed on the steady clock the hold was
    over after 1 s of wall time.)"""
    from rosgraph_msgs.msg import Clock
    from std_msgs.msg import String
    from builtin_interfaces.msg import Time
    from cpg_ros.ros.qos import LATCHED
    from rosharness import Harness, all_cycles
    node = make(gait='auto', use_sim_time=True)
    h = Harness(node)
    sim = {'t': 1.0, 'pace': 1.0}
    clock = h.probe.create_publisher(Clock, '/clock', 10)

    def tick():
        sim['t'] += 0.005 * sim['pace']
        t = sim['t']
        clock.publish(Clock(clock=Time(sec=int(t), nanosec=int((t % 1.0) * 1e9))))
    h.probe.create_timer(0.005, tick)
    try:
        said = h.collect(String, node.get_fully_qualified_name() + '/gait', LATCHED)
        assert h.spin_until(lambda: node.active and all_cycles(node), 120.0)
        assert h.spin_until(lambda: said and said[-1].data == 'auto: rotary_gallop', 30.0)
        pub = h.probe.create_publisher(Twist, node.get_namespace() + '/cmd_vel', 10)
        fast = Twist()
        fast.linear.x = 1.1
        sim['pace'] = 0.1
        t0 = sim['t']
        for _ in range(60):
            pub.publish(fast)
            h.spin_for(0.05)
        assert sim['t'] - t0 < 0.5, sim          # the clock ran slow (a loaded machine too)
        assert said[-1].data == 'auto: rotary_gallop', [m.data for m in said]
        sim['pace'] = 1.0
        for _ in range(100):
            pub.publish(fast)
            h.spin_for(0.05)
            if said[-1].data == 'auto: trot':
                break
        assert said[-1].data == 'auto: trot', [m.data for m in said]
    finally:
        h.close()


def test_auto_without_a_robot_is_refused():
    with pytest.raises(ConfigError, match="gait 'auto' needs a robot profile"):
        CpgNode(node_name='cpg_auto_robotless',
                parameter_overrides=[Parameter('gait', value='auto')])
