"""How long a gait's limit cycle takes: ``limit_cycle.compute`` (Newton's method on the
return map for small networks) beside the settling alone (``limit_cycle.settle``, scipy's
DOP853 until the returns agree, what every cycle took before), in one run, and how far the
two orbits are apart.

``python bench/limit_cycles.py [--legs 4,6,20]``

Per gait of the library: seconds of each (one run each, in turn), the period difference and
the largest difference of the tabulated states. The Table 4 secondary gaits are left out:
they have no eigenvector seed to settle from (their cycles start from the state ``cpg
design`` stored).
"""

import argparse
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchlib  # noqa: E402

sys.path.insert(0, benchlib.ROOT)    # this tree's cpg_ros


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument('--legs', default='4,6,20')
    args = p.parse_args(argv)
    from cpg_ros.rhythm import limit_cycle as lc
    from cpg_ros.model.gaits import load_library
    from cpg_ros.model.stability import eigenvector_seed
    from cpg_ros.model.symmetry import SecondaryPattern
    print(f'# limit_cycles; {benchlib.machine()}', flush=True)
    lib = load_library()
    rows = []
    for legs in (int(x) for x in args.legs.split(',')):
        for name, gait in lib.gaits(legs).items():
            if isinstance(gait.pattern, SecondaryPattern):
                continue
            net = gait.network()
            z0 = eigenvector_seed(net, gait.pattern, lc.SEED_AMPLITUDE)
            t = time.perf_counter()
            fast = lc.compute(net, gait.pattern)
            t_fast = time.perf_counter() - t
            t = time.perf_counter()
            slow = lc.settle(net, z0)
            t_slow = time.perf_counter() - t
            how = 'Newton' if net.size <= lc.NEWTON_MAX else 'settling'
            rows.append([legs, name, how, f'{t_fast:.3f}', f'{t_slow:.3f}',
                         f'{t_slow / t_fast:.1f}', f'{fast.period - slow.period:+.1e}',
                         f'{np.max(np.abs(fast.states - slow.states)):.1e}'])
            print(' '.join(map(str, rows[-1])), flush=True)
    print()
    print(benchlib.table(rows, ['legs', 'gait', 'compute', 'compute s', 'settling s',
                                'ratio', 'period difference', 'largest state difference']))
    return 0


if __name__ == '__main__':
    sys.exit(main())
