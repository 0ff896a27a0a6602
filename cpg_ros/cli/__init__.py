"""The ``cpg`` command: offline work on the network, and talking to a running node.

Each subcommand is a function ``cmd_<name>(args)`` registered in ``SUBCOMMANDS`` with its
argument set-up ``setup_<name>(parser)``, both in the module of its group (``network``:
gaits, simulate, analyze, design; ``node``: set-gait, watch; ``plots``: plot; ``bags``:
record, analyze-bag; ``sim``: sim; ``profile``: profile; ``args``: what they share). The
package's own errors (``CpgError``: a bad argument or file, an unknown gait) become a
one-line message and exit status 2. Anything else is a bug and keeps its traceback.
"""

import argparse
import sys

from cpg_ros.cli import bags, network, node, plots, profile, sim
from cpg_ros.cli.args import CliError
from cpg_ros.errors import CpgError


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise CliError(message)


SUBCOMMANDS = {
    'gaits': (network.setup_gaits, network.cmd_gaits,
              'predicted patterns (Tables 1-2) and stored gaits'),
    'simulate': (network.setup_simulate, network.cmd_simulate,
                 'simulate a gait from the paper\'s start'),
    'analyze': (network.setup_analyze, network.cmd_analyze,
                'growth rate and frequency of every mode'),
    'design': (network.setup_design, network.cmd_design,
               'search and verify a parameter set for a pattern, any leg count'),
    'set-gait': (node.setup_set_gait, node.cmd_set_gait,
                 'switch a running cpg_node to a gait (its ~/set_gait/<gait> service)'),
    'watch': (node.setup_watch, node.cmd_watch,
              'a line a second: the gait cpg_node runs, the gait and phases cpg_monitor sees'),
    'plot': (plots.setup_plot, plots.cmd_plot,
             'gait diagram (--gait G) or a switch (--switch A B) as a picture (--out)'),
    'record': (bags.setup_record, bags.cmd_record,
               'record the running nodes\' topics into a rosbag2 MCAP bag (--out)'),
    'analyze-bag': (bags.setup_analyze_bag, bags.cmd_analyze_bag,
                    'the gait over time in a bag\'s JointState topic, as the monitor '
                    'would name it'),
    'sim': (sim.setup_sim, sim.cmd_sim,
            'simulate a robot walking a gait (MuJoCo, no ROS): speed, drift, tilt, duty '
            'factors, falls; --png a picture'),
    'profile': (profile.setup_profile, profile.cmd_profile,
                'a robot profile from the robot\'s URDF (--urdf), with an overlay of what a '
                'URDF cannot know (--overlay): YAML to stdout or --out'),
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
