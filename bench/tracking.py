"""Tracking bench (issue 21): measured against commanded speed of the Go2 model whose joints
carry viscous damping, the path sent as it is and through the output stage's compensation.

``python bench/tracking.py [--quick] [--seconds S] [--jobs N] [--png FILE] [--json FILE]``

Every run: ``cpg_ros.sim.world.simulate`` on the project's generated Go2 model (PD kp 100,
kd 2 clipped to the torque limits, 2 ms physics, ``--seconds`` from a standing start, the
speed measured after simulate's warm-up: 2 s at 2 strides/s, 1.33 s at 3), the model's
joint damping set to 0.1, 0.5, 1 or 2 N m s/rad (friction loss 0.2 N m and armature 0.01
kg m^2, the profile's), a forward command ``set_command(vx, 0, 0)`` from 0.1 m/s to the
top (the reach-limited stride at the gait's own duty factor), trot and walk at 2 and 3
strides/s. Modes:

  off    the path as it is (``compensation=False``: the output stage before issue 21)
  on     the compensation told the model's damping (``body/joint_follow.py``: feedforward
         through the PD, the rolling foot, the duty governor)
  adapt  the compensation told a damping wrong by a factor of 4 (0.1 -> 0.4, 0.5 -> 2,
         1 -> 0.25, 2 -> 0.5), the damping estimated online from the measured joint states
         (``body/tracking_estimator.py``) and used

Prints one markdown table (the speed, m/s; * a fall), the done criteria of issue 21 per
row group (monotone in the command and within 15 % of it from 0.1 to 0.75 m/s at 2
strides/s and to 1.0 m/s at 3) and the damping the adapt runs ended with; writes the
figure (``--png``, default docs/tracking.png). ``--jobs`` simulations at a time
(concurrent.futures, default 2).
"""

import argparse
import json
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from cpg_ros.body.robot_profile import load_profile  # noqa: E402
from cpg_ros.sim.world import simulate  # noqa: E402

DAMPINGS = (0.1, 0.5, 1.0, 2.0)
MODES = ('off', 'on', 'adapt')
FREQS = (2.0, 3.0)
GAITS = ('trot', 'walk')
GRID = (0.1, 0.25, 0.5, 0.75, 1.0)
CRITERIA = {2.0: 0.75, 3.0: 1.0}      # stride frequency -> top of the 15 % range
WITHIN = 0.15
ROBOT = 'unitree_go2'


def wrong(d):
    """The told damping of the adapt runs: 4 times too much or too little."""
    return 4.0 * d if d <= 0.5 else d / 4.0


def top_speed(profile, gait, f):
    s = profile.shaping.gait_shape(gait)
    return 2.0 * s.reach[0] / s.duty * f


def speeds(profile, gait, f, quick=False):
    top = top_speed(profile, gait, f)
    out = [v for v in GRID if v < top - 0.02]
    if quick:
        out = [v for v in out if v in (0.1, 0.5) or v == CRITERIA[f]]
    return out + [round(top, 3)]


def run(job):
    """One simulation: job = dict(gait, f, v, damping, mode, seconds)."""
    profile = load_profile(ROBOT)
    d, mode = job['damping'], job['mode']
    told = {'off': None, 'on': d, 'adapt': wrong(d)}[mode]
    r = simulate(profile, job['gait'], job['f'], job['seconds'], cmd_vel=(job['v'], 0, 0),
                 joint_dynamics={'damping': d}, compensation=mode != 'off',
                 told=None if told is None else {'damping': told},
                 adaptation=mode == 'adapt')
    out = dict(job, speed=r.speed, tracking_rms=r.tracking_rms, fell=r.fell,
               duty=float(np.mean(list(r.duty_commanded.values()))), wall=r.wall)
    if r.joint_damping is not None:
        b = np.asarray(r.joint_damping).reshape(profile.body.n_legs, -1)
        out['damping_used'] = float(np.mean(b[:, 1:]))         # hip pitch and knee
    return out


def jobs(seconds, quick=False):
    profile = load_profile(ROBOT)
    return [{'gait': g, 'f': f, 'v': v, 'damping': d, 'mode': m, 'seconds': seconds}
            for g in GAITS for f in FREQS for v in speeds(profile, g, f, quick)
            for d in DAMPINGS for m in MODES]


def markdown(results, command):
    idx = {(r['gait'], r['f'], r['v'], r['damping'], r['mode']): r for r in results}
    cols = [(d, m) for d in DAMPINGS for m in MODES]
    lines = [f'`{command}`', '',
             'Measured speed (m/s; * fell) of the Go2 model against the command, per joint '
             'damping of the model (N m s/rad) and mode (off: the path as it is; on: '
             'compensated, told the damping; adapt: told 4x wrong, adapted online).', '',
             '| gait | strides/s | cmd m/s | ' + ' | '.join(f'{d:g} {m}' for d, m in cols)
             + ' |', '|' + '---|' * (3 + len(cols))]
    for g in GAITS:
        for f in FREQS:
            for v in sorted({k[2] for k in idx if k[0] == g and k[1] == f}):
                cells = []
                for d, m in cols:
                    r = idx.get((g, f, v, d, m))
                    cells.append('' if r is None else
                                 f"{r['speed']:+.2f}{'*' if r['fell'] else ''}")
                lines.append(f'| {g} | {f:g} | {v:g} | ' + ' | '.join(cells) + ' |')
    return '\n'.join(lines)


def verdict(rows):
    """(pass, worst ratio, monotone) of the rows of one gait, frequency, damping and mode up
    to the criteria's top."""
    rows = sorted(rows, key=lambda r: r['v'])
    sp = [r['speed'] for r in rows]
    ratio = [r['speed'] / r['v'] for r in rows]
    mono = all(b > a for a, b in zip(sp, sp[1:]))
    worst = max(ratio, key=lambda x: abs(x - 1.0))
    ok = mono and abs(worst - 1.0) <= WITHIN and not any(r['fell'] for r in rows)
    return ok, worst, mono


def criteria(results):
    out = ['', f'Criteria: monotone and within {WITHIN:.0%} from 0.1 m/s to 0.75 (2 strides/s) '
           '/ 1.0 (3 strides/s); the worst ratio measured / commanded in brackets']
    for g in GAITS:
        for f, top in CRITERIA.items():
            cells = []
            for d in DAMPINGS:
                for m in MODES:
                    rows = [r for r in results if r['gait'] == g and r['f'] == f
                            and r['damping'] == d and r['mode'] == m and r['v'] <= top + 1e-9]
                    if rows:
                        ok, worst, mono = verdict(rows)
                        cells.append(f"{d:g} {m} {'PASS' if ok else 'fail'} ({worst:.2f}"
                                     f"{'' if mono else ', not monotone'})")
            if cells:
                out.append(f'- {g} {f:g}/s: ' + '; '.join(cells))
    est = [r for r in results if r['mode'] == 'adapt' and 'damping_used' in r]
    if est:
        out += ['', 'The damping the adapt runs used at the end (hip pitch and knee, mean; '
                'told 4x wrong):']
        for d in DAMPINGS:
            e = [r['damping_used'] for r in est if r['damping'] == d]
            if e:
                out.append(f'- model {d:g}, told {wrong(d):g}: {np.min(e):.2f} .. '
                           f'{np.max(e):.2f} (median {np.median(e):.2f}) over {len(e)} runs')
    return '\n'.join(out)


def figure(results, path):
    from matplotlib import colormaps
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    fig = Figure(figsize=(12, 9), dpi=100)
    FigureCanvasAgg(fig)
    axes = fig.subplots(2, 2, sharex=False, sharey=False)
    colour = {d: colormaps['viridis'](i / (len(DAMPINGS) - 1) * 0.85)
              for i, d in enumerate(DAMPINGS)}
    style = {'off': ':', 'on': '-', 'adapt': '--'}
    for ax, (g, f) in zip(axes.ravel(), [(g, f) for g in GAITS for f in FREQS]):
        rows = [r for r in results if r['gait'] == g and r['f'] == f]
        if not rows:
            continue
        top = max(r['v'] for r in rows)
        x = np.array([0.0, CRITERIA[f]])
        ax.fill_between(x, (1 - WITHIN) * x, (1 + WITHIN) * x, color='0.88', lw=0,
                        label=f'within {WITHIN:.0%}')
        ax.plot([0, top], [0, top], color='0.4', lw=0.8)
        for d in DAMPINGS:
            for m in MODES:
                pts = sorted((r['v'], r['speed']) for r in rows
                             if r['damping'] == d and r['mode'] == m)
                if pts:
                    v, s = np.array(pts).T
                    ax.plot(v, s, style[m], color=colour[d], marker='o', ms=3,
                            label=f'damping {d:g}, {m}')
        ax.set_title(f'{g} at {f:g} strides/s')
        ax.set_xlabel('commanded speed (m/s)')
        ax.set_ylabel('measured speed (m/s)')
        ax.grid(alpha=0.3)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc='lower center', ncol=5, fontsize=8, frameon=False)
    fig.suptitle('Go2 model, joint damping 0.1 .. 2 N m s/rad, kp 100 / kd 2: the path as '
                 'it is (dotted), compensated (solid), adapted from a 4x wrong prior '
                 '(dashed)', fontsize=10)
    fig.subplots_adjust(bottom=0.16, top=0.92, hspace=0.3, wspace=0.2)
    fig.savefig(path)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--quick', action='store_true', help='fewer commands')
    ap.add_argument('--seconds', type=float, default=3.0)
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--png', default=os.path.join(os.path.dirname(os.path.dirname(
        os.path.abspath(__file__))), 'docs', 'tracking.png'))
    ap.add_argument('--json', default=None)
    args = ap.parse_args(argv)
    command = 'python bench/tracking.py ' + ' '.join(argv if argv is not None else sys.argv[1:])
    todo = jobs(args.seconds, args.quick)
    t0 = time.perf_counter()
    with ProcessPoolExecutor(args.jobs) as ex:
        results = list(ex.map(run, todo))
    print(markdown(results, command.strip()))
    print(criteria(results))
    print(f'\n({len(todo)} runs of {args.seconds:g} s, {args.jobs} at a time, '
          f'{time.perf_counter() - t0:.0f} s wall)')
    if args.png:
        figure(results, args.png)
        print(f'wrote {args.png}')
    if args.json:
        with open(args.json, 'w', encoding='utf-8') as fh:
            json.dump(results, fh)


if __name__ == '__main__':
    main()
