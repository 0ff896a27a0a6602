"""``cpg record`` and ``cpg analyze-bag``: a bag of the running nodes' topics, and the gait
over time in a bag's JointState topic (rosbags and rclpy imported only by these)."""

import argparse
import json

from cpg_ros.cli.args import CliError, gait_library, number, out_png, positive
from cpg_ros.cli.node import ros_module


def cmd_record(args):
    import os
    if os.path.lexists(args.out):
        raise CliError(f'{args.out} exists: not writing over it')
    ros_module('recorder').record(args.out, topics=args.topics, duration=args.duration)
    return 0


def setup_record(p):
    p.add_argument('--out', required=True, help='the bag to create (a directory; must not '
                   'exist)')
    p.add_argument('--topics', nargs='+', default=None, metavar='T',
                   help='topic names or shell patterns (/robot1/*), any type (default: the '
                   'setpoints, ~/leg_phases, ~/gait, the monitor\'s outputs, /diagnostics, '
                   '/joint_states, ~/odom, ~/contacts)')
    p.add_argument('--duration', type=positive, default=None,
                   help='seconds to record (default: until Ctrl-C)')


def _ranged(lo, hi):
    check = number(float, lo)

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
            stand_amplitude=args.stand_amplitude, library=gait_library(args), legs=legs,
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


def setup_analyze_bag(p):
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
    p.add_argument('--png', type=out_png, default=None,
                   help='also draw the phases, frequency and names over time (.png, .pdf, .svg)')
    p.add_argument('--rate', type=positive, default=10.0,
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
