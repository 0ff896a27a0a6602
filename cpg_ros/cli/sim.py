"""``cpg sim``: a robot walking a gait in MuJoCo, offline (``cpg_ros.sim``, and with it mujoco,
imported only when it runs)."""

import argparse
import json

import numpy as np

from cpg_ros.body import command
from cpg_ros.cli import perturb
from cpg_ros.cli.args import CliError, gait_library, number, out_png, positive


def _switch_at(value):
    """``--switch G@T``: (gait, seconds)."""
    gait, sep, when = value.partition('@')
    if not sep or not gait:
        raise argparse.ArgumentTypeError(f'expected GAIT@SECONDS (e.g. walk@4), got {value!r}')
    return gait, positive(when)


def _cmd_vel(value):
    """``--cmd-vel vx,vy,wz``: three numbers (m/s, m/s, rad/s) that ``cpg_node``'s
    ``cmd_vel`` would take (``body.command``)."""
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
        out.append(v)
    reason = command.refusal(*out)
    if reason:
        raise argparse.ArgumentTypeError(f'expected a command of at most {command.MAX_SPEED:g} '
                                         f'm/s and {command.MAX_TURN:g} rad/s, got {value!r} '
                                         f'({reason})')
    return tuple(out)


def _stride_frequency(value):
    f = positive(value)
    if f > 10.0:
        raise argparse.ArgumentTypeError(f'expected a stride frequency in (0, 10] strides/s, '
                                         f'got {value!r}')
    return f


def _sim_seconds(value):
    t = positive(value)
    if t > 3600.0:
        raise argparse.ArgumentTypeError(f'expected at most 3600 seconds, got {value!r}')
    return t


def setup_sim(p):
    p.add_argument('--robot', required=True,
                   help='robot profile: a name in config/robots (unitree_go2, hexapod, '
                   'millipede_<legs>, gym_ant) or a YAML file')
    p.add_argument('--gait', default=None,
                   help='gait of the library for its leg count (required but with '
                   '--cost-table)')
    p.add_argument('--stride-frequency', type=_stride_frequency, default=1.5,
                   help='strides per second (default 1.5)')
    p.add_argument('--seconds', type=_sim_seconds, default=10.0,
                   help='simulated seconds from the standing start (default 10)')
    p.add_argument('--switch', type=_switch_at, action='append', default=[], metavar='G@T',
                   help='switch to gait G at T seconds (repeatable)')
    p.add_argument('--cmd-vel', type=_cmd_vel, default=None, metavar='VX,VY,WZ',
                   help='body velocity command, m/s, m/s, rad/s (negative first: '
                   '--cmd-vel=-0.2,0,0); default: the gait\'s own step forward')
    p.add_argument('--kp', type=positive, default=None,
                   help='PD stiffness of every joint, N m/rad (default: the profile\'s)')
    p.add_argument('--kd', type=number(float, 0.0), default=None,
                   help='PD damping of every joint, N m s/rad (default: the profile\'s)')
    p.add_argument('--joint-damping', type=number(float, 0.0), default=None, metavar='D',
                   help='viscous damping of every joint of the simulated model, N m s/rad '
                   '(default: the profile\'s; the compensation is still told the profile\'s; with '
                   '--cost-table: the profile\'s damping for the whole sweep, model and '
                   'compensation)')
    p.add_argument('--compensation', choices=('on', 'off'), default=None,
                   help='the output stage compensates for how the joints follow its targets '
                   '(default: on where the profile states its joints\' dynamics)')
    p.add_argument('--told-damping', type=number(float, 0.0), default=None, metavar='D',
                   help='the joint damping the compensation is told, N m s/rad (default: '
                   'the profile\'s)')
    p.add_argument('--adaptation', choices=('on', 'off'), default='off',
                   help='estimate the joints\' damping online from the measured joint states '
                   'and compensate with it (default off)')
    perturb.setup(p)
    p.add_argument('--gaits-file', default=None, help='gait library (default: the package\'s)')
    p.add_argument('--json', action='store_true', help='print one JSON object')
    p.add_argument('--png', type=out_png, default=None,
                   help='write a picture: the robot along its path above its footfalls')
    p.add_argument('--cost-table', action='store_true',
                   help='no single run: the cost of transport of every gait of the library '
                   'against speed (cpg_ros.sim.cost_sweep), printed as a markdown table')
    p.add_argument('--write', action='store_true',
                   help='with --cost-table: write it to config/cost_tables/<robot>.yaml '
                   '(or --out), for cpg_ros.body.gait_choice')
    p.add_argument('--out', default=None, help='with --cost-table --write: the file')
    p.add_argument('--workers', type=number(int, 1), default=2,
                   help='with --cost-table: simulations at once (default 2)')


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


def _per_chain(values, n_joints):
    """Per-joint values (flat) as the mean over the legs of each chain joint: 'a / b / c'."""
    v = np.asarray(values, dtype=float).reshape(-1, n_joints).mean(axis=0)
    return ' / '.join(f'{x:.3g}' for x in v) + (' (per chain joint)' if n_joints > 1 else '')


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
    lib = gait_library(args)
    names = lib.names(profile.body.n_legs)
    if args.gait is None and not args.cost_table:
        raise CliError('--gait is required (but with --cost-table)')
    for name in ([args.gait] if args.gait else []) + [g for g, _ in args.switch]:
        if name not in names:
            raise CliError(f'no gait {name!r} for {profile.body.n_legs} legs ({profile.name}) '
                           f'in '
                           f'{lib.path} (available: {", ".join(names)})')
    for g, t in args.switch:
        if t >= args.seconds:
            raise CliError(f'--switch {g}@{t:g}: after the end of the run '
                           f'({args.seconds:g} s)')
    if args.joint_damping is not None and profile.body.mjcf:
        raise CliError(f'--joint-damping: {profile.name} has its own model, which keeps its '
                       'joint dynamics')
    compensated = (profile.controller.dynamics_stated if args.compensation is None
                   else args.compensation == 'on')
    if not compensated and (args.adaptation == 'on' or args.told_damping is not None):
        raise CliError('--adaptation and --told-damping need the compensation (--compensation '
                       'on)')
    return profile, lib, sorted(args.switch, key=lambda s: s[1])


def _joint_options(args):
    """simulate's keyword arguments for the joints' dynamics and their compensation."""
    return dict(
        joint_dynamics=(None if args.joint_damping is None else
                        {'damping': args.joint_damping}),
        compensation=None if args.compensation is None else args.compensation == 'on',
        told=None if args.told_damping is None else {'damping': args.told_damping},
        adaptation=args.adaptation == 'on')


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
    used = r['joint_damping']
    comp = ('off' if used is None else
            f"on, damping in use at the end {_per_chain(used, profile.body.n_joints)} N m s/rad"
            f"{' (adapted online)' if r['adaptation'] else ''}")
    print(f"  world           {r['world']}")
    print(f"  joints          damping {_gain_text(r['model_damping'])} N m s/rad (the model's);"
          f" compensation {comp}")
    print(f"  forward speed   {_num(r['speed'], '+.3f')} m/s = {_num(r['bl_per_stride'], '+.3f')}"
          f" body lengths a stride (body length {profile.body.body_length:g} m)")
    print(f"  sideways drift  {_num(r['lateral_speed'], '+.3f')} m/s "
          f"({_num(r['lateral_drift'], '+.3f')} m)")
    print(f"  heading drift   {r['heading_drift']:+.1f} deg (largest "
          f"{r['max_heading_drift']:.1f}; yaw rate {_num(r['yaw_rate'], '+.3f')} rad/s)")
    print(f"  largest roll    {r['max_roll']:.1f} deg, pitch {r['max_pitch']:.1f} deg")
    print(f"  cost of transport {_num(r['cost_of_transport'], '.3f')} (mechanical, sum |tau qd| "
          f"/ (m g v) over {r['cot_strides']} whole strides; {_num(r['mechanical_power'], '.1f')}"
          ' W)')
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


def _cost_table(args, profile, lib):
    """``cpg sim --cost-table``: the sweep of ``cost_sweep``, printed, written if asked."""
    from cpg_ros.body.gait_choice import cost_table_path
    from cpg_ros.sim import cost_sweep
    gaits = [args.gait] if args.gait else list(lib.gaits(profile.body.n_legs))
    feedback = args.feedback == 'on'
    res = cost_sweep.sweep(args.robot, gaits, args.joint_damping, workers=args.workers,
                           gaits_file=args.gaits_file, feedback=feedback,
                           log=lambda m: print(m, flush=True))
    print(cost_sweep.markdown(res))
    if args.write:
        path = args.out or str(cost_table_path(profile.name))
        damping = sorted({float(d) for d in profile.controller.damping.reshape(-1)})
        source = f'cpg sim --cost-table --robot {args.robot}' + (
            f' --gait {args.gait}' if args.gait else '') + (
            f' --joint-damping {args.joint_damping:g}' if args.joint_damping is not None
            else '') + (' --feedback on' if feedback else '') + ' --write'
        cond = {'joint_damping': damping, 'gains': 'the profile\'s (kp, kd)',
                'feedback': 'on (body.feedback, the profile\'s gains)' if feedback else 'off',
                'seconds': cost_sweep.SECONDS, 'frequencies': list(cost_sweep.FREQUENCIES),
                'speed_step': cost_sweep.STEP, 'physics': '2 ms'}
        cost_sweep.write_table(path, cost_sweep.table_document(profile.name, res, cond,
                                                               source))
        print(f'wrote {path}')
    return 0


def cmd_sim(args):
    profile, lib, switches = _sim_inputs(args)
    if args.cost_table:
        return _cost_table(args, profile, lib)
    from cpg_ros.sim.world import gains, simulate     # mujoco only when simulating
    kp = args.kp if args.kp is not None else 'profile'
    kd = args.kd if args.kd is not None else 'profile'
    snapshots = ()
    if args.png:
        import os
        from cpg_ros.sim import render
        os.environ.setdefault('MUJOCO_GL', 'egl')
        snapshots = render.snapshot_times(args.seconds)
    joints = _joint_options(args)
    world = perturb.world_options(args, profile)
    r = simulate(profile, args.gait, args.stride_frequency, args.seconds, switches=switches,
                 cmd_vel=args.cmd_vel, kp=kp, kd=kd, library=lib, record=bool(args.png),
                 snapshots=snapshots, **joints, **world)
    kp_v, kd_v = gains(profile, kp, kd)
    if args.png:
        render.picture(profile, r, args.png)
    out = r.as_dict()
    out.update(kp=_finite(kp_v[0] if np.all(kp_v == kp_v[0]) else kp_v),
               kd=_finite(kd_v[0] if np.all(kd_v == kd_v[0]) else kd_v),
               body_length=profile.body.body_length, legs=profile.body.n_legs, png=args.png,
               model_damping=(profile.controller.damping.reshape(-1).tolist()
                              if args.joint_damping is None else args.joint_damping),
               adaptation=joints['adaptation'], feedback=args.feedback == 'on',
               world=perturb.describe(args))
    if args.json:
        print(json.dumps(_finite(out)))
    else:
        _print_sim(profile, out, kp_v, kd_v)
        if args.png:
            print(f'wrote {args.png}')
    return 1 if r.fell else 0
