"""What runs in the node between two ticks around gait switches: the wall time of every
executor callback and of the calls inside them, and the gaps between ticks.

``python bench/switch_trace.py [--gaits trot,pace,walk,bound,stand,walk] [--rate-calls N]
[--baseline DIR] [--top K]``

cpg_node (4 legs, 1000 Hz) runs as a process through a wrapper that times (``perf_counter``)
its tick (``Ticker.tick``), its gait service callbacks and the calls they make (parameter
callbacks, ``set_parameters``, the switch, ``~/gait``'s publish, the log calls of the
deferred queue, ``Lookahead._fill``) and the garbage collector's runs, and writes them
at exit; a subscriber listens on ``~/joint_setpoints``. This process makes the calls:
``--gaits`` one after another, 0.5 s apart, starting 2 s after the node is up (the first is
the node's first switch), or with ``--rate-calls N`` N calls a second for 4 s (walk and trot
alternately). Printed: for every interval between two tick starts longer than 2 ms, what
ran in it; per timed call its count, median, p99 and longest; and the ``--top`` longest.
Wall time includes any time the process was not running (other processes on the machine),
so a long tick with nothing long inside it is the machine's, not the node's.
``--baseline DIR`` runs cpg_node from another source tree instead (the names that do not
exist there are skipped).
"""

import argparse
import json
import os
import sys
import tempfile
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchlib  # noqa: E402
import service  # noqa: E402

CHILD = r'''
import atexit, gc, json, os, sys, time
try:
    import cpg_ros.ros.cpg_node as m
except ImportError:
    import cpg_ros.cpg_node as m
ev, pc = [], time.perf_counter
def wrap(obj, name, key=None):
    f = getattr(obj, name, None)
    if f is None:
        return
    def w(*a, **k):
        t = pc(); r = f(*a, **k); ev.append((key or name, t, pc())); return r
    setattr(obj, name, w)
for n in ('_tick', '_on_set_parameters', '_after_set_parameters', '_apply_gait', '_switch',
          '_sync_gait', '_publish_gait', '_rewind', '_publish_diagnostics', '_poll',
          '_refresh'):
    wrap(m.CpgNode, n)        # the names of this tree's node, or a baseline's
try:
    import cpg_ros.scheduling.ticker as tk, cpg_ros.scheduling.gait_control as gcm
    import cpg_ros.ros.gait_interface as gi
    wrap(tk.Ticker, 'tick', '_tick')
    wrap(gcm.GaitController, 'request', '_switch')
    wrap(gi.GaitInterface, 'changed', '_sync_gait')
    wrap(gi.GaitInterface, 'publish', '_publish_gait')
except ImportError:
    pass
try:
    import cpg_ros.scheduling.deferred as d
    wrap(d.Deferred, 'run_one', 'deferred item')
except ImportError:
    pass
from rclpy.node import Node
wrap(Node, 'set_parameters')
from rclpy.impl.rcutils_logger import RcutilsLogger
wrap(RcutilsLogger, 'info', 'log line')
for mod in ('cpg_ros.scheduling.lookahead', 'cpg_ros.lookahead'):
    try:
        wrap(__import__(mod, fromlist=['Lookahead']).Lookahead, '_fill', 'batch (_fill)')
        break
    except ImportError:
        pass
import cpg_ros.rhythm.pattern_generator as pg
wrap(pg.PatternGenerator, 'switch', 'generator.switch')
try:
    import cpg_ros.ros.gait_interface as gi
    owner, attr = gi.GaitInterface, 'service'
except ImportError:
    owner, attr = m.CpgNode, '_gait_service'
gs = getattr(owner, attr)
def gait_service(self, name):
    cb = gs(self, name)
    def w(req, resp):
        t = pc(); r = cb(req, resp); ev.append(('service callback', t, pc())); return r
    return w
setattr(owner, attr, gait_service)
gcs = []
gc.callbacks.append(lambda phase, info: gcs.append((phase, info['generation'], pc())))
def report():
    with open(os.environ['CPG_TRACE_OUT'], 'w') as fh:
        json.dump({'ev': ev, 'gc': gcs}, fh)
atexit.register(report)
sys.argv = ['cpg_node'] + sys.argv[1:]
sys.exit(m.main())
'''


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument('--gaits', default='trot,pace,walk,bound,stand,walk')
    p.add_argument('--rate-calls', type=float, default=0.0)
    p.add_argument('--baseline', default=None)
    p.add_argument('--top', type=int, default=12)
    args = p.parse_args(argv)
    env = benchlib.ros_env()
    os.environ.update({k: env[k] for k in ('ROS_DOMAIN_ID', 'ROS_AUTOMATIC_DISCOVERY_RANGE')})
    root = os.path.abspath(args.baseline) if args.baseline else benchlib.ROOT
    env['PYTHONPATH'] = root
    cache = tempfile.mkdtemp(prefix='cpg_trace_cache_')
    env['CPG_ROS_CACHE_DIR'] = cache
    fd, out = tempfile.mkstemp(prefix='cpg_trace_', suffix='.json')
    os.close(fd)
    fd, child = tempfile.mkstemp(prefix='cpg_trace_child_', suffix='.py')
    with os.fdopen(fd, 'w') as fh:
        fh.write(CHILD)
    env['CPG_TRACE_OUT'] = out
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from std_srvs.srv import Trigger
    print(f'# switch_trace: {root}; {benchlib.machine()}', flush=True)
    rclpy.init()
    cl = rclpy.create_node('bench_switch_trace')
    ex = SingleThreadedExecutor()
    ex.add_node(cl)
    try:
        with benchlib.Children() as ch:
            ch.start([sys.executable, child, '--ros-args', '-p', 'rate_hz:=1000.0'], env,
                     cwd=root)
            ch.start([sys.executable, os.path.join(benchlib.HERE, '_bare_subscriber.py'),
                      '/cpg_node/joint_setpoints'], env)
            names = args.gaits.split(',')
            clients = {g: cl.create_client(Trigger, f'/cpg_node/set_gait/{g}')
                       for g in set(names) | {'walk', 'trot'}}
            for c in clients.values():
                if not c.wait_for_service(timeout_sec=60.0):
                    raise RuntimeError('no set_gait service')
            time.sleep(2.0 if args.baseline else 4.0)   # (current: its cycles arrive)
            if args.rate_calls:
                rtts, answers, stop = [], service.Answers(), threading.Event()
                th = threading.Thread(target=service.caller,
                                      args=(cl, ex, args.rate_calls, stop, rtts, answers))
                th.start()
                time.sleep(4.0)
                stop.set()
                th.join()
                print(f'{len(answers)} calls')
            else:
                for g in names:
                    fut = clients[g].call_async(Trigger.Request())
                    while not fut.done():
                        ex.spin_once(timeout_sec=0.1)
                    print(f'set_gait/{g}: {fut.result().message}', flush=True)
                    time.sleep(0.5)
        with open(out) as fh:
            data = json.load(fh)
    finally:
        for path in (out, child):
            os.unlink(path)
        import shutil
        shutil.rmtree(cache, ignore_errors=True)
        ex.remove_node(cl)
        cl.destroy_node()
        ex.shutdown()
        rclpy.try_shutdown()
    ev = data['ev']
    ticks = [e for e in ev if e[0] == '_tick']
    others = [e for e in ev if e[0] != '_tick']
    calls = [e for e in ev if e[0] in ('service callback',)]
    t_from = (calls[0][1] - 0.5) if calls else ticks[0][1]
    ticks = [t for t in ticks if t[1] >= t_from]
    gaps = [(a, b) for a, b in zip(ticks, ticks[1:]) if b[1] - a[1] > 0.002]
    print(f'\n{len(ticks)} ticks from 0.5 s before the first call, {len(gaps)} intervals '
          f'between tick starts longer than 2 ms:')
    for a, b in gaps:
        inside = [f'{o[0]} {1e3 * (o[2] - o[1]):.2f}' for o in others if a[1] <= o[1] <= b[1]]
        gcs = [g[1] for g in data['gc'] if a[1] <= g[2] <= b[1] and g[0] == 'start']
        print(f'  {1e3 * (b[1] - a[1]):6.2f} ms (tick {1e3 * (a[2] - a[1]):.2f} ms): '
              + ', '.join(inside) + (f'; gc generations {gcs}' if gcs else ''))
    import numpy as np
    print('\nper timed call, from 0.5 s before the first call (ms): count, median, p99, max')
    names = sorted({e[0] for e in ev})
    for name in names:
        d = np.array([(e[2] - e[1]) * 1e3 for e in ev if e[0] == name and e[1] >= t_from])
        if d.size:
            print(f'  {name:<22} {d.size:6d} {np.median(d):7.3f} {np.percentile(d, 99):7.3f} '
                  f'{d.max():7.3f}')
    print(f'\nthe {args.top} longest timed calls (ms):')
    for d, name in sorted(((e[2] - e[1]) * 1e3, e[0]) for e in ev
                          if e[1] >= t_from)[-args.top:][::-1]:
        print(f'  {d:7.2f} {name}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
