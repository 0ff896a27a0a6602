"""cpg_monitor on cpg_node's 1000 Hz stream: CPU, phase accuracy, latency after a switch.

``python bench/monitor.py [--seconds S] [--settle STRIDES] [--quick]``

Processes: cpg_node (4 legs, ``rate_hz`` 1000, one stride per second), cpg_monitor on its
``~/joint_setpoints`` (defaults), and ``_bare_subscriber.py`` on the same topic (a
subscription doing nothing, spun like the monitor, same QoS): side by side, CPU %
of a core from /proc/<pid>/stat over the same window. This process watches
``/cpg_monitor/gait`` and ``/cpg_monitor/phases`` and calls ``/cpg_node/set_gait/<gait>``
through trot, pace, bound, pronk, jump, walk. Per switch: strides from the call until the
monitor names the new pattern; until its phases stay within 0.02 cycle of the pattern
(eq. 12, Table 1); and the largest and median phase error over the last 2 strides of
``--settle`` strides after the call.
"""

import argparse
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchlib  # noqa: E402

from cpg_ros.model.gaits import load_library  # noqa: E402
from cpg_ros.model.symmetry import circular_distance  # noqa: E402

SEQUENCE = ('trot', 'pace', 'bound', 'pronk', 'jump', 'walk')


class Watcher:
    def __init__(self):
        import rclpy
        from rclpy.executors import SingleThreadedExecutor
        from cpg_ros.ros.qos import LATCHED
        from std_msgs.msg import Float64MultiArray, String
        self.node = rclpy.create_node('bench_monitor_watcher')
        self.ex = SingleThreadedExecutor()
        self.ex.add_node(self.node)
        self.gaits, self.phases = [], []
        self.node.create_subscription(String, '/cpg_monitor/gait',
                                      lambda m: self.gaits.append((time.monotonic(), m.data)),
                                      LATCHED)
        self.node.create_subscription(
            Float64MultiArray, '/cpg_monitor/phases',
            lambda m: self.phases.append((time.monotonic(), np.array(m.data))), 10)

    def spin_until(self, cond, timeout):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if cond():
                return True
            self.ex.spin_once(timeout_sec=0.02)
        return cond()

    def spin_for(self, seconds):
        self.spin_until(lambda: False, seconds)

    def gait(self):
        return self.gaits[-1][1] if self.gaits else None

    def call(self, gait):
        from std_srvs.srv import Trigger
        c = self.node.create_client(Trigger, f'/cpg_node/set_gait/{gait}')
        if not c.wait_for_service(timeout_sec=30.0):
            raise RuntimeError(f'no service set_gait/{gait}')
        fut = c.call_async(Trigger.Request())
        t0 = time.monotonic()
        self.spin_until(fut.done, 10.0)
        self.node.destroy_client(c)
        return t0

    def close(self):
        self.ex.remove_node(self.node)
        self.node.destroy_node()
        self.ex.shutdown()


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument('--seconds', type=float, default=10.0, help='CPU window')
    p.add_argument('--settle', type=float, default=6.0, help='strides watched per switch')
    p.add_argument('--quick', action='store_true')
    args = p.parse_args(argv)
    if args.quick:
        args.seconds, args.settle = 4.0, 5.0
    env = benchlib.ros_env()
    os.environ.update({k: env[k] for k in ('ROS_DOMAIN_ID', 'ROS_AUTOMATIC_DISCOVERY_RANGE')})
    import rclpy
    lib = load_library()
    print(f'# monitor: cpg_monitor on cpg_node at 1000 Hz; {benchlib.machine()}', flush=True)
    rclpy.init()
    w = Watcher()
    rows = []
    try:
        with benchlib.Children() as ch:
            node = ch.start([benchlib.bin_path('cpg_node'), '--ros-args', '-p',
                             'rate_hz:=1000.0'], env)
            mon = ch.start([benchlib.bin_path('cpg_monitor')], env)
            bare = ch.start([sys.executable, os.path.join(benchlib.HERE, '_bare_subscriber.py'),
                             '/cpg_node/joint_setpoints'], env)
            if not w.spin_until(lambda: w.gait() == 'walk+', 90.0):
                raise RuntimeError(f'the monitor did not name the walk (last: {w.gait()})')
            w.spin_for(2.0)
            procs = {'cpg_monitor': mon, 'bare subscriber': bare,
                     'cpg_node': node}
            c0 = {k: v.cpu() for k, v in procs.items()}
            t0 = time.monotonic()
            w.spin_for(args.seconds)
            span = time.monotonic() - t0
            cpu = {k: 100.0 * (v.cpu() - c0[k]) / span for k, v in procs.items()}
            for k, v in cpu.items():
                print(f'CPU {k}: {v:.1f} % of a core', flush=True)
            ratio = cpu['cpg_monitor'] / max(cpu['bare subscriber'], 1e-9)
            for gait in SEQUENCE:
                g = lib.get(4, gait)
                want = g.pattern.name
                n_ph = len(w.phases)
                t_call = w.call(gait)
                named = w.spin_until(lambda: w.gait() == want, args.settle)
                t_named = w.gaits[-1][0] if named else float('nan')
                w.spin_until(lambda: False, max(0.0, t_call + args.settle - time.monotonic()))
                ph = [(t, v) for t, v in w.phases[n_ph:] if t >= t_call]
                err = np.array([float(np.max(circular_distance(v, g.pattern.leg_phases)))
                                for _, v in ph])
                ts = np.array([t for t, _ in ph])
                bad = np.nonzero(err > 0.02)[0]
                t_ok = (ts[bad[-1] + 1] if bad.size and bad[-1] + 1 < ts.size
                        else (ts[0] if ts.size and not bad.size else float('nan')))
                tail = err[ts >= t_call + args.settle - 2.0]
                rows.append([gait, want, f'{t_named - t_call:.2f}', f'{t_ok - t_call:.2f}',
                             f'{np.max(tail):.4f}' if tail.size else '-',
                             f'{np.median(tail):.4f}' if tail.size else '-'])
                print(' | '.join(rows[-1]), flush=True)
            for k in procs:
                if not procs[k].alive():
                    raise RuntimeError(f'{k} exited')
    finally:
        w.close()
        rclpy.try_shutdown()
    print()
    print(benchlib.table([[k, f'{v:.1f}'] for k, v in cpu.items()]
                         + [['cpg_monitor / bare subscriber', f'{ratio:.2f}']],
                         ['process (same window)', 'CPU % core']))
    print()
    print(benchlib.table(rows, ['switch to', 'monitor name', 'strides to name',
                                'strides to phases within 0.02', 'max error last 2 strides',
                                'median error']))
    return 0


if __name__ == '__main__':
    sys.exit(main())
