"""Shared pieces of the benchmarks: an isolated ROS environment, child processes measured
from /proc, the listener process, statistics.

Every benchmark starts its processes through ``Child`` and stops them itself (SIGINT, then
SIGKILL after a grace period), by process id. ROS traffic stays on loopback in a random
domain away from the test suite's (tests use 1..100).
"""

import json
import os
import random
import signal
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
TICK = os.sysconf('SC_CLK_TCK')


def ros_env(domain=None):
    env = dict(os.environ)
    env['ROS_DOMAIN_ID'] = str(domain if domain is not None
                               else random.SystemRandom().randint(120, 215))
    env['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    env.pop('ROS_STATIC_PEERS', None)
    env['PYTHONUNBUFFERED'] = '1'
    return env


def isolate():
    """Put this process itself in a random loopback-only domain (before rclpy.init)."""
    os.environ.update({k: v for k, v in ros_env().items()
                       if k in ('ROS_DOMAIN_ID', 'ROS_AUTOMATIC_DISCOVERY_RANGE')})


def cpu_seconds(pid):
    """utime + stime of a process (all its threads), seconds, from /proc/<pid>/stat."""
    with open(f'/proc/{pid}/stat') as fh:
        fields = fh.read().rsplit(')', 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / TICK


def node_module(tree=None):
    """The module to run as cpg_node with ``python -m``: from this tree, or from a baseline
    source tree of either layout (``cpg_ros/ros/cpg_node.py`` since the layers, else
    ``cpg_ros/cpg_node.py``)."""
    root = tree or ROOT
    if os.path.exists(os.path.join(root, 'cpg_ros', 'ros', 'cpg_node.py')):
        return 'cpg_ros.ros.cpg_node'
    return 'cpg_ros.cpg_node'


def bin_path(name):
    """A console script of the venv this interpreter runs in."""
    path = os.path.join(os.path.dirname(sys.executable), name)
    if not os.path.exists(path):
        raise SystemExit(f'bench: no {name} next to {sys.executable} (install the package)')
    return path


class Child:
    """A child process in its own session; ``stop()`` ends it (and only it)."""

    def __init__(self, argv, env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                 cwd=None):
        self.argv = argv
        self.proc = subprocess.Popen(argv, env=env, stdout=stdout, stderr=stderr,
                                     stdin=subprocess.DEVNULL, start_new_session=True,
                                     text=True, cwd=cwd)
        self.pid = self.proc.pid

    def cpu(self):
        return cpu_seconds(self.pid)

    def alive(self):
        return self.proc.poll() is None

    def stop(self, grace=5.0):
        if self.proc.poll() is None:
            try:
                os.kill(self.pid, signal.SIGINT)
                self.proc.wait(grace)
            except subprocess.TimeoutExpired:
                os.kill(self.pid, signal.SIGKILL)
                self.proc.wait()
            except ProcessLookupError:
                pass
        return self.proc.returncode


class Children:
    """Context manager: every child started through it is stopped on exit."""

    def __init__(self):
        self.children = []

    def start(self, argv, env, **kw):
        c = Child(argv, env, **kw)
        self.children.append(c)
        return c

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        for c in reversed(self.children):
            c.stop()
        self.children = []


def listen(children, env, topic, seconds, warmup=1.0, timeout=60.0, watch=()):
    """Run ``_listener.py`` on ``topic``; returns (its stats dict, {pid: cpu seconds of each
    process in ``watch`` over the listener's measuring window}, window seconds)."""
    lst = children.start([sys.executable, os.path.join(HERE, '_listener.py'), topic,
                          str(seconds), str(warmup), str(timeout)], env,
                         stdout=subprocess.PIPE)
    cpu0 = cpu1 = None
    t0 = t1 = None
    result = None
    for line in lst.proc.stdout:
        if line.startswith('START'):
            t0 = time.monotonic()
            cpu0 = {c.pid: c.cpu() for c in watch}
        elif line.startswith('STOP'):
            t1 = time.monotonic()
            cpu1 = {c.pid: c.cpu() for c in watch}
        elif line.startswith('{'):
            result = json.loads(line)
            break
    lst.stop()
    if result is None or result.get('error'):
        raise RuntimeError(f'listener on {topic}: {result and result.get("error")}')
    span = t1 - t0
    return result, {pid: (cpu1[pid] - cpu0[pid]) / span for pid in cpu0}, span


def jitter_stats(times, period):
    """p50 / p99 / max of |interval - period| in microseconds, and the achieved rate."""
    times = np.asarray(times, dtype=float)
    if times.size < 3:
        return {'rate_hz': 0.0, 'p50_us': float('nan'), 'p99_us': float('nan'),
                'max_us': float('nan')}
    d = np.abs(np.diff(times) - period) * 1e6
    return {'rate_hz': float((times.size - 1) / (times[-1] - times[0])),
            'p50_us': float(np.percentile(d, 50)), 'p99_us': float(np.percentile(d, 99)),
            'max_us': float(np.max(d))}


def percentiles(values, qs=(50, 99)):
    values = np.asarray(values, dtype=float)
    return [float(np.percentile(values, q)) for q in qs]


def median(values):
    return float(np.median(np.asarray(values, dtype=float)))


def table(rows, header):
    """Rows of strings as a GitHub markdown table."""
    out = ['| ' + ' | '.join(header) + ' |', '|' + '---|' * len(header)]
    out += ['| ' + ' | '.join(str(c) for c in r) + ' |' for r in rows]
    return '\n'.join(out)


def machine():
    model = '?'
    try:
        with open('/proc/cpuinfo') as fh:
            for line in fh:
                if line.startswith('model name'):
                    model = line.split(':', 1)[1].strip()
                    break
    except OSError:
        pass
    load = os.getloadavg()
    return (f'{os.cpu_count()} cores ({model}), Python {sys.version.split()[0]}, '
            f'load average {load[0]:.2f} at start, {time.strftime("%Y-%m-%d %H:%M")}')
