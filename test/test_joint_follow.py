"""The joint-following compensation (cpg_ros.body.joint_follow) and what it needs of the
legs (cpg_ros.body.leg_dynamics).

The expectations come from physics the tests carry themselves: a 1-DOF joint simulated
(``fakes.Joint``: inertia, viscous damping, a smooth Coulomb friction, a constant load,
under a torque-clipped PD, integrated implicitly in the damping like MuJoCo's
implicitfast), virtual work and statics for the stance load, MuJoCo's own mass matrix for
the leg inertia.
"""

import numpy as np
import pytest

from cpg_ros.body.joint_follow import (Differentiator, JointFollow,
                                       told_dynamics)
from cpg_ros.body.leg_dynamics import StanceLoad, leg_inertia
from cpg_ros.body.locomotion import Locomotion
from cpg_ros.body.robot_profile import load_profile
from fakes import KD, KP, TAU_MAX, Joint, compensation, track

GO2 = load_profile('unitree_go2')


def plain_error(inertia, damping, amp=0.5, hz=2.0):
    """RMS error of the linear joint under the PD following a sine with the path's velocity
    target: |1 - G(jw)| amp / sqrt(2), G = (kd s + kp) / (I s^2 + (kd + b) s + kp)."""
    s = 2j * np.pi * hz
    g = (KD * s + KP) / (inertia * s * s + (KD + damping) * s + KP)
    return abs(1.0 - g) * amp / np.sqrt(2.0)


def test_compensated_joint_follows_the_path():
    plain = track(None, Joint())
    comp = track(compensation(), Joint())
    # the path alone lags as the linear model says (friction and sampling aside)
    assert plain == pytest.approx(plain_error(0.02, 2.0), rel=0.15)
    assert plain > 0.07
    assert comp < 0.05 * plain


def test_compensation_helps_at_every_damping_it_is_told():
    for b in (0.1, 0.5, 1.0, 2.0):
        plain = track(None, Joint(damping=b))
        comp = track(compensation(damping=b), Joint(damping=b))
        assert comp < 0.2 * plain, (b, plain, comp)


def test_feedforward_never_asks_more_than_the_margin_of_the_torque_limit():
    comp = compensation(margin=0.8)
    q = np.zeros((5, 1, 1))
    qd = np.linspace(-50, 50, 5).reshape(5, 1, 1)
    qdd = np.full((5, 1, 1), 1e4)
    q_c, qd_c = comp.apply(q, qd, qdd, load=np.full((5, 1, 1), 100.0))
    assert np.all(np.abs(q_c - q) * KP <= 0.8 * TAU_MAX + 1e-9)
    np.testing.assert_array_equal(qd_c, qd)
    q_c, _ = comp.apply(q, qd, np.full((5, 1, 1), np.nan))
    assert np.all(np.isfinite(q_c))


def test_differentiator_is_the_same_in_batches_of_any_size():
    dt = 0.01
    t = np.arange(1, 61) * dt
    v = 3.0 * t * t                                 # a' = 6 t
    exact = 6.0 * (t - 0.5 * dt)                    # a backward difference: half a step late
    for size in (1, 7, 12, 60):
        diff = Differentiator()
        out = np.concatenate([diff(v[i:i + size, None], dt)
                              for i in range(0, 60, size)])[:, 0]
        assert out[0] == 0.0
        np.testing.assert_allclose(out[1:], exact[1:], rtol=1e-9)


def test_stance_load_is_the_virtual_work_of_the_feet_forces():
    body = GO2.body
    load = StanceLoad(body)
    q = body.stance_pose()[None]                    # (1, legs, 3)
    kin = body.kinematics()
    feet = kin.fk(body.to_kinematic(q[0]))
    for flags in ([True, False, True, True], [True, False, False, True]):
        stance = np.array([flags])
        tau = load(q, stance)[0]
        f = load.forces(feet[None], stance)[0]
        assert np.sum(f) == pytest.approx(body.mass * 9.81)
        assert np.all(f[~stance[0]] == 0.0) and np.all(f >= 0.0)
        for leg in range(4):
            for j in range(3):
                dq = np.zeros((4, 3))
                dq[leg, j] = 1e-6
                lift = (kin.fk(body.to_kinematic(q[0] + dq))[leg, 2]
                        - kin.fk(body.to_kinematic(q[0] - dq))[leg, 2]) / 2e-6
                # the joint holds the foot against the ground pushing up: tau = -dz/dq F
                assert tau[leg, j] == pytest.approx(-lift * f[leg], abs=1e-6)


def test_stance_forces_are_the_statics_of_the_feet():
    """Three feet around the centre of mass: the forces that hold the weight and its
    moments about it (FR, diagonal to the lifted RL, carries little: the centre of mass lies
    near the diagonal RR-FL); two diagonal feet: nearly half each; the centre of mass
    estimated within 12 mm of the generated model's."""
    import mujoco
    from cpg_ros.sim.world import World
    body = GO2.body
    load = StanceLoad(body)
    feet = body.stance_feet()
    w = body.mass * 9.81
    three = np.array([False, True, True, True])             # RL lifted
    f = load.forces(feet, three)
    rel = feet[:, :2] - load.com
    np.testing.assert_allclose([np.sum(f), f @ rel[:, 0], f @ rel[:, 1]], [w, 0.0, 0.0],
                               atol=1e-6 * w)
    assert f[3] < 0.1 * w and f[1] == pytest.approx(f[2], rel=0.2)
    two = load.forces(feet, np.array([True, False, False, True]))
    np.testing.assert_allclose(two[[0, 3]], 0.5 * w, rtol=0.1)
    world = World(GO2)
    world.reset_stance()
    mujoco.mj_forward(world.model, world.data)
    trunk = mujoco.mj_name2id(world.model, mujoco.mjtObj.mjOBJ_BODY, 'trunk')
    com = world.data.subtree_com[trunk] - world.data.xpos[trunk]
    np.testing.assert_allclose(load.com, com[:2], atol=0.012)


def test_leg_inertia_against_mujocos_mass_matrix():
    import mujoco
    from cpg_ros.sim.world import World
    body = GO2.body
    world = World(GO2)
    rng = np.random.default_rng(3)
    for trial in range(5):
        pose = body.stance_pose()
        if trial:
            pose = np.clip(pose + rng.normal(0, 0.3, pose.shape), body.lower, body.upper)
        world.reset(pose)
        mujoco.mj_forward(world.model, world.data)
        m = np.zeros((world.model.nv, world.model.nv))
        mujoco.mj_fullM(world.model, world.data, m)
        mine = leg_inertia(body, pose, GO2.controller.armature)
        for leg in range(4):
            idx = world.vadr[3 * leg:3 * leg + 3]
            block = m[np.ix_(idx, idx)]
            np.testing.assert_allclose(np.diag(mine[leg]), np.diag(block), rtol=0.15)
            assert mine[leg, 1, 2] == pytest.approx(block[1, 2], abs=5e-4)


def test_told_dynamics_replace_the_profiles():
    told = told_dynamics(GO2.controller, {'damping': 0.5})
    np.testing.assert_array_equal(told['damping'], np.full((4, 3), 0.5))
    np.testing.assert_array_equal(told['friction_loss'], GO2.controller.friction_loss)
    with pytest.raises(ValueError, match="'stiffness' is not one of"):
        told_dynamics(GO2.controller, {'stiffness': 1.0})
    with pytest.raises(ValueError, match='damping must be >= 0'):
        told_dynamics(GO2.controller, {'damping': -1.0})


def test_the_go2_states_its_dynamics_and_is_compensated_by_default():
    """The profile's joint dynamics (MuJoCo Menagerie's go2.xml) reach the compensation; a
    profile leaving them to the defaults (the Ant's, its own model) gets none."""
    c = GO2.controller
    assert c.dynamics_stated
    np.testing.assert_array_equal(c.damping, 2.0)
    np.testing.assert_array_equal(c.friction_loss, 0.2)
    np.testing.assert_array_equal(c.armature, 0.01)
    loco = Locomotion(GO2, 'trot', 2.0, start='gait')
    assert loco.compensated and loco.output.foot_roll
    np.testing.assert_array_equal(loco.follow.damping, 2.0)
    assert not Locomotion(GO2, 'trot', 2.0, start='gait', compensation=False).compensated
    ant = load_profile('gym_ant')
    assert not ant.controller.dynamics_stated
    assert not Locomotion(ant, 'trot', 2.0, start='gait').compensated


def test_compensated_targets_lead_the_path_by_the_torque_it_needs():
    """Through the controller (kp), the targets' offset from the path is the torque the
    path needs: damping times velocity in a swing, where no load acts."""
    loco = Locomotion(GO2, 'trot', 2.0, start='gait', joint_dynamics={'friction_loss': 0.0})
    loco.set_command(0.5, 0.0, 0.0, ramp=False)
    loco.run(0.002, 250)
    t = loco.run(0.002, 250).targets
    swing = ~t.stance
    offset = (t.q_cmd - t.q) * 100.0                         # N m
    acc = np.diff(t.qd, axis=0, prepend=t.qd[:1]) / 0.002      # backward: half a step late
    limit = 0.9 * GO2.controller.torque                       # the feedforward's margin
    want = np.clip(2.0 * t.qd + loco.follow.comp.inertia * acc, -limit, limit)
    inner = swing.copy()
    inner[[0, -1]] = False
    np.testing.assert_allclose(offset[inner][:, 1:], want[inner][:, 1:], atol=0.3)
    np.testing.assert_array_equal(t.qd_cmd, t.qd)            # the velocity field: the path's
    assert np.max(np.abs(offset[inner])) > 5.0


def test_the_damping_in_use_moves_to_the_one_asked_at_its_rate():
    follow = JointFollow(GO2, {'damping': 0.5})
    loco = Locomotion(GO2, 'trot', 2.0, start='gait')
    batch = loco.run(0.002, 50).targets
    follow.set_damping(2.0)
    follow.apply(batch, 0.002)                  # 0.1 s at 5 N m s/rad a second
    np.testing.assert_allclose(follow.damping, 1.0)
    follow.apply(batch, 0.002)
    np.testing.assert_allclose(follow.damping, 1.5)
    follow.set_damping(np.full((4, 3), np.nan))  # non-finite: the last asked stays
    for _ in range(3):
        follow.apply(batch, 0.002)
    np.testing.assert_allclose(follow.damping, 2.0)
    follow.reset_damping()
    follow.apply(batch, 0.002)
    np.testing.assert_allclose(follow.damping, 1.5)


def test_save_and_restore_replay_the_compensated_targets_exactly():
    """The lookahead's rewind: the differentiator's last sample, the damping in use and
    the duty limit are restored with the rest."""
    loco = Locomotion(GO2, 'trot', 2.0, start='gait')
    loco.set_command(0.75, 0.0, 0.0)
    loco.run(0.002, 100)
    loco.set_joint_damping(0.5)                 # in use: from 2 down to 0.5 over 0.3 s
    loco.run(0.002, 12)
    saved = loco.save()
    limit = loco.output.duty_limit
    assert limit is not None and loco.output.switching     # blending to a shorter stance
    a = [loco.run(0.002, 12).targets for _ in range(20)]
    loco.restore(saved)
    b = [loco.run(0.002, 12).targets for _ in range(20)]
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x.q_cmd, y.q_cmd)
        np.testing.assert_array_equal(x.q, y.q)
    assert loco.output.duty_limit != limit      # lower damping: the longer stance again
