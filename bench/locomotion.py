"""Locomotion bench: the CPG's joint targets moving a simulated robot (MuJoCo, offline).

``python bench/locomotion.py [--robot unitree_go2] [--quick] [--switches] [--seconds S]
[--json FILE]``

Every run: ``cpg_ros.sim.world.simulate`` (the robot generated from its profile, standing
on flat ground, a plain joint PD at kp 100 N m/rad, kd 2 N m s/rad, torque-clipped, 2 ms
physics; the CPG's leg phases through the profile's gait shaping and IK to joint targets).
Tables:

1. gaits: robot x gait x stride frequency (10 s from a standing start): speed (m/s along
   the initial heading), body lengths a stride, sideways speed, heading drift (deg, end /
   largest), largest roll and pitch (deg, after the warm-up), measured duty factor (foot
   contacts; mean over legs, and hind | fore), fell (base below the profile's fall height
   or tilt beyond 60 deg: the time), ``acc``: base above 0.16 m and tilt within 40 deg all
   along, and the acceptance figure where there is one (PASS / MISS);
2. commands: a left turn (wz 0.5 rad/s: yaw rate), walking backward (vx -0.2 m/s);
3. the sequence trot -> walk -> pace -> trot -> walk -> trot, 4 s each;
4. with ``--switches``: all ordered switches between the library's gaits (4 s of A, then
   4 s of B) at 1.5 strides/s: fell, largest tilt, speed (BL/stride) before / after, heading
   drift;
5. the cost of one batch of 25 samples (``Locomotion.run``), and its parts.

``--quick``: 5 s runs, the acceptance rows only, no switch matrix; a few minutes less.
Runs one simulation at a time (one core).
"""

import argparse
import itertools
import json
import math
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from cpg_ros.engine import batching  # noqa: E402
from cpg_ros.engine.locomotion import Locomotion  # noqa: E402
from cpg_ros.engine.robot_profile import load_profile  # noqa: E402
from cpg_ros.model.gaits import load_library  # noqa: E402
from cpg_ros.sim.world import simulate  # noqa: E402

# (gait, stride frequency, least BL/stride for acceptance or None)
ACCEPT = [('trot', 1.5, 0.4), ('trot', 2.0, 0.4), ('walk', 1.0, 0.25), ('walk', 1.5, 0.25),
          ('pace', 2.0, 0.25)]
EXTRA = [('pace', 1.5, None), ('bound', 1.5, None), ('bound', 2.0, None),
         ('pronk', 1.5, None), ('pronk', 2.0, None), ('jump', 1.5, None),
         ('jump', 2.0, None)]
QUICK_EXTRA = [('bound', 1.5, None), ('pronk', 1.5, None), ('jump', 1.5, None)]
SEQUENCE = ['trot', 'walk', 'pace', 'trot', 'walk', 'trot']
HEADING_LIMIT = 10.0


def _f(v, fmt='.3f'):
    return 'nan' if v is None or (isinstance(v, float) and math.isnan(v)) else format(v, fmt)


def _fell(r):
    return f"at {r['fell_at']:.2f}s" if r['fell'] else 'no'


def gait_row(profile, gait, f, seconds, least):
    r = simulate(profile, gait, f, seconds)
    duty = list(r['duty'].values())
    hind, fore = np.mean(duty[:2]), np.mean(duty[2:])
    verdict = ''
    if least is not None:
        ok = (r['bl_per_stride'] >= least and abs(r['heading_drift']) < HEADING_LIMIT
              and r['accepted'])
        verdict = f"{'PASS' if ok else 'MISS'} (>= {least})"
    print(f"{profile.name:12} {gait:6} {f:4.1f} {_f(r['speed']):>7} {_f(r['bl_per_stride']):>6} "
          f"{_f(r['lateral_speed']):>7} {r['heading_drift']:+6.1f}/{r['max_heading_drift']:4.1f} "
          f"{r['max_roll']:5.1f} {r['max_pitch']:5.1f} {np.mean(duty):5.2f} "
          f"{hind:4.2f}|{fore:4.2f} {_fell(r):>9} {str(r['accepted']):5} {verdict}",
          flush=True)
    return r


def command_row(profile, label, gait, f, seconds, cmd, check):
    r = simulate(profile, gait, f, seconds, cmd_vel=cmd)
    ok, what = check(r)
    print(f"{profile.name:12} {label:22} {gait:6} {f:4.1f} cmd {str(cmd):16} "
          f"fwd {_f(r['speed']):>6} side {_f(r['lateral_speed']):>6} path "
          f"{_f(r['path_speed']):>5} m/s  yaw rate {_f(r['yaw_rate']):>6} rad/s  "
          f"heading {r['heading_drift']:+7.1f}  tilt {r['max_tilt']:4.1f}  fell {_fell(r):>9} "
          f"acc {str(r['accepted']):5} {'PASS' if ok else 'MISS'} ({what})", flush=True)
    return r


def sequence_row(profile, f, each):
    switches = [(g, each * i) for i, g in enumerate(SEQUENCE) if i > 0]
    r = simulate(profile, SEQUENCE[0], f, each * len(SEQUENCE), switches=switches)
    segs = ' '.join(f"{s['gait']} {_f(s['bl_per_stride'], '.2f')}" for s in r['segments'])
    print(f"{profile.name:12} f {f:3.1f}  fell {_fell(r):>9}  acc {str(r['accepted']):5} "
          f"tilt {r['max_tilt']:4.1f}  heading {r['heading_drift']:+6.1f}  BL/stride: {segs}  "
          f"{'PASS' if not r['fell'] else 'MISS'}", flush=True)
    return r


def switch_matrix(profile, f, each):
    names = list(load_library().gaits(profile.n_legs))
    rows, falls, strict = [], 0, 0
    for a, b in itertools.permutations(names, 2):
        r = simulate(profile, a, f, 2 * each, switches=[(b, each)])
        s = r['segments']
        falls += r['fell']
        strict += not r['accepted']
        print(f"{a:>6} -> {b:<6} fell {_fell(r):>9}  acc {str(r['accepted']):5} "
              f"tilt {r['max_tilt']:4.1f}  BL/stride {_f(s[0]['bl_per_stride'], '.2f')} -> "
              f"{_f(s[1]['bl_per_stride'], '.2f')}  heading {r['heading_drift']:+6.1f}",
              flush=True)
        rows.append(r)
    print(f'switches: {len(rows)}, falls {falls}, outside the 0.16 m / 40 deg limits {strict}')
    return rows


def cost(profile, repeats=400):
    """Microseconds per batch of 25 samples (1 kHz ticks) for a steady gait and during a
    switch, and the parts of a steady batch."""
    out = {}
    for label, switching in (('steady trot', False), ('switch trot->walk', True)):
        loco = Locomotion(profile, 'trot', 1.5, start='gait')
        loco.run(0.001, 25)
        times = []
        for i in range(repeats):
            if switching and not loco.generator.switching:
                loco.switch('walk' if loco.gait == 'trot' else 'trot')
            t0 = time.perf_counter()
            loco.run(0.001, 25)
            times.append(time.perf_counter() - t0)
        out[label] = 1e6 * float(np.median(times))
    loco = Locomotion(profile, 'trot', 1.5, start='gait')
    gen, ph, lo = loco.generator, loco.phases, loco.output
    parts = {'generator': [], 'leg phase': [], 'output stage': []}
    for _ in range(repeats):
        t0 = time.perf_counter()
        s = batching.run(gen, 0.001, 25)
        t1 = time.perf_counter()
        p, r = ph.update(s.value[:, :2, :4], s.rate[:, :2, :4])
        t2 = time.perf_counter()
        lo.run(p, r, 0.001)
        t3 = time.perf_counter()
        parts['generator'].append(t1 - t0)
        parts['leg phase'].append(t2 - t1)
        parts['output stage'].append(t3 - t2)
    for k, v in parts.items():
        out[f'steady: {k}'] = 1e6 * float(np.median(v))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--robot', default='unitree_go2')
    ap.add_argument('--quick', action='store_true')
    ap.add_argument('--switches', action='store_true', help='the 30-switch matrix too')
    ap.add_argument('--seconds', type=float, default=None)
    ap.add_argument('--json', default=None, help='write every result to this file')
    args = ap.parse_args(argv)
    profile = load_profile(args.robot)
    seconds = args.seconds or (5.0 if args.quick else 10.0)
    results = {'robot': profile.name, 'seconds': seconds}
    t0 = time.perf_counter()

    print(f'== gaits ({seconds:g} s each; PD kp 100, kd 2, 2 ms) ==')
    print(f"{'robot':12} {'gait':6} {'f':>4} {'m/s':>7} {'BL/st':>6} {'side':>7} "
          f"{'heading':>11} {'roll':>5} {'pitch':>5} {'duty':>5} {'hind|fore':>9} "
          f"{'fell':>9} {'acc':5} target")
    rows = ACCEPT + (QUICK_EXTRA if args.quick else EXTRA)
    results['gaits'] = [gait_row(profile, g, f, seconds, least) for g, f, least in rows]

    print('\n== commands ==')
    results['commands'] = [
        command_row(profile, 'turn left (wz 0.5)', 'trot', 2.0, seconds, (0.0, 0.0, 0.5),
                    lambda r: (r['yaw_rate'] >= 0.25 and not r['fell'], 'yaw rate >= 0.25')),
        command_row(profile, 'backward (vx -0.2)', 'trot', 2.0, seconds, (-0.2, 0.0, 0.0),
                    lambda r: (r['speed'] < -0.05 and not r['fell'], 'moves backward')),
    ]
    if not args.quick:
        results['commands'] += [
            command_row(profile, 'turn left (wz 0.5)', 'walk', 1.0, seconds,
                        (0.0, 0.0, 0.5),
                        lambda r: (r['yaw_rate'] >= 0.25 and not r['fell'],
                                   'yaw rate >= 0.25')),
            command_row(profile, 'turn + forward', 'trot', 2.0, seconds, (0.3, 0.0, 0.5),
                        lambda r: (r['yaw_rate'] >= 0.25 and not r['fell'],
                                   'yaw rate >= 0.25')),
            command_row(profile, 'backward (vx -0.2)', 'walk', 1.0, seconds,
                        (-0.2, 0.0, 0.0),
                        lambda r: (r['speed'] < -0.05 and not r['fell'], 'moves backward')),
            command_row(profile, 'sideways (vy 0.1)', 'trot', 2.0, seconds, (0.0, 0.1, 0.0),
                        lambda r: (r['lateral_speed'] > 0.03 and not r['fell'],
                                   'moves left')),
        ]

    print('\n== sequence ' + ' -> '.join(SEQUENCE) + ', 4 s each ==')
    results['sequence'] = [sequence_row(profile, f, 4.0)
                           for f in ((1.5,) if args.quick else (1.5, 2.0))]

    if args.switches and not args.quick:
        print('\n== all ordered switches at 1.5 strides/s, 4 s of A then 4 s of B ==')
        results['switches'] = switch_matrix(profile, 1.5, 4.0)

    print('\n== cost of Locomotion.run(0.001, 25): one batch of 25 samples, 4 legs ==')
    c = cost(profile, 100 if args.quick else 400)
    for k, v in c.items():
        print(f'{k:28} {v:8.0f} us')
    results['cost_us'] = c
    print(f'\n(bench wall time {time.perf_counter() - t0:.0f} s)')
    if args.json:
        with open(args.json, 'w', encoding='utf-8') as fh:
            json.dump(results, fh, indent=1, default=lambda o: o.tolist()
                      if hasattr(o, 'tolist') else str(o))


if __name__ == '__main__':
    main()
