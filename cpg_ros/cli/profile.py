"""``cpg profile``: a robot profile from the robot's URDF and an overlay of what a URDF
cannot know (``body.urdf_profile``; the URDF parser is imported only when it runs)."""

import os

from cpg_ros.cli.args import CliError


def setup_profile(p):
    p.add_argument('--urdf', required=True,
                   help='the robot\'s URDF file (expanded: xacro FILE > robot.urdf)')
    p.add_argument('--overlay', default=None,
                   help='YAML of what a URDF cannot know: name, stance (pose or '
                   'body_height), fall_height, gains, shaping, gaits, leg_kind, ignore '
                   '(see cpg_ros/body/urdf_profile.py); default: stated defaults')
    p.add_argument('--out', default=None,
                   help='write the profile to this file (e.g. config/robots/NAME.yaml); '
                   'default: print it')


def cmd_profile(args):
    from cpg_ros.body import urdf_profile
    try:
        with open(args.urdf, encoding='utf-8') as fh:
            text = fh.read()
    except (OSError, UnicodeDecodeError) as exc:
        raise CliError(f'{args.urdf}: cannot read: {getattr(exc, "strerror", None) or exc}'
                       ) from None
    overlay = urdf_profile.read_overlay(args.overlay) if args.overlay else None
    prof, doc, notes = urdf_profile.generate(text, overlay, args.urdf,
                                             args.overlay or 'overlay')
    command = f'cpg profile --urdf {args.urdf}' + (
        f' --overlay {args.overlay}' if args.overlay else '')
    out = urdf_profile.profile_yaml(doc, notes, command)
    if args.out is None:
        print(out, end='')
        return 0
    folder = os.path.dirname(os.path.abspath(args.out))
    if not os.path.isdir(folder):
        raise CliError(f'--out: no directory {folder} for {args.out!r}')
    try:
        with open(args.out, 'w', encoding='utf-8') as fh:
            fh.write(out)
    except OSError as exc:
        raise CliError(f'{args.out}: cannot write: {exc.strerror or exc}') from None
    print(f'wrote {args.out}: {prof.name}, {prof.body.n_legs} {prof.body.leg_kind} legs '
          f'({", ".join(prof.body.leg_names())}), {len(prof.body.joint_names())} joints, '
          f'{prof.body.mass:g} kg')
    return 0
