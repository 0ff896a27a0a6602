"""Robot profiles: the Go2's data and conventions, and validation messages."""

import copy

import numpy as np
import pytest
import yaml

from cpg_ros.engine.robot_profile import (ProfileError, available, load_profile,
                                          parse_profile, profiles_dir)

GO2 = load_profile('unitree_go2')
with open(profiles_dir() / 'unitree_go2.yaml', encoding='utf-8') as fh:
    RAW = yaml.safe_load(fh)


def test_go2_legs_in_cell_order_with_the_robots_joint_names():
    assert 'unitree_go2' in available()
    assert GO2.leg_names() == ['RL', 'RR', 'FL', 'FR']      # cells 1..4
    assert GO2.joint_names()[:3] == ['RL_hip_joint', 'RL_thigh_joint', 'RL_calf_joint']
    assert GO2.joint_names()[9:] == ['FR_hip_joint', 'FR_thigh_joint', 'FR_calf_joint']
    assert [leg.left for leg in GO2.legs] == [True, False, True, False]
    assert np.allclose(GO2.lower[:, 1], [-0.524, -0.524, -1.571, -1.571])   # hind, fore
    assert np.allclose(GO2.upper[:, 1], [4.538, 4.538, 3.491, 3.491])
    assert np.allclose(GO2.torque, [[23.7, 23.7, 45.43]] * 4)
    assert np.allclose(GO2.kp, 100.0) and np.allclose(GO2.kd, 2.0)


def test_go2_sign_conventions():
    kin = GO2.kinematics()
    feet = GO2.stance_feet()
    q_mid = GO2.to_robot(kin.ik(feet)[0])
    # the standing pose: thigh about 0.9, calf about -1.8 (bent knee: negative)
    assert np.all(np.abs(q_mid[:, 1] - 0.9) < 0.1) and np.all(q_mid[:, 2] < -1.5)
    # a foot moving back along the ground (stance) makes the thigh angle grow
    back = GO2.to_robot(kin.ik(feet - [0.05, 0.0, 0.0])[0])
    front = GO2.to_robot(kin.ik(feet + [0.05, 0.0, 0.0])[0])
    assert np.all(back[:, 1] > q_mid[:, 1]) and np.all(front[:, 1] < q_mid[:, 1])
    # a positive abduction moves the foot to +y (outward on the left legs)
    q = np.tile([0.2, 0.9, -1.8], (4, 1))
    dy = kin.fk(q)[:, 1] - kin.fk(q * [0, 1, 1])[:, 1]
    assert np.all(dy > 0.0)
    # lifting the foot bends the knee further (more negative calf)
    up = GO2.to_robot(kin.ik(feet + [0.0, 0.0, 0.05])[0])
    assert np.all(up[:, 2] < q_mid[:, 2])


def test_stance_feet_under_the_hips():
    feet = GO2.stance_feet()
    hip_y = np.array([leg.origin[1] + leg.lateral for leg in GO2.legs])
    assert np.allclose(feet[:, 0], [leg.origin[0] for leg in GO2.legs])
    assert np.allclose(feet[:, 1], hip_y)
    assert np.allclose(feet[:, 2], -GO2.body_height + GO2.foot_radius)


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
    walk = GO2.gait_shape('walk')
    assert walk.duty == RAW['gaits']['walk']['duty']
    assert GO2.gait_shape('no_such_gait') == GO2.shaping
