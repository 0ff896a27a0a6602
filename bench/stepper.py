"""Does the generated straight-line RK4 (``cpg_ros.model.stepper``) still pay?

``python bench/stepper.py [--legs 4,6,12] [--rounds R] [--seconds S] [--quick]``

For each leg count, with the generated stepper (the default for networks of at most
``PYTHON_MAX`` states) and without it (``cpg_ros.model.network.PYTHON_MAX = 0``: the numpy
RK4 on the matrix form), alternating within each round:

1. in process, no ROS: the node's computation per tick at 1 kHz (``Lookahead`` batches),
   microseconds per tick;
2. as a process: ``cpg_node`` at 1 kHz with a listener on ``~/joint_setpoints``, CPU % of a
   core from /proc/<pid>/stat, and the achieved rate.

Medians over the rounds; the ratio is without / with.
"""

import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchlib  # noqa: E402

NODE = r'''
import sys
import cpg_ros.model.network as network
if sys.argv[1] == 'off':
    network.PYTHON_MAX = 0
from cpg_ros.ros import cpg_node
sys.argv = ['cpg_node'] + sys.argv[2:]
sys.exit(cpg_node.main())
'''


def compute_cost(legs, ticks, stepper):
    import cpg_ros.model.network as network
    from cpg_ros.engine.limit_cycle import for_gait
    from cpg_ros.engine.lookahead import Lookahead
    from cpg_ros.engine.pattern_generator import PatternGenerator
    from cpg_ros.engine.setpoints import SetpointMap
    from cpg_ros.model.gaits import load_library
    saved = network.PYTHON_MAX
    network.PYTHON_MAX = saved if stepper else 0
    try:
        gaits = load_library().gaits(legs)
        name = next(iter(gaits))
        pg = PatternGenerator(gaits, {name: for_gait(gaits[name])}, name)
        la = Lookahead(pg, SetpointMap(legs), 1_000_000)
        now = 0
        for k in range(ticks + 50):
            if k == 50:
                t0 = time.perf_counter()
            now += 1_000_000
            la.sample(now)
            if la.exhausted:
                la.prefetch()
        assert (pg.network._stepper is not None) == stepper
        return (time.perf_counter() - t0) / ticks * 1e6
    finally:
        network.PYTHON_MAX = saved


def node_cpu(legs, stepper, seconds, script):
    env = benchlib.ros_env()
    with benchlib.Children() as ch:
        node = ch.start([sys.executable, script, 'on' if stepper else 'off', '--ros-args',
                         '-p', 'rate_hz:=1000.0', '-p', f'legs:={legs}'], env)
        stats, cpu, _ = benchlib.listen(ch, env, '/cpg_node/joint_setpoints', seconds,
                                        warmup=2.0, watch=[node])
    return 100.0 * cpu[node.pid], stats['stamp']['rate_hz']


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument('--legs', default='4,6,12')
    p.add_argument('--rounds', type=int, default=3)
    p.add_argument('--seconds', type=float, default=8.0)
    p.add_argument('--ticks', type=int, default=20000)
    p.add_argument('--quick', action='store_true')
    args = p.parse_args(argv)
    if args.quick:
        args.rounds, args.seconds, args.ticks = 1, 3.0, 3000
    legs = [int(x) for x in args.legs.split(',')]
    print(benchlib.machine())
    import tempfile
    fd, script = tempfile.mkstemp(prefix='cpg_stepper_', suffix='.py')
    with os.fdopen(fd, 'w') as fh:
        fh.write(NODE)
    res = {}
    try:
        for r in range(args.rounds):
            for n in legs:
                for stepper in (True, False):
                    us = compute_cost(n, args.ticks, stepper)
                    cpu, rate = node_cpu(n, stepper, args.seconds, script)
                    res.setdefault((n, stepper), []).append((us, cpu, rate))
                    print(f'round {r + 1}: {n} legs, stepper {"on" if stepper else "off"}: '
                          f'{us:.1f} us/tick in a loop, node {cpu:.1f} % CPU at {rate:.0f} Hz',
                          flush=True)
    finally:
        os.unlink(script)
    rows = []
    for n in legs:
        on = [benchlib.median([x[i] for x in res[n, True]]) for i in range(3)]
        off = [benchlib.median([x[i] for x in res[n, False]]) for i in range(3)]
        rows.append([n, f'{on[0]:.1f}', f'{off[0]:.1f}', f'{off[0] / on[0]:.2f}',
                     f'{on[1]:.1f}', f'{off[1]:.1f}', f'{off[1] / on[1]:.2f}',
                     f'{on[2]:.0f} / {off[2]:.0f}'])
    print()
    print(benchlib.table(rows, ['legs', 'loop us/tick, generated', 'numpy', 'ratio',
                                'node CPU %, generated', 'numpy', 'ratio',
                                'rate Hz (gen / numpy)']))
    return 0


if __name__ == '__main__':
    sys.exit(main())
