"""The ``cpg`` command: offline work on the network, and talking to a running node.

Each subcommand is a function ``cmd_<name>(args)`` registered in ``SUBCOMMANDS`` with its
argument set-up; the package's own errors (``CpgError``: a bad argument or file, an unknown
gait) become a one-line message and exit status 2. Anything else is a bug and keeps its
traceback.
"""

import argparse
import json
import sys

import numpy as np

from cpg_ros.errors import CpgError
from cpg_ros.model import gaits as gait_mod
from cpg_ros.analysis.simulation import paper_initial_condition, settle
from cpg_ros.model.stability import modes
from cpg_ros.model.symmetry import circular_distance, format_fraction, primary_patterns


class CliError(CpgError):
    pass


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise CliError(message)


def _number(kind, lo=None, strict=False, also=()):
    """An argparse type: a ``kind`` (int or float) number, finite, ``> lo`` (``strict``) or
    ``>= lo``; the words in ``also`` pass as they are."""
    what = 'a whole number' if kind is int else 'a number'
    bound = '' if lo is None else f' {">" if strict else ">="} {lo:g}'
    if strict and lo == 0:
        what, bound = ('a positive whole number' if kind is int else 'a positive number'), ''
    words = ''.join(f'{w} or ' for w in also)

    def parse(value):
        if value in also:
            return value
        try:
            v = kind(value)
        except ValueError:
            raise argparse.ArgumentTypeError(f'expected {words}{what}, got {value!r}') from None
        if not np.isfinite(v) or (lo is not None and (v <= lo if strict else v < lo)):
            raise argparse.ArgumentTypeError(f'expected {words}{what}{bound}, got {value!r}')
        return v
    return parse


_positive = _number(float, 0.0, strict=True)
_count = _number(int, 0)


def _threshold(value):
    _number(float, 0.0, also=('auto',))(value)
    return value


def _legs(value):
    legs = _number(int, 2)(value)
    if legs % 2 or legs > 400:
        raise argparse.ArgumentTypeError(f'legs must be even and in 2..400, got {legs}')
    return legs


def _library(args):
    return gait_mod.load_library(getattr(args, 'gaits_file', None))


def _gait(args):
    lib = _library(args)
    if args.gait == gait_mod.STAND:
        raise CliError('stand has no oscillation to simulate or analyse')
    return lib.get(args.legs, args.gait)


def _pattern_grid(pattern):
    """Rows of leg-cell phases laid out as Tables 1-2 (front pair on top, left | right)."""
    fr = pattern.fractions
    rows = []
    for p in reversed(range(pattern.n_pairs * 2)):
        rows.append((format_fraction(fr[2 * p]), format_fraction(fr[2 * p + 1])))
    return rows


def cmd_gaits(args):
    lib = _library(args)
    n = args.legs // 2
    pats = primary_patterns(n)
    stored = lib.gaits(args.legs)
    by_pattern = {}
    for name, g in stored.items():
        by_pattern.setdefault(g.pattern.name, []).append(name)
    print(f'Primary Hopf patterns for {args.legs} legs ({4 * n} cells), eq. (12); '
          f'phases of cells 1..{4 * n}, front pair on top, left | right:')
    for pat in pats:
        grid = '  '.join(f'{lft}|{rgt}' for lft, rgt in _pattern_grid(pat))
        have = ', '.join(by_pattern.get(pat.name, [])) or '-'
        print(f'  U{pat.j},{pat.k} {pat.name:<16} waves {format_fraction(pat.waves):>4}  '
              f'gaits: {have:<12} cells top->bottom: {grid}')
    print(f'Gaits with parameters for {args.legs} legs in {lib.path}: '
          + ', '.join(lib.names(args.legs)))
    return 0


def cmd_simulate(args):
    gait = _gait(args)
    net = gait.network()
    res = settle(net, paper_initial_condition(net), duration=args.duration)
    legs = args.legs
    if not res.oscillating:
        out = {'gait': gait.name, 'legs': legs, 'oscillating': False,
               'amplitude': float(np.max(res.amplitudes))}
        if args.json:
            print(json.dumps(out))
        else:
            print(f'{gait.name}: no oscillation after {args.duration} time units '
                  f'(amplitude {out["amplitude"]:.3g})')
        return 1
    ref = gait.pattern.phases
    dist = circular_distance(res.phases, ref)
    out = {'gait': gait.name, 'legs': legs, 'pattern': gait.pattern.name,
           'oscillating': True, 'period': res.period,
           'amplitude': float(res.amplitudes[0]),
           'leg_phases': [float(v) for v in res.phases[:legs]],
           'expected_leg_phases': [float(v) for v in ref[:legs]],
           'max_leg_error': float(np.max(dist[:legs])),
           'max_cell_error': float(np.max(dist))}
    if args.json:
        print(json.dumps(out))
        return 0
    print(f'{gait.name} ({legs} legs, pattern {gait.pattern.name}): period '
          f'{res.period:.4f} model time units, x amplitude {res.amplitudes[0]:.4f}')
    print('  leg  cell  phase    expected  error')
    for i in range(legs):
        side = 'L' if i % 2 == 0 else 'R'
        print(f'  {side}{i // 2 + 1:<3} {i + 1:>4}  {res.phases[i]:.4f}   {ref[i]:.4f}    '
              f'{dist[i]:.4f}')
    print(f'  largest error: legs {out["max_leg_error"]:.4f}, all {net.cells} cells '
          f'{out["max_cell_error"]:.4f} cycle')
    return 0


def cmd_analyze(args):
    gait = _gait(args)
    net = gait.network()
    print(f'Modes at the stand for {gait.name} ({args.legs} legs): leading eigenvalue of '
          'each U_jk, sorted by growth rate')
    print('  mode     pattern           growth rate   frequency (cycles/unit)  period')
    for m in modes(net):
        per = f'{1.0 / m.frequency:.3f}' if m.frequency > 0 else '-'
        mark = '  <- intended' if m.pattern == gait.pattern else ''
        print(f'  U{m.pattern.j},{m.pattern.k:<5} {m.pattern.name:<16} {m.growth_rate:+.6f}'
              f'     {m.frequency:.6f}                {per}{mark}')
    return 0


def _design_command(args):
    """The command line that reproduces a design (the ``source`` of a written entry)."""
    cmd = f'cpg design --legs {args.legs} --gait {args.gait} --seed {args.seed}'
    for flag, value, default in (('--extra', args.extra, None),
                                 ('--threshold', args.threshold, 'auto'),
                                 ('--samples', args.samples, 20000),
                                 ('--candidates', args.candidates, 6),
                                 ('--bound', args.bound, 0.03)):
        if value != default:
            cmd += f' {flag} {value}'
    return cmd


def _design_check(args, design_mod):
    """``--check``: the verification of a stored gait, without searching."""
    gait = _gait(args)
    net = gait.network()
    ver = design_mod.verify(net, gait.pattern, n_random=args.random, seed=args.seed)
    print(f'{gait.name} ({args.legs} legs, pattern {gait.pattern.name}) from {_library(args).path}'
          f'; source: {gait.source}')
    print(f'verification: {ver.duration:.0f} time units from each start (seed {args.seed})')
    for r in [ver.seeded] + ver.random:
        print('  ' + design_mod.describe_start(r))
    print(f'seeded start {"reached" if ver.seeded.reached else "missed"} {gait.pattern.name}; '
          f'{ver.random_reached}/{len(ver.random)} random starts reached it')
    return 0 if ver.seeded.reached else 1


def cmd_design(args):
    from cpg_ros.analysis import design as design_mod  # scipy.optimize only when designing
    if args.check:
        return _design_check(args, design_mod)
    n = args.legs // 2
    pattern = design_mod.resolve_target(n, args.gait)
    extra = design_mod.parse_extra(args.extra, pattern) if args.extra else ()
    threshold = None if args.threshold == 'auto' else float(args.threshold)
    if args.write:
        name = args.name or design_mod.gait_name(pattern)
        path = args.gaits_file or gait_mod.default_path()
        design_mod.check_writable(path, args.legs, name)
    try:
        res = design_mod.design(n, pattern, seed=args.seed, extra_terms=extra,
                                samples=args.samples, candidates=args.candidates,
                                bound=args.bound, threshold=threshold, n_random=args.random,
                                log=lambda msg: print(msg, flush=True))
    except design_mod.DesignError as exc:
        print(f'cpg design: {exc}')
        return 1
    print('\n'.join(design_mod.report(res)))
    if args.write:
        fields = {'pattern': pattern.name, **res.params.fields(),
                  'source': _design_command(args), 'note': design_mod.note(res)}
        how = design_mod.write_gait(path, args.legs, name, fields)
        print(f'{how} gait {name!r} for {args.legs} legs in {path}')
    return 0


def _add_common(p, gait=False):
    p.add_argument('--legs', type=_legs, default=4, help='number of legs (even, default 4)')
    p.add_argument('--gaits-file', default=None, help='gait library (default: the package\'s)')
    if gait:
        p.add_argument('--gait', required=True, help='gait name from the library')


def _setup_gaits(p):
    _add_common(p)


def _setup_simulate(p):
    _add_common(p, gait=True)
    p.add_argument('--duration', type=_positive, default=3000.0,
                   help='model time units to simulate (default 3000)')
    p.add_argument('--json', action='store_true', help='print one JSON object')


def _setup_analyze(p):
    _add_common(p, gait=True)


def _setup_design(p):
    _add_common(p)
    p.add_argument('--gait', required=True,
                   help='target pattern, as `cpg gaits` names it (tripod, metachronal+, '
                   'u3_1-) or as a gait name (metachronal, wave_3, wave_3_minus)')
    p.add_argument('--seed', type=int, default=0, help='random seed (default 0)')
    p.add_argument('--write', action='store_true',
                   help='add the verified set to the gaits file under --legs')
    p.add_argument('--check', action='store_true',
                   help='no search: verify the stored gait --gait (period, amplitude, starts)')
    p.add_argument('--name', default=None, help='gait name to write (default from the pattern)')
    p.add_argument('--extra', default=None,
                   help='extra coupling orbits, comma-separated: M (one way i -> i+2M), '
                   'Mx (across, offset M), resonant (orbits the target does not feel)')
    p.add_argument('--threshold', type=_threshold, default='auto',
                   help='growth rate the target must exceed and the others stay below '
                   '(default auto: 0, or 0.004 if the target would grow slower than 0.002)')
    p.add_argument('--samples', type=_count, default=20000, help='random sets (default 20000)')
    p.add_argument('--candidates', type=_count, default=6,
                   help='candidates to simulate at most (default 6)')
    p.add_argument('--bound', type=_positive, default=0.03,
                   help='largest |coupling strength| searched (default 0.03)')
    p.add_argument('--random', type=_count, default=5,
                   help='random small starts simulated (default 5)')


def _ros(module='cli_ros'):
    """The rclpy half of the command (``cpg_ros.ros.<module>``), imported only when a
    subcommand needs it."""
    import importlib
    try:
        return importlib.import_module(f'cpg_ros.ros.{module}')
    except ImportError as exc:
        raise CliError(f'this subcommand needs rclpy (ROS 2 Jazzy): {exc}') from None


def cmd_set_gait(args):
    ros = _ros()
    ok, _ = ros.set_gait(args.gait, node=args.node, timeout=args.timeout, namespace=args.ns)
    return 0 if ok else 1


def cmd_watch(args):
    return _ros().watch(node=args.node, monitor=args.monitor, interval=args.interval,
                        count=args.count, namespace=args.ns)


def _add_node_names(p):
    p.add_argument('--node', default='cpg_node',
                   help='the node: relative names are under --ns (default cpg_node)')
    p.add_argument('--ns', default=None,
                   help='namespace of relative names (default: $ROS_NAMESPACE, else /)')


def _setup_set_gait(p):
    p.add_argument('gait', help='gait name (the node offers one service per gait, and stand)')
    _add_node_names(p)
    p.add_argument('--timeout', type=_positive, default=5.0,
                   help='seconds to wait for the service (default 5)')


def _setup_watch(p):
    _add_node_names(p)
    p.add_argument('--monitor', default='cpg_monitor',
                   help='the monitor (default cpg_monitor, under --ns)')
    p.add_argument('--interval', type=_positive, default=1.0,
                   help='seconds between lines (default 1)')
    p.add_argument('--count', type=int, default=0, help='lines to print (default: until ^C)')


def cmd_plot(args):
    from cpg_ros import plot as plot_mod  # matplotlib only when plotting
    lib = _library(args)
    names = lib.names(args.legs)
    wanted = [args.gait] if args.gait else list(args.switch)
    for name in wanted:
        if name not in names:
            raise CliError(f'no gait {name!r} for {args.legs} legs in {lib.path} '
                           f'(available: {", ".join(names)})')
    if args.gait:
        if args.gait == gait_mod.STAND:
            raise CliError('stand has no oscillation to draw a gait diagram of')
        phases = plot_mod.gait_figure(lib.get(args.legs, args.gait), args.out,
                                      strides=args.strides or 2.0)
        print(f'wrote {args.out}: {args.gait}, {args.legs} legs, measured phases '
              + ' '.join(f'{v:.3f}' for v in phases))
        return 0
    src, dst = args.switch
    if src == dst:
        raise CliError(f'--switch needs two different gaits, got {src} twice')
    tr = plot_mod.switch_figure(lib, args.legs, src, dst, args.out,
                                after=args.strides or 6.0)
    print(f'wrote {args.out}: {src} -> {dst}, {args.legs} legs, lands in '
          f'{tr.strides_to_land:g} strides')
    return 0


def _out_png(value):
    import os
    folder = os.path.dirname(os.path.abspath(value))
    if not os.path.isdir(folder):
        raise argparse.ArgumentTypeError(f'no directory {folder} for {value!r}')
    if not value.lower().endswith(('.png', '.pdf', '.svg')):
        raise argparse.ArgumentTypeError(f'{value!r}: the file name must end in .png, .pdf '
                                         'or .svg')
    return value


def _setup_plot(p):
    _add_common(p)
    what = p.add_mutually_exclusive_group(required=True)
    what.add_argument('--gait', help='gait diagram and signals of this gait')
    what.add_argument('--switch', nargs=2, metavar=('A', 'B'),
                      help='signals and leg phases around a switch from A to B')
    p.add_argument('--out', required=True, type=_out_png, help='picture file (.png, .pdf, .svg)')
    p.add_argument('--strides', type=_positive, default=None,
                   help='strides drawn (default 2 for --gait; 6 after the switch)')


def cmd_record(args):
    import os
    if os.path.lexists(args.out):
        raise CliError(f'{args.out} exists: not writing over it')
    _ros('recorder').record(args.out, topics=args.topics, duration=args.duration)
    return 0


def _setup_record(p):
    p.add_argument('--out', required=True, help='the bag to create (a directory; must not '
                   'exist)')
    p.add_argument('--topics', nargs='+', default=None, metavar='T',
                   help='topic names or shell patterns (/robot1/*), any type (default: the '
                   'setpoints, ~/leg_phases, ~/gait, the monitor\'s outputs, /diagnostics, '
                   '/joint_states, ~/odom, ~/contacts)')
    p.add_argument('--duration', type=_positive, default=None,
                   help='seconds to record (default: until Ctrl-C)')


def _ranged(lo, hi):
    check = _number(float, lo)

    def parse(value):
        v = check(value)
        if v > hi:
            raise argparse.ArgumentTypeError(f'expected a number in {lo:g}..{hi:g}, got '
                                             f'{value!r}')
        return v
    return parse


def cmd_analyze_bag(args):
    from cpg_ros.analysis import bags, gait_segments
    legs = [leg.strip() for leg in args.legs.split(',')] if args.legs else None
    if legs is not None and (len(legs) < 2 or len(legs) % 2 or not all(legs)
                             or len(set(legs)) != len(legs)):
        raise CliError(f'--legs needs an even number (2 or more) of distinct names, got '
                       f'{args.legs!r}')
    with bags.Bag(args.bag) as bag:
        topic = bag.joint_state_topic(args.topic)
        timeline = gait_segments.analyze(
            bag.joint_states(topic), suffix=args.joint_suffix, rate_hz=args.rate,
            window_strides=args.window_strides, tolerance=args.tolerance,
            stand_amplitude=args.stand_amplitude, library=_library(args), legs=legs,
            receive_time=args.receive_time)
    if args.png:
        from cpg_ros import plot as plot_mod  # matplotlib only when drawing
        plot_mod.timeline_figure(timeline, args.png, title=f'{args.bag}: {topic}')
    if args.json:
        print(json.dumps({'bag': str(args.bag), 'topic': topic,
                          'joint_suffix': args.joint_suffix, **timeline.as_dict()}))
        return 0 if timeline.segments else 1
    span = (timeline.last_stamp or 0.0) - (timeline.first_stamp or 0.0)
    clock = 'receive times' if args.receive_time else 'stamps'
    print(f'{args.bag}: {topic}, {len(timeline.legs)} legs ({", ".join(timeline.legs)}; '
          f'joints *{args.joint_suffix}), {timeline.received} messages ({timeline.accepted} '
          f'used) over {span:.2f} s of {clock} from {timeline.first_stamp:.3f}')
    if timeline.counts:
        counts = sorted(timeline.counts.items())
        print('skipped or handled: ' + ', '.join(f'{v} {k}' for k, v in counts))
    if not timeline.segments:
        print('no gait named: the monitor needs a few whole strides of every leg')
        return 1
    print('\n'.join(gait_segments.describe(timeline)))
    if args.png:
        print(f'wrote {args.png}')
    return 0


def _setup_analyze_bag(p):
    p.add_argument('bag', help='a rosbag2 bag (directory, or its .mcap / .db3 file) or a ROS 1 '
                   '.bag file')
    p.add_argument('--topic', default=None,
                   help='the sensor_msgs/JointState topic (default: the bag\'s only one)')
    p.add_argument('--joint-suffix', default='_hip',
                   help='the joint of each leg that carries the rhythm (default _hip)')
    p.add_argument('--legs', default=None, metavar='A,B,...',
                   help='leg names (joint names minus the suffix) in cell order: left, right '
                   'of the rearmost pair first (default: the order of the first message)')
    p.add_argument('--json', action='store_true', help='print one JSON object')
    p.add_argument('--png', type=_out_png, default=None,
                   help='also draw the phases, frequency and names over time (.png, .pdf, .svg)')
    p.add_argument('--rate', type=_positive, default=10.0,
                   help='estimates per second of stamps (the monitor\'s publish_rate_hz; '
                   'default 10)')
    p.add_argument('--window-strides', type=_ranged(1.0, 20.0), default=3.0,
                   help='strides of history an estimate uses (default 3)')
    p.add_argument('--tolerance', type=_ranged(0.001, 0.25), default=0.05,
                   help='largest phase distance (cycles) for a pattern to name the gait '
                   '(default 0.05)')
    p.add_argument('--stand-amplitude', type=_ranged(0.0, 10.0), default=0.01,
                   help='below this peak-to-peak swing on every leg the gait is stand '
                   '(default 0.01)')
    p.add_argument('--receive-time', action='store_true',
                   help='time the samples by the bag\'s receive times, not their header '
                   'stamps (for streams whose stamps are not set)')
    p.add_argument('--gaits-file', default=None,
                   help='gait library for the names of stored gaits (default: the package\'s)')


def _switch_at(value):
    """``--switch G@T``: (gait, seconds)."""
    gait, sep, when = value.partition('@')
    if not sep or not gait:
        raise argparse.ArgumentTypeError(f'expected GAIT@SECONDS (e.g. walk@4), got {value!r}')
    return gait, _positive(when)


def _cmd_vel(value):
    """``--cmd-vel vx,vy,wz``: three finite numbers (m/s, m/s, rad/s)."""
    parts = value.split(',')
    if len(parts) != 3:
        raise argparse.ArgumentTypeError(f'expected VX,VY,WZ (three numbers: m/s, m/s, '
                                         f'rad/s), got {value!r}')
    out = []
    for part in parts:
        try:
            v = float(part)
        except ValueError:
            raise argparse.ArgumentTypeError(f'expected VX,VY,WZ (three numbers), got '
                                             f'{value!r}') from None
        if not np.isfinite(v) or abs(v) > 10.0:
            raise argparse.ArgumentTypeError(f'expected finite numbers within +-10, got '
                                             f'{value!r}')
        out.append(v)
    return tuple(out)


def _stride_frequency(value):
    f = _positive(value)
    if f > 10.0:
        raise argparse.ArgumentTypeError(f'expected a stride frequency in (0, 10] strides/s, '
                                         f'got {value!r}')
    return f


def _sim_seconds(value):
    t = _positive(value)
    if t > 3600.0:
        raise argparse.ArgumentTypeError(f'expected at most 3600 seconds, got {value!r}')
    return t


def _setup_sim(p):
    p.add_argument('--robot', required=True,
                   help='robot profile: a name in config/robots (unitree_go2, hexapod, '
                   'millipede_<legs>, gym_ant) or a YAML file')
    p.add_argument('--gait', required=True, help='gait of the library for its leg count')
    p.add_argument('--stride-frequency', type=_stride_frequency, default=1.5,
                   help='strides per second (default 1.5)')
    p.add_argument('--seconds', type=_sim_seconds, default=10.0,
                   help='simulated seconds from the standing start (default 10)')
    p.add_argument('--switch', type=_switch_at, action='append', default=[], metavar='G@T',
                   help='switch to gait G at T seconds (repeatable)')
    p.add_argument('--cmd-vel', type=_cmd_vel, default=None, metavar='VX,VY,WZ',
                   help='body velocity command, m/s, m/s, rad/s (negative first: '
                   '--cmd-vel=-0.2,0,0); default: the gait\'s own step forward')
    p.add_argument('--kp', type=_positive, default=None,
                   help='PD stiffness of every joint, N m/rad (default: the profile\'s)')
    p.add_argument('--kd', type=_number(float, 0.0), default=None,
                   help='PD damping of every joint, N m s/rad (default: the profile\'s)')
    p.add_argument('--gaits-file', default=None, help='gait library (default: the package\'s)')
    p.add_argument('--json', action='store_true', help='print one JSON object')
    p.add_argument('--png', type=_out_png, default=None,
                   help='write a picture: the robot along its path above its footfalls')


def _finite(value):
    """JSON-safe: NaN and infinities become None, arrays lists."""
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite(v) for v in value]
    if isinstance(value, (np.floating, float)):
        return float(value) if np.isfinite(value) else None
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.bool_):
        return bool(value)
    return value


def _gain_text(values):
    v = np.asarray(values, dtype=float)
    return f'{v[0]:g}' if np.all(v == v[0]) else f'{v.min():g}..{v.max():g}'


def _sim_inputs(args):
    """The profile, the library and the checked switches of ``cpg sim``."""
    import importlib.util
    from cpg_ros.body.robot_profile import ProfileError, load_profile
    if importlib.util.find_spec('mujoco') is None:
        raise CliError('cpg sim needs MuJoCo: pip install mujoco (see requirements.txt)')
    try:
        profile = load_profile(args.robot)
    except ProfileError as exc:
        raise CliError(str(exc)) from None
    lib = _library(args)
    names = lib.names(profile.body.n_legs)
    for name in [args.gait] + [g for g, _ in args.switch]:
        if name not in names:
            raise CliError(f'no gait {name!r} for {profile.body.n_legs} legs ({profile.name}) in '
                           f'{lib.path} (available: {", ".join(names)})')
    for g, t in args.switch:
        if t >= args.seconds:
            raise CliError(f'--switch {g}@{t:g}: after the end of the run '
                           f'({args.seconds:g} s)')
    return profile, lib, sorted(args.switch, key=lambda s: s[1])


def _num(value, spec):
    """``value`` formatted, or n/a (not measured: a run too short for its warm-up)."""
    return format(value, spec) if value is not None and np.isfinite(value) else 'n/a'


def _print_sim(profile, r, kp, kd):
    f = r['stride_frequency']
    crit = profile.criteria
    fell = (f"at {r['fell_at']:.2f} s (base below {crit.fall_height:g} m or tilt beyond "
            f"{crit.fall_tilt:g} deg)" if r['fell'] else 'no')
    print(f"{profile.name}: {r['gait']} at {f:g} strides/s for {r['seconds']:g} s (PD kp "
          f"{_gain_text(kp)}, kd {_gain_text(kd)}; 2 ms physics); measured from "
          f"{r['measured_from']:.2f} s")
    print(f"  forward speed   {_num(r['speed'], '+.3f')} m/s = {_num(r['bl_per_stride'], '+.3f')}"
          f" body lengths a stride (body length {profile.body.body_length:g} m)")
    print(f"  sideways drift  {_num(r['lateral_speed'], '+.3f')} m/s "
          f"({_num(r['lateral_drift'], '+.3f')} m)")
    print(f"  heading drift   {r['heading_drift']:+.1f} deg (largest "
          f"{r['max_heading_drift']:.1f}; yaw rate {_num(r['yaw_rate'], '+.3f')} rad/s)")
    print(f"  largest roll    {r['max_roll']:.1f} deg, pitch {r['max_pitch']:.1f} deg")
    print('  duty factor from the foot contacts (commanded), front pair on top, left | right:')
    names = profile.body.leg_names()
    w = max(len(n) for n in names)
    for p in reversed(range(profile.body.n_legs // 2)):
        cells = [f"{names[k]:>{w}} {r['duty'][names[k]]:.2f} "
                 f"({r['duty_commanded'][names[k]]:.2f})" for k in (2 * p, 2 * p + 1)]
        print('   ' + ' | '.join(cells))
    if len(r['segments']) > 1:
        print('  segments (from the end of each switch): ' + ';  '.join(
            f"{s['gait']} {_num(s['speed'], '+.3f')} m/s {_num(s['bl_per_stride'], '+.2f')} "
            f"BL/stride"
            for s in r['segments']))
    print(f'  fell: {fell}')


def cmd_sim(args):
    profile, lib, switches = _sim_inputs(args)
    from cpg_ros.sim.world import gains, simulate     # mujoco only when simulating
    kp = args.kp if args.kp is not None else 'profile'
    kd = args.kd if args.kd is not None else 'profile'
    snapshots = ()
    if args.png:
        import os
        from cpg_ros.sim import render
        os.environ.setdefault('MUJOCO_GL', 'egl')
        snapshots = render.snapshot_times(args.seconds)
    r = simulate(profile, args.gait, args.stride_frequency, args.seconds, switches=switches,
                 cmd_vel=args.cmd_vel, kp=kp, kd=kd, library=lib, record=bool(args.png),
                 snapshots=snapshots)
    kp_v, kd_v = gains(profile, kp, kd)
    if args.png:
        render.picture(profile, r, args.png)
    out = r.as_dict()
    out.update(kp=_finite(kp_v[0] if np.all(kp_v == kp_v[0]) else kp_v),
               kd=_finite(kd_v[0] if np.all(kd_v == kd_v[0]) else kd_v),
               body_length=profile.body.body_length, legs=profile.body.n_legs, png=args.png)
    if args.json:
        print(json.dumps(_finite(out)))
    else:
        _print_sim(profile, out, kp_v, kd_v)
        if args.png:
            print(f'wrote {args.png}')
    return 1 if r.fell else 0


SUBCOMMANDS = {
    'gaits': (_setup_gaits, cmd_gaits, 'predicted patterns (Tables 1-2) and stored gaits'),
    'simulate': (_setup_simulate, cmd_simulate, 'simulate a gait from the paper\'s start'),
    'analyze': (_setup_analyze, cmd_analyze, 'growth rate and frequency of every mode'),
    'design': (_setup_design, cmd_design,
               'search and verify a parameter set for a pattern, any leg count'),
    'set-gait': (_setup_set_gait, cmd_set_gait,
                 'switch a running cpg_node to a gait (its ~/set_gait/<gait> service)'),
    'watch': (_setup_watch, cmd_watch,
              'a line a second: the gait cpg_node runs, the gait and phases cpg_monitor sees'),
    'plot': (_setup_plot, cmd_plot,
             'gait diagram (--gait G) or a switch (--switch A B) as a picture (--out)'),
    'record': (_setup_record, cmd_record,
               'record the running nodes\' topics into a rosbag2 MCAP bag (--out)'),
    'analyze-bag': (_setup_analyze_bag, cmd_analyze_bag,
                    'the gait over time in a bag\'s JointState topic, as the monitor '
                    'would name it'),
    'sim': (_setup_sim, cmd_sim,
            'simulate a robot walking a gait (MuJoCo, no ROS): speed, drift, tilt, duty '
            'factors, falls; --png a picture'),
}


def build_parser():
    parser = _Parser(prog='cpg', description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest='command', parser_class=_Parser)
    for name, (setup, _, helptext) in SUBCOMMANDS.items():
        setup(sub.add_parser(name, help=helptext, description=helptext))
    return parser


def main(argv=None):
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
        if not args.command:
            parser.print_help()
            return 2
        return SUBCOMMANDS[args.command][1](args)
    except CpgError as exc:
        msg = exc.args[0] if exc.args else str(exc)
        print(f'cpg: error: {msg}', file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:  # output piped into head and the like
        return 0


if __name__ == '__main__':
    sys.exit(main())
