"""``cpg plot``: a gait diagram or a switch as a picture (matplotlib, imported only here)."""

from cpg_ros.cli.args import CliError, add_common, gait_library, out_png, positive
from cpg_ros.model import gaits as gait_mod


def cmd_plot(args):
    from cpg_ros import plot as plot_mod  # matplotlib only when plotting
    lib = gait_library(args)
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


def setup_plot(p):
    add_common(p)
    what = p.add_mutually_exclusive_group(required=True)
    what.add_argument('--gait', help='gait diagram and signals of this gait')
    what.add_argument('--switch', nargs=2, metavar=('A', 'B'),
                      help='signals and leg phases around a switch from A to B')
    p.add_argument('--out', required=True, type=out_png, help='picture file (.png, .pdf, .svg)')
    p.add_argument('--strides', type=positive, default=None,
                   help='strides drawn (default 2 for --gait; 6 after the switch)')
