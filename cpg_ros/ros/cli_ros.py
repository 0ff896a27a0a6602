"""The ``cpg`` subcommands that talk to running nodes over ROS 2: ``set-gait`` and ``watch``.

Imported only when one of them runs, so the offline subcommands work without rclpy.
"""

import math
import os
import sys
import time

import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from std_msgs.msg import Float64, Float64MultiArray, String
from std_srvs.srv import Trigger

from cpg_ros.errors import CpgError
from cpg_ros.model.legs import short_name
from cpg_ros.ros.qos import LATCHED


class RosError(CpgError):
    """Becomes a one-line error of the ``cpg`` command."""


def resolve(name, namespace=None):
    """The full name of a node given as ``--node``: an absolute name (``/robot1/cpg_node``)
    as it is, a relative one (``cpg_node``) under ``namespace`` (``--ns``; by default the
    environment's ``ROS_NAMESPACE``, else the root), as ROS resolves relative names."""
    if namespace is None:
        namespace = os.environ.get('ROS_NAMESPACE', '')
    name = name.rstrip('/')
    if name.startswith('/'):
        return name
    ns = namespace.strip('/')
    return f'/{ns}/{name}' if ns else f'/{name}'


class _Session:
    def __init__(self, prefix):
        self.own_context = not rclpy.ok()
        if self.own_context:
            rclpy.init(args=['--ros-args', '--disable-rosout-logs'])
        self.node = rclpy.create_node(f'{prefix}_{os.getpid()}')
        self.executor = SingleThreadedExecutor()
        self.executor.add_node(self.node)

    def spin_for(self, seconds):
        end = time.monotonic() + seconds
        while True:
            left = end - time.monotonic()
            if left <= 0:
                return
            self.executor.spin_once(timeout_sec=min(left, 0.05))

    def close(self):
        self.executor.shutdown()
        self.node.destroy_node()
        if self.own_context:
            rclpy.try_shutdown()


def set_gait(gait, node='cpg_node', timeout=5.0, out=None, namespace=None):
    """Call ``<node>/set_gait/<gait>`` (``node`` resolved by ``resolve``); returns
    (success, message)."""
    node = resolve(node, namespace)
    srv = f'{node}/set_gait/{gait}'
    s = _Session('cpg_set_gait')
    try:
        client = s.node.create_client(Trigger, srv)
        deadline = time.monotonic() + timeout
        while not client.service_is_ready() and time.monotonic() < deadline:
            s.spin_for(0.05)
        if not client.service_is_ready():
            raise RosError(_why_not_ready(s.node, node, gait, srv, timeout))
        fut = client.call_async(Trigger.Request())
        while not fut.done() and time.monotonic() < deadline + timeout:
            s.executor.spin_once(timeout_sec=0.05)
        if not fut.done():
            raise RosError(f'{srv} did not answer within {timeout:g} s')
        res = fut.result()
        print(res.message, file=out or sys.stdout)
        return bool(res.success), res.message
    finally:
        s.close()


def _why_not_ready(me, node, gait, srv, timeout):
    """A one-line reason: no such node, no such gait (with the list), or not ready."""
    prefix = f'{node}/set_gait/'
    have = sorted(n[len(prefix):] for n, _ in me.get_service_names_and_types()
                  if n.startswith(prefix) and me.count_services(n) > 0)
    if gait in have:
        return f'{srv} exists but did not answer within {timeout:g} s'
    if have:
        return f'{node} has no gait {gait!r} (available: {", ".join(have)})'
    ns, _, name = node.rpartition('/')
    if (name, ns or '/') in set(me.get_node_names_and_namespaces()):
        return f'{node} offers no {prefix}<gait> services'
    return f'no service {srv} within {timeout:g} s: is {node} running?'


class Watch:
    """Latest values of a node's and a monitor's topics, and a one-line summary."""

    def __init__(self, session, node='cpg_node', monitor='cpg_monitor', namespace=None):
        self.node_gait = None
        self.gait = None
        self.phases = None
        self.freq = None
        self.legs = []
        self.detail = ''
        self.node_rate = None
        self.n_phases = 0
        n = session.node
        node, monitor = resolve(node, namespace), resolve(monitor, namespace)
        self.monitor = monitor
        self.node = node
        n.create_subscription(String, f'{node}/gait', self._node_gait, LATCHED)
        n.create_subscription(String, f'{monitor}/gait', self._gait, LATCHED)
        n.create_subscription(Float64MultiArray, f'{monitor}/phases', self._phases, 10)
        n.create_subscription(Float64, f'{monitor}/frequency', self._freq, 10)
        n.create_subscription(DiagnosticArray, '/diagnostics', self._diag, 10)

    def _node_gait(self, m):
        self.node_gait = m.data

    def _gait(self, m):
        self.gait = m.data

    def _phases(self, m):
        self.phases = list(m.data)
        self.n_phases += 1

    def _freq(self, m):
        self.freq = m.data

    def _diag(self, m):
        mon = self.monitor.rsplit('/', 1)[-1]
        node = self.node.rsplit('/', 1)[-1]
        for st in m.status:
            vals = {kv.key: kv.value for kv in st.values}
            if st.name.startswith(f'{node}: ') and 'achieved_rate_hz' in vals:
                self.node_rate = vals['achieved_rate_hz']
            elif st.name == f'{mon}: input' and vals.get('legs'):
                self.legs = vals['legs'].split(', ')
            elif st.name == f'{mon}: gait':
                self.detail = st.message

    def line(self, fresh=True):
        node = self.node_gait or '-'
        if self.node_rate is not None:
            node += f' at {self.node_rate} Hz'
        parts = [f'node: {node}', f'monitor: {self.gait or "-"}']
        if self.freq is not None and math.isfinite(self.freq) and fresh:
            parts.append(f'{self.freq:.3f} Hz')
        if self.phases and fresh:
            names = self.legs if len(self.legs) == len(self.phases) else [
                str(i + 1) for i in range(len(self.phases))]
            parts.append('phases ' + ' '.join(f'{short_name(nm)} {p:.3f}'
                                              for nm, p in zip(names, self.phases)))
        if self.gait == 'unknown' and self.detail:
            parts.append(f'({self.detail})')
        return '  '.join(parts)


def watch(node='cpg_node', monitor='cpg_monitor', interval=1.0, count=0, out=None,
          namespace=None):
    """Print a line every ``interval`` s: the node's gait, the monitor's gait, frequency
    and phases. ``count`` lines (0 = until interrupted)."""
    s = _Session('cpg_watch')
    try:
        w = Watch(s, node, monitor, namespace)
        start = time.monotonic()
        printed = 0
        last_n = 0
        while count <= 0 or printed < count:
            s.spin_for(interval)
            fresh = w.n_phases != last_n
            last_n = w.n_phases
            print(f'{time.monotonic() - start:6.1f} s  {w.line(fresh)}', file=out or sys.stdout,
                  flush=True)
            printed += 1
        return 0
    except (KeyboardInterrupt, ExternalShutdownException):
        return 0
    finally:
        s.close()
