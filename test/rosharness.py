"""In-process ROS test harness: a probe node spun together with the node under test."""

import contextlib
import threading
import time

import numpy as np
import rclpy
from rclpy.executors import SingleThreadedExecutor
from sensor_msgs.msg import JointState
from std_msgs.msg import String

from cpg_ros.model.crossings import upward_crossings
from cpg_ros.ros.qos import LATCHED


class Harness:
    def __init__(self, *nodes):
        self.executor = SingleThreadedExecutor()
        self.probe = rclpy.create_node(f'probe_{id(self)}')
        self.executor.add_node(self.probe)
        for n in nodes:
            self.executor.add_node(n)
        self.nodes = list(nodes)

    def add(self, node):
        self.executor.add_node(node)
        self.nodes.append(node)

    def spin_for(self, seconds):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.executor.spin_once(timeout_sec=0.01)

    def spin_until(self, cond, timeout=10.0):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if cond():
                return True
            self.executor.spin_once(timeout_sec=0.01)
        return cond()

    def collect(self, msg_type, topic, qos=10):
        box = []
        self.probe.create_subscription(msg_type, topic, box.append, qos)
        return box

    def call(self, srv_type, name, request=None, timeout=10.0):
        client = self.probe.create_client(srv_type, name)
        assert self.spin_until(client.service_is_ready, timeout), f'no service {name}'
        future = client.call_async(request or srv_type.Request())
        assert self.spin_until(future.done, timeout), f'no answer from {name}'
        self.probe.destroy_client(client)
        return future.result()

    def close(self):
        for n in self.nodes:
            self.executor.remove_node(n)
            n.destroy_node()
        self.executor.remove_node(self.probe)
        self.probe.destroy_node()
        self.executor.shutdown()


@contextlib.contextmanager
def spinning(*nodes, active=True):
    """``nodes`` spun by one executor in a background thread while the block runs (and
    destroyed after it); with ``active``, first wait until every lifecycle node among
    them has activated itself."""
    ex = SingleThreadedExecutor()
    for n in nodes:
        ex.add_node(n)
    stop = threading.Event()

    def spin():
        while not stop.is_set():
            ex.spin_once(timeout_sec=0.01)
    th = threading.Thread(target=spin, daemon=True)
    th.start()
    try:
        if active:
            lifecycle = [n for n in nodes if hasattr(n, 'trigger_configure')]
            end = time.monotonic() + 60.0
            while not all(n.active for n in lifecycle) and time.monotonic() < end:
                time.sleep(0.02)
            assert all(n.active for n in lifecycle), 'a node did not activate'
            while not all(all_cycles(n) for n in lifecycle) and time.monotonic() < end:
                time.sleep(0.02)      # and every limit cycle computed behind the first
        yield
    finally:
        stop.set()
        th.join(5)
        ex.shutdown()
        for n in nodes:
            n.destroy_node()


def all_cycles(node):
    """Every limit cycle of a cpg_node has arrived (those behind the first included)."""
    gaits = getattr(node, 'gaits', None)
    return gaits is None or gaits.supply.done


def started(node):
    """A Harness spinning ``node`` (a cpg_node), once it has activated itself and every
    limit cycle has arrived."""
    h = Harness(node)
    assert h.spin_until(lambda: node.active, 60.0), 'the node did not activate'
    assert h.spin_until(lambda: all_cycles(node), 120.0), 'limit cycles missing'
    return h


def joint_series(msgs, suffix='_hip'):
    """Stamps (s) and, per joint ending in ``suffix``, positions: (t, (legs, samples))."""
    names = list(msgs[0].name)
    idx = [i for i, n in enumerate(names) if n.endswith(suffix)]
    t = np.array([m.header.stamp.sec + 1e-9 * m.header.stamp.nanosec for m in msgs])
    pos = np.array([[m.position[i] for i in idx] for m in msgs]).T
    return t, pos


def measured_leg_phases(t, pos, offset=0.0):
    """Phases of every leg relative to leg 1 (Table 4 convention) and the stride period.

    The period is the median interval between leg 1's upward crossings; each leg's phase is
    that of its first harmonic, fitted by least squares over the whole strides between leg
    1's first and last crossing, so that late or bunched ticks (irregular sample times) do
    not bias it. All legs share one waveform, so harmonic phases differ by the gait's."""
    cross = upward_crossings(t, pos[0], offset)
    period = float(np.median(np.diff(cross)))
    keep = (t >= cross[0]) & (t <= cross[-1])
    w = 2.0 * np.pi * t[keep] / period
    basis = np.column_stack([np.ones(w.size), np.cos(w), np.sin(w)])
    coef, *_ = np.linalg.lstsq(basis, pos[:, keep].T, rcond=None)
    theta = np.arctan2(coef[2], coef[1])  # x ~ a + r cos(w t - theta)
    return np.mod((theta[0] - theta) / (2.0 * np.pi), 1.0), period


__all__ = ['Harness', 'JointState', 'String', 'LATCHED', 'joint_series',
           'measured_leg_phases', 'spinning', 'started']
