"""Issue 19's ramp over ROS: cpg_sim (the Go2) driven by cpg_node with ``gait:=auto``.

``python bench/gait_speed_ros.py [--top 1.0] [--low 0.1] [--seconds 60] [--feedback on|off]
[--gait auto|G --stride-frequency F] [--rate HZ] [--lead S] [--json F]``

cpg_sim (``robot:=unitree_go2``, ``lockstep_lead:=0.007``: simulated time waits for
cpg_node) and cpg_node (``robot:=unitree_go2 gait:=auto use_sim_time:=true``, feedback on
by default, fed cpg_sim's joint_states, imu, odom and foot_contacts) in this process, spun
by one executor. A forward ``cmd_vel`` on simulated time, as ``sim/speed_ramp.py`` has it:
``--low`` (0.1 m/s) for 4 s from the first setpoints cpg_sim takes, then up to ``--top``
over half of ``--seconds`` and back down over the other half, sent every 0.1 s.

Measured from what the nodes publish, resampled on a 5 ms grid of simulated time: the
trunk's pose from cpg_sim's ``~/odom``, the mechanical power sum |tau q_dot| from its
``joint_states`` (effort and velocity), the gait from cpg_node's ``~/gait`` (``auto: G``)
and its stride frequency parameter; then the measures of ``sim/speed_ramp.py`` (2 s
windows of speed against command, the cost of transport around 0.2, 0.5 and 1.0 m/s, the
gait changes up and down, the slowest stride after each switch), and cpg_sim's fall
count. Prints one summary; ``--json`` writes the windows.
"""

import argparse
import json
import math
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                'test'))

from ros_ramp import measure, run  # noqa: E402


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    p.add_argument('--top', type=float, default=1.0)
    p.add_argument('--low', type=float, default=0.1)
    p.add_argument('--seconds', type=float, default=60.0)
    p.add_argument('--feedback', choices=('on', 'off'), default='on')
    p.add_argument('--gait', default='auto', help='cpg_node\'s gait (a fixed one: '
                   '--stride-frequency too)')
    p.add_argument('--stride-frequency', type=float, default=2.0)
    p.add_argument('--rate', type=float, default=200.0,
                   help="cpg_node's rate_hz (simulated time)")
    p.add_argument('--lead', type=float, default=0.007, help="cpg_sim's lockstep_lead, s")
    p.add_argument('--json', help='write the windows and the summary here')
    args = p.parse_args(argv)
    os.environ.setdefault('ROS_DOMAIN_ID', str(random.SystemRandom().randint(120, 215)))
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    import rclpy
    rclpy.init()
    try:
        got, start, end, falls, mass, gravity, wall = run(args)
    finally:
        rclpy.try_shutdown()
    res = measure(args, got, start, end, falls, mass, gravity)
    worst = res.worst_ratio(lo=args.low)
    print(f'ramp {args.low}-{args.top} m/s over {args.seconds:.0f} s, gait:={args.gait}, feedback '
          f'{args.feedback}, over ROS: {wall:.0f} s wall for {end - start:.1f} s simulated')
    print(f'fell: {"at %.1f s" % res.fell_at if res.fell else "no"}; gaits: '
          + ' -> '.join(f'{g} ({t:.1f} s)' for t, g in res.gaits_used)
          + f'; changes up {res.changes_up}, down {res.changes_down}')
    print(f'windows within 15 %: {100 * res.within(0.15):.0f} % of {len(res.windows)}; '
          f'worst {worst["ratio"]:.2f} at {worst["command"]:.2f} m/s ({worst["gait"]})'
          if worst else 'no windows')
    for d in res.dips:
        print(f"after the switch to {d['gait']} at {d['t']:.1f} s: slowest 0.5 s "
              f"{d['ratio']:.2f} of the command")
    for v, (up, down) in sorted(res.cot.items()):
        print(f'CoT at {v} m/s: up {up:.3f}, down {down:.3f}')
    if args.json:
        with open(args.json, 'w') as fh:
            json.dump({'windows': res.windows, 'gaits': res.gaits_used,
                       'changes': [res.changes_up, res.changes_down],
                       'cot': {str(k): v for k, v in res.cot.items()}, 'dips': res.dips,
                       'fell_at': None if not res.fell else res.fell_at,
                       'wall': wall, 'simulated': end - start}, fh, indent=1,
                      default=lambda x: None if isinstance(x, float) and math.isnan(x) else x)
    return 0


if __name__ == '__main__':
    sys.exit(main())
