"""The generated MuJoCo model and one short physics run (a few simulated seconds)."""

import mujoco
import numpy as np
import pytest

from cpg_ros.body.robot_profile import load_profile
from cpg_ros.sim import model as sim_model
from cpg_ros.sim.world import World, simulate

GO2 = load_profile('unitree_go2')


def test_model_from_the_profile():
    m = sim_model.build(GO2)
    assert m.opt.timestep == pytest.approx(0.002)
    assert np.sum(m.body_mass) == pytest.approx(15.2, rel=0.01)
    for leg, drives in zip(GO2.body.legs, GO2.controller.drives):
        for k, (j, drive) in enumerate(zip(leg.joints, drives)):
            jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j.name)
            assert jid >= 0
            assert np.allclose(m.jnt_range[jid], [j.lower, j.upper])
            axis = [(1, 0, 0), (0, 1, 0), (0, 1, 0)][k]
            assert np.allclose(m.jnt_axis[jid], np.multiply(axis, j.sign))
            act = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, j.name + '_motor')
            assert m.actuator_trnid[act, 0] == jid
            assert np.allclose(m.actuator_ctrlrange[act], [-drive.torque, drive.torque])
        foot = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f'{leg.name}_foot')
        assert m.geom_size[foot, 0] == pytest.approx(0.022)
        assert m.geom_friction[foot, 0] == pytest.approx(0.8)


def test_model_kinematics_match_the_profiles():
    world = World(GO2)
    rng = np.random.default_rng(0)
    kin = GO2.body.kinematics()
    for _ in range(5):
        q = rng.uniform([-0.5, 0.0, -2.5], [0.5, 1.5, -1.0], size=(4, 3))
        world.reset(q)
        d = world.data
        body = d.geom_xpos[world.foot_geoms] - d.qpos[:3]      # trunk level at reset
        assert np.allclose(body, kin.fk(q), atol=1e-9)


def test_stands_in_the_stance_pose():
    world = World(GO2)
    pose = GO2.body.stance_pose()
    world.reset(pose)
    for _ in range(500):
        world.step(pose.reshape(-1), np.zeros(12))
    pos, quat = world.base()
    assert 0.22 < pos[2] < GO2.body.stance.body_height + 0.01
    assert world.contacts().all()


def test_short_trot_moves_forward_without_falling():
    r = simulate(GO2, 'trot', 2.0, 3.0)
    assert not r.fell and r.accepted
    assert r.bl_per_stride > 0.4              # the acceptance figure (0.68 in 10 s)
    assert abs(r.lateral_speed) < 0.05 and abs(r.heading_drift) < 10.0
    assert max(r.max_roll, r.max_pitch) < 15.0
    # every foot is down for about the profile's duty factor (0.7), diagonal pairs alike
    duty = r.duty
    assert all(0.55 < d < 0.9 for d in duty.values())
    assert abs(duty['RL'] - duty['RR']) < 0.05 and abs(duty['FL'] - duty['FR']) < 0.05


def hexapod_profile():
    from cpg_ros.body.robot_profile import parse_profile
    legs = []
    for k, x in enumerate((-0.12, 0.0, 0.12)):
        for side, name in ((1, 'L'), (-1, 'R')):
            tag = f'{name}{k + 1}'
            legs.append({'name': tag, 'mount': [x, side * 0.06, 0.0],
                         'mount_yaw': side * (np.pi / 2 - 0.3 * (k - 1)),
                         'joints': [f'{tag}_coxa', f'{tag}_femur', f'{tag}_tibia']})
    data = {'name': 'test_hexapod', 'body_length': 0.24, 'mass': 2.0, 'leg_kind': 'insect',
            'trunk': {'size': [0.3, 0.12, 0.05]},
            'kinematics': {'coxa': 0.04, 'femur': 0.08, 'tibia': 0.12, 'foot_radius': 0.01,
                           'knee': -1},
            'joint_defaults': [
                {'sign': 1, 'zero': 0.0, 'range': [-0.8, 0.8], 'torque': 3, 'kp': 10, 'kd': 0.2},
                {'sign': -1, 'zero': 0.1, 'range': [-1.5, 1.5], 'torque': 3, 'kp': 10, 'kd': 0.2},
                {'sign': 1, 'zero': 0.0, 'range': [-2.8, -0.2], 'torque': 3, 'kp': 10,
                 'kd': 0.2}],
            'legs': legs, 'stance': {'body_height': 0.1, 'reach_out': 0.12},
            'fall_height': 0.03}
    return parse_profile(data, 'test_hexapod')


def test_insect_model_kinematics_match_the_profiles():
    prof = hexapod_profile()
    world = World(prof)
    kin = prof.body.kinematics()
    rng = np.random.default_rng(1)
    for _ in range(5):
        q_kin = rng.uniform([-0.5, -0.8, -2.5], [0.5, 0.8, -0.3], size=(6, 3))
        world.reset(prof.body.to_robot(q_kin))   # the robot's angles, sign and zero applied
        d = world.data
        body = d.geom_xpos[world.foot_geoms] - d.qpos[:3]
        assert np.allclose(body, kin.fk(q_kin), atol=1e-9)
    # and its stance pose stands
    assert np.all(np.isfinite(prof.body.stance_pose()))
    body = prof.body
    assert np.allclose(kin.fk(body.to_kinematic(body.stance_pose())), body.stance_feet(),
                       atol=1e-9)


def go2_data():
    import yaml
    from cpg_ros.body.robot_profile import profiles_dir
    with open(profiles_dir() / 'unitree_go2.yaml', encoding='utf-8') as fh:
        return yaml.safe_load(fh)


def test_model_joints_take_the_profiles_dynamics():
    from cpg_ros.body.robot_profile import parse_profile
    m = sim_model.build(GO2)
    # the profile's: the Go2's public model's (MuJoCo Menagerie's go2.xml)
    assert np.allclose(m.dof_armature[6:], 0.01) and np.allclose(m.dof_damping[6:], 2.0)
    assert np.allclose(m.dof_frictionloss[6:], 0.2)
    # a World's model may take other dynamics (the physics only: the profile keeps its own)
    world = World(GO2, joint_dynamics={'damping': 0.5, 'armature': 0.02})
    assert np.allclose(world.model.dof_damping[6:], 0.5)
    assert np.allclose(world.model.dof_armature[6:], 0.02)
    assert np.allclose(world.model.dof_frictionloss[6:], 0.2)
    np.testing.assert_array_equal(world.profile.controller.damping, 2.0)
    with pytest.raises(ValueError, match="'stiffness' is not one of"):
        World(GO2, joint_dynamics={'stiffness': 1.0})
    data = go2_data()
    data['joint_dynamics'] = {'armature': 0.03, 'damping': 0.2, 'friction_loss': 0.1}
    data['legs'][3]['joints'][2] = {'name': 'FR_calf_joint', 'damping': 0.7}
    m = sim_model.build(parse_profile(data, 'go2.yaml'))
    knee = m.jnt_dofadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, 'FR_calf_joint')]
    others = [d for d in range(6, m.nv) if d != knee]
    assert m.dof_damping[knee] == pytest.approx(0.7)
    assert np.allclose(m.dof_damping[others], 0.2)
    assert np.allclose(m.dof_armature[6:], 0.03) and np.allclose(m.dof_frictionloss[6:], 0.1)


def test_acceptance_takes_the_profiles_limits():
    from cpg_ros.body.robot_profile import parse_profile
    data = go2_data()
    data['accept_height'] = 0.279      # the trunk sags below its 0.28 m stance at once
    r = simulate(parse_profile(data, 'go2.yaml'), 'trot', 2.0, 1.0)
    assert not r.fell and not r.accepted and r.min_height < 0.279
    data = go2_data()
    data['accept_tilt'] = 0.1
    r = simulate(parse_profile(data, 'go2.yaml'), 'trot', 2.0, 1.0)
    assert not r.fell and not r.accepted and r.max_tilt > 0.1
