"""The cost of transport of every gait against speed, measured (Hoyt & Taylor's picture for
a simulated robot): ``cpg sim --cost-table`` and ``bench/gait_speed.py``.

For each gait the commanded forward speed rises from ``start`` in steps of ``step`` m/s;
at each speed the gait runs (``world.simulate``, the profile's PD gains) at every stride
frequency of ``frequencies`` with that speed commanded (the output stage sets the step,
within the legs' reach), and the point kept is the run that did not fall and moved faster
than the gait's last point, with the lowest cost of transport of those that held the
command (at least ``HOLD`` of it), or of all such runs if none held it (so each gait runs
at its own cheapest stride frequency that goes the speed asked, as an animal picks its
own; a cheaper run that fell short would be a cost at a speed nobody asked for, and a
chooser using it would under-speed). A gait's top speed is its last
point: at the next speed every run fell or none gained speed. A gait without a point yet
goes on to the next speed (a gait may not go as slowly as 0.1 m/s), until ``patience``
speeds in a row gave none. Runs go to ``workers`` processes (``concurrent.futures``), one
speed of every gait still going at a time.

``feedback``: every run closed loop (``body.feedback.Feedback``, the profile's gains).
``joint_damping`` replaces the profile's joint damping (N m s/rad) for the whole sweep, in
the model and in what the compensation is told (the Go2's profile states 2, its public
model's). The result is a cost-table
document (``body.gait_choice``'s format), every point with the command that measured it.
"""

import concurrent.futures
import math

FREQUENCIES = (1.0, 1.5, 1.75, 2.0, 2.25, 2.5)   # strides/s tried at every speed
START, STEP = 0.1, 0.1               # m/s
TOP = 3.0                            # m/s: no command beyond this
SECONDS = 8.0                        # per run; the first (3 + 1) / f s are not measured
GAIN = 0.01                          # m/s: a point must be this much faster than the last
PATIENCE = 3                         # speeds without a point before a gait's first one
HOLD = 0.9                           # share of the command a run must reach to be preferred


def load(robot, joint_damping=None):
    """The profile ``robot``, with every joint's damping replaced if asked (under a path
    of its own, so that the simulation's model cache keeps them apart)."""
    from cpg_ros.body.robot_profile import load_profile, parse_profile
    from cpg_ros.share import read_yaml
    profile = load_profile(robot)
    if joint_damping is None:
        return profile
    data = read_yaml(profile.path)
    data['joint_dynamics'] = dict(data['joint_dynamics'], damping=float(joint_damping))
    return parse_profile(data, f'{profile.path}#damping={joint_damping:g}')


def command(robot, gait, f, v, seconds, joint_damping=None, feedback=False):
    """The ``cpg sim`` line of one run."""
    cmd = (f'cpg sim --robot {robot} --gait {gait} --stride-frequency {f:g} '
           f'--cmd-vel {v:g},0,0 --seconds {seconds:g}')
    return cmd + (f' --joint-damping {joint_damping:g}' if joint_damping is not None else
                  '') + (' --feedback on' if feedback else '')


def run(job):
    """One run (in a worker): a dict of what it measured."""
    robot, gait, f, v, seconds, damping, gaits_file, feedback = job
    from cpg_ros.body.feedback.feedback import Feedback
    from cpg_ros.model.gaits import load_library
    from cpg_ros.sim.world import simulate
    profile = load(robot, damping)
    lib = load_library(gaits_file) if gaits_file else None
    r = simulate(profile, gait, f, seconds, cmd_vel=(v, 0.0, 0.0), kp='profile',
                 kd='profile', library=lib, feedback=Feedback(profile) if feedback else None)
    return {'gait': gait, 'stride_frequency': f, 'command': v, 'speed': r.speed,
            'cot': r.cost_of_transport, 'power': r.mechanical_power, 'fell': r.fell,
            'accepted': r.accepted, 'strides': r.cot_strides,
            'source': command(robot, gait, f, v, seconds, damping, feedback)}


def _best(runs, last_speed):
    ok = [r for r in runs if not r['fell'] and math.isfinite(r['cot'])
          and r['speed'] > last_speed + GAIN]
    held = [r for r in ok if r['speed'] >= HOLD * r['command']]
    return min(held or ok, key=lambda r: r['cot'], default=None)


def _why(runs):
    fell = sum(r['fell'] for r in runs)
    return f'{fell}/{len(runs)} fell, fastest {max(r["speed"] for r in runs):.3f} m/s'


def sweep(robot, gaits, joint_damping=None, seconds=SECONDS, frequencies=FREQUENCIES,
          start=START, step=STEP, top=TOP, workers=2, gaits_file=None, patience=PATIENCE,
          feedback=False, log=None):
    """{gait: {'points': [run dicts kept], 'top_speed': m/s, 'runs': every run}}."""
    out = {g: {'points': [], 'top_speed': 0.0, 'runs': [], 'misses': 0} for g in gaits}
    going = list(gaits)
    v = start
    with concurrent.futures.ProcessPoolExecutor(max_workers=workers) as pool:
        while going and v <= top + 1e-9:
            jobs = [(robot, g, f, round(v, 3), seconds, joint_damping, gaits_file, feedback)
                    for g in going for f in frequencies]
            results = list(pool.map(run, jobs))
            for g in list(going):
                runs = [r for r in results if r['gait'] == g]
                out[g]['runs'] += runs
                last = out[g]['points'][-1]['speed'] if out[g]['points'] else 0.0
                best = _best(runs, last)
                if best is None:
                    out[g]['misses'] += 1
                    waiting = not out[g]['points'] and out[g]['misses'] < patience
                    if not waiting:
                        going.remove(g)
                    if log:
                        log(f'{g} {v:.2f} m/s commanded: no point ({_why(runs)})' + (
                            '' if waiting else f'; top {last:.3f} m/s'))
                    continue
                out[g]['points'].append(best)
                out[g]['top_speed'] = best['speed']
                if log:
                    log(f'{g} {v:.2f} m/s commanded: {best["speed"]:.3f} m/s at '
                        f'{best["stride_frequency"]:g} strides/s, CoT {best["cot"]:.3f}')
            v += step
    return out


def table_document(robot, result, conditions, source):
    """The cost-table document (``body.gait_choice``) of a sweep."""
    gaits = {}
    for g, res in result.items():
        if not res['points']:       # it went at no speed: no curve (the markdown says so)
            continue
        gaits[g] = {'top_speed': round(float(res['top_speed']), 4), 'points': [
            {'speed': round(float(p['speed']), 4), 'cot': round(float(p['cot']), 4),
             'stride_frequency': float(p['stride_frequency']),
             'command': round(float(p['command']), 4), 'source': p['source']}
            for p in res['points']]}
    return {'robot': robot, 'source': source, 'conditions': conditions, 'gaits': gaits}


HEADER = '''\
# Mechanical cost of transport by gait and speed, measured in MuJoCo (cpg_ros.sim.cost_sweep):
# CoT = sum |tau q_dot| / (m g v) over whole strides (sim/metrics.py). Every point is the
# cheapest of the stride frequencies tried at that commanded speed that reached 90 % of it
# (or, if none did, the cheapest), its `source` the run;
# top_speed is the gait's fastest point (beyond it every run fell or none gained speed).
# Read by cpg_ros.body.gait_choice (GaitChooser); written by `cpg sim --cost-table --write`.
'''


def write_table(path, document):
    """Write the document with ``HEADER``, atomically."""
    import os
    import tempfile
    import yaml
    text = HEADER + yaml.safe_dump(document, sort_keys=False, width=99)
    folder = os.path.dirname(os.path.abspath(str(path)))
    os.makedirs(folder, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix='.cost-', suffix='.yaml', dir=folder)
    with os.fdopen(fd, 'w', encoding='utf-8') as fh:
        fh.write(text)
    os.replace(tmp, str(path))


def markdown(result):
    """The sweep as a markdown table: per gait and point, speed, CoT, stride frequency."""
    rows = ['| gait | commanded m/s | speed m/s | CoT | strides/s | power W |',
            '|---|---|---|---|---|---|']
    for g, res in result.items():
        for p in res['points']:
            rows.append(f'| {g} | {p["command"]:.2f} | {p["speed"]:.3f} | {p["cot"]:.3f} | '
                        f'{p["stride_frequency"]:g} | {p["power"]:.1f} |')
        rows.append(f'| {g} | top | {res["top_speed"]:.3f} | | | |')
    return '\n'.join(rows)
