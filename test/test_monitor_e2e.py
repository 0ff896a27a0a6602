"""cpg_monitor on cpg_node's real output, in one process (rclpy, real time).

One run drives cpg_node through the six Table 5 gaits (and the stand) with its
~/set_gait/<gait> services, at 5 strides/s to keep the test short, while cpg_monitor watches
~/joint_setpoints. Expectations (issue 4): each gait named as its Table 1 pattern, every
phase within 0.005 cycle of Table 1 in the steady gait, and the new name on ~/gait within 2
strides of the setpoints reaching the new pattern (every leg within 0.02 cycle of Table 1,
measured here independently from the recorded setpoints' mid-level crossings).
"""

import time

import numpy as np
import pytest
import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray, String
from std_srvs.srv import Trigger

from cpg_ros.model.gaits import load_library
from cpg_ros.model.crossings import upward_crossings
from cpg_ros.model.symmetry import circular_distance

from cpg_ros.ros import cpg_node

FREQ = 5.0          # strides per second (cpg_node's stride_frequency_hz)
DWELL = 2.4         # seconds in each gait: 12 strides (the jump settles in about 3)
SEQUENCE = ['pronk', 'pace', 'bound', 'trot', 'jump', 'walk', 'stand', 'trot']
LEGS = ['left_hind', 'right_hind', 'left_fore', 'right_fore']


@pytest.fixture(scope='module')
def run():
    return drive(SEQUENCE)


def drive(sequence):
    """cpg_node (in its default walk, then) switched through ``sequence`` with its
    services, DWELL seconds each, cpg_monitor watching: what was recorded."""
    rclpy.init()
    lib = load_library()
    node = cpg_node.CpgNode(parameter_overrides=[
        Parameter('stride_frequency_hz', value=FREQ)])
    from cpg_ros.ros.cpg_monitor import CpgMonitor
    mon = CpgMonitor()
    probe = rclpy.create_node('e2e_probe')
    ex = SingleThreadedExecutor()
    for n in (node, mon, probe):
        ex.add_node(n)
    rec = {'setpoints': [], 'phases': [], 'named': [], 'node_gait': [], 'switch': []}

    def on_sp(m):
        t = m.header.stamp.sec + 1e-9 * m.header.stamp.nanosec
        pos = dict(zip(m.name, m.position))
        rec['setpoints'].append([t] + [pos[f'{leg}_hip'] for leg in LEGS])

    probe.create_subscription(JointState, '/cpg_node/joint_setpoints', on_sp, 1000)
    probe.create_subscription(
        Float64MultiArray, '/cpg_monitor/phases',
        lambda m: rec['phases'].append((mon.tracker.last_t, list(m.data))), 100)
    probe.create_subscription(String, '/cpg_node/gait',
                              lambda m: rec['node_gait'].append(m.data), 10)
    publish = mon.pub_gait.publish

    def named(m):
        rec['named'].append((mon.tracker.last_t if mon.tracker else 0.0, m.data))
        publish(m)

    mon.pub_gait.publish = named
    clients = {g: probe.create_client(Trigger, f'/cpg_node/set_gait/{g}')
               for g in set(sequence)}

    def spin(seconds):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            ex.spin_once(timeout_sec=0.005)

    def now_stamp():
        return node.get_clock().now().nanoseconds * 1e-9

    try:
        end = time.monotonic() + 60
        while not node.active and time.monotonic() < end:   # autostart, once spun
            ex.spin_once(timeout_sec=0.01)
        assert node.active
        spin(DWELL)  # the default walk
        for g in sequence:
            cl = clients[g]
            deadline = time.monotonic() + 5
            while not cl.service_is_ready() and time.monotonic() < deadline:
                spin(0.02)
            fut = cl.call_async(Trigger.Request())
            while not fut.done() and time.monotonic() < deadline:
                ex.spin_once(timeout_sec=0.005)
            assert fut.done() and fut.result().success, g
            rec['switch'].append((now_stamp(), g))
            spin(DWELL)
    finally:
        ex.shutdown()
        for n in (node, mon, probe):
            n.destroy_node()
        rclpy.try_shutdown()
    rec['setpoints'] = np.array(rec['setpoints'])
    rec['lib'] = lib
    return rec


def expected(lib, gait):
    """Table 1 pattern of a Table 5 gait (its name and leg phases), or stand."""
    if gait == 'stand':
        return 'stand', None
    pat = lib.get(4, gait).pattern
    return pat.name, pat.leg_phases


def segments(run):
    out = [(run['setpoints'][0, 0], 'walk')] + run['switch']
    ends = [s for s, _ in run['switch']] + [run['setpoints'][-1, 0]]
    return [(t0, t1, g) for (t0, g), t1 in zip(out, ends)]


def cycle_phases(sp, t0, t1):
    """Per cycle of leg 1, from mid-level (0 rad) crossings of the recorded setpoints:
    (time of the leg-1 crossing, leg phases), x_j(t) = x_1(t + phi_j)."""
    sel = (sp[:, 0] >= t0) & (sp[:, 0] < t1)
    t, x = sp[sel, 0], sp[sel, 1:]
    ref = upward_crossings(t, x[:, 0], 0.0)
    out = []
    for i in range(1, ref.size):
        period = ref[i] - ref[i - 1]
        ph = [0.0]
        for j in range(1, x.shape[1]):
            cr = upward_crossings(t, x[:, j], 0.0)
            before = cr[cr <= ref[i]]
            if before.size == 0:
                break
            ph.append(((ref[i] - before[-1]) / period) % 1.0)
        if len(ph) == x.shape[1]:
            out.append((ref[i], np.array(ph)))
    return out


def test_each_table_5_gait_named_and_phases_within_0_005(run):
    lib = run['lib']
    for t0, t1, gait in segments(run):
        name, phases = expected(lib, gait)
        names = [n for t, n in run['named'] if t0 <= t < t1]
        assert names and names[-1] == name, (gait, names)
        if phases is None:
            continue
        steady = [p for t, p in run['phases'] if t1 - 1.0 / FREQ <= t < t1]
        assert steady, gait
        err = max(float(np.max(circular_distance(p, phases))) for p in steady)
        print(f'{gait:>6} -> {name:<6} largest phase error in the last stride {err:.5f}')
        assert err < 0.005, (gait, err)
    assert run['node_gait'][-len(SEQUENCE):] == SEQUENCE


def test_named_within_two_strides_of_reaching_the_pattern(run):
    lib = run['lib']
    sp = run['setpoints']
    for t0, t1, gait in segments(run)[1:]:
        name, phases = expected(lib, gait)
        first = next((t for t, n in run['named'] if t0 <= t < t1 and n == name), None)
        assert first is not None, gait
        if phases is None:  # stand: no phases to reach
            print(f'{gait:>6}: named {(first - t0) * FREQ:.2f} strides after the switch')
            continue
        cyc = cycle_phases(sp, t0, t1)
        ok = [float(np.max(circular_distance(p, phases))) <= 0.02 for _, p in cyc]
        # reached: the first cycle from which every later cycle is within 0.02
        k = len(ok)
        while k > 0 and ok[k - 1]:
            k -= 1
        assert k < len(ok), (gait, 'setpoints never reached the pattern')
        reached = cyc[k][0]
        lag = (first - reached) * FREQ
        print(f'{gait:>6}: setpoints within 0.02 after {(reached - t0) * FREQ:.2f} strides, '
              f'named {lag:+.2f} strides after that')
        assert lag <= 2.0, (gait, lag)
