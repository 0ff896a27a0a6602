"""The feedback layer without physics: each controller against what it must do, the inputs
checked, the switch off giving today's targets exactly."""

import math

import numpy as np
import pytest

from cpg_ros.body.feedback.feedback import Feedback, level
from cpg_ros.body.feedback.foot_placement import FootPlacement
from cpg_ros.body.feedback.gains import Gains
from cpg_ros.body.feedback.phase_events import PhaseEvents
from cpg_ros.body.feedback.stance_height import StanceHeight
from cpg_ros.body.locomotion import Locomotion
from cpg_ros.body.robot_profile import load_profile, parse_profile
from cpg_ros.body.schema import ProfileError
from cpg_ros.share import read_yaml

GO2 = load_profile('unitree_go2')
HEX = load_profile('hexapod')
DT, N = 0.002, 12
OFF = {k: 0.0 for k in ('touchdown', 'liftoff', 'reach_down', 'speed_kp', 'speed_ki',
                        'lateral_kp', 'lateral_ki', 'yaw_kp', 'yaw_ki', 'posture_kp',
                        'posture_ki', 'placement_x', 'placement_y')}


def chain(profile=GO2, gait='trot', f=2.0, feedback=None, cmd=(0.5, 0.0, 0.0),
          compensation=False):
    """The engine (without the joint compensation by default: its duty governor's blends
    would hold the feedback at the start)."""
    loco = Locomotion(profile, gait, f, start='gait', feedback=feedback,
                      compensation=compensation)
    loco.set_command(*cmd, ramp=False)
    return loco


def batches(loco, count, feed=None):
    out = []
    for k in range(count):
        if feed is not None:
            feed(loco.feedback, k)
        out.append(loco.run(DT, N).targets)
    return out


def tilted(roll, pitch):
    """The quaternion (w, x, y, z) of a trunk rolled then pitched (no yaw)."""
    cr, sr = math.cos(0.5 * roll), math.sin(0.5 * roll)
    cp, sp = math.cos(0.5 * pitch), math.sin(0.5 * pitch)
    return (cr * cp, sr * cp, cr * sp, -sr * sp)


# -- the switch --------------------------------------------------------------------------


@pytest.mark.parametrize('profile, gait, compensation', [
    (GO2, 'trot', True), (GO2, 'trot', False), (GO2, 'walk', True), (HEX, 'tripod', False)])
def test_feedback_off_gives_the_open_loop_targets_exactly(profile, gait, compensation):
    def feed(fb, k):        # measurements arriving change nothing while it is off
        fb.odom((0.1, 0.3, 0.0), (0.0, 0.0, 0.4))
        fb.foot_forces(np.full(profile.body.n_legs, 60.0 if k % 2 else 0.0))
    ref = batches(chain(profile, gait, compensation=compensation), 60)
    off = batches(chain(profile, gait, feedback=Feedback(profile, enabled=False),
                        compensation=compensation), 60, feed)
    for a, b in zip(ref, off):
        assert np.array_equal(a.q, b.q) and np.array_equal(a.qd, b.qd)
        assert np.array_equal(a.q_cmd, b.q_cmd) and np.array_equal(a.qd_cmd, b.qd_cmd)


@pytest.mark.parametrize('compensation', [True, False])
def test_feedback_on_without_inputs_gives_the_open_loop_targets(compensation):
    """cpg_node's default (feedback on) before any input arrives, or once every input is
    stale: each term falls back to open loop, and the targets are today's."""
    ref = batches(chain(compensation=compensation), 60)
    fb = Feedback(GO2)
    got = batches(chain(feedback=fb, compensation=compensation), 60)
    for a, b in zip(ref, got):
        assert np.array_equal(a.q, b.q) and np.array_equal(a.q_cmd, b.q_cmd)
    assert set(fb.input_status().values()) == {'none: open loop'}


def test_feedback_with_every_gain_zero_leaves_the_targets_as_they_are():
    """Every term acts only through its gain: all zero, measurements fed or not, the
    targets are the open loop's (to rounding: the offsets add exact zeros)."""
    def feed(fb, k):
        fb.odom((0.1, 0.3, 0.0), (0.0, 0.0, 0.4))
        fb.imu((math.cos(0.1), math.sin(0.1), 0.0, 0.0), (0.0, 0.0, 0.4))
        fb.foot_forces(np.full(4, 60.0) if k % 2 else np.zeros(4))
    ref = batches(chain(), 60)
    fb = Feedback(GO2, GO2.feedback.replace(**OFF))
    got = batches(chain(feedback=fb), 60, feed)
    for a, b in zip(ref, got):
        assert np.allclose(a.q, b.q, atol=1e-12, rtol=0.0)


# -- touch-down and lift-off --------------------------------------------------------------


def network(phi0, f, n):
    """Network leg phases advancing at f strides/s from phi0 (legs,)."""
    t = DT * np.arange(1, n + 1)
    phi = phi0[None, :] + f * t[:, None]
    return phi, np.full_like(phi, f)


def test_a_foot_landing_early_ends_its_swing():
    g = Gains()
    duty, f = 0.7, 2.0
    ev = PhaseEvents(2)
    phi, rate = network(np.array([0.9, 0.9]), f, 1)
    ev.apply(phi, rate, duty, g)                       # the last batch ended at 0.904
    left = 1.0 - np.mod(ev.psi_last, 1.0)
    ev.begin(np.array([1, 0]), np.array([True, False]), duty, g)
    phi, rate = network(phi[-1], f, 12)
    psi, out = ev.apply(phi, rate, duty, g)
    # the landed leg reaches its touch-down (a whole stride) within the batch, at
    # advance_rate times the network's rate, and goes on from there; the other does not
    reach = left[0] / (g.advance_rate * f)
    k = int(math.ceil(reach / DT))
    assert np.mod(psi[k, 0], 1.0) < duty and psi[k, 0] >= 1.0
    assert np.isclose(psi[-1, 0] - phi[-1, 0], left[0])
    assert np.array_equal(psi[:, 1], phi[:, 1])
    assert np.all(out[:k - 1, 0] == pytest.approx(g.advance_rate * f))
    assert np.all(np.diff(psi[:, 0]) >= 0.0)


def test_a_leg_ahead_returns_to_the_network_in_its_swing_not_its_stance():
    g = Gains()
    duty, f = 0.7, 2.0
    ev = PhaseEvents(1)
    ev.delta[:] = 0.1
    phi, rate = network(np.array([0.2]), f, 100)          # stance all through
    psi, out = ev.apply(phi, rate, duty, g)
    assert np.allclose(psi - phi, 0.1) and np.allclose(out, f)
    phi, rate = network(np.array([0.62]), f, 100)         # into the swing at 0.7
    psi, out = ev.apply(phi, rate, duty, g)
    assert ev.delta[0] < 0.1 and np.all(np.diff(psi[:, 0]) >= 0.0)
    assert np.min(out) == pytest.approx((1.0 - g.phase_relax) * f)


def test_an_unloaded_foot_late_in_its_stance_lifts_off():
    g = Gains()
    duty, f = 0.7, 2.0
    ev = PhaseEvents(2)
    phi, rate = network(np.array([0.6, 0.6]), f, 1)
    ev.apply(phi, rate, duty, g)
    ev.begin(np.array([0, 1]), np.zeros(2, dtype=bool), duty, g)
    phi, rate = network(phi[-1], f, 30)
    psi, _ = ev.apply(phi, rate, duty, g)
    first_swing = lambda p: int(np.argmax(np.mod(p, 1.0) >= duty))   # noqa: E731
    assert first_swing(psi[:, 0]) < first_swing(psi[:, 1])


def stance_batch(sh, psi0, f=2.0, n=12, lift=None):
    psi = psi0 + f * DT * np.arange(1, n + 1)[:, None]
    rate = np.full_like(psi, f)
    lift = np.zeros_like(psi) if lift is None else lift
    return sh.apply(psi, rate, np.full((n, 1), 0.7), lift, np.zeros_like(psi), Gains())


def test_a_foot_not_landed_reaches_down_at_most_the_bound_and_stays_where_it_lands():
    g = Gains()
    sh = StanceHeight(1)
    sh.stride = np.array([0.0])
    sh.begin(np.array([0]), np.zeros(1, bool), np.full(1, np.nan), np.array([0.95]), 0.7, g)
    psi0 = np.array([0.99])
    values = []
    for _ in range(30):                        # through the stance, never touching down
        v, _ = stance_batch(sh, psi0)
        values.append(v[:, 0])
        psi0 = psi0 + 2.0 * DT * 12
        if np.mod(psi0[0], 1.0) > 0.3:
            break
    v = np.concatenate(values)
    assert v.min() == pytest.approx(-g.reach_down) and np.all(v >= -g.reach_down - 1e-12)
    assert v[0] == 0.0                         # not before the grace
    # it lands: the offset holds from there to the lift-off
    sh2 = StanceHeight(1)
    sh2.stride = np.array([0.0])
    sh2.begin(np.array([0]), np.zeros(1, bool), np.full(1, np.nan), np.array([0.95]), 0.7, g)
    stance_batch(sh2, np.array([0.99]))
    a, _ = stance_batch(sh2, np.array([1.04]))
    sh2.begin(np.array([1]), np.zeros(1, bool), np.zeros(1), np.array([1.064]), 0.7, g)
    b, _ = stance_batch(sh2, np.array([1.064]))
    assert a[-1, 0] < 0.0 and np.allclose(b[:, 0], a[-1, 0])


def test_a_foot_landing_on_a_block_stands_there_and_comes_back_in_the_next_swing():
    g = Gains()
    sh = StanceHeight(4)
    # legs 1..3 in stance on the ground (as drawn), leg 0 late in its swing, 4 cm higher
    feet = np.array([[0.2, 0.1, -0.24], [0.2, -0.1, -0.28], [-0.2, 0.1, -0.28],
                     [-0.2, -0.1, -0.28]])
    psi = np.array([0.95, 0.3, 0.3, 0.3])
    contact = np.array([1, 1, 1, 1])
    heights = sh.foot_heights(contact, psi, 0.7, feet, g)
    assert heights[0] == pytest.approx(0.04)
    landed = sh.early_landings(contact, heights, psi, 0.7, g)
    assert landed.tolist() == [True, False, False, False]
    sh.stride = np.floor(psi)
    sh.begin(contact, landed, heights, psi, 0.7, g)
    v, _ = stance_batch(sh, psi, n=60)           # the touch-down, then stance
    stance = np.mod(psi + 2.0 * DT * np.arange(1, 61)[:, None], 1.0) < 0.7
    assert np.allclose(v[stance[:, 0], 0], 0.04)
    assert np.allclose(v[:, 1:], 0.0)


def test_a_body_sagging_evenly_reads_no_block():
    sh = StanceHeight(4)
    feet = np.array([[0.2, 0.1, -0.25], [0.2, -0.1, -0.25], [-0.2, 0.1, -0.25],
                     [-0.2, -0.1, -0.25]])           # 3 cm closer than drawn, all of them
    h = sh.foot_heights(np.ones(4, int), np.array([0.95, 0.3, 0.3, 0.3]), 0.7, feet,
                        Gains())
    assert np.allclose(h, 0.0)


def test_the_level_frame_takes_out_the_trunks_tilt():
    # a foot straight below the hip of a trunk rolled 0.3 rad is below it along gravity
    # after the roll: its level-frame point is R_x(0.3) p
    p = np.array([[0.0, 0.0, -0.3]])
    got = level(p, 0.3, 0.0)[0]
    assert got == pytest.approx([0.0, 0.3 * math.sin(0.3), -0.3 * math.cos(0.3)])


# -- speed, posture, placement through the whole chain -----------------------------------


def _yaw_through(gait, batches_before=60, batches_during=20):
    """The stride's yaw (rad) of a trot whose trunk turns right at 0.05 rad/s against a
    straight command, before and during a switch to ``gait``."""
    fb = Feedback(GO2)
    loco = chain(feedback=fb)

    def feed(fb, k):
        fb.odom((0.5, 0.0, 0.0), (0.0, 0.0, -0.05))
    before = [t.stride[-1, 2] for t in batches(loco, batches_before, feed)]
    loco.switch(gait)
    during = [t.stride[-1, 2] for t in batches(loco, batches_during, feed)]
    return before, during, loco


def test_the_yaw_loop_keeps_the_heading_lost_through_a_switch():
    # the yaw integral is the heading lost: a switch stops the proportional part, but the
    # turn still measured goes on adding to the integral instead of it being forgotten
    before, during, loco = _yaw_through('walk')
    assert loco.output.switching
    assert before[-1] > 0.0                     # turning left against the drift
    yaw_ki = Gains().yaw_ki
    # without the proportional part the stride drops by kp e / f, then grows with e
    assert np.all(np.diff(during[1:]) > 0.0)
    assert during[-1] > before[-1] - Gains().yaw_kp * 0.05 / 2.0 + yaw_ki * 0.01 / 2.0


def test_the_yaw_loop_forgets_the_heading_while_standing():
    # standing there is no heading to hold: the correction decays (over 0.5 s) once the
    # blend into the stand is over, though the measured turn goes on
    before, _, loco = _yaw_through('stand', batches_during=200)
    assert not loco.output.switching
    assert before[-1] > 0.02
    assert abs(loco.feedback.speed.correction[2]) < 0.1 * 2.0 * before[-1]


def test_the_speed_loop_lengthens_the_step_when_slow_and_never_beyond_its_share_of_reach():
    shape = GO2.shaping.gait_shape('trot')
    cap = Gains().stride_share * 2.0 * shape.reach[0] / shape.duty
    fb = Feedback(GO2)
    loco = chain(feedback=fb, cmd=(0.5, 0.0, 0.0))
    strides = [t.stride[-1, 0] for t in batches(
        loco, 300, lambda fb, k: fb.odom((0.4, 0.0, 0.0), (0.0, 0.0, 0.0)))]
    # 0.5 m/s at 2 strides/s: 0.25 m, plus kp x 0.1 m/s at once, then the integral
    assert 0.25 < strides[0] < 0.27
    assert strides[-1] == pytest.approx(cap) and max(strides) <= cap + 1e-12
    assert np.all(np.diff(strides) >= -1e-12)     # the integral only grows here
    # at the command: no correction
    fb2 = Feedback(GO2)
    same = batches(chain(feedback=fb2), 100,
                   lambda fb, k: fb.odom((0.5, 0.0, 0.0), (0.0, 0.0, 0.0)))
    assert np.allclose([t.stride[-1, 0] for t in same], 0.25)


def test_the_speed_loop_shortens_the_step_when_fast():
    fb = Feedback(GO2)
    got = batches(chain(feedback=fb), 200,
                  lambda fb, k: fb.odom((0.8, 0.0, 0.0), (0.0, 0.0, 0.0)))
    assert got[-1].stride[-1, 0] < 0.2


def test_posture_lowers_the_downhill_legs():
    """Uphill: the trunk pitched nose up (negative pitch); the posture loop draws the hind
    (downhill) feet lower and the fore feet higher than the open loop, by at most its
    height bound."""
    g = Gains()
    ref = batches(chain(), 200)
    quat = tilted(0.0, -0.3)
    fb = Feedback(GO2)
    got = batches(chain(feedback=fb), 200, lambda fb, k: fb.imu(quat, (0.0, 0.0, 0.0)))
    dz = got[-1].foot[..., 2] - ref[-1].foot[..., 2]
    hind, fore = [0, 1], [2, 3]
    assert np.all(dz[:, hind] < -0.01) and np.all(dz[:, fore] > 0.01)
    assert np.all(np.abs(dz) <= g.posture_height + 1e-9)
    assert fb.posture.slopes[0] > 0.0


def test_posture_lowers_the_legs_on_the_low_side_of_a_cross_slope():
    ref = batches(chain(), 200)
    # roll +0.2 (the left side up) at the trot's drawn pitch (no pitch error)
    quat = tilted(0.2, GO2.shaping.gait_shape('trot').body_pitch)
    got = batches(chain(feedback=Feedback(GO2)), 200,
                  lambda fb, k: fb.imu(quat, (0.0, 0.0, 0.0)))
    dz = got[-1].foot[..., 2] - ref[-1].foot[..., 2]
    left, right = [0, 2], [1, 3]
    assert np.all(dz[:, left] > 0.005) and np.all(dz[:, right] < -0.005)


def test_a_sideways_velocity_moves_the_next_touch_downs_that_way_and_holds_the_stance():
    g = Gains()
    fp = FootPlacement(2)
    fp.begin(np.array([0.5, 0.3, 0.0]), (0.5, 0.0, 0.0), g, True)
    assert fp.target == pytest.approx([0.0, min(g.placement_y * 0.3, g.placement_max)])
    # leg 0 swings through its touch-down, leg 1 stays in stance
    psi = np.stack([0.9 + 2.0 * DT * np.arange(1, 61), 0.2 + 2.0 * DT * np.arange(1, 61)],
                   axis=1)
    fp.stride = np.floor(psi[0] - 1e-9)
    v, r = fp.apply(psi, np.full_like(psi, 2.0), 0.7)
    td = int(np.argmax(psi[:, 0] >= 1.0))
    assert np.allclose(v[td:, 0], fp.target)                 # landed there, held
    assert np.all(np.abs(np.diff(v[:td + 1, 0, 1])) < 0.01)  # grown smoothly in the swing
    assert np.allclose(v[:, 1], 0.0)                         # the stance foot stays


# -- inputs ------------------------------------------------------------------------------


def test_non_finite_inputs_are_dropped_and_the_targets_stay_finite():
    fb = Feedback(GO2)
    n = 12

    def feed(fb, k):
        fb.odom((np.nan, np.inf, 0.0), (np.nan, 0.0, -np.inf))
        fb.imu((np.nan, 0.0, 0.0, 0.0), (np.inf, 0.0, np.nan), (np.nan,) * 3)
        fb.joint_states(np.full(n, np.nan), np.full(n, np.inf), np.full(n, -np.inf))
        fb.foot_forces((np.nan, np.inf, -np.inf, np.nan))
    got = batches(chain(feedback=fb), 100, feed)
    ref = batches(chain(), 100)
    for a, b in zip(got, ref):
        assert np.all(np.isfinite(a.q)) and np.all(np.isfinite(a.qd))
        assert np.allclose(a.q, b.q, atol=1e-12, rtol=0.0)
    st = fb.state
    assert st.roll is None and st.velocity is None and st.yaw_rate is None
    assert np.all(st.contact == -1) and st.feet is not None and np.all(np.isnan(st.feet))


def test_a_quaternion_off_unit_length_is_dropped():
    fb = Feedback(GO2)
    fb.imu((2.0, 0.0, 0.0, 0.0))
    chain(feedback=fb).run(DT, N)
    assert fb.state.roll is None
    fb.imu((0.99, 0.0, 0.1411, 0.0))                 # near unit: normalised, kept
    chain(feedback=fb).run(DT, N)
    assert fb.state.pitch == pytest.approx(2.0 * math.asin(0.1411 / math.hypot(0.99, 0.1411)),
                                           abs=1e-3)


def test_a_stale_input_stops_its_term():
    """The speed correction grows while the odometry comes, and decays once it is older
    than the stale limit (open loop for that input)."""
    fb = Feedback(GO2)
    loco = chain(feedback=fb)
    batches(loco, 100, lambda fb, k: fb.odom((0.2, 0.0, 0.0)))
    grown = fb.speed.correction[0]
    batches(loco, 150)                                 # 3.6 s without odometry
    assert grown > 0.1 and abs(fb.speed.correction[0]) < 0.01 * grown


def test_an_old_measurement_counts_as_missing():
    fb = Feedback(GO2)
    loco = chain(feedback=fb)
    batches(loco, 100, lambda fb, k: fb.odom((0.2, 0.0, 0.0), age=0.5))
    assert fb.state.velocity is None and fb.speed.correction[0] == 0.0


def test_the_load_read_from_efforts_is_the_foot_force_that_balances_them():
    """A foot pressed by the ground with force F (trunk frame) is held by the joint
    torques tau = -J^T F: the estimate reads F's normal as a share of the standing
    weight."""
    fb = Feedback(GO2)
    body = GO2.body
    kin = body.kinematics()
    pose = body.stance_pose(GO2.shaping.default)
    q_kin = body.to_kinematic(pose)
    jac = kin.jacobian(q_kin)
    force = np.array([[5.0, 0.0, 60.0], [0.0, 3.0, 5.0], [0.0, 0.0, 0.0], [-4.0, 0.0, 35.0]])
    tau_kin = -np.einsum('lij,li->lj', jac, force)
    effort = (tau_kin * body.sign).reshape(-1)          # tau_robot = sign tau_kin
    fb.joint_states(pose.reshape(-1), np.zeros(12), effort)
    chain(feedback=fb).run(DT, N)
    weight = 15.2 * 9.81 / 4                            # the Go2's 15.2 kg on 4 feet
    assert fb.state.load == pytest.approx(force[:, 2] / weight, abs=1e-9)
    assert fb.state.contact.tolist() == [1, 0, 0, 1]


def test_a_leg_accelerating_in_the_air_reads_no_load():
    """The torque that accelerates a swinging leg (its inertia, armature included, times
    the joints' acceleration, differenced between two joint states 10 ms apart) and the
    joints' damping and friction are taken out of the efforts: no load is read from them."""
    from cpg_ros.body.leg_dynamics import leg_inertia
    body, c = GO2.body, GO2.controller
    fb = Feedback(GO2)
    pose = body.stance_pose(GO2.shaping.default)
    acc = np.tile([5.0, 200.0, -300.0], (4, 1))              # rad/s^2
    qd = acc * 0.01
    effort = (np.einsum('lij,lj->li', leg_inertia(body, pose, c.armature), acc)
              + c.damping * qd + c.friction_loss * np.tanh(qd / 0.05))
    fb.joint_states(pose.reshape(-1), np.zeros(12), np.zeros(12))
    fb.time += 0.01
    fb.joint_states(pose.reshape(-1), qd.reshape(-1), effort.reshape(-1))
    load = fb.state._load_from_efforts(fb.inputs, fb.gains)
    assert np.abs(load).max() < 0.02
    # without the acceleration (one message only) the same torques read as a load
    other = Feedback(GO2)
    other.joint_states(pose.reshape(-1), qd.reshape(-1), effort.reshape(-1))
    assert np.abs(other.state._load_from_efforts(other.inputs, other.gains)).max() > 0.2


def test_the_loads_come_from_the_foot_forces_when_there_are_some():
    fb = Feedback(GO2)
    fb.joint_states(GO2.body.stance_pose(GO2.shaping.default).reshape(-1), np.zeros(12),
                    np.zeros(12))
    fb.foot_forces((50.0, 0.0, 50.0, 0.0))
    chain(feedback=fb).run(DT, N)
    assert fb.state.contact.tolist() == [1, 0, 1, 0]


def test_inputs_of_the_wrong_size_are_refused():
    fb = Feedback(GO2)
    with pytest.raises(ValueError, match='12 values'):
        fb.joint_states(np.zeros(11))
    with pytest.raises(ValueError, match='4 values'):
        fb.foot_forces(np.zeros(6))


# -- gains and rewinding -----------------------------------------------------------------


def test_gains_out_of_range_are_refused_and_the_old_ones_kept():
    fb = Feedback(GO2)
    with pytest.raises(ValueError, match='touchdown'):
        fb.set_gains(touchdown=1.5)
    with pytest.raises(ValueError, match='unknown'):
        fb.set_gains(no_such_gain=1.0)
    with pytest.raises(ValueError, match='finite'):
        fb.set_gains(speed_ki=float('nan'))
    assert fb.gains == GO2.feedback
    fb.set_gains(speed_ki=0.5)
    assert fb.gains.speed_ki == 0.5


def go2_with(feedback):
    data = read_yaml(GO2.path, ProfileError)
    data['feedback'] = feedback
    return parse_profile(data, 'p.yaml')


def test_a_profiles_feedback_section_is_checked():
    assert go2_with({'speed_ki': 0.7}).feedback.speed_ki == 0.7
    assert go2_with({'speed_ki': 0.7}).feedback.speed_kp == Gains().speed_kp
    with pytest.raises(ProfileError, match="p.yaml: .*feedback.*speed_kj"):
        go2_with({'speed_kj': 0.7})
    with pytest.raises(ProfileError, match="p.yaml: .*speed_ki.*>= 0"):
        go2_with({'speed_ki': -1.0})
    with pytest.raises(ProfileError, match="p.yaml: field 'feedback'.*contact_off"):
        go2_with({'contact_off': 0.5, 'contact_on': 0.4})


def test_the_chain_rewinds_with_its_feedback():
    def feed(fb, k):
        fb.odom((0.3, 0.05, 0.0), (0.0, 0.0, 0.1))
        fb.imu((math.cos(0.05), 0.0, math.sin(0.05), 0.0), (0.0, 0.0, 0.1))
        fb.foot_forces((60.0, 0.0, 0.0, 60.0) if k % 3 else (0.0, 60.0, 60.0, 0.0))
    fb = Feedback(GO2)
    loco = chain(feedback=fb)
    batches(loco, 40, feed)
    saved = loco.save()
    first = batches(loco, 10, feed)
    loco.restore(saved)
    again = batches(loco, 10, feed)
    for a, b in zip(first, again):
        assert np.array_equal(a.q, b.q)
