"""The robots beyond the Go2 in MuJoCo, and the step-by-step ``World`` API (a few simulated
seconds each)."""

import math

import mujoco
import numpy as np
import pytest

from cpg_ros.body.robot_profile import load_profile
from cpg_ros.sim import model as sim_model
from cpg_ros.sim.world import World, simulate

GO2 = load_profile('unitree_go2')


def test_world_api_standing_go2():
    world = World(GO2, kp='profile', kd='profile')
    pose = world.reset_stance()
    assert pose.shape == (4, 3) and world.time == 0.0
    q_t, zeros = pose.reshape(-1), np.zeros(12)
    for _ in range(500):
        world.step(q_t, zeros)
    assert world.time == pytest.approx(1.0)
    q, qd, effort = world.joint_states()
    assert q.shape == qd.shape == effort.shape == (12,)
    assert np.max(np.abs(q - q_t)) < 0.1 and np.max(np.abs(qd)) < 0.05   # the calves sag
    assert np.all(np.abs(effort) <= GO2.controller.torque.reshape(-1) + 1e-9)
    lin, ang = world.base_twist()
    assert np.max(np.abs(lin)) < 0.01 and np.max(np.abs(ang)) < 0.05
    # standing on all four feet: the floor carries the robot's weight
    assert world.contacts().all()
    forces = world.foot_forces()
    assert forces.shape == (4,) and np.all(forces > 0)
    assert forces.sum() == pytest.approx(GO2.body.mass * 9.81, rel=0.05)
    assert not world.fallen()


def test_world_refuses_bad_targets_and_reports_a_fall():
    world = World(GO2)
    pose = world.reset_stance().reshape(-1)
    before = world.data.qpos.copy()
    for q_t, qd_t in ((np.full(12, np.nan), np.zeros(12)), (pose, np.full(12, np.inf)),
                      (pose[:11], np.zeros(11)), (pose, np.zeros(13))):
        with pytest.raises(ValueError, match='targets'):
            world.step(q_t, qd_t)
    assert np.array_equal(world.data.qpos, before) and world.time == 0.0
    # upside down: fallen; a twist in the trunk's frame is the world one turned back
    world.data.qpos[3:7] = (0.0, 1.0, 0.0, 0.0)
    assert world.fallen()
    world.data.qpos[3:7] = (math.cos(math.pi / 4), 0.0, 0.0, math.sin(math.pi / 4))  # yaw 90
    world.data.qvel[0:6] = (1.0, 0.0, 0.0, 0.0, 0.0, 0.5)
    lin, ang = world.base_twist(frame='body')
    assert np.allclose(lin, [0.0, -1.0, 0.0], atol=1e-12)
    assert np.allclose(world.base_twist()[1], [0.0, 0.0, 0.5], atol=1e-12)


def test_hexapod_model():
    hexapod = load_profile('hexapod')
    m = sim_model.build(hexapod)
    assert np.sum(m.body_mass) == pytest.approx(4.1)
    assert m.nu == 18
    # the model's joints carry the profile's signs: feet where the kinematics put them
    world = World(hexapod)
    kin = hexapod.body.kinematics()
    rng = np.random.default_rng(3)
    q_kin = rng.uniform([-0.5, -0.8, -2.5], [0.5, 0.8, -0.3], size=(6, 3))
    world.reset(hexapod.body.to_robot(q_kin))
    d = world.data
    # (the model file has the mount directions to 6 digits)
    assert np.allclose(d.geom_xpos[world.foot_geoms] - d.qpos[:3], kin.fk(q_kin), atol=1e-6)
    # (its walking: test_acceptance.py)


def test_gym_ant_profile_matches_ant_xml():
    ant = load_profile('gym_ant')
    world = World(ant)
    m, d = world.model, world.data
    assert m.opt.timestep == pytest.approx(0.002)
    for leg in ant.body.legs:
        for j in leg.joints:
            jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j.name)
            assert jid >= 0, j.name
            assert np.allclose(m.jnt_range[jid], [j.lower, j.upper], atol=1e-4), j.name
    # every joint has its motor, gear 150 x control 1 = the profile's torque limit
    assert np.allclose(world.gear * m.actuator_ctrlrange[world.actuators, 1],
                       ant.controller.torque.reshape(-1))
    # the profile's kinematics (signs, zeros, mounts) put the feet where ant.xml does: the
    # far end of each lower leg's capsule
    kin = ant.body.kinematics()
    rng = np.random.default_rng(4)
    for _ in range(5):
        q_kin = rng.uniform([-0.5, -1.2], [0.5, -0.5], size=(4, 2))
        world.reset(ant.body.to_robot(q_kin))
        for i, g in enumerate(world.foot_geoms):
            axis = d.geom_xmat[g].reshape(3, 3)[:, 2] * m.geom_size[g, 1]
            ends = np.array([d.geom_xpos[g] + axis, d.geom_xpos[g] - axis]) - d.qpos[:3]
            far = ends[np.argmax(np.hypot(ends[:, 0], ends[:, 1]))]
            assert np.allclose(far, kin.fk(q_kin)[i], atol=1e-6)


def test_gym_ant_trots_forward():
    ant = load_profile('gym_ant')
    r = simulate(ant, 'trot', 1.0, 5.0, kp='profile', kd='profile')
    assert not r.fell and r.bl_per_stride > 0.3       # 0.57 in the 10 s bench run
    assert abs(r.heading_drift) < 10.0


def test_a_missing_model_package_is_one_clear_error(tmp_path):
    import yaml
    from cpg_ros.body.robot_profile import parse_profile, profiles_dir
    with open(profiles_dir() / 'gym_ant.yaml', encoding='utf-8') as fh:
        data = yaml.safe_load(fh)
    data['mjcf']['package'] = 'no_such_package_here'
    prof = parse_profile(data, str(tmp_path / 'ant.yaml'))
    with pytest.raises(sim_model.ModelError, match="package 'no_such_package_here', which is "
                                                   'not installed'):
        World(prof)
