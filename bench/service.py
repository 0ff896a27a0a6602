"""Round trip of ``~/set_gait/<gait>`` while cpg_node publishes at 1000 Hz, and the
publishing rate under 100 calls a second.

``python bench/service.py [--rounds R] [--seconds S] [--baseline DIR] [--quick]``

cpg_node (4 legs, ``rate_hz`` 1000) runs as a process; ``_listener.py`` (another process)
measures the rate of ``~/joint_setpoints`` from the header stamps and the jitter from its
receive times (the stamps are the samples' grid times, see
``cpg_ros/scheduling/lookahead.py``); this process is the client (``std_srvs/Trigger``, an
rclpy SingleThreadedExecutor spun until each answer). Each round has three windows, in
turn: no calls; calls at 10/s; calls at 100/s. Every call switches gait (walk and trot
alternately), so the node is steering most of the time at 100/s. Round trip =
``call_async`` to the answer in this process. CPU of the node from /proc/<pid>/stat over
each window.
"""

import argparse
import os
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchlib  # noqa: E402


def caller(node, executor, rate, stop, rtts, answers):
    from std_srvs.srv import Trigger
    clients = {g: node.create_client(Trigger, f'/cpg_node/set_gait/{g}')
               for g in ('walk', 'trot')}
    for c in clients.values():
        if not c.wait_for_service(timeout_sec=30.0):
            raise RuntimeError('no set_gait service')
    period = 1.0 / rate
    nxt = answers.start = time.monotonic()
    k = 0
    while not stop.is_set():
        gait = ('trot', 'walk')[k % 2]
        t0 = time.perf_counter()
        fut = clients[gait].call_async(Trigger.Request())
        while not fut.done():
            executor.spin_once(timeout_sec=0.5)
        rtts.append(time.perf_counter() - t0)
        answers.append(bool(fut.result().success))
        k += 1
        nxt += period
        delay = nxt - time.monotonic()
        if delay > 0:
            time.sleep(delay)
        else:
            nxt = time.monotonic()
    answers.end = time.monotonic()
    for c in clients.values():
        node.destroy_client(c)


class Answers(list):
    start = end = 0.0


def window(ch, env, node_proc, client, executor, rate, seconds):
    """One measuring window; calls at ``rate`` per second (0: none) around it."""
    rtts, answers, stop = [], Answers(), threading.Event()
    out = {}

    def listen():
        out['res'] = benchlib.listen(ch, env, '/cpg_node/joint_setpoints', seconds,
                                     warmup=0.5, watch=[node_proc])
    th = threading.Thread(target=listen)
    th.start()
    if rate > 0:
        cth = threading.Thread(target=caller, args=(client, executor, rate, stop, rtts,
                                                    answers))
        cth.start()
    th.join()
    if rate > 0:
        stop.set()
        cth.join()
    res, cpu, span = out['res']
    return {'rate': res['stamp']['rate_hz'], 'p99': res['recv']['p99_us'],
            'max': res['recv']['max_us'], 'cpu': 100.0 * cpu[node_proc.pid],
            'rtts': rtts, 'ok': sum(answers), 'calls': len(answers),
            'call_span': answers.end - answers.start}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument('--rounds', type=int, default=3)
    p.add_argument('--seconds', type=float, default=8.0)
    p.add_argument('--baseline', default=None, help='also cpg_node from this source tree '
                   '(git archive <commit> | tar -x -C DIR), in turn')
    p.add_argument('--quick', action='store_true')
    args = p.parse_args(argv)
    if args.quick:
        args.rounds, args.seconds = 1, 4.0
    env = benchlib.ros_env()
    os.environ.update({k: env[k] for k in ('ROS_DOMAIN_ID', 'ROS_AUTOMATIC_DISCOVERY_RANGE')})
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    print(f'# service: set_gait while publishing at 1000 Hz; {benchlib.machine()}',
          flush=True)
    rclpy.init()
    client = rclpy.create_node('bench_service_client')
    executor = SingleThreadedExecutor()
    executor.add_node(client)
    codes = ['current'] + (['baseline'] if args.baseline else [])
    results = {(c, rate): [] for c in codes for rate in (0, 10, 100)}
    try:
        for r in range(args.rounds):
            for code in codes:
                cenv, cwd, argv = dict(env), None, [benchlib.bin_path('cpg_node')]
                if code == 'baseline':   # python -m puts the working directory first
                    cwd = cenv['PYTHONPATH'] = os.path.abspath(args.baseline)
                    argv = [sys.executable, '-m', benchlib.node_module(args.baseline)]
                with benchlib.Children() as ch:
                    node = ch.start(argv + ['--ros-args', '-p', 'rate_hz:=1000.0'], cenv,
                                    cwd=cwd)
                    for rate in (0, 10, 100):
                        w = window(ch, env, node, client, executor, rate, args.seconds)
                        results[(code, rate)].append(w)
                        rt = (benchlib.percentiles(w['rtts']) if w['rtts']
                              else [float('nan')] * 2)
                        print(f'round {r + 1} {code} calls/s {rate:>3}: rate '
                              f'{w["rate"]:7.1f} Hz, recv jitter p99 {w["p99"]:6.0f} us, '
                              f'node CPU {w["cpu"]:5.1f} %, {w["calls"]} calls ({w["ok"]} '
                              f'ok), round trip p50/p99 {rt[0] * 1e3:.2f} / '
                              f'{rt[1] * 1e3:.2f} ms', flush=True)
                    if not node.alive():
                        raise RuntimeError('cpg_node exited')
    finally:
        executor.remove_node(client)
        client.destroy_node()
        executor.shutdown()
        rclpy.try_shutdown()
    rows = []
    med = benchlib.median
    for (code, rate), ws in results.items():
        rtts = [x for w in ws for x in w['rtts']]
        rt = benchlib.percentiles(rtts) if rtts else None
        achieved = sum(w['calls'] for w in ws) / max(sum(w['call_span'] for w in ws), 1e-9)
        rows.append([code, rate, f'{achieved:.1f}' if rate else '-',
                     f'{rt[0] * 1e3:.2f} / {rt[1] * 1e3:.2f}' if rt else '-',
                     f'{med([w["rate"] for w in ws]):.1f}', f'{med([w["p99"] for w in ws]):.0f}',
                     f'{med([w["cpu"] for w in ws]):.1f}'])
    print()
    print(benchlib.table(rows, ['code', 'calls/s asked', 'calls/s made', 'round trip p50 / p99 ms',
                                'publishing rate Hz', 'recv jitter p99 us',
                                'node CPU % core']))
    return 0


if __name__ == '__main__':
    sys.exit(main())
