"""Hoyt & Taylor's picture for a simulated robot: cost of transport against speed, one curve
per gait.

``python bench/gait_speed.py [--robot unitree_go2] [--joint-damping D] [--gaits a,b]
[--workers 2] [--png docs/gait_speed_go2.png] [--table FILE] [--json FILE]``;
``--ramp TOP [--ramp-seconds S] [--feedback on] [--switch-phase G=P,...|none]``;
``--margins TOP``; ``--usable``

Every gait of the library for the robot's leg count (the six primary gaits of Table 5 and
the Table 4 secondary gaits ``cpg design`` found), from 0.1 m/s in steps of 0.1 m/s to
the gait's top speed (where every run fell or none gained speed), each speed at the
stride frequencies 1, 1.5, 1.75, 2, 2.25 and 2.5 strides/s with the speed commanded, the
cheapest run kept (``cpg_ros.sim.cost_sweep``; the mechanical cost of transport sum
|tau q_dot| / (m g v) over whole strides, ``sim/metrics.py``). Runs in parallel (``--workers``
processes). ``--joint-damping`` replaces the profile's joint damping (N m s/rad) in the
model and in what the joint compensation is told. ``--table`` draws an existing cost table
(``cpg sim --cost-table --write``) without simulating. Prints a markdown table (for
BENCHMARKS.md) and writes the PNG.

``--ramp TOP`` instead runs issue 19's acceptance ramp (``cpg_ros.sim.speed_ramp``): the
command from 0.1 m/s to TOP and back over ``--ramp-seconds`` (60) with ``gait:=auto``
(the robot's cost table, else the Froude rule), and prints the speed held per window, the
gait changes each way, the slowest stride after each switch, and the cost of transport at
0.2, 0.5 and 1.0 m/s beside the cheapest fixed gait's of the cost table.
``--switch-phase`` replaces the table's ``switch_phase`` (``rotary_gallop=0.35``; ``none``:
every switch at once), to measure where a switch is best begun.
"""

import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from cpg_ros.body.gait_choice import (FROUDE_TROT_GALLOP, FROUDE_WALK_TROT,  # noqa: E402
                                      froude_speed, leg_length, load_cost_table)
from cpg_ros.body.robot_profile import load_profile  # noqa: E402
from cpg_ros.model.gaits import load_library  # noqa: E402
from cpg_ros.sim import cost_sweep  # noqa: E402


def from_table(table):
    """A cost table as a sweep result (the points only)."""
    out = {}
    for g, curve in table.curves.items():
        out[g] = {'top_speed': curve.top_speed, 'runs': [], 'points': [
            {'speed': p.speed, 'cot': p.cot, 'stride_frequency': p.stride_frequency,
             'command': p.command, 'power': float('nan'), 'source': p.source}
            for p in curve.points]}
    return out


def picture(result, path, title, froude_marks=()):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 5))
    for g, res in result.items():
        pts = res['points']
        if not pts:
            continue
        ax.plot([p['speed'] for p in pts], [p['cot'] for p in pts], 'o-', label=g, ms=4,
                lw=1.5, ls='--' if 'gallop' in g or 'canter' in g else '-')
    for v, text in froude_marks:
        ax.axvline(v, color='0.6', lw=0.8, ls=':')
        ax.text(v, ax.get_ylim()[1] * 0.97, text, rotation=90, va='top', ha='right',
                fontsize=8, color='0.4')
    ax.set_xlabel('forward speed (m/s)')
    ax.set_ylabel('mechanical cost of transport  sum|tau qd| / (m g v)')
    ax.set_title(title, fontsize=10)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def margins(profile, top, seconds, step=0.024):
    import dataclasses
    from cpg_ros.body.gait_choice import GaitChooser, covering_gaits
    from cpg_ros.sim.speed_ramp import command_at
    table = load_cost_table(profile.name)
    print(f'# the chooser alone on {table.path}: 0.1 -> {top:g} -> 0.1 m/s over {seconds:g} s '
          '(2 strides/s for the hold)\n')
    if table.cover is not None:
        print(f'the table\'s cover {table.cover:g} keeps '
              f'{", ".join(covering_gaits(table, table.cover))}\n')
    print('| cover | margin | changes up | changes down | gaits |\n|---|---|---|---|---|')
    covers = [None] + ([table.cover] if table.cover is not None else [])
    for cover in covers:
        t_ = dataclasses.replace(table, cover=cover)
        for m in (0.05, 0.1, 0.15, 0.2, 0.25, 0.3):
            ch = GaitChooser(t_, margin=m)
            ch.current = ch.preferred(0.1)
            seq, t = [(0.0, ch.current)], 0.0
            while t < seconds:
                g = ch.update(command_at(t, 0.1, top, seconds), 2.0 * step)
                if g != seq[-1][1]:
                    seq.append((t, g))
                t += step
            up = sum(t <= 0.5 * seconds for t, _ in seq[1:])
            print(f'| {"none" if cover is None else f"{cover:g}"} | {m:g} | {up} | '
                  f'{len(seq) - 1 - up} | {" -> ".join(g for _, g in seq)} |')
    return 0


def usable(profile):
    """Each gait's usable range by the cost table (``CostCurve.usable`` to its reach)."""
    from cpg_ros.body.gait_choice import GaitChooser
    table = load_cost_table(profile.name)
    chooser = GaitChooser(table)
    reach = chooser.reach
    print(f'# usable ranges of {os.path.relpath(table.path)} (reach {reach:g}; the chooser '
          f'uses {", ".join(chooser.gaits)})\n')
    print('| gait | top speed m/s | usable speed m/s | stride frequency /s | step m |\n'
          '|---|---|---|---|---|')
    for g, curve in table.curves.items():
        u = curve.usable(reach)
        (v0, v1), (f0, f1), (s0, s1) = u['speed'], u['stride_frequency'], u['step']
        print(f'| {g} | {curve.top_speed:.3f} | {v0:.2f}-{v1:.2f} | {f0:g}-{f1:g} | '
              f'{s0:.3f}-{s1:.3f} |')
    return 0


def switch_phases(text):
    """``--switch-phase``: 'none' -> {}, 'g=p,h=q' -> {g: p, h: q}."""
    if text.strip() == 'none':
        return {}
    out = {}
    for item in text.split(','):
        gait, _, value = item.partition('=')
        out[gait.strip()] = float(value)
    return out


def ramp(profile, top, seconds, feedback, phases=None):
    from dataclasses import replace

    from cpg_ros.body.gait_choice import parse_cost_table
    from cpg_ros.sim.speed_ramp import ramp_run
    table = load_cost_table(profile.name)
    if table is not None and phases is not None:
        # validated as the file's field is
        parse_cost_table({'gaits': {g: {'top_speed': 1.0, 'points': []} for g in table.curves},
                          'switch_phase': phases}, '--switch-phase')
        table = replace(table, switch_phase=phases)
    r = ramp_run(profile, 'auto', top=top, seconds=seconds, table=table, feedback=feedback)
    how = table.path if table is not None else 'no cost table: the Froude rule'
    print(f'# gait_speed --ramp {top:g}: {profile.name}, gait auto ({how}), 0.1 -> {top:g} '
          f'-> 0.1 m/s over {seconds:g} s, feedback {"on" if feedback else "off"}\n')
    print('| t s | command m/s | measured m/s | ratio | gait | heading deg |\n'
          '|---|---|---|---|---|---|')
    for w in r.windows:
        print(f"| {w['t']:.0f} | {w['command']:.3f} | {w['speed']:.3f} | {w['ratio']:.2f} | "
              f"{w['gait']} | {w['heading_deg']:.0f} |")
    worst = r.worst_ratio(0.1)
    print(f'\nfell: {"at %.1f s" % r.fell_at if r.fell else "no"}; gait changes up '
          f'{r.changes_up}, down {r.changes_down}: {r.gaits_used}; windows within 15 %: '
          f'{100 * r.within(0.15):.0f} %, worst ratio {worst["ratio"]:.2f} at '
          f'{worst["command"]:.2f} m/s')
    phase = table.switch_phase if table is not None else {}
    for d in r.dips:
        print(f"after the switch to {d['gait']} at {d['t']:.1f} s (begun at "
              f"{phase.get(d['gait'], 'once chosen')}): slowest 0.5 s {d['ratio']:.2f} of the "
              f'command')
    for v, (up, down) in r.cot.items():
        best = table.cheapest(v) if table is not None else (None, float('nan'))
        print(f'CoT at {v:g} m/s: up {up:.3f}, down {down:.3f}; cheapest fixed gait of the '
              f'table: {best[0]} {best[1]:.3f}')
    return 0


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument('--robot', default='unitree_go2')
    p.add_argument('--joint-damping', type=float, default=None)
    p.add_argument('--gaits', default=None, help='comma-separated (default: the library\'s)')
    p.add_argument('--workers', type=int, default=2)
    p.add_argument('--seconds', type=float, default=cost_sweep.SECONDS)
    p.add_argument('--png', default=None, help='default docs/gait_speed_<robot>.png')
    p.add_argument('--table', default=None, help='draw this cost table, no simulation')
    p.add_argument('--json', default=None, help='write every run as JSON')
    p.add_argument('--ramp', type=float, default=None, metavar='TOP',
                   help='the auto ramp from 0.1 m/s to TOP and back (no sweep)')
    p.add_argument('--ramp-seconds', type=float, default=60.0)
    p.add_argument('--feedback', choices=('on', 'off'), default='off',
                   help='with --ramp: close the loop (body.feedback)')
    p.add_argument('--switch-phase', default=None, metavar='G=P,...|none',
                   help='with --ramp: the switch phases instead of the cost table\'s')
    p.add_argument('--margins', type=float, default=None, metavar='TOP',
                   help='no simulation: the gaits the cost table\'s chooser takes on the ramp '
                   'to TOP and back at each hysteresis margin (the table\'s margin)')
    p.add_argument('--usable', action='store_true',
                   help='no simulation: each gait\'s usable range by the cost table')
    args = p.parse_args(argv)
    profile = load_profile(args.robot)
    if args.usable:
        return usable(profile)
    if args.margins is not None:
        return margins(profile, args.margins, args.ramp_seconds)
    if args.ramp is not None:
        return ramp(profile, args.ramp, args.ramp_seconds, args.feedback == 'on',
                    None if args.switch_phase is None else switch_phases(args.switch_phase))
    if args.table:
        table = load_cost_table(args.table)
        result = from_table(table)
        how = os.path.relpath(table.path)
    else:
        gaits = (args.gaits.split(',') if args.gaits else
                 list(load_library().gaits(profile.body.n_legs)))
        result = cost_sweep.sweep(args.robot, gaits, args.joint_damping, args.seconds,
                                  workers=args.workers, log=lambda m: print(m, flush=True))
        how = (f'cost_sweep, {args.seconds:g} s runs, joint damping '
               f'{args.joint_damping if args.joint_damping is not None else "profile"}')
    if args.json:
        with open(args.json, 'w', encoding='utf-8') as fh:
            json.dump(result, fh, indent=1)
    h = leg_length(profile)
    marks = [(froude_speed(FROUDE_WALK_TROT, h), f'Fr {FROUDE_WALK_TROT}'),
             (froude_speed(FROUDE_TROT_GALLOP, h), f'Fr {FROUDE_TROT_GALLOP}')]
    marks = [m for m in marks if m[0] <= 1.2 * max(
        (r['top_speed'] for r in result.values()), default=0.0)]
    png = args.png or f'docs/gait_speed_{profile.name}.png'
    picture(result, png, f'{profile.name}: cost of transport by gait ({how})', marks)
    print(f'# gait_speed: {profile.name}, {how}\n')
    print(cost_sweep.markdown(result))
    print(f'\nwrote {png}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
