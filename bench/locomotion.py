"""Locomotion bench: the CPG's joint targets moving a simulated robot (MuJoCo, offline).

``python bench/locomotion.py [--robot NAME ...] [--all] [--quick] [--switches]
[--seconds S] [--json FILE]``

Every run: ``cpg_ros.sim.world.simulate`` (the robot from its profile, standing on flat
ground, a plain joint PD, torque-clipped, 2 ms physics; the CPG's leg phases through the
profile's gait shaping and IK to joint targets). The PD gains are the profile's
recommended ones (kp 100 N m/rad, kd 2 N m s/rad for every robot of the project; the Ant's
profile recommends kp 400, kd 30, and its trot and walk are also run at 100 / 2). Tables
per robot (``--robot``, repeatable, default unitree_go2; ``--all``: unitree_go2, hexapod,
millipede_8, millipede_20, millipede_40, gym_ant):

1. gaits: robot x gait x stride frequency (10 s from a standing start): speed (m/s along
   the initial heading), body lengths a stride, sideways speed, heading drift (deg, end /
   largest), largest roll and pitch (deg, after the warm-up), measured duty factor (foot
   contacts; mean over legs, and the smallest and largest leg), fell (base below the
   profile's fall height or tilt beyond its fall tilt, 60 deg: the time), ``acc``: base
   above the profile's ``accept_height`` and tilt within its ``accept_tilt`` all along
   (the Go2's: 0.16 m and 40 deg),
   ``track``: the joints' RMS distance from their position targets (rad), the real-time
   factor of the offline loop (simulated / wall seconds, one core, model building
   included), and the goal where there is one (PASS / MISS):
   the Go2's acceptance figures, the hexapod's (tripod and metachronal >= 0.4 BL/stride,
   the other six forward; no fall, heading within 10 deg), forward without a fall for the
   40-leg waves 3 and 4 and the Ant's trot and walk;
2. commands: a left turn (wz 0.5 rad/s: yaw rate), walking backward (vx -0.2 m/s), ...;
3. quadrupeds: the sequence trot -> walk -> pace -> trot -> walk -> trot, 4 s each;
4. with ``--switches``, the Go2: all ordered switches between the library's gaits (4 s of
   A, then 4 s of B) at 1.5 strides/s: fell, largest tilt, speed (BL/stride) before /
   after, heading drift;
5. the cost of one batch of 25 samples (``Locomotion.run``), and its parts.

``--quick``: 5 s runs, the goal rows only, no switch matrix; a few minutes less.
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

from cpg_ros.rhythm import batching  # noqa: E402
from cpg_ros.body.locomotion import Locomotion  # noqa: E402
from cpg_ros.body.robot_profile import load_profile  # noqa: E402
from cpg_ros.model.gaits import load_library  # noqa: E402
from cpg_ros.sim.model import ModelError  # noqa: E402
from cpg_ros.sim.world import simulate  # noqa: E402

# (gait, stride frequency, goal): the goal is None, or (least BL/stride, heading limit in
# deg or None); a least of 0.0 means "forward"
ACCEPT = [('trot', 1.5, (0.4, 10.0)), ('trot', 2.0, (0.4, 10.0)), ('walk', 1.0, (0.25, 10.0)),
          ('walk', 1.5, (0.25, 10.0)), ('pace', 2.0, (0.25, 10.0))]
EXTRA = [('pace', 1.5, None), ('bound', 1.5, None), ('bound', 2.0, None),
         ('pronk', 1.5, None), ('pronk', 2.0, None), ('jump', 1.5, None),
         ('jump', 2.0, None)]
QUICK_EXTRA = [('bound', 1.5, None), ('pronk', 1.5, None), ('jump', 1.5, None)]
SEQUENCE = ['trot', 'walk', 'pace', 'trot', 'walk', 'trot']
HEXAPOD_GAITS = ['tripod', 'metachronal', 'rolling_tripod', 'lurch', 'caterpillar',
                 'inchworm', 'pronk', 'pace']
ALL = ['unitree_go2', 'hexapod', 'millipede_8', 'millipede_20', 'millipede_40', 'gym_ant']
FORWARD = (0.0, None)


def plan(profile, quick):
    """The gait rows of a robot: [(gait, f, goal, kp, kd)]; kp / kd 'profile' or numbers."""
    name, legs = profile.name, profile.body.n_legs
    gaits = list(load_library().gaits(legs))
    if name == 'unitree_go2':
        rows = ACCEPT + (QUICK_EXTRA if quick else EXTRA)
    elif name == 'hexapod':
        goal = {g: ((0.4, 10.0) if g in ('tripod', 'metachronal') else (0.0, 10.0))
                for g in HEXAPOD_GAITS}
        freqs = (1.5,) if quick else (1.0, 1.5, 2.0)
        rows = [(g, f, goal[g]) for f in freqs for g in HEXAPOD_GAITS]
    elif legs == 4:             # another quadruped (the Ant): its trot and walk forward
        freqs = (1.0,) if quick else (1.0, 1.5)
        rows = [(g, f, FORWARD if g in ('trot', 'walk') else None) for f in freqs
                for g in (('trot', 'walk') if quick else gaits)]
    else:                       # many legs: every gait of the library at 1 stride/s
        want = {'wave_3', 'wave_4'} if legs == 40 else set()
        freqs = (1.0,) if quick or legs != 40 else (1.0, 1.5)
        rows = [(g, f, FORWARD if g in want else None) for f in freqs for g in gaits
                if not quick or g in want or legs != 40]
    out = [(g, f, goal, 'profile', 'profile') for g, f, goal in rows]
    if name == 'gym_ant':       # and under the Go2's gains, for comparison
        out += [(g, 1.0, FORWARD, 100.0, 2.0) for g in ('trot', 'walk')]
    return out


def commands_for(profile, quick):
    """(label, gait, f, cmd, check) rows of the command table."""
    turn = (lambda r: (r.yaw_rate >= 0.25 and not r.fell, 'yaw rate >= 0.25'))
    back = (lambda r: (r.speed < -0.05 and not r.fell, 'moves backward'))
    left = (lambda r: (r.lateral_speed > 0.03 and not r.fell, 'moves left'))
    slow_back = (lambda r: (r.speed < -0.01 and not r.fell, 'moves backward'))
    if profile.name == 'unitree_go2':
        rows = [('turn left (wz 0.5)', 'trot', 2.0, (0.0, 0.0, 0.5), turn),
                ('backward (vx -0.2)', 'trot', 2.0, (-0.2, 0.0, 0.0), back)]
        if not quick:
            rows += [('turn left (wz 0.5)', 'walk', 1.0, (0.0, 0.0, 0.5), turn),
                     ('turn + forward', 'trot', 2.0, (0.3, 0.0, 0.5), turn),
                     ('backward (vx -0.2)', 'walk', 1.0, (-0.2, 0.0, 0.0), back),
                     ('sideways (vy 0.1)', 'trot', 2.0, (0.0, 0.1, 0.0), left)]
        return rows
    if profile.name == 'hexapod':
        rows = [('turn left (wz 0.5)', 'tripod', 1.5, (0.0, 0.0, 0.5), turn),
                ('backward (vx -0.2)', 'tripod', 1.5, (-0.2, 0.0, 0.0), back)]
        if not quick:
            rows += [('turn + forward', 'tripod', 1.5, (0.2, 0.0, 0.5), turn),
                     ('backward (vx -0.2)', 'metachronal', 1.5, (-0.2, 0.0, 0.0), back),
                     ('sideways (vy 0.1)', 'tripod', 1.5, (0.0, 0.1, 0.0), left)]
        return rows
    if profile.name == 'gym_ant':
        return [('turn left (wz 0.5)', 'trot', 1.0, (0.0, 0.0, 0.5), turn),
                ('backward (vx -0.2)', 'trot', 1.0, (-0.2, 0.0, 0.0), back)]
    if profile.body.n_legs == 20 and not quick:
        turn_slow = (lambda r: (r.yaw_rate >= 0.05 and not r.fell, 'yaw rate >= 0.05'))
        return [('turn left (wz 0.2)', 'wave_3', 1.0, (0.0, 0.0, 0.2), turn_slow),
                ('backward (vx -0.04)', 'wave_3', 1.0, (-0.04, 0.0, 0.0), slow_back)]
    return []


def _f(v, fmt='.3f'):
    return 'nan' if v is None or (isinstance(v, float) and math.isnan(v)) else format(v, fmt)


def _fell(r):
    return f"at {r.fell_at:.2f}s" if r.fell else 'no'


def _gains(kp, kd):
    return 'prof' if kp == 'profile' else f'{kp:g}/{kd:g}'


def gait_row(profile, gait, f, seconds, goal, kp='profile', kd='profile'):
    r = simulate(profile, gait, f, seconds, kp=kp, kd=kd)
    duty = list(r.duty.values())
    verdict = ''
    if goal is not None:
        least, heading = goal
        ok = (r.bl_per_stride >= least if least > 0 else r.speed > 0.0) and not r.fell
        if heading is not None:
            ok = ok and abs(r.heading_drift) < heading
        if profile.name == 'unitree_go2':
            ok = ok and r.accepted
        what = f'>= {least}' if least > 0 else 'forward'
        verdict = f"{'PASS' if ok else 'MISS'} ({what})"
    rtf = r.seconds / r.wall
    print(f"{profile.name:12} {gait:14} {f:4.1f} {_gains(kp, kd):>7} {_f(r.speed):>7} "
          f"{_f(r.bl_per_stride):>6} {_f(r.lateral_speed):>7} "
          f"{r.heading_drift:+6.1f}/{r.max_heading_drift:5.1f} "
          f"{r.max_roll:5.1f} {r.max_pitch:5.1f} {np.mean(duty):5.2f} "
          f"{min(duty):4.2f}-{max(duty):4.2f} {_fell(r):>9} {str(r.accepted):5} "
          f"{r.tracking_rms:5.3f} {rtf:5.1f} {verdict}", flush=True)
    return r


def command_row(profile, label, gait, f, seconds, cmd, check):
    r = simulate(profile, gait, f, seconds, cmd_vel=cmd, kp='profile', kd='profile')
    ok, what = check(r)
    print(f"{profile.name:12} {label:22} {gait:11} {f:4.1f} cmd {str(cmd):17} "
          f"fwd {_f(r.speed):>6} side {_f(r.lateral_speed):>6} path "
          f"{_f(r.path_speed):>5} m/s  yaw rate {_f(r.yaw_rate):>6} rad/s  "
          f"heading {r.heading_drift:+7.1f}  tilt {r.max_tilt:4.1f}  fell {_fell(r):>9} "
          f"acc {str(r.accepted):5} {'PASS' if ok else 'MISS'} ({what})", flush=True)
    return r


def sequence_row(profile, f, each):
    switches = [(g, each * i) for i, g in enumerate(SEQUENCE) if i > 0]
    r = simulate(profile, SEQUENCE[0], f, each * len(SEQUENCE), switches=switches,
                 kp='profile', kd='profile')
    segs = ' '.join(f"{s.gait} {_f(s.bl_per_stride, '.2f')}" for s in r.segments)
    print(f"{profile.name:12} f {f:3.1f}  fell {_fell(r):>9}  acc {str(r.accepted):5} "
          f"tilt {r.max_tilt:4.1f}  heading {r.heading_drift:+6.1f}  BL/stride: {segs}  "
          f"{'PASS' if not r.fell else 'MISS'}", flush=True)
    return r


def switch_matrix(profile, f, each):
    names = list(load_library().gaits(profile.body.n_legs))
    rows, falls, strict = [], 0, 0
    for a, b in itertools.permutations(names, 2):
        r = simulate(profile, a, f, 2 * each, switches=[(b, each)], kp='profile',
                     kd='profile')
        s = r.segments
        falls += r.fell
        strict += not r.accepted
        print(f"{a:>6} -> {b:<6} fell {_fell(r):>9}  acc {str(r.accepted):5} "
              f"tilt {r.max_tilt:4.1f}  BL/stride {_f(s[0].bl_per_stride, '.2f')} -> "
              f"{_f(s[1].bl_per_stride, '.2f')}  heading {r.heading_drift:+6.1f}",
              flush=True)
        rows.append(r)
    crit = profile.criteria
    print(f'switches: {len(rows)}, falls {falls}, outside the {crit.accept_height:g} m / '
          f'{crit.accept_tilt:g} deg limits {strict}')
    return rows


def cost(profile, repeats=400):
    """Microseconds per batch of 25 samples (1 kHz ticks) for a steady gait and during a
    switch, and the parts of a steady batch (the library's first two gaits for the legs;
    trot and walk for a quadruped)."""
    out = {}
    legs = profile.body.n_legs
    names = list(load_library().gaits(legs))
    a, b = ('trot', 'walk') if legs == 4 else (names[0], names[1])
    for label, switching in ((f'steady {a}', False), (f'switch {a}->{b}', True)):
        loco = Locomotion(profile, a, 1.5, start='gait')
        loco.run(0.001, 25)
        times = []
        for i in range(repeats):
            if switching and not loco.generator.switching:
                loco.switch(b if loco.gait == a else a)
            t0 = time.perf_counter()
            loco.run(0.001, 25)
            times.append(time.perf_counter() - t0)
        out[label] = 1e6 * float(np.median(times))
    loco = Locomotion(profile, a, 1.5, start='gait')
    gen, ph, lo = loco.generator, loco.phases, loco.output
    parts = {'generator': [], 'leg phase': [], 'output stage': []}
    for _ in range(repeats):
        t0 = time.perf_counter()
        s = batching.run(gen, 0.001, 25)
        t1 = time.perf_counter()
        p, r = ph.update(s.value[:, :2, :legs], s.rate[:, :2, :legs])
        t2 = time.perf_counter()
        lo.run(p, r, 0.001)
        t3 = time.perf_counter()
        parts['generator'].append(t1 - t0)
        parts['leg phase'].append(t2 - t1)
        parts['output stage'].append(t3 - t2)
    for k, v in parts.items():
        out[f'steady: {k}'] = 1e6 * float(np.median(v))
    return out


def robot_section(profile, args, seconds):
    """Every table of one robot; returns its results."""
    results = {'robot': profile.name, 'seconds': seconds}
    quick = args.quick
    body = profile.body
    print(f'\n######## {profile.name}: {body.n_legs} legs, {body.mass:g} kg, body length '
          f'{body.body_length:g} m ########')
    print(f'== gaits ({seconds:g} s each; PD gains: prof = the profile\'s, kp '
          f'{_gain(profile.controller.kp)}, kd {_gain(profile.controller.kd)}; 2 ms) ==')
    print(f"{'robot':12} {'gait':14} {'f':>4} {'kp/kd':>7} {'m/s':>7} {'BL/st':>6} "
          f"{'side':>7} {'heading':>12} {'roll':>5} {'pitch':>5} {'duty':>5} {'min-max':>9} "
          f"{'fell':>9} {'acc':5} {'track':>5} {'RTF':>5} goal")
    results['gaits'] = [gait_row(profile, g, f, seconds, goal, kp, kd)
                        for g, f, goal, kp, kd in plan(profile, quick)]
    rows = commands_for(profile, quick)
    if rows:
        print('\n== commands ==')
        results['commands'] = [command_row(profile, label, g, f, seconds, cmd, check)
                               for label, g, f, cmd, check in rows]
    if profile.body.n_legs == 4:
        print('\n== sequence ' + ' -> '.join(SEQUENCE) + ', 4 s each ==')
        results['sequence'] = [sequence_row(profile, f, 4.0)
                               for f in ((1.5,) if quick else (1.5, 2.0))]
        if args.switches and not quick:
            print('\n== all ordered switches at 1.5 strides/s, 4 s of A then 4 s of B ==')
            results['switches'] = switch_matrix(profile, 1.5, 4.0)
    print(f'\n== cost of Locomotion.run(0.001, 25): one batch of 25 samples, '
          f'{profile.body.n_legs} legs ==')
    c = cost(profile, 100 if quick else 400)
    for k, v in c.items():
        print(f'{k:34} {v:8.0f} us')
    results['cost_us'] = c
    return results


def _gain(values):
    v = np.asarray(values, dtype=float)
    return f'{v.flat[0]:g}' if np.all(v == v.flat[0]) else f'{v.min():g}..{v.max():g}'


def _plain(o):
    """JSON of a run's metrics and of numpy values."""
    if hasattr(o, 'as_dict'):
        return dict(o.as_dict(), wall=o.wall)
    return o.tolist() if hasattr(o, 'tolist') else str(o)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--robot', action='append', default=None,
                    help='a robot profile (repeatable; default unitree_go2)')
    ap.add_argument('--all', action='store_true', help='every robot: ' + ', '.join(ALL))
    ap.add_argument('--quick', action='store_true')
    ap.add_argument('--switches', action='store_true', help='the 30-switch matrix too')
    ap.add_argument('--seconds', type=float, default=None)
    ap.add_argument('--json', default=None, help='write every result to this file')
    args = ap.parse_args(argv)
    names = ALL if args.all else (args.robot or ['unitree_go2'])
    seconds = args.seconds or (5.0 if args.quick else 10.0)
    t0 = time.perf_counter()
    results = {'seconds': seconds, 'robots': []}
    for name in names:
        profile = load_profile(name)
        try:
            results['robots'].append(robot_section(profile, args, seconds))
        except ModelError as exc:          # the Ant without gymnasium
            print(f'\n######## {name}: skipped: {exc}')
    print(f'\n(bench wall time {time.perf_counter() - t0:.0f} s)')
    if args.json:
        with open(args.json, 'w', encoding='utf-8') as fh:
            json.dump(results, fh, indent=1, default=_plain)


if __name__ == '__main__':
    main()
