"""The cpg_monitor node in-process (rclpy), on synthetic JointState streams.

Most tests call the node's callbacks directly with stamped messages (faster than real
time, deterministic); the topic tests go through the middleware. Expected patterns: Table 1
(4 legs), Table 2 (6 legs), Table 4 and §5.2 (secondary gaits) of the paper.
"""

import math
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, ReliabilityPolicy
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64, Float64MultiArray, String

from cpg_ros.analysis import joint_stream
from cpg_ros.model.symmetry import circular_distance, pattern_by_name
from cpg_ros.ros.cpg_monitor import PARAMS, CpgMonitor
from cpg_ros.ros.parameters import ConfigError
from cpg_ros.ros.qos import LATCHED

LEGS4 = ['left_hind', 'right_hind', 'left_fore', 'right_fore']
LEGS6 = ['left_hind', 'right_hind', 'left_middle', 'right_middle', 'left_fore', 'right_fore']


pytestmark = pytest.mark.usefixtures('ros')  # conftest: rclpy for this module


class Capture:
    """Replaces a node's publishers' publish() to record what it would send."""

    def __init__(self, node):
        self.gait, self.phases, self.freq = [], [], []
        node.pub_gait.publish = lambda m: self.gait.append(m.data)
        node.pub_phases.publish = lambda m: self.phases.append(m)
        node.pub_freq.publish = lambda m: self.freq.append(m.data)


def joint_state(t, legs, hips, knees=None):
    msg = JointState()
    sec = math.floor(t)
    msg.header.stamp.sec = int(sec)
    msg.header.stamp.nanosec = min(int(round((t - sec) * 1e9)), 999999999)
    names, pos = [], []
    knees = hips if knees is None else knees
    for i, leg in enumerate(legs):
        names += [f'{leg}_hip', f'{leg}_knee']
        pos += [float(hips[i]), float(knees[i])]
    msg.name, msg.position = names, pos
    return msg


def feed(node, legs, phase_fn, strides, freq=1.0, rate=100.0, t0=1000.0, amp=0.3, rng=None,
         noise=0.0, jitter=0.0, every=10, waveform=None):
    """Stream x_j(t) = amp * w(f t + phi_j) (+ noise), calling the timer every ``every``
    samples. ``phase_fn(t)`` gives the leg phases (for switches)."""
    rng = rng or np.random.default_rng(0)
    wave = waveform or (lambda c, j: np.sin(2 * np.pi * c))
    n = int(strides * rate / freq)
    t = t0
    for k in range(n):
        t = t0 + (k + rng.uniform(-jitter, jitter)) / rate
        ph = np.asarray(phase_fn(t))
        x = np.array([amp * wave(freq * (t - t0) + ph[j], j) for j in range(len(legs))])
        x = x + noise * amp * rng.standard_normal(len(legs))
        node.on_joint_state(joint_state(t, legs, x, -x))
        if k % every == 0:
            node.on_timer()
    node.on_timer()
    return t0 + n / rate


@pytest.fixture
def node():
    n = CpgMonitor()
    yield n
    n.destroy_node()


def diag_values(node):
    st = {s.name.split(': ')[1]: s for s in node.diagnostics()}
    return st, {k: {kv.key: kv.value for kv in s.values} for k, s in st.items()}


# ---------------------------------------------------------------- parameters

def test_parameters_declared_with_descriptors_and_defaults(node):
    expected = {'input_topic': 'cpg_node/joint_setpoints', 'joint_suffix': '_hip',
                'window_strides': 3.0, 'publish_rate_hz': 10.0, 'stand_amplitude': 0.01,
                'gaits_file': '', 'tolerance': 0.05}
    for name, value in expected.items():
        assert node.get_parameter(name).value == value
    specs = {spec.name: spec for spec in PARAMS}
    for d in node.describe_parameters(list(specs)):
        assert d.description
        if isinstance(specs[d.name].default, float):
            assert len(d.floating_point_range) == 1
    assert node.get_name() == 'cpg_monitor'
    topics = {node.pub_phases.topic_name, node.pub_freq.topic_name, node.pub_gait.topic_name,
              node.pub_diag.topic_name, node.sub.topic_name}
    assert topics == {'/cpg_monitor/phases', '/cpg_monitor/frequency', '/cpg_monitor/gait',
                      '/diagnostics', '/cpg_node/joint_setpoints'}
    assert node.pub_gait.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL
    assert node.pub_gait.qos_profile.reliability == ReliabilityPolicy.RELIABLE


@pytest.mark.parametrize('name,value,words', [
    ('window_strides', 0.5, 'window_strides=0.5'),
    ('window_strides', 3, 'window_strides=3'),
    ('publish_rate_hz', 1000.0, 'publish_rate_hz=1000.0'),
    ('stand_amplitude', -1.0, 'stand_amplitude=-1.0'),
    ('tolerance', 0.5, 'tolerance=0.5'),
    ('joint_suffix', '', "joint_suffix=''"),
    ('input_topic', 'a b', "input_topic='a b'"),
    ('gaits_file', '/no/such/gaits.yaml', '/no/such/gaits.yaml'),
])
def test_bad_start_values_name_the_value(name, value, words):
    with pytest.raises(ConfigError) as exc:
        CpgMonitor(parameter_overrides=[Parameter(name, value=value)])
    assert words in str(exc.value)
    assert '\n' not in str(exc.value)


def test_runtime_parameter_rules(node):
    bad = node.set_parameters([Parameter('window_strides', value=50.0)])[0]
    assert not bad.successful and '50' in bad.reason
    assert not node.set_parameters([Parameter('input_topic', value='/x')])[0].successful
    assert not node.set_parameters([Parameter('tolerance', value=math.nan)])[0].successful
    assert node.set_parameters([Parameter('window_strides', value=5.0),
                                Parameter('tolerance', value=0.1),
                                Parameter('publish_rate_hz', value=20.0)])[0].successful
    assert node.window_strides == 5.0 and node.tolerance == 0.1
    assert node.timer.timer_period_ns == 50_000_000
    feed(node, LEGS4, lambda t: [0, 0.5, 0.5, 0], strides=2)
    assert node.tracker.window_strides == 5.0
    assert node.recognizer.tolerance == 0.1


# ---------------------------------------------------------------- estimation and naming

@pytest.mark.parametrize('name', ['pronk', 'pace', 'bound', 'trot', 'jump+', 'jump-',
                                  'walk+', 'walk-'])
def test_table_1_patterns_named_with_noise_and_jitter(node, name):
    """5 % noise and ±20 % sample-time jitter (issue 4): every phase within 0.02 cycle of
    Table 1, and the pattern's name on ~/gait."""
    cap = Capture(node)
    ph = pattern_by_name(2, name).leg_phases
    feed(node, LEGS4, lambda t: ph, strides=5, freq=1.7, rate=150.0,
         rng=np.random.default_rng(len(name)), noise=0.05, jitter=0.2)
    assert cap.gait == [name]
    last = cap.phases[-1]
    assert last.layout.dim[0].label == 'legs' and last.layout.dim[0].size == 4
    assert np.max(circular_distance(last.data, ph)) < 0.02
    assert abs(cap.freq[-1] - 1.7) < 0.01
    _, vals = diag_values(node)
    assert vals['gait']['nearest pattern'] == name
    assert float(vals['gait']['left_fore phase (cycles)']) == pytest.approx(ph[2], abs=0.02)


def test_hexapod_tripod_and_metachronal(node):
    """Table 2 names for 6 legs (the legs found by suffix, in message order)."""
    cap = Capture(node)
    end = feed(node, LEGS6, lambda t: pattern_by_name(3, 'tripod').leg_phases, strides=4)
    feed(node, LEGS6, lambda t: pattern_by_name(3, 'metachronal-').leg_phases, strides=4,
         t0=end)
    # an abrupt switch: the stride that straddles it matches nothing for a moment
    assert cap.gait in (['tripod', 'metachronal-'], ['tripod', 'unknown', 'metachronal-'])
    assert len(cap.phases[-1].data) == 6


def test_secondary_transverse_gallop_with_waveform_difference(node):
    """§5.2: the transverse gallop, legs (0, phi, 1/2, phi + 1/2), the right legs carrying a
    second waveform (half the amplitude, with a second harmonic)."""
    cap = Capture(node)
    phi = 0.12
    ph = [0, phi, 0.5, phi + 0.5]

    def wave(c, j):
        a = 2 * np.pi * c
        return np.sin(a) if j in (0, 2) else 0.5 * np.sin(a) + 0.2 * np.sin(2 * a)

    feed(node, LEGS4, lambda t: ph, strides=4, waveform=wave)
    assert cap.gait == ['transverse_gallop']
    st, vals = diag_values(node)
    g = vals['gait']
    assert g['kind'] == 'secondary'
    assert float(g['secondary phi (cycles)']) == pytest.approx(phi, abs=0.01)
    assert g['waveforms (A/B per leg)'] == 'A B A B'
    assert float(g['waveform difference (relative RMS)']) > 0.4
    assert float(g['waveform amplitude ratio B/A']) == pytest.approx(
        np.hypot(0.5, 0.2), rel=0.05)


def test_stand_and_unknown(node):
    cap = Capture(node)
    end = feed(node, LEGS4, lambda t: [0, 0.5, 0.5, 0], strides=3, amp=0.003)
    assert cap.gait == ['stand']
    assert cap.phases == []  # nothing to publish for a stand
    feed(node, LEGS4, lambda t: [0, 0.13, 0.71, 0.36], strides=4, t0=end)
    assert cap.gait == ['stand', 'unknown']
    st, vals = diag_values(node)
    assert 'nearest' in st['gait'].message
    assert vals['gait']['nearest pattern']
    assert float(vals['gait']['nearest distance (cycles)']) > 0.05


def test_switch_renames_within_two_strides(node):
    """A switch in the stream (walk+ -> trot at t_s): the new name within 2 strides."""
    cap = Capture(node)
    names = []
    t_s = 1005.0
    walk, trot = pattern_by_name(2, 'walk+').leg_phases, pattern_by_name(2, 'trot').leg_phases
    orig = node.pub_gait.publish

    def rec(m):
        names.append((node.tracker.last_t, m.data))
        orig(m)

    node.pub_gait.publish = rec
    feed(node, LEGS4, lambda t: walk if t < t_s else trot, strides=10)
    # in between, the stride that straddles the abrupt switch may fit a Table 4 running
    # walk (0, 1/2, psi, psi + 1/2), which joins walk+ (psi = 1/4) to trot (psi = 1/2)
    assert names[0][1] == 'walk+' and names[-1][1] == 'trot'
    assert {n for _, n in names[1:-1]} <= {'running_walk', 'unknown'}
    assert names[-1][0] - t_s < 2.0
    assert cap.gait[-1] == 'trot'


# ---------------------------------------------------------------- bad input

def _fuzz_message(rng, t, legs, kind, freq=1.0, ph=(0, 0.5, 0.25, 0.75)):
    hips = 0.3 * np.sin(2 * np.pi * (freq * t + np.asarray(ph)))
    msg = joint_state(t, legs, hips, -hips)
    if kind == 'good':
        return msg
    names, pos = list(msg.name), list(msg.position)
    if kind == 'length':
        cut = int(rng.integers(0, len(pos)))
        msg.position = pos[:cut] if rng.random() < 0.5 else pos + [0.0] * (1 + cut)
        if rng.random() < 0.3:
            msg.position = pos
            msg.velocity = [0.0] * int(rng.integers(1, len(pos)))
    elif kind == 'nan':
        i = int(rng.integers(0, len(pos)))
        pos[i] = [math.nan, math.inf, -math.inf, 1e300][int(rng.integers(0, 4))]
        msg.position = pos
    elif kind == 'missing':
        keep = [i for i in range(len(names)) if rng.random() < 0.5 or
                not names[i].endswith('_hip')]
        if len(keep) == len(names):
            keep = keep[1:]
        msg.name = [names[i] for i in keep]
        msg.position = [pos[i] for i in keep]
        if rng.random() < 0.3:
            msg.name = [n.replace('_hip', '_thigh') for n in msg.name]
    elif kind == 'reorder':
        perm = rng.permutation(len(names))
        msg.name = [names[i] for i in perm]
        msg.position = [pos[i] for i in perm]
    elif kind == 'backwards':
        back = t - rng.uniform(1e-4, 100.0)
        sec = math.floor(back)
        msg.header.stamp.sec = int(sec)
        msg.header.stamp.nanosec = min(int((back - sec) * 1e9), 999999999)
    elif kind == 'future':  # a stamp far ahead: later good ones look old until a reset
        ahead = t + rng.uniform(10.0, 1e6)
        msg.header.stamp.sec = int(ahead)
        msg.header.stamp.nanosec = 0
    elif kind == 'duplicate':
        msg.name = names + [names[0]]
        msg.position = pos + [0.0]
    elif kind == 'garbage':
        k = int(rng.integers(0, 12))
        msg.name = [''.join(rng.choice(list('ab_hipknee'), size=int(rng.integers(0, 8))))
                    for _ in range(k)]
        msg.position = list(rng.normal(0, 1e3, k))
    return msg


def test_fuzz_ten_thousand_malformed_messages(node):
    """12,000 malformed messages (seeded) mixed into a walk: no exception, nothing
    non-finite published, every kind counted, the walk still named (also after stamps far
    in the future, which leave the good ones looking old until the estimate restarts)."""
    cap = Capture(node)
    rng = np.random.default_rng(2024)
    kinds = ['length', 'nan', 'missing', 'reorder', 'backwards', 'duplicate', 'garbage']
    kinds_rare = ['future']
    t, dt, bad = 2000.0, 0.01, 0
    # a clean stride first so the layout is the real one
    for _ in range(100):
        node.on_joint_state(_fuzz_message(rng, t, LEGS4, 'good'))
        t += dt
    while bad < 12000:
        if rng.random() < 0.5:
            kind = kinds[int(rng.integers(0, len(kinds)))]
            if rng.random() < 0.001:
                kind = kinds_rare[0]
            bad += 1
        else:
            kind = 'good'
            t += dt
        node.on_joint_state(_fuzz_message(rng, t, LEGS4, kind))
        if rng.random() < 0.02:
            node.on_timer()
    for _ in range(400):  # a few clean strides at the end
        t += dt
        node.on_joint_state(_fuzz_message(rng, t, LEGS4, 'good'))
        if _ % 10 == 0:
            node.on_timer()
    for m in cap.phases:
        assert all(math.isfinite(v) for v in m.data)
    assert all(math.isfinite(v) for v in cap.freq)
    assert cap.gait[-1] == 'walk+'
    c = node.counts
    for reason in ('length_mismatch', 'non_finite', 'missing_joints', 'duplicate_names',
                   'time_backwards', 'reordered'):
        assert c[reason] > 100, (reason, c)
    assert c['time_reset'] >= 1
    st, vals = diag_values(node)
    assert int(float(vals['input']['messages received'])) == node.stream.received
    assert st['input'].level == DiagnosticStatus.WARN
    assert node.legs == LEGS4


def test_reordered_joints_are_matched_by_name(node):
    """A publisher that shuffles its joints every message: handled, same phases."""
    cap = Capture(node)
    rng = np.random.default_rng(5)
    ph = pattern_by_name(2, 'walk+').leg_phases
    node.on_joint_state(joint_state(999.0, LEGS4, np.zeros(4)))  # fixes the leg order
    for k in range(400):
        t = 1000.0 + k / 100
        m = joint_state(t, LEGS4, 0.3 * np.sin(2 * np.pi * (t + ph)))
        perm = rng.permutation(8)
        m.name = [m.name[i] for i in perm]
        m.position = [m.position[i] for i in perm]
        node.on_joint_state(m)
        if k % 10 == 0:
            node.on_timer()
    assert cap.gait == ['walk+']
    assert node.counts['reordered'] > 300
    assert np.max(circular_distance(cap.phases[-1].data, ph)) < 1e-3


def test_clock_reset_restarts_the_estimate(node):
    """Stamps jump back 500 s and go on from there (a sim-time restart): after a few
    skipped messages the estimate starts afresh and names the new gait."""
    cap = Capture(node)
    feed(node, LEGS4, lambda t: [0, 0.5, 0.5, 0], strides=4, t0=1500.0)
    feed(node, LEGS4, lambda t: [0, 0, 0.5, 0.5], strides=4, t0=1000.0)
    assert node.counts['time_backwards'] == joint_stream.BACKWARDS_RESET - 1
    assert node.counts['time_reset'] == 1
    assert cap.gait == ['trot', 'bound']


def test_bursts_counted_and_handled(node):
    """The whole stream at once (as after a stalled link): counted as bursts, and the
    phases are right because samples are timed by their stamps."""
    cap = Capture(node)
    feed(node, LEGS4, lambda t: [0, 0.5, 0.5, 0], strides=4, every=10**9)
    assert node.counts['burst'] >= 1
    assert cap.gait == ['trot']


def test_analyze_bag_names_as_the_node_does(node):
    """One stream (trot, bound, walk+, 4 s each, and a 3 s gap) through the node's callbacks
    with its timer at 10 Hz of the stamps, and through ``gait_segments.analyze`` (what
    ``cpg analyze-bag`` runs): the same names at the same ticks, since both run
    ``GaitMonitor``."""
    from types import SimpleNamespace
    from cpg_ros.analysis import gait_segments
    clock = [0.0]
    node.wall = lambda: clock[0]
    told = []
    node.pub_gait.publish = lambda m: told.append((clock[0], m.data))
    chain = [[0, 0.5, 0.5, 0], [0, 0, 0.5, 0.5], [0, 0.5, 0.25, 0.75]]
    samples = []
    for k in range(1200):
        t = 500.0 + k / 100 + (3.0 if k >= 800 else 0.0)
        ph = chain[min(k // 400, 2)]
        hips = [0.3 * np.sin(2 * np.pi * (2.0 * (t - 500.0) + p)) for p in ph]
        names = [n for leg in LEGS4 for n in (f'{leg}_hip', f'{leg}_knee')]
        samples.append(SimpleNamespace(names=names,
                                       positions=[v for h in hips for v in (h, -h)],
                                       n_velocity=0, n_effort=0, stamp=t, received=t))
    tl = gait_segments.analyze(samples, rate_hz=10.0)
    next_t, last = None, None
    for smp in samples:
        while next_t is not None and next_t <= smp.stamp:
            clock[0] = next_t
            node.on_timer()
            next_t += 0.1
        clock[0] = smp.stamp
        m = joint_state(smp.stamp, LEGS4, smp.positions[::2], smp.positions[1::2])
        node.on_joint_state(m)
        last = smp.stamp
        next_t = smp.stamp + 0.1 if next_t is None else next_t
    clock[0] = last
    node.on_timer()
    assert [s.name for s in tl.segments] == [n for _, n in told]
    assert [s.start for s in tl.segments] == pytest.approx([t for t, _ in told], abs=1e-9)
    names = [n for _, n in told]
    assert names[0] == 'trot' and 'bound' in names and names[-1] == 'walk+'
    assert 'unknown' in names[names.index('bound'):]         # the gap: stale input


def test_stale_input_becomes_unknown(node):
    """No input for max(2 s, 2 strides) of arrival time: unknown, and the input WARNs."""
    cap = Capture(node)
    clock = [100.0]
    node.wall = lambda: clock[0]
    feed(node, LEGS4, lambda t: [0, 0.5, 0.5, 0], strides=8, freq=10.0, rate=200.0)
    node.on_timer()
    assert cap.gait == ['trot']
    clock[0] += 1.9       # within 2 s: still trot
    node.on_timer()
    assert cap.gait == ['trot']
    clock[0] += 0.2
    node.on_timer()
    assert cap.gait == ['trot', 'unknown']
    st, _ = diag_values(node)
    assert st['input'].level == DiagnosticStatus.WARN


# ---------------------------------------------------------------- through the middleware

def test_topics_end_to_end_with_a_synthetic_publisher():
    """A real publisher at 100 Hz (stride 2.5 Hz, pace) and real subscribers: ~/gait is
    latched (a late subscriber gets it), ~/phases and /diagnostics arrive, and 300 malformed
    messages on the wire do no harm."""
    mon = CpgMonitor(parameter_overrides=[Parameter('input_topic', value='js')])
    src = rclpy.create_node('synthetic_cpg')
    pub = src.create_publisher(JointState, 'js', 10)
    ex = SingleThreadedExecutor()
    ex.add_node(mon)
    ex.add_node(src)
    got = {'phases': [], 'freq': [], 'diag': []}
    src.create_subscription(Float64MultiArray, '/cpg_monitor/phases',
                            lambda m: got['phases'].append(list(m.data)), 10)
    src.create_subscription(Float64, '/cpg_monitor/frequency',
                            lambda m: got['freq'].append(m.data), 10)
    src.create_subscription(DiagnosticArray, '/diagnostics',
                            lambda m: got['diag'].append(m), 10)
    ph = pattern_by_name(2, 'pace').leg_phases
    rng = np.random.default_rng(1)
    start = time.monotonic()
    k = 0
    late = []
    try:
        while time.monotonic() - start < 3.0:
            now = time.monotonic()
            if now - start >= k * 0.01:
                t = 100.0 + k * 0.01
                kind = 'good' if k % 3 else ['length', 'nan', 'garbage'][k % 9 // 3]
                msg = _fuzz_message(rng, t, LEGS4, kind, 2.5, ph)
                pub.publish(msg)
                k += 1
                if k == 200:  # a subscriber that comes late still gets the gait
                    src.create_subscription(String, '/cpg_monitor/gait',
                                            lambda m: late.append(m.data), LATCHED)
            ex.spin_once(timeout_sec=0.002)
    finally:
        ex.shutdown()
        mon.destroy_node()
        src.destroy_node()
    assert late == ['pace']
    assert got['phases'] and np.max(circular_distance(got['phases'][-1], ph)) < 1e-3
    assert got['freq'][-1] == pytest.approx(2.5, rel=1e-3)
    names = {s.name for d in got['diag'] for s in d.status}
    assert {'cpg_monitor: gait', 'cpg_monitor: input'} <= names
    assert mon.counts['length_mismatch'] + mon.counts['non_finite'] > 50


def _env():
    env = dict(os.environ)
    env.setdefault('PYTHONUNBUFFERED', '1')
    return env


def test_console_script_exits_cleanly_on_sigint_and_rejects_bad_values():
    exe = os.path.join(os.path.dirname(sys.executable), 'cpg_monitor')
    bad = subprocess.run([exe, '--ros-args', '-p', 'window_strides:=0.5'],
                         capture_output=True, text=True, timeout=60, env=_env())
    assert bad.returncode == 2
    assert 'window_strides=0.5' in bad.stderr
    proc = subprocess.Popen([exe], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, env=_env())
    try:
        deadline = time.monotonic() + 30
        out = ''
        while 'monitoring' not in out and time.monotonic() < deadline:
            line = proc.stdout.readline()
            if not line:
                break
            out += line
        assert 'monitoring' in out
        proc.send_signal(signal.SIGINT)
        rc = proc.wait(timeout=20)
    finally:
        if proc.poll() is None:
            proc.kill()
    rest = proc.stdout.read()
    assert rc == 0, rest
    assert 'Traceback' not in rest
