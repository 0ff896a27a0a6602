"""cpg_node against the middleware floor, side by side in one run.

``python bench/node_vs_bare.py [--rounds R] [--seconds S] [--rate HZ] [--variants V,..]
[--baseline DIR] [--quick]``

Each round runs every variant once, in turn (alternating, so that the machine's load hits
them alike): the publisher as its own process, and ``_listener.py`` as another process
subscribed to its ``joint_setpoints``. CPU = utime + stime of the publisher process from
/proc/<pid>/stat over the listener's measuring window, in % of one core. Rate and period
jitter (|interval - median interval|) come from the header stamps the listener receives
(``recv`` = from its receive times). Figures are medians over the rounds; the ratio is the
median of the per-round ratios to ``bare``. ``--baseline DIR`` adds ``node_baseline``:
cpg_node from another source tree (e.g. ``git archive <commit> | tar -x -C DIR``), run as
``python -m cpg_ros.ros.cpg_node`` (or the old layout's module) with ``PYTHONPATH=DIR``,
for before/after figures.
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchlib  # noqa: E402
from bare_publisher import leg_names  # noqa: E402

VARIANTS = {
    'node_baseline': (lambda a: [sys.executable, '-m', benchlib.node_module(a.baseline),
                                 '--ros-args', '-p', f'rate_hz:={a.rate}', '-p',
                                 f'legs:={a.legs}'],
                      '/cpg_node/joint_setpoints', 'cpg_node from --baseline DIR, defaults'),
    # name: (argv builder, topic, what)
    'node': (lambda a: [benchlib.bin_path('cpg_node'), '--ros-args', '-p',
                        f'rate_hz:={a.rate}', '-p', f'legs:={a.legs}'],
             '/cpg_node/joint_setpoints', 'cpg_node, defaults (1 + legs messages a tick)'),
    'node_no_leg_topics': (
        lambda a: [benchlib.bin_path('cpg_node'), '--ros-args', '-p', f'rate_hz:={a.rate}',
                   '-p', f'legs:={a.legs}', '-p', 'per_leg_topics:=false'],
        '/cpg_node/joint_setpoints', 'cpg_node with per_leg_topics:=false (1 message)'),
    'bare': (lambda a: [sys.executable, os.path.join(benchlib.HERE, 'bare_publisher.py'),
                        '--rate', str(a.rate), '--legs', str(a.legs)],
             '/bare/joint_setpoints', 'bare publisher, EventsExecutor (1 message)'),
    'bare_per_leg': (lambda a: [sys.executable,
                                os.path.join(benchlib.HERE, 'bare_publisher.py'), '--rate',
                                str(a.rate), '--legs', str(a.legs), '--per-leg'],
                     '/bare/joint_setpoints', 'bare publisher, EventsExecutor, 1 + legs '
                     'messages'),
    'bare_compute': (lambda a: [sys.executable,
                                os.path.join(benchlib.HERE, 'bare_publisher.py'), '--rate',
                                str(a.rate), '--legs', str(a.legs), '--compute'],
                     '/bare/joint_setpoints', 'bare publisher + the node\'s computation '
                     '(Lookahead, as cpg_node) in its tick'),
    'bare_compute_per_tick': (
        lambda a: [sys.executable, os.path.join(benchlib.HERE, 'bare_publisher.py'), '--rate',
                   str(a.rate), '--legs', str(a.legs), '--compute', '--per-tick'],
        '/bare/joint_setpoints', 'bare publisher + the computation before the lookahead '
        '(one advance and output per tick)'),
    'bare_40_ops': (lambda a: [sys.executable,
                               os.path.join(benchlib.HERE, 'bare_publisher.py'), '--rate',
                               str(a.rate), '--legs', str(a.legs), '--ops', '40'],
                    '/bare/joint_setpoints', 'bare publisher + 40 numpy calls on 16 doubles '
                    'a tick (about what the computation makes)'),
    'node_leg_listeners': (
        lambda a: [benchlib.bin_path('cpg_node'), '--ros-args', '-p', f'rate_hz:={a.rate}',
                   '-p', f'legs:={a.legs}'],
        '/cpg_node/joint_setpoints', 'cpg_node, defaults, with a subscriber on every '
        '~/legs/<leg> too (1 + legs messages a tick)',
        lambda a: [f'/cpg_node/legs/{leg}' for leg in leg_names(a.legs)]),
    'bare_per_leg_listeners': (
        lambda a: [sys.executable, os.path.join(benchlib.HERE, 'bare_publisher.py'), '--rate',
                   str(a.rate), '--legs', str(a.legs), '--per-leg'],
        '/bare/joint_setpoints', 'bare publisher of 1 + legs messages, with a subscriber on '
        'every leg topic too',
        lambda a: [f'/bare/legs/{leg}' for leg in leg_names(a.legs)]),
    'bare_single': (lambda a: [sys.executable, os.path.join(benchlib.HERE,
                                                            'bare_publisher.py'),
                               '--rate', str(a.rate), '--legs', str(a.legs), '--executor',
                               'single'],
                    '/bare/joint_setpoints', 'bare publisher, SingleThreadedExecutor.spin()'),
}


def run_one(name, args):
    build, topic, _, *extra = VARIANTS[name]
    env = benchlib.ros_env()
    cwd = None
    if name == 'node_baseline':  # python -m puts the working directory first on sys.path
        cwd = env['PYTHONPATH'] = os.path.abspath(args.baseline)
    with benchlib.Children() as ch:
        pub = ch.start(build(args), env, cwd=cwd)
        for t in (extra[0](args) if extra else []):  # more subscribers, not measured
            ch.start([sys.executable, os.path.join(benchlib.HERE, '_bare_subscriber.py'), t],
                     env)
        res, cpu, span = benchlib.listen(ch, env, topic, args.seconds, warmup=args.warmup,
                                         watch=[pub])
        if not pub.alive():
            raise RuntimeError(f'{name} exited')
    return {'cpu': 100.0 * cpu[pub.pid], 'stamp': res['stamp'], 'recv': res['recv']}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument('--rounds', type=int, default=5)
    p.add_argument('--seconds', type=float, default=10.0, help='measuring window per run')
    p.add_argument('--warmup', type=float, default=2.0)
    p.add_argument('--rate', type=float, default=1000.0)
    p.add_argument('--legs', type=int, default=4)
    p.add_argument('--variants', default='node,node_no_leg_topics,bare,bare_per_leg,'
                   'bare_single', help='comma-separated, of: ' + ', '.join(VARIANTS))
    p.add_argument('--baseline', default=None, help='source tree for node_baseline')
    p.add_argument('--quick', action='store_true', help='2 rounds of 4 s')
    args = p.parse_args(argv)
    if args.quick:
        args.rounds, args.seconds, args.warmup = 2, 4.0, 1.0
    names = [v for v in args.variants.split(',') if v]
    if args.baseline:
        names = ['node_baseline'] + [v for v in names if v != 'node_baseline']
    elif 'node_baseline' in names:
        p.error('node_baseline needs --baseline DIR')
    for v in names:
        if v not in VARIANTS:
            p.error(f'unknown variant {v!r}')
    print(f'# node_vs_bare: {args.legs} legs at {args.rate:g} Hz, {args.rounds} rounds of '
          f'{args.seconds:g} s; {benchlib.machine()}', flush=True)
    results = {v: [] for v in names}
    for r in range(args.rounds):
        for v in names:
            res = run_one(v, args)
            results[v].append(res)
            print(f'round {r + 1} {v:<20} cpu {res["cpu"]:5.1f} %  rate '
                  f'{res["stamp"]["rate_hz"]:7.1f} Hz  jitter p50/p99/max '
                  f'{res["stamp"]["p50_us"]:6.1f} / {res["stamp"]["p99_us"]:7.1f} / '
                  f'{res["stamp"]["max_us"]:8.1f} us', flush=True)
    rows = []
    med = benchlib.median
    for v in names:
        rs = results[v]
        ratio = '-'
        if 'bare' in results and v != 'bare':
            ratio = f'{med([a["cpu"] / b["cpu"] for a, b in zip(rs, results["bare"])]):.2f}'
        rows.append([v, f'{med([x["cpu"] for x in rs]):.1f}', ratio,
                     f'{med([x["stamp"]["rate_hz"] for x in rs]):.1f}',
                     ' / '.join(f'{med([x["stamp"][k] for x in rs]):.0f}'
                                for k in ('p50_us', 'p99_us', 'max_us')),
                     ' / '.join(f'{med([x["recv"][k] for x in rs]):.0f}'
                                for k in ('p50_us', 'p99_us', 'max_us')),
                     VARIANTS[v][2]])
    print()
    print(benchlib.table(rows, ['variant', 'CPU % core', 'CPU / bare', 'rate Hz',
                                'stamp jitter p50/p99/max us', 'recv jitter p50/p99/max us',
                                'what']))
    return 0


if __name__ == '__main__':
    sys.exit(main())
