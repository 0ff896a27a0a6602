"""The limit-cycle cache: where it lives, what its keys depend on, atomic writes, corrupt
files ignored (every test in its own directory under tmp_path)."""

import dataclasses
import os

import numpy as np
import pytest

from cpg_ros.cycles import cycle_cache
from cpg_ros.cycles.cycle_cache import CycleCache, cycle_key, default_dir
from cpg_ros.rhythm.limit_cycle import compute
from cpg_ros.model.gaits import load_library

LIB = load_library()
WALK = LIB.get(4, 'walk')


@pytest.fixture(scope='module')
def walk_cycle():
    return compute(WALK.network(), WALK.pattern)


def test_the_directory_comes_from_the_environment(monkeypatch, tmp_path):
    monkeypatch.setenv('CPG_ROS_CACHE_DIR', str(tmp_path / 'own'))
    monkeypatch.setenv('XDG_CACHE_HOME', str(tmp_path / 'xdg'))
    assert default_dir() == tmp_path / 'own'
    monkeypatch.delenv('CPG_ROS_CACHE_DIR')
    assert default_dir() == tmp_path / 'xdg' / 'cpg_ros'
    monkeypatch.delenv('XDG_CACHE_HOME')
    monkeypatch.setenv('HOME', str(tmp_path / 'home'))
    assert default_dir() == tmp_path / 'home' / '.cache' / 'cpg_ros'
    monkeypatch.setenv('XDG_CACHE_HOME', 'relative/is/ignored')   # XDG: must be absolute
    assert default_dir() == tmp_path / 'home' / '.cache' / 'cpg_ros'


def test_a_stored_cycle_loads_equal(tmp_path, walk_cycle):
    cache = CycleCache(tmp_path / 'c')
    key = cycle_key(WALK)
    assert cache.load(key) is None
    assert cache.store(key, walk_cycle)
    got = cache.load(key)
    assert got.period == walk_cycle.period and got.cells == walk_cycle.cells
    for field in ('states', 'phases', 'lo', 'hi'):
        assert np.array_equal(getattr(got, field), getattr(walk_cycle, field))
    assert [p.name for p in (tmp_path / 'c').iterdir()] == [f'{key}.npz']   # no leftovers


def test_the_key_follows_the_parameters_the_cell_model_and_the_code(monkeypatch):
    base = cycle_key(WALK)
    assert cycle_key(LIB.get(4, 'walk')) == base                    # same gait, same key
    assert cycle_key(dataclasses.replace(WALK, c=WALK.c + 1e-6)) != base
    assert cycle_key(dataclasses.replace(WALK, alpha=WALK.alpha + 1e-9)) != base
    assert cycle_key(dataclasses.replace(WALK, a=0.021)) != base     # the cell model's
    assert cycle_key(dataclasses.replace(WALK, pattern=LIB.get(4, 'trot').pattern)) != base
    assert cycle_key(dataclasses.replace(WALK, name='other', source='x')) == base
    monkeypatch.setattr(cycle_cache, '_CODE_VERSION', 'another version')
    assert cycle_key(WALK) != base


def test_a_write_is_a_rename_of_a_whole_file(tmp_path, walk_cycle, monkeypatch):
    cache = CycleCache(tmp_path)
    key = cycle_key(WALK)
    seen = []
    real = os.replace

    def replace(src, dst):
        seen.append((os.path.exists(dst), os.path.getsize(src)))
        real(src, dst)
    monkeypatch.setattr(cycle_cache.os, 'replace', replace)
    assert cache.store(key, walk_cycle)
    assert seen and seen[0][0] is False and seen[0][1] > 0   # nothing there before


def test_a_write_that_fails_half_way_leaves_nothing(tmp_path, walk_cycle, monkeypatch):
    cache = CycleCache(tmp_path)

    def savez(fh, **arrays):
        fh.write(b'PK half a file')
        raise OSError(28, 'No space left on device')
    monkeypatch.setattr(cycle_cache.np, 'savez', savez)
    assert cache.store(cycle_key(WALK), walk_cycle) is False
    assert list(tmp_path.iterdir()) == [] and 'No space' in cache.errors[-1]


@pytest.mark.parametrize('damage', ['truncated', 'garbage', 'empty', 'other key', 'nan',
                                    'shape'])
def test_a_corrupt_file_is_ignored_and_replaced(tmp_path, walk_cycle, damage):
    cache = CycleCache(tmp_path)
    key = cycle_key(WALK)
    path = cache.path(key, '.npz')
    if damage in ('truncated', 'garbage', 'empty'):
        cache.store(key, walk_cycle)
        data = path.read_bytes()
        path.write_bytes({'truncated': data[:len(data) // 2], 'garbage': b'\x00junk' * 99,
                          'empty': b''}[damage])
    elif damage == 'other key':
        cache.store('0' * 64, walk_cycle)
        os.replace(cache.path('0' * 64, '.npz'), path)
    elif damage == 'nan':
        states = walk_cycle.states.copy()
        states[5, 3] = np.nan
        cache.store(key, dataclasses.replace(walk_cycle, states=states))
    else:
        cache.store(key, dataclasses.replace(walk_cycle, lo=walk_cycle.lo[:1]))
    assert cache.load(key) is None
    assert cache.errors and str(path) in cache.errors[-1]
    assert cache.store(key, walk_cycle) and cache.load(key) is not None


def test_an_unwritable_directory_only_means_no_cache(tmp_path, walk_cycle):
    blocker = tmp_path / 'file'
    blocker.write_text('not a directory')
    cache = CycleCache(blocker / 'cache')
    assert cache.store(cycle_key(WALK), walk_cycle) is False
    assert cache.load(cycle_key(WALK)) is None
    assert cache.store_json('k', {'x': 1}) is False and 'cannot write' in cache.errors[-1]


def test_documents_round_trip_and_a_bad_one_is_ignored(tmp_path):
    cache = CycleCache(tmp_path)
    assert cache.store_json('abc', {'fields': {'c': 0.44}})
    assert cache.load_json('abc')['fields'] == {'c': 0.44}
    cache.path('abc', '.json').write_text('{"fields": ')
    assert cache.load_json('abc') is None
