"""Gait-switch matrix: strides to land in the target pattern, and the largest step.

``python bench/switching.py [--legs 4] [--rate 200] [--quick]``

For every ordered pair (A, B) of the library's gaits for ``legs`` legs (30 pairs for the six
quadruped gaits of Table 5), ``switch_metrics.run_switch``: the pattern generator runs 2
strides of A at ``rate`` ticks per second, switches to B, runs 8 strides. *Strides to land*:
from the switch to the first crossing of leg 1 after which every leg stays within 0.02 cycle
of B's pattern (eq. 12) at each crossing. *Step ratio*: the largest sample-to-sample change
of any hip or knee signal after the switch over the largest one in steady B (1 = no bigger
than B's own fastest motion). Offline (no ROS, no clock): deterministic.
"""

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchlib  # noqa: E402

from cpg_ros.model.gaits import load_library  # noqa: E402
from cpg_ros.rhythm.limit_cycle import for_gait  # noqa: E402
from cpg_ros.rhythm.pattern_generator import PatternGenerator  # noqa: E402
from cpg_ros.analysis.switch_metrics import run_switch  # noqa: E402


def matrix(legs, rate, after, names=None):
    lib = load_library()
    gaits = lib.gaits(legs)
    cycles = {n: for_gait(g) for n, g in gaits.items()}
    names = names or list(cycles)
    land, ratio = {}, {}
    for a in names:
        for b in names:
            if a == b:
                continue
            pg = PatternGenerator(gaits, cycles, a)
            tr = run_switch(pg, b, gaits[b].pattern.leg_phases, rate_hz=rate, before=2.0,
                            after=after)
            land[a, b] = tr.strides_to_land
            ratio[a, b] = tr.max_step / tr.steady_step if tr.steady_step > 0 else np.inf
    return names, land, ratio


def render(names, values, fmt):
    rows = [[f'**{a}**'] + ['-' if a == b else fmt(values[a, b]) for b in names]
            for a in names]
    return benchlib.table(rows, ['from \\ to'] + names)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument('--legs', type=int, default=None,
                   help='one leg count (default: 4, and 6 if the library has 6-leg gaits)')
    p.add_argument('--rate', type=float, default=200.0)
    p.add_argument('--after', type=float, default=8.0, help='strides after the switch')
    p.add_argument('--quick', action='store_true', help='pronk, trot, walk only')
    args = p.parse_args(argv)
    lib = load_library()
    counts = [args.legs] if args.legs else [n for n in (4, 6) if n in lib.leg_counts()]
    print(f'# switching: {args.rate:g} ticks/s; {benchlib.machine()}')
    for legs in counts:
        names = None
        if args.quick:
            names = [n for n in ('pronk', 'trot', 'walk', 'tripod', 'metachronal')
                     if n in lib.gaits(legs)][:3] or None
        names, land, ratio = matrix(legs, args.rate, args.after, names)
        finite = [v for v in land.values() if np.isfinite(v)]
        print(f'\n## {legs} legs: strides to land (inf: not within {args.after:g})\n')
        print(render(names, land, lambda v: f'{v:.2f}' if np.isfinite(v) else 'inf'))
        print(f'\n## {legs} legs: largest step after the switch / largest steady step\n')
        print(render(names, ratio, lambda v: f'{v:.2f}'))
        print(f'\n{len(land)} pairs; landed {len(finite)}; strides to land median '
              f'{np.median(finite):.2f}, max {max(finite):.2f}; step ratio median '
              f'{np.median(list(ratio.values())):.2f}, max {max(ratio.values()):.2f}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
