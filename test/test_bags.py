"""`cpg analyze-bag` on bags the tests write themselves with rosbags (no ROS running):
synthetic legs with jitter, dropped messages and a robot's own joint names; bad bags; the
Foxglove layout as a file. The bags recorded from running nodes: test_record.py."""

import json
import math
import runpy
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from rosbags.rosbag1 import Writer as Writer1
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.typesys import Stores, get_typestore

from cpg_ros import cli
from cpg_ros.analysis import gait_segments
from cpg_ros.analysis.bags import Bag
from cpg_ros.model.symmetry import circular_distance

REPO = Path(__file__).resolve().parent.parent
STORE = get_typestore(Stores.ROS2_JAZZY)
JS = 'sensor_msgs/msg/JointState'
# a quadruped with another naming: legs in the order a Unitree robot sends them, three
# joints each; the thigh carries the rhythm. Cell order (the paper's): RL, RR, FL, FR.
SENT = ['FL', 'FR', 'RL', 'RR']
CELLS = ['RL', 'RR', 'FL', 'FR']
FREQ = 1.25          # strides per second
RATE = 200.0         # messages per second (before the drops)
DWELL = 8.0          # seconds per gait: 10 strides
CHAIN = [('walk+', [0.0, 0.5, 0.25, 0.75]), ('trot', [0.0, 0.5, 0.5, 0.0]),
         ('pace', [0.0, 0.5, 0.0, 0.5]), ('bound', [0.0, 0.0, 0.5, 0.5]),
         ('rotary_gallop', [0.0, 0.1, 0.6, 0.5])]     # Table 4, phi = 0.1


def joint_state(t, names, positions, store=STORE, seq=None):
    types = store.types
    sec = math.floor(t)
    stamp = types['builtin_interfaces/msg/Time'](sec=int(sec),
                                                 nanosec=int(round((t - sec) * 1e9)) % 10**9)
    head = (types['std_msgs/msg/Header'](stamp=stamp, frame_id='') if seq is None else
            types['std_msgs/msg/Header'](seq=seq, stamp=stamp, frame_id=''))
    return types[JS](header=head, name=list(names), position=np.asarray(positions, float),
                     velocity=np.zeros(0), effort=np.zeros(0))


def wave(c):
    """A non-sinusoidal stride waveform (the fundamental plus two harmonics)."""
    a = 2 * np.pi * c
    return np.sin(a) + 0.3 * np.sin(2 * a + 0.4) + 0.1 * np.cos(3 * a)


def unitree_samples(chain=CHAIN, seed=7, jitter=0.3, drop=0.1, noise=0.01, t0=1.7e9):
    """(stamp, receive time, names, positions) of the chain: each gait for DWELL s, the legs'
    phases switched at once; stamps jittered by +-jitter of a period, ``drop`` of the
    messages left out, thigh noise ``noise`` of the swing, received 1-2 ms later."""
    rng = np.random.default_rng(seed)
    names = [f'{leg}_{j}_joint' for leg in SENT for j in ('hip', 'thigh', 'calf')]
    out, switches = [], []
    for g, (name, phases) in enumerate(chain):
        start = t0 + g * DWELL
        switches.append((start, name, phases))
        ph = {leg: p for leg, p in zip(CELLS, phases)}
        for k in range(int(DWELL * RATE)):
            if rng.random() < drop:
                continue
            t = start + (k + rng.uniform(-jitter, jitter)) / RATE
            pos = []
            for leg in SENT:
                c = FREQ * (t - t0) + ph[leg]
                pos += [0.05 * rng.standard_normal(),
                        0.7 + 0.35 * wave(c) + noise * 0.7 * rng.standard_normal(), -1.4]
            out.append((t, t + rng.uniform(0.001, 0.002), names, pos))
    return out, switches


def write_bag(path, samples, topic='/joint_states', storage=StoragePlugin.MCAP, extra=()):
    """A rosbag2 bag of ``samples`` ((stamp, receive, names, positions)) on ``topic``;
    ``extra``: (topic, type, [message, ...]) written after them."""
    with Writer(path, version=9, storage_plugin=storage) as w:
        conn = w.add_connection(topic, JS, typestore=STORE)
        for t, rx, names, pos in samples:
            w.write(conn, int(rx * 1e9), STORE.serialize_cdr(joint_state(t, names, pos), JS))
        for name, typ, msgs in extra:
            c = w.add_connection(name, typ, typestore=STORE)
            for i, m in enumerate(msgs):
                w.write(c, int((samples[-1][1] + 0.01 * (i + 1)) * 1e9),
                        STORE.serialize_cdr(m, typ))
    return path


@pytest.fixture(scope='module')
def unitree_bag(tmp_path_factory):
    samples, switches = unitree_samples()
    path = write_bag(tmp_path_factory.mktemp('bags') / 'unitree', samples)
    return path, samples, switches


def run_cli(argv, capsys):
    rc = cli.main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return rc, out, err


def steady(segments, min_strides=3.0):
    return [s for s in segments if s['strides'] >= min_strides]


def test_synthetic_chain_recovers_the_phases_given(unitree_bag, capsys, tmp_path):
    """Jittered stamps, 10 % of the messages dropped, noise, a non-sinusoidal waveform and
    FL_thigh_joint-style names sent front legs first: every gait of the chain is named,
    its phases within 0.005 cycle of those given, each named within 2.5 strides of its
    switch; --png draws it."""
    path, samples, switches = unitree_bag
    png = tmp_path / 'chain.png'
    rc, out, err = run_cli(['analyze-bag', path, '--joint-suffix', '_thigh_joint',
                            '--legs', ','.join(CELLS), '--json', '--png', png], capsys)
    assert rc == 0, err
    res = json.loads(out)
    assert res['topic'] == '/joint_states' and res['legs'] == CELLS
    assert res['messages'] == len(samples) and res['accepted'] == len(samples)
    segs = steady(res['segments'])
    assert [s['name'] for s in segs] == [name for _, name, _ in switches]
    for s, (t_switch, name, phases) in zip(segs, switches):
        err_ph = float(np.max(circular_distance(s['phases'], phases)))
        lag = (s['start'] - t_switch) * FREQ
        print(f'{name:>14}: phase error {err_ph:.5f} cycle, named {lag:.2f} strides after '
              f'the switch, frequency {s["frequency"]:.5f} Hz, spread {s["spread"]:.4f}')
        assert err_ph < 0.005, (name, s['phases'])
        assert 0.0 < lag <= 2.5, (name, lag)
        assert s['frequency'] == pytest.approx(FREQ, rel=1e-3)
        assert s['kind'] == ('secondary' if name == 'rotary_gallop' else 'primary')
    assert png.read_bytes()[:8] == b'\x89PNG\r\n\x1a\n'


def test_default_leg_order_is_the_messages(unitree_bag):
    """Without --legs the legs come in the order of the first message (FL, FR, RL, RR), and
    the phases are relative to FL: the given ones re-expressed."""
    path, _, switches = unitree_bag
    with Bag(path) as bag:
        tl = gait_segments.analyze(bag.joint_states('/joint_states'), suffix='_thigh_joint')
    assert tl.legs == SENT
    trot = [s for s in tl.segments if s.strides >= 3][1]
    given = dict(zip(CELLS, switches[1][2]))
    want = [(given[leg] - given['FL']) % 1.0 for leg in SENT]
    assert float(np.max(circular_distance(trot.phases, want))) < 0.005


def test_text_output_lists_the_segments(unitree_bag, capsys):
    path, _, _ = unitree_bag
    rc, out, _ = run_cli(['analyze-bag', path, '--joint-suffix', '_thigh_joint', '--legs',
                          ','.join(CELLS)], capsys)
    assert rc == 0
    lines = out.splitlines()
    assert lines[0].startswith(f'{path}: /joint_states, 4 legs (RL, RR, FL, FR')
    assert 'start' in lines[1] and 'RL    RR    FL    FR' in lines[1]
    rows = [ln.split() for ln in lines[2:]]
    trot = next(r for r in rows if r[3] == 'trot')
    assert np.max(circular_distance([float(v) for v in trot[6:10]], [0, 0.5, 0.5, 0])) < 0.005


def test_sqlite3_storage_and_a_ros1_bag(tmp_path):
    """The same reading for a rosbag2 sqlite3 bag and a ROS 1 .bag file (trot, 100 Hz)."""
    samples = [(100 + k / 100, 100 + k / 100, [f'l{j}_hip' for j in range(4)],
                [np.sin(2 * np.pi * (k / 100 + p)) for p in (0, 0.5, 0.5, 0)])
               for k in range(800)]
    db3 = write_bag(tmp_path / 'sq', samples, storage=StoragePlugin.SQLITE3)
    ros1 = get_typestore(Stores.ROS1_NOETIC)
    bag1 = tmp_path / 'r1.bag'
    with Writer1(bag1) as w:
        conn = w.add_connection('/joint_states', JS, typestore=ros1)
        for k, (t, rx, names, pos) in enumerate(samples):
            w.write(conn, int(rx * 1e9), ros1.serialize_ros1(
                joint_state(t, names, pos, store=ros1, seq=k), JS))
    for path in (db3, bag1):
        with Bag(path) as bag:
            tl = gait_segments.analyze(bag.joint_states(bag.joint_state_topic()))
        assert [s.name for s in tl.segments] == ['trot'], path
        assert tl.accepted == len(samples)


def test_unset_stamps_need_receive_time(tmp_path, capsys):
    """Stamps all zero: nothing to time them by (exit 1, duplicate stamps counted); with
    --receive-time the bag's receive times do, and the gait is named."""
    samples = [(0.0, 50 + k / 100, ['a_hip', 'b_hip'], [np.sin(2 * np.pi * k / 100 + p)
                                                        for p in (0, np.pi)])
               for k in range(600)]
    path = write_bag(tmp_path / 'zero', samples)
    rc, out, _ = run_cli(['analyze-bag', path], capsys)
    assert rc == 1 and 'no gait named' in out and '599 duplicate_stamp' in out
    rc, out, _ = run_cli(['analyze-bag', path, '--receive-time', '--json'], capsys)
    assert rc == 0
    assert [s['name'] for s in json.loads(out)['segments']] == ['walk']


# ---------------------------------------------------------------- bad bags: one line, exit 2

def _string(text):
    return STORE.types['std_msgs/msg/String'](data=text)


@pytest.fixture(scope='module')
def small(tmp_path_factory):
    """A good bag (trot) with a String topic beside it, and files made from it."""
    d = tmp_path_factory.mktemp('bad')
    samples = [(10 + k / 100, 10 + k / 100, ['a_hip', 'b_hip', 'c_hip', 'd_hip'],
                [np.sin(2 * np.pi * (k / 100 + p)) for p in (0, 0.5, 0.5, 0)])
               for k in range(400)]
    good = write_bag(d / 'good', samples, extra=[('/chatter', 'std_msgs/msg/String',
                                                  [_string('hi')])])
    return d, good, samples


def _truncated_dir(d, good):
    out = d / 'truncated'
    if not out.exists():
        shutil.copytree(good, out)
        mcap = out / 'good.mcap'
        data = mcap.read_bytes()
        (out / 'truncated.mcap').write_bytes(data[:len(data) // 2])
        mcap.unlink()
        meta = (out / 'metadata.yaml').read_text().replace('good.mcap', 'truncated.mcap')
        (out / 'metadata.yaml').write_text(meta)
    return out


def _make(kind, d, good, samples):
    if kind == 'truncated':
        return [_truncated_dir(d, good)], 'truncated'
    if kind == 'truncated_file':
        return [_truncated_dir(d, good) / 'truncated.mcap'], 'truncated'
    if kind == 'no_metadata':
        out = d / 'no_metadata'
        if not out.exists():
            shutil.copytree(good, out)
            (out / 'metadata.yaml').unlink()
        return [out], 'has no metadata.yaml'
    if kind == 'missing':
        return [d / 'nothing_here'], 'no such file or directory'
    if kind == 'garbage':
        (d / 'garbage.mcap').write_bytes(b'this is not a bag at all')
        return [d / 'garbage.mcap'], 'cannot read bag'
    if kind == 'wrong_type':
        return [good, '--topic', '/chatter'], \
            'topic /chatter in bag', 'is std_msgs/msg/String, not sensor_msgs/msg/JointState'
    if kind == 'no_such_topic':
        return [good, '--topic', 'nope'], \
            'has no topic /nope (its JointState topics: /joint_states)'
    if kind == 'no_joint_state':
        out = d / 'strings'
        if not out.exists():
            with Writer(out, version=9, storage_plugin=StoragePlugin.MCAP) as w:
                c = w.add_connection('/chatter', 'std_msgs/msg/String', typestore=STORE)
                w.write(c, 1, STORE.serialize_cdr(_string('hi'), 'std_msgs/msg/String'))
        return [out], 'has no sensor_msgs/msg/JointState topic (topics: /chatter'
    if kind == 'two_joint_states':
        out = d / 'two'
        if not out.exists():
            write_bag(out, samples[:10], extra=[('/other', JS, [joint_state(1, ['a'], [0])])])
        return [out], 'has 2 JointState topics (/joint_states, /other): choose one with --topic'
    if kind == 'corrupt_message':
        out = d / 'corrupt'
        if not out.exists():
            with Writer(out, version=9, storage_plugin=StoragePlugin.MCAP) as w:
                c = w.add_connection('/joint_states', JS, typestore=STORE)
                w.write(c, 1, b'\x00\x01\x00\x00\xff\xff\xff\x7f')
        return [out], 'message 1 of /joint_states: cannot read bag'
    if kind == 'no_rhythm_joints':
        return [good, '--joint-suffix', '_thigh'], 'none of 400 messages gave legs'
    if kind == 'bad_legs':
        return [good, '--legs', 'a,b,c'], '--legs needs an even number'
    raise AssertionError(kind)


BAD = ['truncated', 'truncated_file', 'no_metadata', 'missing', 'garbage', 'wrong_type',
       'no_such_topic', 'no_joint_state', 'two_joint_states', 'corrupt_message',
       'no_rhythm_joints', 'bad_legs']


@pytest.mark.parametrize('kind', BAD)
def test_bad_bags_give_one_line_and_exit_2(kind, small, capsys):
    d, good, samples = small
    args, *words = _make(kind, d, good, samples)
    rc, out, err = run_cli(['analyze-bag'] + args, capsys)
    assert rc == 2, (out, err)
    assert err.startswith('cpg: error: ') and err.count('\n') == 1, err
    for w in words:
        assert w in err, err
    assert out == ''


def test_a_truncated_bag_in_a_process_has_no_traceback(small):
    d, good, samples = small
    bad = _truncated_dir(d, good)
    res = subprocess.run([sys.executable, '-m', 'cpg_ros.cli', 'analyze-bag', str(bad)],
                         capture_output=True, text=True, timeout=120, cwd=REPO)
    assert res.returncode == 2
    assert res.stderr.count('\n') == 1 and 'Traceback' not in res.stderr
    assert 'truncated: the recording did not finish?' in res.stderr


@pytest.mark.parametrize('existing', ['dir', 'file'])
def test_record_writes_nothing_over_an_existing_path(small, existing, tmp_path):
    """`cpg record --out` an existing bag (or file): one line, exit 2, and it is untouched
    (refused before any ROS is started)."""
    d, good, _ = small
    target = good if existing == 'dir' else tmp_path / 'file.mcap'
    if existing == 'file':
        target.write_bytes(b'mine')
    before = {p: p.read_bytes() for p in ([target] if target.is_file()
                                          else sorted(target.rglob('*')))}
    res = subprocess.run([sys.executable, '-c', 'import sys, cpg_ros.cli as c; '
                          f'rc = c.main(["record", "--out", {str(target)!r}, "--duration", '
                          '"1"]); assert "rclpy" not in sys.modules; sys.exit(rc)'],
                         capture_output=True, text=True, timeout=120, cwd=REPO)
    assert res.returncode == 2, res.stderr
    assert res.stderr == f'cpg: error: {target} exists: not writing over it\n'
    assert {p: p.read_bytes() for p in before} == before


# ---------------------------------------------------------------- the Foxglove layout

LAYOUT = REPO / 'config' / 'foxglove' / 'cpg.json'
# the topics the layout may show: cpg_node's and cpg_monitor's under their default names
KNOWN = {'/cpg_node/joint_setpoints', '/cpg_node/gait', '/cpg_node/leg_phases',
         '/cpg_monitor/phases', '/cpg_monitor/frequency', '/cpg_monitor/gait'}


def layout_paths(doc):
    """Every message path of the layout's panels (plot series, state transitions, raw
    messages)."""
    out = []
    for cfg in doc['configById'].values():
        out += [p['value'] for p in cfg.get('paths', [])]
        if 'topicPath' in cfg:
            out.append(cfg['topicPath'])
    return out


def leaves(node):
    if isinstance(node, str):
        return [node]
    assert 0 < node['splitPercentage'] < 100 and node['direction'] in ('row', 'column')
    return leaves(node['first']) + leaves(node['second'])


def test_foxglove_layout_is_whole_and_shows_what_is_asked():
    doc = json.loads(LAYOUT.read_text())
    ids = leaves(doc['layout'])
    assert sorted(ids) == sorted(doc['configById']) and len(set(ids)) == len(ids)
    paths = layout_paths(doc)
    assert {p.split('.')[0] for p in paths} == KNOWN
    kinds = {i.split('!')[0] for i in ids}
    assert {'Plot', 'StateTransitions', 'RawMessages'} <= kinds
    texts = {doc['configById'][i]['topicPath'] for i in ids if i.startswith('RawMessages')}
    assert texts == {'/cpg_node/gait.data', '/cpg_monitor/gait.data',
                     '/cpg_monitor/frequency.data'}
    plotted = {p.split('.')[0] for i in ids if i.startswith('Plot')
               for p in (s['value'] for s in doc['configById'][i]['paths'])}
    assert {'/cpg_node/joint_setpoints', '/cpg_monitor/phases', '/cpg_node/leg_phases'} <= plotted


def test_setup_installs_the_layout(monkeypatch):
    """setup.py's data_files put config/foxglove/cpg.json under share/cpg_ros (so colcon
    installs it too)."""
    import setuptools
    seen = {}
    monkeypatch.setattr(setuptools, 'setup', lambda **kw: seen.update(kw))
    monkeypatch.chdir(REPO)
    runpy.run_path(str(REPO / 'setup.py'))
    files = dict(seen['data_files'])
    assert files['share/cpg_ros/config/foxglove'] == ['config/foxglove/cpg.json']
