"""The output stage: duty factors, foot paths, stand, ramps, switches, chain-rule
velocities, no NaN."""

import itertools

import numpy as np
import pytest

from cpg_ros.body.leg_output import LegOutput
from cpg_ros.body.locomotion import Locomotion
from cpg_ros.body.robot_profile import load_profile
from cpg_ros.model.gaits import load_library
from cpg_ros.sim.world import World

GO2 = load_profile('unitree_go2')
NAMES = list(load_library().gaits(4))
OFFSETS = np.array([0.0, 0.5, 0.25, 0.75])


def synthetic(out, f, dt, n, offsets=OFFSETS, t0=0.0):
    """Phases advancing uniformly at f strides/s, and the targets for them."""
    t = t0 + dt * np.arange(1, n + 1)
    phase = t[:, None] * f + offsets
    return out.run(phase, np.full_like(phase, f), dt)


@pytest.mark.parametrize('name', NAMES)
def test_the_feet_are_down_for_the_profiles_duty_factor(name):
    """Measured from the foot targets, not from the stance flags: the share of the stride
    a foot is on the ground as drawn (at the body height, tilted by the body pitch)."""
    f, dt = 1.5, 1.0 / 1.5 / 400             # 400 samples a stride
    loco = Locomotion(GO2, name, f, start='gait', compensation=False)
    shape = GO2.shaping.gait_shape(name)
    feet = np.concatenate([loco.run(dt, 400).targets.foot for _ in range(4)])
    stance = GO2.body.stance_feet(shape)
    ground = stance[:, 2] + np.tan(shape.body_pitch) * stance[:, 0]
    down = np.abs(feet[..., 2] - ground) < 1e-6
    assert np.all(np.abs(down.mean(axis=0) - shape.duty) < 0.01)


@pytest.mark.parametrize('name,f,compensation', [('trot', 2.0, True), ('walk', 1.5, False),
                                                 ('pace', 2.0, True)])
def test_in_physics_the_feet_touch_the_ground_about_the_duty_factor(name, f, compensation):
    """The Go2 in MuJoCo (its joints' damping 2) under the profile's PD, sent the
    compensated targets: each foot's share of time in contact with the floor
    (World.contacts) over 4 strides after the start is the duty factor the output stage
    draws (the profile's, or the duty governor's where the joints could not swing it) to
    within 0.1. The walk is sent its path as it is: compensated, its fore feet leave the
    ground early (measured 0.51 of the stride against 0.75 drawn, the hind feet 0.79: the
    stance load's feedforward, docs/design.md)."""
    world = World(GO2, kp='profile', kd='profile')
    loco = Locomotion(GO2, name, f, start='gait', compensation=compensation)
    world.reset(loco.output.stance_pose())
    n = int(round(1.0 / f / world.dt))        # control steps a stride
    touching, drawn = [], []
    for stride in range(6):
        b = loco.run(world.dt, n)
        q, qd = b.targets.commanded()
        for k in range(n):
            world.step(q[k], qd[k])
            if stride >= 2:
                touching.append(world.contacts())
                drawn.append(b.targets.stance[k])
    assert not world.fallen()
    duty, want = np.mean(touching, axis=0), np.mean(drawn)
    assert np.all(np.abs(duty - want) < 0.1), (duty, want)


def test_stance_is_a_straight_line_back_at_constant_speed_and_swing_lifts():
    out = LegOutput(GO2, 'trot', 1.0)
    shape = GO2.shaping.gait_shape('trot')
    tg = synthetic(out, 1.0, 0.001, 3000)
    feet = GO2.body.stance_feet(shape)
    for j in range(4):
        st = tg.stance[:, j]
        p = tg.foot[:, j]
        assert np.allclose(p[st, 2], feet[j, 2] + np.tan(shape.body_pitch) * feet[j, 0])
        assert np.allclose(p[st, 1], feet[j, 1])
        assert np.allclose(tg.foot_velocity[st, j, 0], -shape.step_length)   # m/s at 1 Hz
        assert np.allclose(tg.foot_velocity[st, j, 1:], 0.0)
        # centred on the stance point, the body's travel times the duty factor long
        assert np.isclose(p[st, 0].max() - p[st, 0].min(), shape.duty * shape.step_length,
                          rtol=0.01)
        assert np.isclose(0.5 * (p[st, 0].max() + p[st, 0].min()), feet[j, 0], atol=1e-3)
        ground = feet[j, 2] + np.tan(shape.body_pitch) * feet[j, 0]
        assert np.all(p[~st, 2] >= ground - 1e-12)
        assert np.isclose(p[~st, 2].max(), ground + shape.swing_height, rtol=1e-3)


def test_swing_meets_the_ground_with_the_grounds_velocity():
    # at lift-off and touch-down the foot moves with the ground: its velocity is continuous
    # from stance into swing and back (zero relative to the ground), also when turning
    out = LegOutput(GO2, 'walk', 1.0)
    out.set_command(0.15, 0.05, 0.3, ramp=False)
    tg = synthetic(out, 1.0, 0.0005, 4000)
    v = tg.foot_velocity
    change = tg.stance[1:] != tg.stance[:-1]
    assert change.sum() >= 8
    # continuous, not smooth: across a change a sample's velocity step is at most the
    # largest step elsewhere on each side (the two paths' accelerations times dt), where a
    # discontinuity would step by a share of the stride's speed
    step = np.abs(v[1:] - v[:-1])
    assert step[change].max() <= 2.0 * step[~change].max()
    assert np.abs(v[1:][change][:, 2]).max() < 1e-3      # no vertical speed at the ground
    p = tg.foot
    assert np.abs(p[1:] - p[:-1]).max() < 0.002          # and no position step


def test_foot_velocity_is_the_derivative_of_the_foot_path():
    out = LegOutput(GO2, 'pace', 2.0)
    out.set_command(0.3, -0.1, -0.4, ramp=False)
    dt = 0.0002
    tg = synthetic(out, 2.0, dt, 5000)
    num = (tg.foot[2:] - tg.foot[:-2]) / (2 * dt)
    ok = (tg.stance[2:] == tg.stance[:-2]) & (tg.stance[1:-1] == tg.stance[2:])
    err = np.abs(num - tg.foot_velocity[1:-1])[ok]
    assert err.max() < 1e-3 * np.abs(tg.foot_velocity).max()


def test_joint_velocities_by_the_chain_rule_match_the_positions_derivative():
    f, dt = 2.0, 0.0005
    loco = Locomotion(GO2, 'trot', f, start='gait', compensation=False)
    loco.run(dt, 200)
    tg = [loco.run(dt, 25).targets for _ in range(40)]
    q = np.concatenate([t.q for t in tg])
    qd = np.concatenate([t.qd for t in tg])
    num = (q[2:] - q[:-2]) / (2 * dt)
    err = np.abs(num - qd[1:-1])
    assert err.max() < 0.02 * np.abs(qd).max()
    assert np.abs(qd).max() > 1.0          # it moves


def test_stand_holds_the_stance_pose():
    out = LegOutput(GO2, 'stand', 1.0)
    rng = np.random.default_rng(0)
    tg = out.run(rng.uniform(0, 5, (200, 4)), rng.uniform(0, 3, (200, 4)), 0.01)
    pose = GO2.body.stance_pose()
    assert np.allclose(tg.q, pose, atol=1e-9) and np.all(tg.qd == 0.0)
    assert np.allclose(tg.foot, GO2.body.stance_feet(), atol=1e-12)
    # a running gait switched to stand ends there too (after the window), and stays
    loco = Locomotion(GO2, 'walk', 1.0, start='gait')
    steady = np.abs(np.diff(loco.run(0.01, 100).targets.q, axis=0)).max()
    loco.switch('stand')
    q = np.concatenate([loco.run(0.01, 25).targets.q for _ in range(16)])
    shape = loco.output.current_shape()
    assert np.abs(q[-200:] - q[-1]).max() < 1e-9
    held = loco.output.targets(np.zeros((1, 4)), np.zeros((1, 4)), shape[None, :],
                               np.zeros((1, 3))).q[0]
    assert np.allclose(q[-1], held)
    assert np.abs(np.diff(q, axis=0)).max() < 1.5 * steady     # no jump on the way


def test_standing_start_grows_from_the_stance_pose():
    loco = Locomotion(GO2, 'trot', 1.5, start='cycle')
    first = loco.run(0.002, 1).targets.q[0]
    assert np.allclose(first, loco.output.stance_pose(), atol=0.01)


def test_command_ramps_over_one_stride():
    f, dt = 2.0, 0.001
    out = LegOutput(GO2, 'trot', f)
    out.set_command(0.0, ramp=False)
    synthetic(out, f, dt, 100)
    out.set_command(0.4, 0.1, 0.5)
    tg = synthetic(out, f, dt, 1000, t0=0.1)
    s = tg.stride
    target = np.array([0.4, 0.1, 0.5]) / f
    k = int(round(1.0 / f / dt))                # one stride of samples
    assert np.allclose(s[k - 1:], target, atol=1e-9)
    assert np.all(np.abs(s[:k - 5] - target).max(axis=1) > 0)
    assert np.allclose(np.diff(s[:k], axis=0), target / k, atol=1e-9)   # linear
    # the stance feet follow: a turn left moves them clockwise about the centre
    st = tg.stance[k:]
    v = tg.foot_velocity[k:]
    p = tg.foot[k:]
    ground = -(np.array([0.4, 0.1])[None, None, :] + 0.5 * np.stack(
        [-p[..., 1], p[..., 0]], axis=-1))
    assert np.allclose(v[st][:, :2], ground[st], atol=1e-9)


def test_negative_command_walks_backward_and_the_reach_limits_the_step():
    out = LegOutput(GO2, 'trot', 1.5)
    out.set_command(-0.2, ramp=False)
    tg = synthetic(out, 1.5, 0.002, 500)
    assert np.allclose(tg.foot_velocity[tg.stance][:, 0], 0.2)
    out.set_command(50.0, ramp=False)
    tg = synthetic(out, 1.5, 0.002, 500)
    shape = GO2.shaping.gait_shape('trot')
    assert np.allclose(tg.stride[:, 0], 2 * shape.reach[0] / shape.duty)
    assert np.all(np.isfinite(tg.q))


def test_the_step_gain_draws_the_forward_step_longer_not_the_command():
    out = LegOutput(GO2, 'trot', 2.0)
    out.set_command(0.4, 0.1, 0.2, ramp=False)
    out.set_step_gain(1.1)
    tg = synthetic(out, 2.0, 0.002, 200)
    # forward 1.1 x 0.4 m/s at 2 strides/s; sideways and the turn as commanded
    assert np.allclose(tg.stride[-1], [0.22, 0.05, 0.1])
    assert out.command_velocity() == pytest.approx((0.4, 0.1, 0.2))   # what is held
    saved = out.save()
    out.set_step_gain(1.0)
    out.restore(saved)
    assert out.step_gain == 1.1
    with pytest.raises(ValueError, match='step gain'):
        out.set_step_gain(float('nan'))


def test_stride_frequency_change_ramps_without_a_jump():
    out = LegOutput(GO2, 'walk', 1.0, rate_compensation=None)
    out.set_command(0.2, ramp=False)
    a = synthetic(out, 1.0, 0.001, 500)
    out.set_stride_frequency(2.0)
    b = synthetic(out, 1.0, 0.001, 2000, t0=0.5)
    assert np.isclose(a.stride[-1, 0], 0.2) and np.isclose(b.stride[-1, 0], 0.1)
    q = np.concatenate([a.q, b.q])
    steady = np.abs(np.diff(a.q, axis=0)).max()
    assert np.abs(np.diff(q, axis=0)).max() <= 1.01 * steady   # a shorter step: no jump


def test_a_leg_running_slow_strides_longer_to_keep_the_ground_speed():
    f, dt = 1.5, 0.001
    out = LegOutput(GO2, 'trot', f)
    out.set_command(0.3, ramp=False)
    t = dt * np.arange(1, 2001)
    rates = np.array([1.0, 0.8, 1.25, 1.0]) * f       # legs 2 and 3 off the beat
    phase = t[:, None] * rates + OFFSETS
    tg = out.run(phase, np.broadcast_to(rates, phase.shape), dt)
    v = tg.foot_velocity[..., 0]
    for j in range(4):
        assert np.allclose(v[tg.stance[:, j], j], -0.3)   # every stance foot at -0.3 m/s
    # all legs slowing down together (into the stand): no longer strides
    slow = LegOutput(GO2, 'trot', f)
    slow.set_command(0.3, ramp=False)
    half = np.full(phase.shape, 0.5 * f)
    tg = slow.run(t[:, None] * 0.5 * f + OFFSETS, half, dt)
    assert np.allclose(tg.foot_velocity[..., 0][tg.stance], -0.15)
    plain = LegOutput(GO2, 'trot', f, rate_compensation=None)
    plain.set_command(0.3, ramp=False)
    tg = plain.run(phase, np.broadcast_to(rates, phase.shape), dt)
    assert np.allclose(tg.foot_velocity[tg.stance[:, 1], 1, 0], -0.3 * 0.8)


@pytest.mark.parametrize('src, dst', list(itertools.permutations(NAMES, 2)))
def test_no_joint_target_jump_through_a_switch(src, dst):
    f, dt = 1.5, 0.002

    def steady(name):
        loco = Locomotion(GO2, name, f, start='gait')
        q = np.concatenate([loco.run(dt, 25).targets.q for _ in range(14)])
        return np.abs(np.diff(q, axis=0)).max()

    loco = Locomotion(GO2, src, f, start='gait')
    q0 = np.concatenate([loco.run(dt, 25).targets.q for _ in range(8)])
    loco.switch(dst)
    q1 = np.concatenate([loco.run(dt, 25).targets.q for _ in range(20)])
    q = np.concatenate([q0, q1])
    during = np.abs(np.diff(q[len(q0) - 1:], axis=0)).max()
    assert during < 2.5 * max(steady(src), steady(dst))
    assert np.all(np.isfinite(q))


def test_never_nan():
    out = LegOutput(GO2, 'trot', 1.0)
    phase = np.array([[np.nan, np.inf, -np.inf, 1e300]] * 3)
    tg = out.run(phase, phase, 0.01)
    assert np.all(np.isfinite(tg.q)) and np.all(np.isfinite(tg.qd))
    assert np.all(tg.q >= GO2.body.lower) and np.all(tg.q <= GO2.body.upper)
    with pytest.raises(ValueError):
        out.set_command(np.nan)


def test_targets_respect_the_joint_limits_and_count_clamps():
    out = LegOutput(GO2, 'trot', 1.0)
    shapes = out.current_shape()[None, :].repeat(50, axis=0)
    shapes[:, 2] = 0.05                       # the body 5 cm above the ground: too low
    tg = out.targets(np.linspace(0, 1, 200).reshape(50, 4), np.ones((50, 4)), shapes,
                     np.zeros((50, 3)))
    assert tg.clamped > 0 and np.all(tg.q <= GO2.body.upper) and np.all(tg.q >= GO2.body.lower)
    assert np.all(tg.qd[(tg.q == GO2.body.upper) | (tg.q == GO2.body.lower)] == 0.0)


def test_a_batch_equals_one_sample_at_a_time():
    def run(batch):
        loco = Locomotion(GO2, 'walk', 1.5, start='cycle')
        loco.set_command(0.3, 0.0, 0.2)
        qs = []
        for _ in range(300 // batch):
            b = loco.run(0.002, batch)
            qs.append(b.targets.q)
            if len(qs) * batch == 150:
                loco.switch('trot')
        return np.concatenate(qs)
    assert np.allclose(run(25), run(1), atol=1e-6)


def test_save_and_restore_replay_exactly():
    loco = Locomotion(GO2, 'trot', 1.5, start='cycle')
    loco.run(0.002, 60)
    saved = loco.save()
    a = [loco.run(0.002, 25).targets.q for _ in range(2)]
    loco.switch('walk')
    a.append(loco.run(0.002, 25).targets.q)
    loco.restore(saved)
    b = [loco.run(0.002, 25).targets.q for _ in range(2)]
    loco.switch('walk')
    b.append(loco.run(0.002, 25).targets.q)
    assert all(np.array_equal(x, y) for x, y in zip(a, b))
