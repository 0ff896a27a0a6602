"""``cpg sim``'s world and loop options: the perturbations of the stress suite (pushes,
slopes, payload, ground friction, blocks, a step down; ``cpg_ros.sim.terrain``) and the
closed loop (``--feedback``, ``cpg_ros.body.feedback``)."""

import argparse
import math

from cpg_ros.cli.args import CliError, positive

MAX_SLOPE = 45.0        # deg
MAX_PUSH = 5.0          # m/s
MAX_PAYLOAD = 100.0     # kg
MAX_FRICTION = 5.0
MAX_HEIGHT = 0.3        # m: blocks and steps


def _push(value):
    """``--push VX,VY@T``: (t s, forward m/s, left m/s)."""
    speed, sep, when = value.partition('@')
    parts = speed.split(',')
    try:
        vx, vy = (float(p) for p in parts) if len(parts) == 2 else (None, None)
        t = float(when) if sep else None
    except ValueError:
        vx = t = None
    if vx is None or t is None:
        raise argparse.ArgumentTypeError(f'expected VX,VY@SECONDS (m/s forward, left; e.g. '
                                         f'0,1@3), got {value!r}')
    if not all(math.isfinite(v) for v in (vx, vy, t)) or t <= 0.0:
        raise argparse.ArgumentTypeError(f'expected finite speeds and a time > 0, got '
                                         f'{value!r}')
    if math.hypot(vx, vy) > MAX_PUSH:
        raise argparse.ArgumentTypeError(f'expected a push of at most {MAX_PUSH:g} m/s, got '
                                         f'{value!r}')
    return t, vx, vy


def _bounded(what, hi, lo=None, unit=''):
    """An argparse type: a finite number in (0, hi] (or [lo, hi] with ``lo``)."""
    def parse(value):
        v = positive(value) if lo is None else float('nan')
        if lo is not None:
            try:
                v = float(value)
            except ValueError:
                pass
            if not (math.isfinite(v) and lo <= v <= hi):
                raise argparse.ArgumentTypeError(f'expected {what} in [{lo:g}, {hi:g}]{unit}, '
                                                 f'got {value!r}')
        elif v > hi:
            raise argparse.ArgumentTypeError(f'expected {what} in (0, {hi:g}]{unit}, got '
                                             f'{value!r}')
        return v
    return parse


def setup(p):
    p.add_argument('--feedback', choices=('on', 'off'), default='off',
                   help='close the loop: the rhythm and the feet listen to the simulated '
                   'joint states, IMU, odometry and foot forces (default off: open loop)')
    p.add_argument('--push', type=_push, action='append', default=[], metavar='VX,VY@T',
                   help='add VX forward, VY left (m/s) to the trunk at T seconds '
                   '(repeatable)')
    p.add_argument('--slope', type=_bounded('a slope', MAX_SLOPE, -MAX_SLOPE, ' deg'),
                   default=0.0, metavar='DEG', help='ground slope, + uphill (deg)')
    p.add_argument('--cross-slope', type=_bounded('a cross-slope', MAX_SLOPE, -MAX_SLOPE,
                                                  ' deg'),
                   default=0.0, metavar='DEG', help='ground slope across, + left side up (deg)')
    p.add_argument('--payload', type=_bounded('a payload', MAX_PAYLOAD, unit=' kg'),
                   default=0.0, metavar='KG', help='mass on the trunk (kg)')
    p.add_argument('--friction', type=_bounded('a friction coefficient', MAX_FRICTION),
                   default=None, metavar='MU', help='ground friction (default: the model\'s '
                   '0.8)')
    p.add_argument('--blocks', type=_bounded('a block height', MAX_HEIGHT, unit=' m'),
                   default=None, metavar='H', help='scattered blocks H m high ahead of the '
                   'start (seeded)')
    p.add_argument('--step-down', type=_bounded('a step height', MAX_HEIGHT, unit=' m'),
                   default=None, metavar='H', help='start on a platform ending 0.6 m ahead, '
                   'the ground beyond H m lower')


def world_options(args, profile):
    """simulate's keyword arguments for the perturbations and the loop (``CliError`` for a
    push after the end, or terrain on a robot with its own model)."""
    from cpg_ros.sim.terrain import Terrain
    for t, vx, vy in args.push:
        if t >= args.seconds:
            raise CliError(f'--push {vx:g},{vy:g}@{t:g}: after the end of the run '
                           f'({args.seconds:g} s)')
    shaped = {'slope': args.slope, 'cross_slope': args.cross_slope,
              'blocks': None if args.blocks is None else (args.blocks, args.blocks),
              'step_down': args.step_down or 0.0, 'friction': args.friction}
    terrain = Terrain(**shaped)
    changed = not terrain.flat or args.friction is not None
    if (changed or args.payload) and profile.body.mjcf:
        raise CliError(f'--slope, --cross-slope, --blocks, --step-down, --friction and '
                       f'--payload: {profile.name} has its own model (they need the '
                       f'generated one)')
    feedback = None
    if args.feedback == 'on':
        from cpg_ros.body.feedback.feedback import Feedback
        feedback = Feedback(profile)
    return dict(terrain=terrain if changed else None, payload=args.payload,
                pushes=tuple(args.push), feedback=feedback)


def describe(args):
    """One line: what the world does and whether the loop is closed."""
    parts = [f'feedback {args.feedback}']
    if args.slope:
        parts.append(f'slope {args.slope:+g} deg')
    if args.cross_slope:
        parts.append(f'cross-slope {args.cross_slope:+g} deg')
    if args.payload:
        parts.append(f'payload {args.payload:g} kg')
    if args.friction is not None:
        parts.append(f'friction {args.friction:g}')
    if args.blocks is not None:
        parts.append(f'blocks {args.blocks:g} m')
    if args.step_down is not None:
        parts.append(f'step down {args.step_down:g} m')
    parts += [f'push {vx:g},{vy:g} m/s at {t:g} s' for t, vx, vy in args.push]
    return '; '.join(parts)
