"""Where a tick of the running node goes: thread CPU per tick of each part of the tick.

``python bench/tick_breakdown.py [--rounds R] [--seconds S] [--baseline DIR]
[--per-leg-topics false] [--leg-listeners] [--quick]``

Runs cpg_node (4 legs, 1000 Hz) as a process with a listener on ``~/joint_setpoints`` (and
with ``--leg-listeners`` subscribers on every ``~/legs/<leg>``), its ``_tick`` and the calls
inside it (``Lookahead.sample`` and ``prefetch`` = the batch, ``_refresh``, the publishes;
for code from before the lookahead ``PatternGenerator.advance`` and ``output`` and
``SetpointMap.apply``) wrapped to add up ``time.thread_time()``, as microseconds per tick
(a batch's cost spread over the ticks); at exit the child writes them. ``--baseline DIR``
alternates with cpg_node from another source tree (``git archive <commit> | tar -x -C
DIR``). The wrappers cost a little themselves (two clock reads per wrapped call); "rest" is
the tick minus the parts (clock reads, stamp, message filling).
"""

import argparse
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchlib  # noqa: E402

CHILD = r'''
import atexit, json, os, sys, time
try:
    import cpg_ros.ros.cpg_node as m
except ImportError:   # a baseline tree from before the layers
    import cpg_ros.cpg_node as m
acc = {}
def wrap(obj, name, key):
    f = getattr(obj, name)
    def w(*a, **k):
        c = time.thread_time()
        r = f(*a, **k)
        d = acc.setdefault(key, [0.0, 0]); d[0] += time.thread_time() - c; d[1] += 1
        return r
    setattr(obj, name, w)
conf = m.CpgNode.on_configure
def on_configure(self, state):
    r = conf(self, state)
    ahead = getattr(self, 'lookahead', None)
    if ahead is not None:
        wrap(ahead, 'sample', 'sample')
        wrap(ahead, 'prefetch', 'batch')
        ticker = getattr(self, 'ticker', None)
        wrap(ticker if ticker is not None else self, 'refresh' if ticker else '_refresh',
             'refresh')
    else:  # code from before the lookahead
        wrap(self.generator, 'advance', 'advance')
        wrap(self.generator, 'output', 'output')
        wrap(self.setpoints, 'apply', 'apply')
    outputs = getattr(self, 'outputs', None)
    topics = outputs.topics if outputs is not None else getattr(self, 'topics', None)
    wrap(topics.all if topics else self.setpoint_pub, 'publish', 'publish all-legs')
    for p in (topics.legs if topics else getattr(self, 'leg_pubs', [])):
        wrap(p, 'publish', 'publish per-leg')
    return r
m.CpgNode.on_configure = on_configure
try:        # this tree: the timer calls the node's Ticker.tick; a baseline: CpgNode._tick
    import cpg_ros.scheduling.ticker as tk
    owner, attr = tk.Ticker, 'tick'
except ImportError:
    owner, attr = m.CpgNode, '_tick'
tick = getattr(owner, attr)
def timed(self):
    c = time.thread_time()
    tick(self)
    d = acc.setdefault('tick', [0.0, 0]); d[0] += time.thread_time() - c; d[1] += 1
setattr(owner, attr, timed)
def report():
    n = max(acc.get('tick', [0, 1])[1], 1)
    with open(os.environ['CPG_TICK_OUT'], 'w') as fh:
        json.dump({k: v[0] / n * 1e6 for k, v in acc.items()}, fh)
atexit.register(report)
sys.argv = ['cpg_node'] + sys.argv[1:]
sys.exit(m.main())
'''

PARTS = ('sample', 'batch', 'refresh', 'advance', 'output', 'apply', 'publish all-legs',
         'publish per-leg')


def run(child, args, baseline):
    env = benchlib.ros_env()
    fd, out = tempfile.mkstemp(prefix='cpg_tick_', suffix='.json')
    os.close(fd)
    env['CPG_TICK_OUT'] = out
    cwd = None
    if baseline:
        cwd = env['PYTHONPATH'] = os.path.abspath(baseline)
    try:
        with benchlib.Children() as ch:
            node = ch.start([sys.executable, child, '--ros-args', '-p', 'rate_hz:=1000.0', '-p',
                             f'per_leg_topics:={args.per_leg_topics}'] if not baseline else
                            [sys.executable, child, '--ros-args', '-p', 'rate_hz:=1000.0'],
                            env, cwd=cwd)
            if args.leg_listeners:
                for leg in ('left_hind', 'right_hind', 'left_fore', 'right_fore'):
                    ch.start([sys.executable, os.path.join(benchlib.HERE, '_bare_subscriber.py'),
                              f'/cpg_node/legs/{leg}'], env)
            _, cpu, _ = benchlib.listen(ch, env, '/cpg_node/joint_setpoints', args.seconds,
                                        warmup=1.0, watch=[node])
        with open(out) as fh:
            parts = json.load(fh)
    finally:
        os.unlink(out)
    parts['process CPU %'] = 100.0 * cpu[node.pid]
    return parts


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument('--rounds', type=int, default=3)
    p.add_argument('--seconds', type=float, default=6.0)
    p.add_argument('--baseline', default=None)
    p.add_argument('--per-leg-topics', default='true', choices=('true', 'false'))
    p.add_argument('--leg-listeners', action='store_true',
                   help='subscribers on every ~/legs/<leg> too')
    p.add_argument('--quick', action='store_true')
    args = p.parse_args(argv)
    if args.quick:
        args.rounds, args.seconds = 1, 3.0
    print(f'# tick_breakdown: cpg_node 4 legs at 1000 Hz; {benchlib.machine()}', flush=True)
    fd, child = tempfile.mkstemp(prefix='cpg_tick_child_', suffix='.py')
    with os.fdopen(fd, 'w') as fh:
        fh.write(CHILD)
    names = ['current'] + (['baseline'] if args.baseline else [])
    res = {n: [] for n in names}
    try:
        for r in range(args.rounds):
            for n in names:
                res[n].append(run(child, args, args.baseline if n == 'baseline' else None))
                line = ', '.join(f'{k} {v:.0f}' for k, v in res[n][-1].items())
                print(f'round {r + 1} {n}: {line}', flush=True)
    finally:
        os.unlink(child)
    rows = []
    for n in names:
        med = {k: benchlib.median([x.get(k, 0.0) for x in res[n]])
               for k in ('tick', 'process CPU %') + PARTS}
        rest = med['tick'] - sum(med[k] for k in PARTS)
        rows.append([n] + [f'{med[k]:.0f}' for k in PARTS]
                    + [f'{rest:.0f}', f'{med["tick"]:.0f}', f'{med["process CPU %"]:.1f}'])
    print()
    print(benchlib.table(rows, ['code'] + [f'{k} us' for k in PARTS]
                         + ['rest us', 'tick us', 'process CPU %']))
    return 0


if __name__ == '__main__':
    sys.exit(main())
