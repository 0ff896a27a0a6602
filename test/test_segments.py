"""The many-legged body generated for any number of legs (``body/segments.py``)."""

import copy

import numpy as np
import pytest
import yaml

from cpg_ros.body.robot_profile import ProfileError, load_profile, parse_profile, profiles_dir

with open(profiles_dir() / 'millipede.yaml', encoding='utf-8') as fh:
    RAW = yaml.safe_load(fh)
SPACING = RAW['segments']['spacing']


@pytest.mark.parametrize('legs', [2, 6, 8, 20, 40, 200])
def test_legs_in_cell_order_one_pair_a_segment(legs):
    prof = load_profile('millipede', legs=legs)
    pairs = legs // 2
    assert prof.body.n_legs == legs
    assert prof.body.leg_names()[:2] == ['L1', 'R1'] and prof.body.leg_names()[-1] == f'R{pairs}'
    assert prof.body.joint_names()[:3] == ['L1_coxa', 'L1_femur', 'L1_tibia']
    x = np.array([leg.origin[0] for leg in prof.body.legs])
    y = np.array([leg.origin[1] for leg in prof.body.legs])
    # pair 1 the rearmost, evenly spaced, centred on the body; left = odd cell = +y
    assert np.allclose(x[0::2], x[1::2]) and np.allclose(np.diff(x[0::2]), SPACING)
    assert abs(x.mean()) < 1e-12
    assert np.all(y[0::2] > 0) and np.allclose(y[0::2], -y[1::2])
    assert [leg.left for leg in prof.body.legs] == [True, False] * pairs
    assert np.allclose([leg.mount_yaw for leg in prof.body.legs], [1.5708, -1.5708] * pairs)
    assert prof.body.body_length == pytest.approx(max(pairs - 1, 1) * SPACING)
    leg_mass = sum(RAW['link_masses'].values())
    assert prof.body.mass == pytest.approx(pairs * RAW['segments']['mass'] + legs * leg_mass)
    assert prof.body.segments.pairs == pairs
    assert prof.body.trunk.size[0] == pytest.approx(pairs * SPACING)


@pytest.mark.parametrize('legs', [8, 40])
def test_generated_model_of_the_many_legged_body(legs):
    import mujoco
    from cpg_ros.sim import model as sim_model
    from cpg_ros.sim.world import World
    prof = load_profile(f'millipede_{legs}')
    m = sim_model.build(prof)
    assert m.nu == 3 * legs and m.njnt == 3 * legs + 1
    assert np.sum(m.body_mass) == pytest.approx(prof.body.mass)
    segments = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) for g in range(m.ngeom)]
    assert sum(1 for s in segments if s and s.startswith('trunk_geom_')) == legs // 2
    # the model's feet where the profile's kinematics put them
    world = World(prof)
    rng = np.random.default_rng(legs)
    q = rng.uniform([-0.5, -0.8, -2.5], [0.5, 0.8, -0.3], size=(legs, 3))
    world.reset(q)
    d = world.data
    assert np.allclose(d.geom_xpos[world.foot_geoms] - d.qpos[:3], prof.body.kinematics().fk(q),
                       atol=1e-9)


@pytest.mark.parametrize('path, value, words', [
    (('segments', 'pairs'), 0, ["segments: field 'pairs'", '1..100', '0']),
    (('segments', 'pairs'), 101, ["segments: field 'pairs'", '1..100', '101']),
    (('segments', 'spacing'), -0.1, ["segments: field 'spacing'", '-0.1']),
    (('segments', 'mount'), [0, -0.04, 0], ["segments: field 'mount'", 'y > 0']),
    (('segments', 'names'), ['L', 'R'], ["segments: field 'names'", '{pair}']),
    (('segments', 'joints'), ['coxa'], ["segments: field 'joints'", '{leg}']),
    (('segments', 'colour'), 'red', ["unknown field 'colour'"]),
    (('segments', 'mass'), KeyError, ["missing field 'mass'"]),
    (('legs',), [], ["field 'legs'", 'one or the other']),
])
def test_segments_validation_names_file_field_and_value(path, value, words):
    data = copy.deepcopy(RAW)
    node = data
    for key in path[:-1]:
        node = node[key]
    if value is KeyError:
        del node[path[-1]]
    else:
        node[path[-1]] = value
    with pytest.raises(ProfileError) as err:
        parse_profile(data, 'robots/m.yaml')
    msg = str(err.value)
    assert msg.startswith('robots/m.yaml: ')
    for w in words:
        assert w in msg
