"""Ticks lost to gait switches: the stamps a listener receives while cpg_node (4 legs, 1 kHz)
switches through every ordered pair of the six quadruped gaits, and under 100 calls/s.

``python bench/switch_ticks.py [--rounds R] [--interval S] [--seconds S] [--baseline DIR]
[--nice N] [--quick]``

Each round, for the current tree and (``--baseline DIR``) another source tree in turn:
cpg_node as a process at ``rate_hz`` 1000 (defaults otherwise), ``_recorder.py`` (another
process) recording the receive time and stamp of every message on ``~/joint_setpoints``,
this process the client (``std_srvs/Trigger``, as ``service.py``). Three windows, in turn:

1. *circuit*, right after the node has started and its services are up (the first switch is
   the node's first): the 30 switches of an Euler circuit through every ordered pair of
   pronk, pace, bound, trot, jump, walk (from walk), then walk -> stand -> walk, one call
   every ``--interval`` s (0.5), then 2 s;
2. *100/s*: ``--seconds`` (8) of calls at 100/s, walk and trot alternately (``service.py``);
3. *quiet*: ``--seconds`` without calls (the machine's own noise, for reference).

The stamps are the samples' times on a grid of one period (a late tick sends the sample of
its time), so a lost tick is a missing stamp. Per window: *on time* = messages / grid slots
between the first and the last stamp; *gaps > 2*: stamp intervals longer than 2 periods
(2.5 or more); the longest stamp interval, in periods; *recv gaps > 2*: receive intervals
longer than 2.5 ms (what a 1 kHz controller sees, the middleware included); for the
circuit, the longest interval within 0.1 s after the first call; the rate = messages per
second of stamps; the gaps are also counted by where they fall: within 50 ms after a call
(the switch's doing) or not. The node runs with ``CPG_ROS_CACHE_DIR`` pointed at a fresh
directory that one start of the node has filled first (a warm cache: every gait ready at
configure). ``--nice N`` starts both nodes under ``nice -n N`` (N < 0 needs the privilege):
on a machine shared with other work, the other processes then preempt the node less, and
what is left is more the code's own.
"""

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchlib  # noqa: E402
import service  # noqa: E402

QUAD = ('pronk', 'pace', 'bound', 'trot', 'jump', 'walk')
PERIOD = 1e-3


def euler_circuit(nodes, start):
    """Every ordered pair of distinct ``nodes`` once, as a walk from ``start`` back to it
    (Hierholzer on the complete digraph; deterministic)."""
    out = {a: [b for b in nodes if b != a] for a in nodes}
    stack, path = [start], []
    while stack:
        v = stack[-1]
        if out[v]:
            stack.append(out[v].pop(0))
        else:
            path.append(stack.pop())
    return path[::-1]


def circuit():
    seq = euler_circuit(QUAD, 'walk')[1:]       # 30 switches, from walk back to walk
    return seq + ['stand', 'walk']


def stamp_stats(rows, t0, t1, calls=()):
    """The figures of one window: rows (receive time, stamp) received in [t0, t1];
    ``calls``: the times of the service calls in it."""
    sel = rows[(rows[:, 0] >= t0) & (rows[:, 0] <= t1)]
    if len(sel) < 3:
        return None
    order = np.argsort(sel[:, 1])
    st, rv = sel[order, 1], sel[order, 0]
    steps = np.diff(st) / PERIOD
    slots = int(round((st[-1] - st[0]) / PERIOD)) + 1
    recv = np.diff(sel[:, 0])
    near = None
    if calls is not None:
        calls, near = np.sort(np.asarray(calls, dtype=float)), 0
        for i in np.flatnonzero(steps >= 2.5):    # received after the gap: near a call?
            k = np.searchsorted(calls, rv[i + 1]) - 1
            near += bool(k >= 0 and rv[i + 1] - calls[k] < 0.05)
    return {'on_time': 100.0 * len(st) / slots, 'gaps': int(np.sum(steps >= 2.5)),
            'near_calls': near,
            'max_gap': float(np.max(steps)), 'recv_gaps': int(np.sum(recv > 2.5 * PERIOD)),
            'max_recv_ms': float(np.max(recv) * 1e3),
            'rate': (len(st) - 1) / (st[-1] - st[0])}


class Client:
    def __init__(self):
        import rclpy
        from rclpy.executors import SingleThreadedExecutor
        rclpy.init()
        self.node = rclpy.create_node('bench_switch_client')
        self.executor = SingleThreadedExecutor()
        self.executor.add_node(self.node)

    def call(self, cl):
        from std_srvs.srv import Trigger
        fut = cl.call_async(Trigger.Request())
        while not fut.done():
            self.executor.spin_once(timeout_sec=0.5)
        return fut.result()

    def close(self):
        import rclpy
        self.executor.remove_node(self.node)
        self.node.destroy_node()
        self.executor.shutdown()
        rclpy.try_shutdown()


NICE = [0]


def start_node(ch, env, code, baseline):
    argv = [sys.executable, '-m', benchlib.node_module(baseline if code == 'baseline'
                                                       else None),
            '--ros-args', '-p', 'rate_hz:=1000.0']
    if NICE[0]:
        argv = ['nice', '-n', str(NICE[0])] + argv
    cenv, cwd = dict(env), None
    if code == 'baseline':   # python -m puts the working directory first
        cwd = cenv['PYTHONPATH'] = os.path.abspath(baseline)
    else:
        cenv['PYTHONPATH'] = benchlib.ROOT
        cwd = benchlib.ROOT
    return ch.start(argv, cenv, cwd=cwd)


def one_run(client, env, code, args):
    from std_srvs.srv import Trigger
    fd, out = tempfile.mkstemp(prefix='cpg_rec_', suffix='.npy')
    os.close(fd)
    res = {}
    try:
        with benchlib.Children() as ch:
            rec = ch.start([sys.executable, os.path.join(benchlib.HERE, '_recorder.py'),
                            '/cpg_node/joint_setpoints', out], env, stdout=subprocess.PIPE)
            assert rec.proc.stdout.readline().startswith('READY')
            node = start_node(ch, env, code, args.baseline)
            clients = {g: client.node.create_client(Trigger, f'/cpg_node/set_gait/{g}')
                       for g in QUAD + ('stand',)}
            for c in clients.values():
                if not c.wait_for_service(timeout_sec=60.0):
                    raise RuntimeError('no set_gait service')
            first = rec.proc.stdout.readline()       # FIRST: the node publishes
            assert first.startswith('FIRST'), first
            time.sleep(args.settle)
            windows = {}
            t0 = time.monotonic()
            waits, first_call, called = 0, None, []
            for g in circuit():
                tc = time.monotonic()
                called.append(tc)
                first_call = first_call or tc
                ans = client.call(clients[g])
                if not ans.success:
                    raise RuntimeError(f'set_gait/{g}: {ans.message}')
                waits += 'waiting' in ans.message
                time.sleep(max(0.0, tc + args.interval - time.monotonic()))
            time.sleep(2.0)
            windows['circuit'] = (t0, time.monotonic())
            rtts, answers, stop = [], service.Answers(), threading.Event()
            th = threading.Thread(target=service.caller,
                                  args=(client.node, client.executor, 100.0, stop, rtts,
                                        answers))
            t1 = time.monotonic()
            th.start()
            time.sleep(args.seconds)
            stop.set()
            th.join()
            windows['100/s'] = (t1 + 0.2, time.monotonic())
            res['calls'] = len(answers) / max(answers.end - answers.start, 1e-9)
            t2 = time.monotonic()
            time.sleep(args.seconds)
            windows['quiet'] = (t2, time.monotonic())
            for c in clients.values():
                client.node.destroy_client(c)
            if not node.alive():
                raise RuntimeError('cpg_node exited')
            rec.stop(grace=10.0)
        rows = np.load(out)
    finally:
        os.unlink(out)
    for name, (a, b) in windows.items():
        res[name] = stamp_stats(rows, a, b, called if name == 'circuit' else None)
    res['first_switch'] = stamp_stats(rows, first_call, first_call + 0.1)['max_gap']
    res['waits'] = waits
    return res


def fill_cache(env, count=6, timeout=300.0):
    """Start the current node once and wait until its ``count`` limit cycles are cached."""
    cache = env['CPG_ROS_CACHE_DIR']
    with benchlib.Children() as ch:
        node = start_node(ch, env, 'current', None)
        end = time.monotonic() + timeout
        while len([f for f in os.listdir(cache) if f.endswith('.npz')]) < count:
            if time.monotonic() > end or not node.alive():
                raise RuntimeError('the cache was not filled')
            time.sleep(0.2)


def fmt(w):
    near = f' ({w["near_calls"]} within 50 ms after a call)' if w['near_calls'] is not None \
        else ''
    return (f'on time {w["on_time"]:7.3f} %, gaps > 2: {w["gaps"]:3d}{near}, longest '
            f'{w["max_gap"]:4.0f} periods, recv gaps > 2.5 ms: {w["recv_gaps"]:3d} (longest '
            f'{w["max_recv_ms"]:5.1f} ms), rate {w["rate"]:6.1f} Hz')


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument('--rounds', type=int, default=3)
    p.add_argument('--interval', type=float, default=0.5)
    p.add_argument('--seconds', type=float, default=8.0)
    p.add_argument('--settle', type=float, default=1.0, help='seconds between the first '
                   'setpoint and the first switch')
    p.add_argument('--baseline', default=None)
    p.add_argument('--nice', type=int, default=0)
    p.add_argument('--quick', action='store_true')
    args = p.parse_args(argv)
    NICE[0] = args.nice
    if args.quick:
        args.rounds, args.seconds = 1, 3.0
    env = benchlib.ros_env()
    os.environ.update({k: env[k] for k in ('ROS_DOMAIN_ID', 'ROS_AUTOMATIC_DISCOVERY_RANGE')})
    cache = tempfile.mkdtemp(prefix='cpg_cache_')
    env['CPG_ROS_CACHE_DIR'] = cache
    print(f'# switch_ticks: cpg_node 4 legs at 1000 Hz, nice {args.nice}, circuit '
          f'{" ".join(circuit())}; {benchlib.machine()}', flush=True)
    fill_cache(env)
    client = Client()
    codes = ['current'] + (['baseline'] if args.baseline else [])
    results = {c: [] for c in codes}
    try:
        for r in range(args.rounds):
            for code in codes:
                res = one_run(client, env, code, args)
                results[code].append(res)
                for name in ('circuit', '100/s', 'quiet'):
                    print(f'round {r + 1} {code:<8} {name:<7}: {fmt(res[name])}', flush=True)
                print(f'round {r + 1} {code:<8} first switch: longest {res["first_switch"]:.0f} '
                      f'periods; answers saying waiting: {res["waits"]}; calls/s made '
                      f'{res["calls"]:.1f}', flush=True)
    finally:
        client.close()
        shutil.rmtree(cache, ignore_errors=True)
    med = benchlib.median
    rows = []
    for code in codes:
        rs = results[code]
        for name in ('circuit', '100/s', 'quiet'):
            ws = [x[name] for x in rs]
            rows.append([code, name, f'{med([w["on_time"] for w in ws]):.3f}',
                         f'{med([w["gaps"] for w in ws]):.0f}' + (
                             f' ({med([w["near_calls"] for w in ws]):.0f})'
                             if name == 'circuit' else ''),
                         f'{max(w["max_gap"] for w in ws):.0f}',
                         f'{med([w["recv_gaps"] for w in ws]):.0f}',
                         f'{max(w["max_recv_ms"] for w in ws):.1f}',
                         f'{med([w["rate"] for w in ws]):.1f}',
                         f'{max(x["first_switch"] for x in rs):.0f}' if name == 'circuit'
                         else '-'])
    print()
    print(benchlib.table(rows, ['code', 'window', 'ticks on time % (median)',
                                'stamp gaps > 2 periods (median; of them within 50 ms after '
                                'a call)', 'longest gap periods (max)',
                                'recv gaps > 2.5 ms (median)', 'longest recv ms (max)',
                                'rate Hz (median)', 'first switch longest (max)']))
    return 0


if __name__ == '__main__':
    sys.exit(main())
