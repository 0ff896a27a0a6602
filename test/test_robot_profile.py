"""Robot profiles: the Go2's data and conventions, and validation messages."""

import copy
import math

import numpy as np
import pytest
import yaml

from cpg_ros.body.robot_profile import (ProfileError, available, load_profile,
                                        parse_profile, profiles_dir)

GO2 = load_profile('unitree_go2')
with open(profiles_dir() / 'unitree_go2.yaml', encoding='utf-8') as fh:
    RAW = yaml.safe_load(fh)


def test_go2_legs_in_cell_order_with_the_robots_joint_names():
    assert 'unitree_go2' in available()
    assert GO2.body.leg_names() == ['RL', 'RR', 'FL', 'FR']      # cells 1..4
    assert GO2.body.joint_names()[:3] == ['RL_hip_joint', 'RL_thigh_joint', 'RL_calf_joint']
    assert GO2.body.joint_names()[9:] == ['FR_hip_joint', 'FR_thigh_joint', 'FR_calf_joint']
    assert [leg.left for leg in GO2.body.legs] == [True, False, True, False]
    assert np.allclose(GO2.body.lower[:, 1], [-0.524, -0.524, -1.571, -1.571])   # hind, fore
    assert np.allclose(GO2.body.upper[:, 1], [4.538, 4.538, 3.491, 3.491])
    assert np.allclose(GO2.controller.torque, [[23.7, 23.7, 45.43]] * 4)
    assert np.allclose(GO2.controller.kp, 100.0) and np.allclose(GO2.controller.kd, 2.0)


def test_go2_sign_conventions():
    kin = GO2.body.kinematics()
    feet = GO2.body.stance_feet()
    q_mid = GO2.body.to_robot(kin.ik(feet)[0])
    # the standing pose: thigh about 0.9, calf about -1.8 (bent knee: negative)
    assert np.all(np.abs(q_mid[:, 1] - 0.9) < 0.1) and np.all(q_mid[:, 2] < -1.5)
    # a foot moving back along the ground (stance) makes the thigh angle grow
    back = GO2.body.to_robot(kin.ik(feet - [0.05, 0.0, 0.0])[0])
    front = GO2.body.to_robot(kin.ik(feet + [0.05, 0.0, 0.0])[0])
    assert np.all(back[:, 1] > q_mid[:, 1]) and np.all(front[:, 1] < q_mid[:, 1])
    # a positive abduction moves the foot to +y (outward on the left legs)
    q = np.tile([0.2, 0.9, -1.8], (4, 1))
    dy = kin.fk(q)[:, 1] - kin.fk(q * [0, 1, 1])[:, 1]
    assert np.all(dy > 0.0)
    # lifting the foot bends the knee further (more negative calf)
    up = GO2.body.to_robot(kin.ik(feet + [0.0, 0.0, 0.05])[0])
    assert np.all(up[:, 2] < q_mid[:, 2])


def test_stance_feet_under_the_hips():
    feet = GO2.body.stance_feet()
    hip_y = np.array([leg.origin[1] + leg.lateral for leg in GO2.body.legs])
    assert np.allclose(feet[:, 0], [leg.origin[0] for leg in GO2.body.legs])
    assert np.allclose(feet[:, 1], hip_y)
    assert np.allclose(feet[:, 2], -GO2.body.stance.body_height + GO2.body.foot_radius)


def broken(path, value):
    data = copy.deepcopy(RAW)
    node = data
    for key in path[:-1]:
        node = node[key]
    if value is KeyError:
        del node[path[-1]]
    else:
        node[path[-1]] = value
    return data


@pytest.mark.parametrize('path, value, words', [
    (('gaits', 'walk', 'duty'), 1.5, ['gaits: walk', "'duty'", '1.5']),
    (('joint_defaults', 2, 'torque'), -3, ['joint_defaults[2]', "'torque'", '-3']),
    (('legs', 0, 'joints', 1, 'range'), [2.0, 1.0], ['legs[0] (RL)', "'range'", '[2.0, 1.0]']),
    (('legs', 1, 'hip'), [0.0, 0.1], ['legs[1] (RR)', "'hip'", '[0.0, 0.1]']),
    (('stance', 'body_height'), 'high', ["'body_height'", "'high'"]),
    (('kinematics', 'knee'), 0, ["'knee'", '0']),
    (('legs', 2, 'joints'), ['a', 'b'], ['legs[2] (FL)', "'joints'", "['a', 'b']"]),
    (('fall_height',), 0.5, ["'fall_height'", '0.5']),
    (('stance', 'body_height'), KeyError, ["missing field 'body_height'"]),
    (('gaits', 'trot', 'stride'), 0.3, ['gaits: trot', "unknown field 'stride'"]),
])
def test_validation_names_file_field_and_value(path, value, words):
    with pytest.raises(ProfileError) as err:
        parse_profile(broken(path, value), 'robots/x.yaml')
    msg = str(err.value)
    assert msg.startswith('robots/x.yaml: ')
    for w in words:
        assert w in msg


def test_more_legs_than_the_package_runs_are_refused():
    data = copy.deepcopy(RAW)
    data['legs'] = RAW['legs'] * 51                                   # 204 legs
    with pytest.raises(ProfileError, match=r"field 'legs': must list an even number \(2..200\)"):
        parse_profile(data, 'x.yaml')


def test_legs_out_of_cell_order_are_refused():
    data = copy.deepcopy(RAW)
    data['legs'][0], data['legs'][1] = data['legs'][1], data['legs'][0]   # right first
    with pytest.raises(ProfileError, match=r'legs\[0\] \(RR\).*left of RL'):
        parse_profile(data, 'x.yaml')
    data = copy.deepcopy(RAW)
    data['legs'] = data['legs'][2:] + data['legs'][:2]                   # fore pair first
    with pytest.raises(ProfileError, match='from the rear to the front'):
        parse_profile(data, 'x.yaml')


def test_a_joint_named_twice_is_refused():
    data = copy.deepcopy(RAW)
    data['legs'][1]['joints'][0] = 'RL_hip_joint'
    with pytest.raises(ProfileError, match="legs\\[1\\] \\(RR\\): joints\\[0\\]: joint "
                                           "'RL_hip_joint' appears twice"):
        parse_profile(data, 'x.yaml')


def test_missing_file_and_bad_yaml(tmp_path):
    with pytest.raises(ProfileError, match='no robot profile'):
        load_profile('no_such_robot')
    bad = tmp_path / 'bad.yaml'
    bad.write_text('name: [unclosed\n')
    with pytest.raises(ProfileError, match=r'bad.yaml: malformed YAML at line'):
        load_profile(str(bad))


def test_gait_shapes_override_the_defaults():
    walk = GO2.shaping.gait_shape('walk')
    assert walk.duty == RAW['gaits']['walk']['duty']
    assert GO2.shaping.gait_shape('no_such_gait') == GO2.shaping.default


# -- the other shipped profiles ------------------------------------------------------------

HEX = load_profile('hexapod')


def test_all_shipped_profiles_load():
    assert {'unitree_go2', 'hexapod', 'millipede', 'gym_ant'} <= set(available())
    for name in available():
        prof = load_profile(name)
        assert prof.body.n_legs % 2 == 0
        assert np.all(np.isfinite(prof.body.stance_pose()))
        pose = prof.body.stance_pose()
        assert np.all((pose >= prof.body.lower - 1e-12) & (pose <= prof.body.upper + 1e-12)), name


def test_hexapod_legs_joints_and_sign_conventions():
    assert HEX.body.leg_names() == ['LH', 'RH', 'LM', 'RM', 'LF', 'RF']
    assert HEX.body.joint_names()[:3] == ['LH_coxa', 'LH_femur', 'LH_tibia']
    assert HEX.body.n_joints == 3 and len(HEX.body.joint_names()) == 18
    assert HEX.body.mass == pytest.approx(4.1) and HEX.body.body_length == pytest.approx(0.3)
    kin = HEX.body.kinematics()
    feet = HEX.body.stance_feet()
    mid = HEX.body.to_robot(kin.ik(feet)[0])
    fwd = HEX.body.to_robot(kin.ik(feet + [0.03, 0.0, 0.0])[0])
    # a positive coxa angle swings the foot forward on both sides (mirrored servos)
    assert np.all(fwd[:, 0] > mid[:, 0])
    assert np.allclose(HEX.body.sign[:, 0], [-1, 1, -1, 1, -1, 1])
    # the tibia angle: 0 at a right angle to the femur, positive folding it in
    q = np.tile([0.0, 0.3, -math.pi / 2], (6, 1))
    assert np.allclose(HEX.body.to_robot(q)[:, 2], 0.0, atol=1e-4)
    assert np.all(HEX.body.to_robot(q - [0, 0, 0.3])[:, 2] > 0.0)
    # lifting a foot raises the femur
    up = HEX.body.to_robot(kin.ik(feet + [0.0, 0.0, 0.04])[0])
    assert np.all(up[:, 1] > mid[:, 1])
    # standing: the feet 0.18 m out from the mounts, at the body height below
    out = feet[:, :2] - np.array([leg.origin[:2] for leg in HEX.body.legs])
    assert np.allclose(np.hypot(out[:, 0], out[:, 1]), 0.18)
    assert np.allclose(feet[:, 2], -0.12 + 0.015)


def test_hexapod_shapes_every_gait_of_the_library():
    from cpg_ros.model.gaits import load_library
    lib = load_library()
    for gait in lib.gaits(6):
        assert gait in HEX.shaping.gaits, gait


def test_the_many_legged_body_by_name():
    for legs in (4, 8, 20, 40):
        prof = load_profile(f'millipede_{legs}')
        assert prof.name == f'millipede_{legs}' and prof.body.n_legs == legs
    assert load_profile('millipede').body.n_legs == 20      # the file's default
    assert load_profile('millipede', legs=12).name == 'millipede_12'
    with pytest.raises(ProfileError, match='legs: must be an even'):
        load_profile('millipede_7')
    with pytest.raises(ProfileError, match="no robot profile 'centipede_40'"):
        load_profile('centipede_40')
    with pytest.raises(ProfileError, match="has no 'segments'"):
        load_profile('unitree_go2', legs=8)
    with pytest.raises(ProfileError, match='must be a whole number of pairs'):
        load_profile('millipede', legs=400)


def test_gym_ant_profile_without_its_model():
    ant = load_profile('gym_ant')
    assert ant.body.leg_kind == 'yaw_pitch' and ant.body.n_joints == 2
    assert ant.body.joint_names() == ['hip_2', 'ankle_2', 'hip_3', 'ankle_3', 'hip_1',
                                      'ankle_1', 'hip_4', 'ankle_4']
    assert [leg.foot_geom for leg in ant.body.legs] == [
        'right_ankle_geom', 'third_ankle_geom', 'left_ankle_geom', 'fourth_ankle_geom']
    assert ant.body.mjcf == {'package': 'gymnasium', 'file': 'envs/mujoco/assets/ant.xml'}
    # the fore ankles bend with a positive angle, the hind ones with a negative one
    assert np.allclose(ant.body.sign[:, 1], [1, 1, -1, -1])
    pose = ant.body.stance_pose()
    assert np.all(pose[2:, 1] > 0) and np.all(pose[:2, 1] < 0)
    assert np.allclose(ant.controller.kp, 400.0) and np.allclose(ant.controller.kd, 30.0)


@pytest.mark.parametrize('change, words', [
    ({'mjcf': {'package': 'gymnasium'}}, ["field 'mjcf'", 'package and file']),
    ({'mjcf': {'path': 3}}, ["mjcf: field 'path'", '3']),
    ({'mjcf': {'url': 'x'}}, ["unknown field 'url'"]),
    ({'joint_defaults': [{'sign': 1}]}, ["'joint_defaults'", 'must list 2 joints']),
])
def test_yaw_pitch_profile_validation(change, words):
    with open(profiles_dir() / 'gym_ant.yaml', encoding='utf-8') as fh:
        data = yaml.safe_load(fh)
    data.update(change)
    with pytest.raises(ProfileError) as err:
        parse_profile(data, 'robots/ant.yaml')
    for w in words:
        assert w in str(err.value)


# -- the joints' dynamics and the simulation criteria ----------------------------------------

def test_joint_dynamics_default_then_per_chain_index_then_per_joint():
    data = copy.deepcopy(RAW)
    del data['joint_dynamics']
    prof = parse_profile(data, 'x.yaml')
    c = prof.controller
    # without the section: a small geared motor's (what the generated model always had)
    assert np.all(c.armature == 0.01) and np.all(c.damping == 0.1)
    assert np.all(c.friction_loss == 0.2)
    data['joint_dynamics'] = {'armature': 0.02, 'damping': 0.3}
    data['joint_defaults'][2]['friction_loss'] = 0.5          # every knee
    data['legs'][3]['joints'][2] = {'name': 'FR_calf_joint', 'damping': 0.7}
    c = parse_profile(data, 'x.yaml').controller
    assert np.all(c.armature == 0.02)
    assert np.allclose(c.friction_loss, [[0.2, 0.2, 0.5]] * 4)
    assert np.allclose(c.damping, [[0.3] * 3] * 3 + [[0.3, 0.3, 0.7]])
    # the gains stay the chain index's where a joint overrides only its dynamics
    assert np.allclose(c.kp, 100.0) and c.torque[3, 2] == pytest.approx(45.43)


def test_simulation_criteria_per_robot():
    assert (GO2.criteria.fall_height, GO2.criteria.accept_height) == (0.12, 0.16)
    assert (GO2.criteria.fall_tilt, GO2.criteria.accept_tilt) == (60.0, 40.0)
    # each robot's acceptance height is 4/7 of its own stance (the yaml comments' rule)
    for name in available():
        prof = load_profile(name)
        ratio = prof.criteria.accept_height / prof.body.stance.body_height
        assert ratio == pytest.approx(4.0 / 7.0, rel=0.01), name
    data = copy.deepcopy(RAW)
    for key in ('accept_height', 'accept_tilt'):
        del data[key]
    crit = parse_profile(data, 'x.yaml').criteria
    assert (crit.accept_height, crit.accept_tilt) == (0.12, 60.0)   # not falling is accepted


@pytest.mark.parametrize('change, words', [
    ({'joint_dynamics': {'damping': -0.1}}, ["joint_dynamics: field 'damping'", '-0.1']),
    ({'joint_dynamics': {'stiction': 1.0}}, ["field 'joint_dynamics'", "unknown field "
                                             "'stiction'"]),
    ({'accept_height': 0.3}, ["field 'accept_height'", 'below the body height', '0.3']),
    ({'accept_height': 0.1}, ["field 'accept_height'", 'from the fall height', '0.1']),
    ({'accept_tilt': 70.0}, ["field 'accept_tilt'", 'within the fall tilt', '70.0']),
    ({'fall_tilt': 'steep'}, ["field 'fall_tilt'", "'steep'"]),
    ({'description': 3}, ["field 'description'", 'text', '3']),
    ({'trunk': {'size': [0.3, 0.1]}}, ["trunk: field 'size'", 'list of 3 numbers']),
    ({'link_masses': {'thigh': 0}}, ["link_masses: field 'thigh'", 'must be > 0']),
    ({'shaping': {'reach': [0.1, -0.1]}}, ["shaping: field 'reach'[1]", '-0.1']),
    ({'leg_kind': 'bird'}, ["field 'leg_kind'", 'one of mammal, insect, yaw_pitch', 'bird']),
])
def test_more_validation_messages(change, words):
    data = copy.deepcopy(RAW)
    data.update(change)
    with pytest.raises(ProfileError) as err:
        parse_profile(data, 'robots/x.yaml')
    msg = str(err.value)
    assert msg.startswith('robots/x.yaml: ')
    for w in words:
        assert w in msg, msg
