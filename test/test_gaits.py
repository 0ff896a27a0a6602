"""The gait library as data: Table 5 values and validation of the file."""

import pytest
import yaml

from cpg_ros.model.gaits import GaitFileError, STAND, load_library

# Table 5 of the paper, typed in: gait -> (c, alpha, beta, gamma, delta)
TABLE_5 = {
    'pronk': (0.5, 0.01, 0.014, 0.025, 0.02),
    'pace': (0.44, 0.025, 0.02, -0.01, -0.012),
    'bound': (0.44, -0.01, -0.0102, 0.025, 0.02),
    'trot': (0.44, -0.02, -0.002, -0.025, 0.015),
    'jump': (0.44, -0.02, 0.01, 0.025, 0.015),
    'walk': (0.44, -0.01, 0.0102, -0.025, 0.02),
}
# Table 1 column of each gait
TABLE_1_COLUMN = {'pronk': (0, 0), 'pace': (0, 1), 'jump': (1, 0), 'walk': (1, 1),
                  'bound': (2, 0), 'trot': (2, 1)}


def test_library_holds_table_5():
    lib = load_library()
    quad = lib.gaits(4)
    assert set(TABLE_5) <= set(quad)
    for name, values in TABLE_5.items():
        g = quad[name]
        assert (g.c, g.alpha, g.beta, g.gamma, g.delta) == values
        assert (g.a, g.b) == (0.02, 0.2)
        assert (g.pattern.j, g.pattern.k) == TABLE_1_COLUMN[name]
    assert lib.names(4)[-1] == STAND


def write(tmp_path, data):
    p = tmp_path / 'g.yaml'
    p.write_text(data if isinstance(data, str) else yaml.safe_dump(data))
    return p


GOOD = {'pattern': 'trot', 'c': 0.44, 'alpha': -0.02, 'beta': -0.002, 'gamma': -0.025,
        'delta': 0.015}


@pytest.mark.parametrize('data,match', [
    ('legs: {4: {trot: [1, 2}', 'malformed YAML at line'),
    ({'legs': {4: {'trot': {k: v for k, v in GOOD.items() if k != 'beta'}}}},
     "gait 'trot': missing field 'beta'"),
    ({'legs': {4: {'trot': dict(GOOD, speed=3)}}}, "unknown field 'speed'"),
    ({'legs': {4: {'trot': dict(GOOD, alpha='fast')}}}, "field 'alpha' must be a number"),
    ({'legs': {4: {'trot': dict(GOOD, alpha=True)}}}, "field 'alpha' must be a number"),
    ('legs: {4: {trot: {pattern: trot, c: .nan, alpha: 0, beta: 0, gamma: 0, delta: 0}}}',
     "field 'c' is not finite"),
    ('legs: {4: {trot: {pattern: trot, c: .inf, alpha: 0, beta: 0, gamma: 0, delta: 0}}}',
     "field 'c' is not finite"),
    ({'legs': {5: {'trot': GOOD}}}, 'leg count 5 must be an even'),
    ({'legs': {0: {'trot': GOOD}}}, 'leg count 0 must be an even'),
    ({'legs': {'four': {'trot': GOOD}}}, "leg count 'four' is not a whole number"),
    ({'legs': {4: {'trot': dict(GOOD, pattern='gallop')}}}, "field 'pattern'"),
    ({'legs': {4: {'Trot!': GOOD}}}, 'must match'),
    ({'legs': {4: {'stand': GOOD}}}, 'built in'),
    ({'legs': {4: {'trot': dict(GOOD, c=0)}}}, "field 'c' must not be 0"),
    ({'legs': {4: {'trot': dict(GOOD, extra_couplings=[{'offset': 1, 'cross': 'no', 'x': 0,
                                                        'y': 0}])}}}, "field 'cross'"),
    ({'legs': {4: {'trot': dict(GOOD, extra_couplings=[{'offset': 4, 'cross': False, 'x': 0,
                                                        'y': 0}])}}}, 'itself'),
    ({'gaits': {}}, "top-level 'legs'"),
    ('- 1\n- 2\n', "top-level 'legs'"),
])
def test_bad_files_name_the_file_and_field(tmp_path, data, match):
    path = write(tmp_path, data)
    with pytest.raises(GaitFileError, match=match) as err:
        load_library(path)
    assert str(path) in str(err.value)
    assert '\n' not in str(err.value)


def test_missing_file(tmp_path):
    with pytest.raises(GaitFileError, match='cannot read'):
        load_library(tmp_path / 'nope.yaml')


def test_extra_couplings_round_trip(tmp_path):
    entry = dict(GOOD, extra_couplings=[{'offset': 2, 'cross': True, 'x': 0.01, 'y': -0.02}],
                 source='test')
    lib = load_library(write(tmp_path, {'legs': {4: {'trot': entry}}}))
    g = lib.get(4, 'trot')
    assert len(g.network().couplings) == 3
    assert g.as_dict()['extra_couplings'] == entry['extra_couplings']
    with pytest.raises(KeyError, match='available: trot, stand'):
        lib.get(4, 'walk')
