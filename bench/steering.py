"""Cost of the engine while it steers a switch, in a loop: ``advance`` over 1 ms and
``output``, at one stride per second (a new switch whenever one ends).

``python bench/steering.py [--calls N] [--rounds R] [--baseline DIR]``

``--baseline DIR`` runs the same measurement on cpg_ros from another source tree (``git
archive <commit> | tar -x -C DIR``), in its own process, taking turns with this tree.
"""

import argparse
import os
import subprocess
import sys

CHILD = r'''
import sys, time
try:
    from cpg_ros.model.gaits import load_library
    from cpg_ros.rhythm.limit_cycle import for_gait
    from cpg_ros.rhythm.pattern_generator import PatternGenerator
except ImportError:   # a baseline tree from before the layers
    from cpg_ros.gaits import load_library
    from cpg_ros.limit_cycle import for_gait
    from cpg_ros.pattern_generator import PatternGenerator
g = load_library().gaits(4)
gen = PatternGenerator(g, {n: for_gait(g[n]) for n in ('walk', 'trot')}, 'walk')
gen.switch('trot')
n = int(sys.argv[1])
def timed(f):
    t = time.perf_counter()
    for _ in range(n):
        f()
        if not gen.switching:
            gen.switch('walk' if gen.gait == 'trot' else 'trot')
    return (time.perf_counter() - t) / n * 1e6
print(timed(lambda: gen.advance(0.001)), timed(gen.output))
'''


def measure(calls, tree):
    env = dict(os.environ)
    if tree:
        env['PYTHONPATH'] = os.path.abspath(tree)
    out = subprocess.run([sys.executable, '-c', CHILD, str(calls)], env=env, check=True,
                         capture_output=True, text=True, cwd=tree or None).stdout
    return [float(x) for x in out.split()]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument('--calls', type=int, default=2000)
    p.add_argument('--rounds', type=int, default=3)
    p.add_argument('--baseline', default=None)
    args = p.parse_args(argv)
    trees = [('current', None)] + ([('baseline', args.baseline)] if args.baseline else [])
    res = {name: [] for name, _ in trees}
    for r in range(args.rounds):
        for name, tree in trees:
            res[name].append(measure(args.calls, tree))
            a, o = res[name][-1]
            print(f'round {r + 1} {name}: advance {a:.0f} us, output {o:.0f} us', flush=True)
    print()
    print('| code | advance us (median) | output us (median) |')
    print('|---|---|---|')
    for name, rs in res.items():
        med = sorted(rs)[len(rs) // 2]
        print(f'| {name} | {med[0]:.0f} | {sorted(x[1] for x in rs)[len(rs) // 2]:.0f} |')
    return 0


if __name__ == '__main__':
    sys.exit(main())
