"""A robot profile from the robot's URDF: the Go2's and the hexapod's URDFs give the facts of
their hand-written profiles, bad URDFs are refused in one line naming the link or joint, and
the generated profiles walk in MuJoCo as the hand-written ones do."""

import math
import re

import numpy as np
import pytest
import yaml

from cpg_ros.body import urdf_profile
from cpg_ros.body.robot_profile import ProfileError, load_profile, parse_profile, profiles_dir
from cpg_ros.body.urdf_tree import UrdfError, read_tree
from cpg_ros.cli import main
from cpg_ros.share import config_path

GO2_URDF = config_path('urdf', 'unitree_go2.urdf')
HEX_URDF = config_path('urdf', 'hexapod.urdf')
GO2_TEXT = GO2_URDF.read_text(encoding='utf-8')
HEX_TEXT = HEX_URDF.read_text(encoding='utf-8')


def hand(name):
    with open(profiles_dir() / f'{name}.yaml', encoding='utf-8') as fh:
        return yaml.safe_load(fh)


GO2_RAW, HEX_RAW = hand('unitree_go2'), hand('hexapod')
GO2, HEX = load_profile('unitree_go2'), load_profile('hexapod')


def overlay_of(raw):
    """What a URDF cannot know, as the hand-written profile has it."""
    out = {k: raw[k] for k in ('name', 'description', 'stance', 'fall_height', 'shaping',
                               'gaits')}
    out['gains'] = {key: [j[key] for j in raw['joint_defaults']] for key in ('kp', 'kd')}
    return out


def from_urdf(text, overlay=None):
    return urdf_profile.profile_from_urdf(text, overlay, 'robot.urdf')


GO2_GEN = from_urdf(GO2_TEXT, overlay_of(GO2_RAW))
HEX_GEN = from_urdf(HEX_TEXT, overlay_of(HEX_RAW))


def test_go2_urdf_gives_the_hand_written_facts():
    gen, raw = GO2_GEN, GO2_RAW
    assert gen.body.leg_kind == 'mammal'
    assert gen.body.leg_names() == ['RL', 'RR', 'FL', 'FR']         # the URDF lists FL first
    assert gen.body.joint_names() == GO2.body.joint_names()
    for part, attr in (('body', 'sign'), ('body', 'zero'), ('controller', 'torque'),
                       ('controller', 'kp'), ('controller', 'kd'), ('controller', 'damping'),
                       ('controller', 'friction_loss'), ('controller', 'armature')):
        assert np.array_equal(getattr(getattr(gen, part), attr),
                              getattr(getattr(GO2, part), attr)), attr
    assert gen.controller.dynamics_stated           # from the joints' <dynamics>
    # the URDF's limits to 4-5 digits, the profile's to 3
    assert np.allclose(gen.body.lower, GO2.body.lower, atol=6e-4)
    assert np.allclose(gen.body.upper, GO2.body.upper, atol=6e-4)
    kin = raw['kinematics']
    for leg, spec in zip(gen.body.legs, raw['legs']):
        assert leg.dims == {'thigh': kin['thigh'], 'calf': kin['calf']}
        assert leg.origin == tuple(spec['hip']) and leg.lateral == spec['lateral']
    assert gen.body.foot_radius == kin['foot_radius'] and gen.body.knee == kin['knee']
    assert gen.body.body_length == pytest.approx(raw['body_length'], abs=5e-4)
    assert gen.body.link_masses == raw['link_masses']
    assert gen.body.trunk.size == tuple(raw['trunk']['size'])
    # the trunk link and two 1 g head links; its centre of mass as the public model has it
    assert gen.body.trunk.mass == pytest.approx(raw['trunk']['mass'] + 0.002)
    assert np.allclose(gen.body.trunk.com, raw['trunk']['com'], atol=2e-4)
    # every link: the trunk and four legs of the hand-written parts (its 15.2 kg total is
    # the public MJCF model's, whose calves are heavier)
    parts = raw['trunk']['mass'] + 0.002 + 4 * sum(raw['link_masses'].values())
    assert gen.body.mass == pytest.approx(parts)
    assert gen.body.mass == pytest.approx(raw['mass'], rel=0.015)


def test_hexapod_urdf_gives_the_hand_written_facts():
    gen, raw = HEX_GEN, HEX_RAW
    assert gen.body.leg_kind == 'insect'
    assert gen.body.leg_names() == ['LH', 'RH', 'LM', 'RM', 'LF', 'RF']   # the URDF: front first
    assert gen.body.joint_names() == HEX.body.joint_names()
    # the mirrored coxa servos (-1 on the left), the tibia at a right angle at 0
    assert np.array_equal(gen.body.sign, HEX.body.sign)
    assert np.allclose(gen.body.zero, HEX.body.zero, atol=1e-4)
    for part, attr in (('body', 'lower'), ('body', 'upper'), ('controller', 'torque'),
                       ('controller', 'kp'), ('controller', 'kd'), ('controller', 'damping'),
                       ('controller', 'friction_loss')):
        assert np.array_equal(getattr(getattr(gen, part), attr),
                              getattr(getattr(HEX, part), attr)), attr
    kin = raw['kinematics']
    for leg, spec in zip(gen.body.legs, raw['legs']):
        assert leg.dims == {k: kin[k] for k in ('coxa', 'femur', 'tibia')}
        assert leg.origin == tuple(spec['mount'])
        assert leg.mount_yaw == pytest.approx(spec['mount_yaw'], abs=1e-9)
    assert gen.body.foot_radius == kin['foot_radius'] and gen.body.knee == kin['knee']
    assert gen.body.body_length == raw['body_length']
    assert gen.body.link_masses == raw['link_masses']
    assert gen.body.mass == pytest.approx(raw['mass'])
    assert gen.body.trunk.size == tuple(raw['trunk']['size'])


@pytest.mark.parametrize('gen, ref', [(GO2_GEN, GO2), (HEX_GEN, HEX)])
def test_the_generated_legs_move_as_the_hand_written_ones(gen, ref):
    """The same robot joint angles put the feet at the same places."""
    rng = np.random.default_rng(5)
    q = rng.uniform(ref.body.lower, ref.body.upper, (20,) + ref.body.lower.shape)
    feet = gen.body.kinematics().fk(gen.body.to_kinematic(q))
    assert np.allclose(feet, ref.body.kinematics().fk(ref.body.to_kinematic(q)), atol=1e-4)


def test_tree_walk_of_the_go2():
    tree = read_tree(GO2_TEXT, 'go2.urdf')
    assert tree.trunk == 'base_link'          # below the root 'base', where the legs hang
    assert [leg.foot_link for leg in tree.legs] == ['FL_foot', 'FR_foot', 'RL_foot',
                                                    'RR_foot']   # not the calves' side links
    leg = tree.legs[0]
    assert np.allclose(leg.foot, [0.1934, 0.0465 + 0.0955, -0.426])
    # the chain's forward kinematics: a positive pitch about +y swings the foot backward
    assert np.allclose(leg.foot_at([0.0, 0.5 * math.pi, 0.0])[0],
                       [0.1934 - 0.426, 0.142, 0.0], atol=1e-12)
    # abduction 90 deg about +x: the straight leg points to +y
    assert np.allclose(leg.foot_at([0.5 * math.pi, 0.0, 0.0])[0],
                       [0.1934, 0.0465 + 0.426, 0.0955], atol=1e-12)


def test_signs_and_zeros_from_flipped_axes_and_turned_frames():
    """A URDF whose FL abduction axis points backward and whose FL knee frame is turned
    by -1 rad about y with its axis flipped: the same leg, other joint angles."""
    text = GO2_TEXT.replace('<axis xyz="1 0 0"/>', '<axis xyz="-1 0 0"/>', 1)
    start = text.index('<joint name="FL_calf_joint"')
    knee = text[start:text.index('</joint>', start)]
    text = text.replace(knee, knee.replace('rpy="0 0 0"', 'rpy="0 -1.0 0"').replace(
        '<axis xyz="0 1 0"/>', '<axis xyz="0 -1 0"/>'))
    gen = from_urdf(text, overlay_of(GO2_RAW))       # checked against the URDF's chain
    fl = gen.body.leg_names().index('FL')
    # q_robot = sign * q_kin + zero; at the URDF's zero the knee is bent to q_kin = -1
    assert gen.body.sign[fl].tolist() == [-1, 1, -1]
    assert gen.body.zero[fl].tolist() == [0.0, 0.0, -1.0]
    assert gen.body.sign[fl - 1].tolist() == [1, 1, 1]      # RR as before
    assert gen.body.legs[fl].dims == {'thigh': 0.213, 'calf': 0.213}


def test_the_stance_from_a_standing_pose():
    overlay = {'stance': {'pose': GO2_RAW['stance']['pose']}}          # [0, 0.9, -1.8]
    doc, notes = urdf_profile.profile_document(GO2_TEXT, overlay)
    height = 2 * 0.213 * math.cos(0.9) + 0.022       # both links 0.9 rad off the vertical
    assert doc['stance']['body_height'] == pytest.approx(height, abs=1e-4)
    assert doc['stance']['foot_offset'] == [0.0, 0.0]     # the foot under the hip
    assert doc['stance']['pose'] == [0.0, 0.9, -1.8]
    assert doc['fall_height'] == pytest.approx(urdf_profile.FALL_SHARE * height, abs=1e-4)
    assert 'pose' in notes['stance'] and notes['fall_height'].startswith('default')


def test_without_an_overlay_the_defaults_are_stated():
    doc, notes = urdf_profile.profile_document(GO2_TEXT)
    assert doc['name'] == 'go2_description'
    assert doc['stance'] == {'body_height': pytest.approx(0.65 * 0.426, abs=1e-4)}
    kp = [j['kp'] for j in doc['joint_defaults']]
    assert kp == pytest.approx([23.7 / 0.25, 23.7 / 0.25, 45.43 / 0.25])
    assert 'gaits' not in doc
    for key in ('stance', 'fall_height', 'shaping'):
        assert notes[key].startswith('default'), key
    assert 'default: kp' in notes['joint_defaults']
    text = urdf_profile.profile_yaml(doc, notes, 'cpg profile --urdf go2.urdf')
    assert yaml.safe_load(text) == doc
    comments = [line for line in text.splitlines() if line.startswith('#')]
    assert any('stance: default: body height 0.65 x thigh + calf' in c for c in comments)
    assert any(c.startswith('# link_masses: URDF') for c in comments)
    assert max(map(len, text.splitlines())) <= 99


def test_an_overlay_with_unknown_fields_or_urdf_facts_is_refused():
    with pytest.raises(ProfileError, match="overlay: unknown field 'legs'"):
        urdf_profile.profile_document(GO2_TEXT, {'legs': []})
    with pytest.raises(ProfileError, match="kinematics: field 'thigh': the URDF gives it"):
        urdf_profile.profile_document(GO2_TEXT, {'kinematics': {'thigh': 0.3}})
    with pytest.raises(ProfileError, match="gains: field 'kp': must list 3 numbers"):
        urdf_profile.profile_document(GO2_TEXT, {'gains': {'kp': [1.0, 2.0]}})
    with pytest.raises(UrdfError, match='the legs have 3 joints, a yaw_pitch leg 2'):
        urdf_profile.profile_document(GO2_TEXT, {'leg_kind': 'yaw_pitch'})
    # an insect leg's coxa turns about z: the Go2's abduction axis is refused for it
    with pytest.raises(UrdfError, match="joint 'FL_hip_joint': its axis .* not along "
                                        r'\+-z \(coxa yaw\)'):
        urdf_profile.profile_document(GO2_TEXT, {'leg_kind': 'insect'})


def _leg_block(text, name):
    """The text of one Go2 leg (its joints and links, between the leg comments)."""
    start = text.index(f'<!-- {name}:')
    end = text.index('<!--', start + 4)
    return start, end


def _without_leg(text, name):
    start, end = _leg_block(text, name)
    return text[:start] + text[end:]


HEAD = '''  <joint name="neck_joint" type="revolute">
    <origin xyz="0.3 0 0.05"/><parent link="base_link"/><child link="head"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="5" velocity="5"/>
  </joint>
  <link name="head"><inertial><mass value="0.5"/><inertia ixx="1e-4" ixy="0" ixz="0"
    iyy="1e-4" iyz="0" izz="1e-4"/></inertial>
    <collision><geometry><sphere radius="0.05"/></geometry></collision></link>
</robot>'''


BAD = [
    ('no legs', GO2_TEXT.replace('type="revolute"', 'type="fixed"'),
     "no legs: no movable joint leaves the trunk (the 30 links fixed to 'base')"),
    ('no limit', re.sub(r'(name="FR_calf_joint".*?)<limit [^>]*/>', r'\1', GO2_TEXT, count=1,
                        flags=re.S),
     "joint 'FR_calf_joint' has no <limit>: a leg joint needs its range and effort"),
    ('continuous', GO2_TEXT.replace('name="RL_thigh_joint" type="revolute"',
                                    'name="RL_thigh_joint" type="continuous"'),
     "joint 'RL_thigh_joint' is continuous, without limits"),
    ('empty range', GO2_TEXT.replace('lower="-2.7227" upper="-0.83776" effort="45.43"',
                                     'effort="45.43"', 1),
     "joint 'FL_calf_joint': its <limit> gives no range (lower 0, upper 0)"),
    ('four joints', GO2_TEXT.replace(
        '<joint name="FL_foot_joint" type="fixed">',
        '<joint name="FL_foot_joint" type="revolute"><axis xyz="0 1 0"/><limit lower="-1" '
        'upper="1" effort="1" velocity="1"/>'),
     "the leg of joint 'FL_hip_joint' (foot 'FL_foot') has 4 joints"),
    ('a head', GO2_TEXT.replace('</robot>', HEAD),
     "the leg of joint 'neck_joint' (foot 'head') has 1 joints"),
    ('three legs', _without_leg(GO2_TEXT, 'RR'),
     'the legs are not in left-right pairs (2 left: FL, RL; 1 right: FR)'),
    ('tilted axis', GO2_TEXT.replace('<axis xyz="1 0 0"/>', '<axis xyz="1 0 0.2"/>', 1),
     "joint 'FL_hip_joint': its axis [0.9806, 0.0, 0.1961] (trunk frame, zero pose) is not "
     'along +-x'),
    ('off the model', GO2_TEXT.replace('<origin xyz="0 0.0955 0" rpy="0 0 0"/>',
                                       '<origin xyz="0 0.0955 0.03" rpy="0 0 0"/>', 1),
     "leg 'FL' (joints FL_hip_joint, FL_thigh_joint, FL_calf_joint): the mammal leg model "
     "puts the foot"),
    ('a loop', GO2_TEXT.replace('<child link="Head_lower"/>', '<child link="FL_calf"/>'),
     "link 'FL_calf' is the child of two joints ('Head_lower_joint', 'FL_calf_joint')"),
    ('malformed', GO2_TEXT.replace('</robot>', ''), 'malformed XML: no element found'),
    ('xacro', '<robot xmlns:xacro="http://www.ros.org/wiki/xacro"><xacro:include/></robot>',
     'a xacro file: expand it first'),
    ('not a robot', '<robot name="r"><link/></robot>',
     "not a URDF robot: ParseError in /robot[@name='r']/link[1]: Required attribute not set "
     'in XML: name'),
]


@pytest.mark.parametrize('text, words', [(t, w) for _, t, w in BAD], ids=[b[0] for b in BAD])
def test_bad_urdfs_are_refused_in_one_line_naming_the_link_or_joint(text, words):
    with pytest.raises(UrdfError) as exc:
        from_urdf(text)
    msg = str(exc.value)
    assert '\n' not in msg and msg.startswith('robot.urdf: ')
    assert words in msg


def test_a_chain_that_is_no_leg_is_ignored_by_the_overlay():
    text = GO2_TEXT.replace('</robot>', HEAD)
    gen = from_urdf(text, dict(overlay_of(GO2_RAW), ignore=['neck_joint']))
    assert gen.body.joint_names() == GO2.body.joint_names()
    assert gen.body.mass == pytest.approx(GO2_GEN.body.mass + 0.5)   # the head: the trunk's load
    with pytest.raises(UrdfError, match="ignore: no joint 'neck'"):
        from_urdf(text, {'ignore': ['neck']})


ANT_LEG = '''
  <joint name="hip_{k}" type="revolute">
    <origin xyz="{x} {y} 0" rpy="0 0 {yaw}"/><parent link="torso"/><child link="leg_{k}"/>
    <axis xyz="0 0 1"/><limit lower="-0.5" upper="0.5" effort="150" velocity="5"/>
  </joint>
  <link name="leg_{k}"/>
  <joint name="ankle_{k}" type="revolute">
    <origin xyz="0.2 0 0"/><parent link="leg_{k}"/><child link="shin_{k}"/>
    <axis xyz="0 {ay} 0"/><limit lower="-1.2" upper="-0.5" effort="150" velocity="5"/>
  </joint>
  <link name="shin_{k}">
    <collision><origin xyz="0.28 0 -0.28"/><geometry><sphere radius="0.08"/></geometry>
    </collision>
  </link>'''


def test_a_two_joint_leg_is_yaw_pitch():
    """An Ant-like body: hip yaw, one pitch joint (its axis flipped on two legs), the foot a
    sphere on the last link (no foot link)."""
    legs = [(1, 0.2, 0.2, 0.785398, 1), (2, -0.2, 0.2, 2.356194, -1),
            (3, -0.2, -0.2, -2.356194, 1), (4, 0.2, -0.2, -0.785398, -1)]
    text = ('<robot name="ant"><link name="torso"/>'
            + ''.join(ANT_LEG.format(k=k, x=x, y=y, yaw=yaw, ay=ay)
                      for k, x, y, yaw, ay in legs) + '</robot>')
    prof = from_urdf(text, {'stance': {'body_height': 0.4}})
    assert prof.body.leg_kind == 'yaw_pitch'
    # no common prefix of the joints' names: the foot links'
    assert prof.body.leg_names() == ['shin_2', 'shin_3', 'shin_1', 'shin_4']
    assert [leg.mount_yaw for leg in prof.body.legs] == pytest.approx(
        [2.356194, -2.356194, 0.785398, -0.785398])
    assert all(leg.dims == {'coxa': 0.2, 'tibia': pytest.approx(0.28 * math.sqrt(2))}
               for leg in prof.body.legs)
    # the model's pitch axis is -y in the leg frame: an axis along -y has sign 1
    assert prof.body.sign.tolist() == [[1, 1], [1, -1], [1, -1], [1, 1]]
    # at the URDF's zero the shin points 45 deg down: the kinematic angle -pi/4
    assert prof.body.zero[:, 1] == pytest.approx(prof.body.sign[:, 1] * math.pi / 4)
    assert prof.body.foot_radius == 0.08


def test_cell_order_and_the_yaml_file_round_trip(tmp_path):
    doc, notes = urdf_profile.profile_document(HEX_TEXT, overlay_of(HEX_RAW))
    text = urdf_profile.profile_yaml(doc, notes)
    path = tmp_path / 'hexapod_urdf.yaml'
    path.write_text(text, encoding='utf-8')
    again = load_profile(str(path))
    assert again.body.joint_names() == HEX_GEN.body.joint_names()
    assert np.array_equal(again.body.zero, HEX_GEN.body.zero)
    assert again.shaping == HEX_GEN.shaping
    assert parse_profile(yaml.safe_load(text), str(path)).body.stance_pose() == \
        pytest.approx(HEX_GEN.body.stance_pose())


# -- the command -----------------------------------------------------------------------


def run(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_cpg_profile_prints_the_yaml(capsys):
    code, out, err = run(capsys, 'profile', '--urdf', str(HEX_URDF))
    assert code == 0, err
    doc = yaml.safe_load(out)
    assert doc['name'] == 'hexapod' and len(doc['legs']) == 6
    comments = ' '.join(line.lstrip('# ') for line in out.splitlines() if line[:1] == '#')
    assert f'(cpg profile --urdf {HEX_URDF})' in comments


def test_cpg_profile_writes_a_file_with_the_overlay(capsys, tmp_path):
    overlay = tmp_path / 'go2.overlay.yaml'
    overlay.write_text(yaml.safe_dump(overlay_of(GO2_RAW)), encoding='utf-8')
    out_path = tmp_path / 'go2_urdf.yaml'
    code, out, err = run(capsys, 'profile', '--urdf', str(GO2_URDF), '--overlay', str(overlay),
                         '--out', str(out_path))
    assert code == 0, err
    assert out.startswith(f'wrote {out_path}: unitree_go2, 4 mammal legs (RL, RR, FL, FR), '
                          '12 joints, 15.019 kg')
    prof = load_profile(str(out_path))
    assert prof.shaping == GO2.shaping
    assert prof.body.stance.body_height == GO2.body.stance.body_height
    assert '# gaits: overlay' in out_path.read_text(encoding='utf-8')


@pytest.mark.parametrize('argv, words', [
    (['--urdf', 'no/such.urdf'], 'no/such.urdf: cannot read: No such file'),
    (['--urdf', str(GO2_URDF), '--overlay', 'no/such.yaml'], 'no/such.yaml: cannot read'),
    (['--urdf', str(GO2_URDF), '--out', 'no/such/dir/x.yaml'], '--out: no directory'),
])
def test_cpg_profile_refusals_are_one_line(capsys, argv, words):
    code, out, err = run(capsys, 'profile', *argv)
    assert code == 2 and out == ''
    assert err.count('\n') == 1 and words in err


def test_cpg_profile_names_the_joint_of_a_bad_urdf(capsys, tmp_path):
    bad = tmp_path / 'bad.urdf'
    bad.write_text(BAD[1][1], encoding='utf-8')
    code, out, err = run(capsys, 'profile', '--urdf', str(bad))
    assert code == 2
    assert err == f'cpg: error: {bad}: joint \'FR_calf_joint\' has no <limit>: a leg joint ' \
                  'needs its range and effort\n'


# -- walking -----------------------------------------------------------------------------


def test_the_go2_from_its_urdf_trots_as_the_hand_written_profile():
    from cpg_ros.sim.world import simulate
    ref = simulate(GO2, 'trot', 2.0, 4.0)
    gen = simulate(GO2_GEN, 'trot', 2.0, 4.0)
    assert not ref.fell and not gen.fell
    assert gen.speed == pytest.approx(ref.speed, rel=0.1)       # 0.578 m/s both


def test_the_hexapod_from_its_urdf_walks_the_tripod_as_the_hand_written_profile():
    from cpg_ros.sim.world import simulate
    ref = simulate(HEX, 'tripod', 1.5, 4.0)
    gen = simulate(HEX_GEN, 'tripod', 1.5, 4.0)
    assert not ref.fell and not gen.fell
    assert gen.speed == pytest.approx(ref.speed, rel=0.1)       # 0.304 m/s both


def test_the_go2_from_its_urdf_alone_walks():
    """No overlay: the stated defaults (stance, shaping, gains) give a trot that does not
    fall and goes forward."""
    from cpg_ros.sim.world import simulate
    r = simulate(from_urdf(GO2_TEXT), 'trot', 2.0, 4.0, kp='profile', kd='profile')
    assert not r.fell and r.speed > 0.2                         # 0.44 m/s measured
