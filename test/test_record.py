"""`cpg record` against running nodes, and `cpg analyze-bag` on what it recorded.

One recording (module fixture) runs cpg_node (5 strides/s) and cpg_monitor in-process
through a chain of switches (walk, trot, pace, bound, walk), with the recorder in its own
thread: the bag is read back with rosbags (topics, types, counts, contents as published)
and analysed offline (the switch times and names). Other tests: topics of the kinds cpg_sim
publishes, appearing after the recorder started (exact counts); the command as a process,
stopped by SIGINT or SIGTERM; message definitions from the installed .msg files.
"""

import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest
import rclpy
from nav_msgs.msg import Odometry
from rclpy.parameter import Parameter
from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray, String
from std_srvs.srv import Trigger

from cpg_ros import cli
from cpg_ros.model.gaits import load_library
from cpg_ros.model.symmetry import circular_distance
from cpg_ros.ros import recorder
from cpg_ros.ros.cpg_node import CpgNode
from rosharness import Harness, spinning

REPO = Path(__file__).resolve().parent.parent
FREQ = 5.0                       # strides per second
DWELL = 1.6                      # seconds per gait: 8 strides
CHAIN = ['trot', 'pace', 'bound', 'walk']     # after the default walk
EXPECTED = {'/cpg_node/joint_setpoints': 'sensor_msgs/msg/JointState',
            '/cpg_node/gait': 'std_msgs/msg/String',
            '/cpg_monitor/phases': 'std_msgs/msg/Float64MultiArray',
            '/cpg_monitor/frequency': 'std_msgs/msg/Float64',
            '/cpg_monitor/gait': 'std_msgs/msg/String',
            '/diagnostics': 'diagnostic_msgs/msg/DiagnosticArray'}

pytestmark = pytest.mark.usefixtures('ros')  # conftest: rclpy for this module


def wait_for(cond, timeout=60.0, step=0.02):
    end = time.monotonic() + timeout
    while not cond() and time.monotonic() < end:
        time.sleep(step)
    return cond()


def read_bag(path):
    """topic -> [(receive time ns, message)] and topic -> type, read with rosbags."""
    out, types = {}, {}
    with AnyReader([Path(path)]) as r:
        for c in r.connections:
            types[c.topic] = c.msgtype
        for c, t, raw in r.messages():
            out.setdefault(c.topic, []).append((t, r.deserialize(raw, c.msgtype)))
    return out, types


def stamp(m):
    return m.header.stamp.sec + 1e-9 * m.header.stamp.nanosec


@pytest.fixture(scope='module')
def chain(tmp_path_factory, ros):
    out = tmp_path_factory.mktemp('record') / 'chain'
    from cpg_ros.ros.cpg_monitor import CpgMonitor
    node = CpgNode(parameter_overrides=[Parameter('stride_frequency_hz', value=FREQ)])
    mon = CpgMonitor()
    named = []
    publish = mon.pub_gait.publish

    def tell(m):
        named.append(m.data)
        publish(m)
    mon.pub_gait.publish = tell
    h = Harness()
    probe = h.collect(JointState, '/cpg_node/joint_setpoints', 1000)
    logs, warns = [], []
    rec = recorder.Recorder(out, log=logs.append, warn=warns.append)
    stop = threading.Event()
    th = threading.Thread(target=rec.run, kwargs={'until': stop.is_set}, daemon=True)
    switches = []
    try:
        with spinning(node, mon):
            th.start()
            assert wait_for(lambda: set(EXPECTED) <= set(rec.counts)
                            and rec.counts['/cpg_monitor/phases'] > 0), (rec.counts, warns)
            h.spin_for(DWELL)                                   # the default walk
            for g in CHAIN:
                called = node.get_clock().now().nanoseconds * 1e-9
                res = h.call(Trigger, f'/cpg_node/set_gait/{g}')
                answered = node.get_clock().now().nanoseconds * 1e-9
                assert res.success, res.message
                switches.append((g, called, answered))   # the switch is in between
                h.spin_for(DWELL)
            stop.set()
            th.join(30)
    finally:
        stop.set()
        th.join(30)
        summary = rec.close()
        h.close()
    return {'path': out, 'counts': dict(rec.counts), 'named': named, 'probe': probe,
            'summary': summary, 'logs': logs, 'warns': warns, 'switches': switches}


def test_recorded_topics_types_and_counts(chain):
    """The running nodes' topics with the types they publish; metadata.yaml and the .mcap as
    rosbags writes them (rosbag2 version 9); counts in the metadata = messages in the bag =
    messages the recorder took; the per-leg topics (not asked for) not recorded."""
    import yaml
    path = chain['path']
    assert sorted(p.name for p in path.iterdir()) == ['chain.mcap', 'metadata.yaml']
    msgs, types = read_bag(path)
    assert types == EXPECTED, types
    meta = yaml.safe_load((path / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    assert meta['version'] == 9 and meta['storage_identifier'] == 'mcap'
    assert meta['relative_file_paths'] == ['chain.mcap']
    in_meta = {t['topic_metadata']['name']: t['message_count']
               for t in meta['topics_with_message_count']}
    assert in_meta == {t: len(v) for t, v in msgs.items()} == chain['counts']
    latched = {t['topic_metadata']['name']: t['topic_metadata']['offered_qos_profiles'][0]
               for t in meta['topics_with_message_count']}
    assert latched['/cpg_node/gait']['durability'] == 'transient_local'
    assert chain['summary'][0].startswith(f'wrote {path}: 6 topics, ')
    assert not chain['warns']


def test_recorded_messages_are_as_published(chain):
    """The node's gait messages are the chain (the first one latched, sent before the
    recorder listened); the monitor's are a run of those it published; every setpoint an
    independent subscriber got while the recorder ran is in the bag, unchanged."""
    msgs, _ = read_bag(chain['path'])
    assert [m.data for _, m in msgs['/cpg_node/gait']] == ['walk'] + CHAIN
    mon = [m.data for _, m in msgs['/cpg_monitor/gait']]
    named = chain['named']
    assert len(mon) >= len(CHAIN)
    assert any(named[i:i + len(mon)] == mon for i in range(len(named))), (mon, named)
    bag = {stamp(m): m for _, m in msgs['/cpg_node/joint_setpoints']}
    assert len(bag) == len(msgs['/cpg_node/joint_setpoints'])      # no stamp twice
    lo, hi = min(bag), max(bag)
    heard = [m for m in chain['probe'] if lo <= stamp(m) <= hi]
    assert len(heard) > 100
    for m in heard:
        got = bag.get(stamp(m))
        assert got is not None, stamp(m)
        assert list(got.name) == list(m.name)
        assert np.array_equal(got.position, np.array(m.position))
    for _, m in msgs['/cpg_monitor/phases']:
        assert len(m.data) == 4 and m.layout.dim[0].label == 'legs'


def test_analyze_bag_gives_the_switch_times_and_names(chain, capsys):
    """Offline over the recorded setpoints (timed by their stamps): the steady segments are
    the chain's Table 1 patterns; each is named after its switch and within 3 strides of
    it (the switch: between the service call and its answer, on the node clock; the node's
    ~/gait message in the same bag was received after the call), with the phases of
    Table 1 within 0.005 cycle; the same names the live monitor gave."""
    rc = cli.main(['analyze-bag', str(chain['path']), '--json'])
    out, err = capsys.readouterr()
    assert rc == 0, err
    res = json.loads(out)
    assert res['topic'] == '/cpg_node/joint_setpoints'
    lib = load_library()
    steady = [s for s in res['segments'] if s['strides'] >= 2.0]
    gaits = ['walk'] + CHAIN
    want = [lib.get(4, g).pattern for g in gaits]
    assert [s['name'] for s in steady] == [p.name for p in want], res['segments']
    msgs, _ = read_bag(chain['path'])
    in_bag = [t * 1e-9 for t, _ in msgs['/cpg_node/gait']][1:]
    for seg, pattern, (g, called, answered), t_bag in zip(steady[1:], want[1:],
                                                          chain['switches'], in_bag):
        lag = (seg['start'] - answered) * FREQ
        err_ph = float(np.max(circular_distance(seg['phases'], pattern.leg_phases)))
        print(f'{g:>6} -> {seg["name"]:<6} named {lag:.2f} strides after the switch was '
              f'answered ({(answered - called) * FREQ:.2f} strides after the call; in the '
              f'bag {(t_bag - called) * FREQ:.2f}), phase error {err_ph:.5f} cycle, '
              f'{seg["frequency"]:.4f} Hz')
        assert t_bag > called and seg['start'] > called, g
        assert lag <= 3.0, (g, lag)
        assert err_ph < 0.005, (g, seg['phases'])
        assert seg['frequency'] == pytest.approx(FREQ, rel=0.01)
    live = [n for n in chain['named'] if n in {p.name for p in want}]
    live = [n for i, n in enumerate(live) if i == 0 or live[i - 1] != n]
    assert [s['name'] for s in steady] == live[-len(steady):]


def _path_value(msg, path):
    """``field[i].field`` of a message (the subset of Foxglove's message paths the layout
    uses)."""
    value = msg
    for part in path.split('.'):
        name, _, index = part.partition('[')
        value = getattr(value, name)
        if index:
            value = value[int(index.rstrip(']'))]
    return value


def test_foxglove_layout_paths_resolve_in_the_recording(chain):
    """Every message path of config/foxglove/cpg.json whose topic was recorded reads a value
    from the recorded messages (~/leg_phases comes with the robot profiles)."""
    doc = json.loads((REPO / 'config' / 'foxglove' / 'cpg.json').read_text())
    msgs, _ = read_bag(chain['path'])
    paths = []
    for cfg in doc['configById'].values():
        paths += [p['value'] for p in cfg.get('paths', [])]
        paths += [cfg['topicPath']] if 'topicPath' in cfg else []
    checked = 0
    for p in paths:
        topic, _, field = p.partition('.')
        if topic == '/cpg_node/leg_phases':
            continue
        value = _path_value(msgs[topic][-1][1], field)
        assert isinstance(value, (float, str, np.floating)), (p, value)
        checked += 1
    assert checked >= 12


def test_topics_of_the_simulator_kinds_appearing_later_are_recorded_exactly(tmp_path):
    """Publishers created after the recorder started, of the kinds cpg_sim and the robot
    profiles publish (/joint_states, ~/odom, ~/contacts, ~/leg_phases), are found and every
    message is in the bag as sent; topics of other names, or of a listed name but another
    type, are not recorded."""
    n = 60
    rec = recorder.Recorder(tmp_path / 'sim', log=lambda _: None, warn=lambda _: None)
    stop = threading.Event()
    th = threading.Thread(target=rec.run, kwargs={'until': stop.is_set}, daemon=True)
    th.start()
    src = rclpy.create_node('fake_sim')
    try:
        pubs = {'/joint_states': src.create_publisher(JointState, '/joint_states', 100),
                '/cpg_sim/odom': src.create_publisher(Odometry, '/cpg_sim/odom', 100),
                '/cpg_sim/contacts': src.create_publisher(Float64MultiArray,
                                                          '/cpg_sim/contacts', 100),
                '/cpg_node/leg_phases': src.create_publisher(Float64MultiArray,
                                                             '/cpg_node/leg_phases', 100)}
        others = [src.create_publisher(String, '/chatter', 10),
                  src.create_publisher(String, '/cpg_sim/odom_text', 10),
                  src.create_publisher(String, '/other/odom', 10)]    # listed name, not type
        assert wait_for(lambda: all(p.get_subscription_count() >= 1 for p in pubs.values()))
        for k in range(n):
            js = JointState(name=['a_hip', 'b_hip'], position=[0.01 * k, -0.01 * k])
            js.header.stamp.sec = 100 + k
            pubs['/joint_states'].publish(js)
            od = Odometry()
            od.pose.pose.position.x = float(k)
            pubs['/cpg_sim/odom'].publish(od)
            pubs['/cpg_sim/contacts'].publish(Float64MultiArray(data=[float(k), 1.0, 0.0, 1.0]))
            pubs['/cpg_node/leg_phases'].publish(Float64MultiArray(data=[0.0, 0.5, k / n]))
            for p in others:
                p.publish(String(data='x'))
            time.sleep(0.005)
        assert wait_for(lambda: all(rec.counts.get(t) == n for t in pubs), 30), rec.counts
        time.sleep(0.2)               # anything extra would arrive now
    finally:
        stop.set()
        th.join(30)
        rec.close()
        src.destroy_node()
    msgs, types = read_bag(tmp_path / 'sim')
    assert types == {'/joint_states': 'sensor_msgs/msg/JointState',
                     '/cpg_sim/odom': 'nav_msgs/msg/Odometry',
                     '/cpg_sim/contacts': 'std_msgs/msg/Float64MultiArray',
                     '/cpg_node/leg_phases': 'std_msgs/msg/Float64MultiArray'}
    assert {t: len(v) for t, v in msgs.items()} == {t: n for t in pubs}
    assert [m.header.stamp.sec for _, m in msgs['/joint_states']] == [100 + k for k in range(n)]
    assert [m.pose.pose.position.x for _, m in msgs['/cpg_sim/odom']] == list(range(n))
    assert [list(m.data) for _, m in msgs['/cpg_sim/contacts']][-1] == [n - 1.0, 1, 0, 1]


def _record_process(tmp_path, sig):
    """`cpg record` as a process on a synthetic JointState topic, stopped by ``sig``."""
    src = rclpy.create_node('synthetic_for_record')
    pub = src.create_publisher(JointState, '/synthetic/joint_states', 100)
    sent = [0]

    def tick():
        msg = JointState(name=['a_hip', 'b_hip'], position=[0.0, 1.0])
        msg.header.stamp = src.get_clock().now().to_msg()
        pub.publish(msg)
        sent[0] += 1
    src.create_timer(0.02, tick)
    out = tmp_path / f'proc_{sig.name}'
    proc = subprocess.Popen([sys.executable, '-m', 'cpg_ros.cli', 'record', '--out', str(out),
                             '--topics', 'synthetic/*'], cwd=REPO, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=os.environ.copy())
    lines = []
    started = threading.Event()

    def read():
        for line in proc.stdout:
            lines.append(line.rstrip('\n'))
            if line.startswith('recording /synthetic/joint_states'):
                started.set()
    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    with spinning(src):
        assert started.wait(60), (lines, proc.poll())
        assert wait_for(lambda: pub.get_subscription_count() >= 1)
        first = sent[0]
        assert wait_for(lambda: sent[0] >= first + 50)
        proc.send_signal(sig)
        try:
            rc = proc.wait(30)
        except subprocess.TimeoutExpired:
            proc.kill()
            pytest.fail('cpg record did not stop')
    reader.join(10)
    return out, rc, lines, proc.stderr.read()


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM])
def test_the_command_closes_the_bag_on_a_signal(tmp_path, sig):
    out, rc, lines, err = _record_process(tmp_path, sig)
    assert rc == 0, err
    assert 'Traceback' not in err
    msgs, types = read_bag(out)
    assert types == {'/synthetic/joint_states': 'sensor_msgs/msg/JointState'}
    n = len(msgs['/synthetic/joint_states'])
    assert n > 0
    assert f'wrote {out}: 1 topics, {n} messages over' in lines[-2], lines
    assert (out / 'metadata.yaml').is_file()


def test_nothing_to_record_writes_nothing(tmp_path):
    res = subprocess.run([sys.executable, '-m', 'cpg_ros.cli', 'record', '--out',
                          str(tmp_path / 'none'), '--duration', '1', '--topics',
                          '/no/such/topic'], cwd=REPO, capture_output=True, text=True,
                         timeout=120)
    assert res.returncode == 2
    assert res.stderr.startswith('cpg: error: no publisher on any topic to record within ')
    assert res.stderr.count('\n') == 1 and '/no/such/topic' in res.stderr
    assert not (tmp_path / 'none').exists()


def test_definitions_from_the_installed_msg_files():
    """Without rosbags' own types, the installed .msg files give JointState (and what it
    refers to) with the hash ROS gives it; a definition of another hash is refused."""
    defs = recorder.Definitions()
    jazzy = defs.lookup('sensor_msgs/msg/JointState')
    defs.store = get_typestore(Stores.EMPTY)
    installed = defs.lookup('sensor_msgs/msg/JointState', jazzy[1])
    assert installed is not None and installed[1] == jazzy[1]
    assert 'std_msgs/Header' in installed[0]
    assert defs.lookup('sensor_msgs/msg/JointState', 'RIHS01_' + '0' * 64) is None
    assert recorder.message_class('no_such_pkg/msg/Nothing') is None
    assert recorder.message_class('nav_msgs/msg/Odometry') is Odometry
