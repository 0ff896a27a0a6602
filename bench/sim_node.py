"""cpg_sim as a ROS 2 node, driven by cpg_node in simulated time: real-time factor, CPU of
both processes, and what the robot did.

``python bench/sim_node.py [--robot R] [--gait G] [--stride-frequency F] [--rate HZ]
[--rtf X,..] [--feedback on,off] [--seconds S] [--rounds N] [--quick]``

Each round starts, for every real-time factor asked, ``cpg_node`` (the robot's profile,
``use_sim_time``, at ``--rate`` Hz of simulated time) and ``cpg_sim`` (``publish_clock``)
as processes, lets the robot settle and start (4 s of wall time), then over ``--seconds``
of wall time measures: the CPU of each process from /proc/<pid>/stat (% of one core), the
simulated time that passed (from ``/clock``) over the wall time (the achieved real-time
factor; 0 asked = as fast as possible), the setpoints received per simulated second, and
the robot's forward speed in body lengths a stride and whether it fell (from ``~/odom``).
``--feedback on,off`` runs cpg_node with its ``feedback`` parameter each way, in turn in
every round (cpg_sim publishes the inputs it listens to): the closed loop's cost.
"""

import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchlib  # noqa: E402

CHILD = r'''
import json, sys, time
import rclpy
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
seconds, warmup = float(sys.argv[1]), float(sys.argv[2])
rclpy.init()
n = rclpy.create_node('bench_sim_watch')
clock, odom, sp = [], [], []
n.create_subscription(Clock, '/clock', lambda m: clock.append(
    (time.monotonic(), m.clock.sec + 1e-9 * m.clock.nanosec)), 100)
n.create_subscription(Odometry, '/cpg_sim/odom', lambda m: odom.append(
    (m.header.stamp.sec + 1e-9 * m.header.stamp.nanosec, m.pose.pose.position.x,
     m.pose.pose.position.z)), 100)
n.create_subscription(JointState, '/cpg_node/joint_setpoints', lambda m: sp.append(
    m.header.stamp.sec + 1e-9 * m.header.stamp.nanosec), 100)
end = time.monotonic() + 120
while not (clock and odom and sp) and time.monotonic() < end:
    rclpy.spin_once(n, timeout_sec=0.05)
t0 = time.monotonic()
while time.monotonic() - t0 < warmup:
    rclpy.spin_once(n, timeout_sec=0.05)
del clock[:], odom[:], sp[:]
print('START', flush=True)
t0 = time.monotonic()
while time.monotonic() - t0 < seconds:
    rclpy.spin_once(n, timeout_sec=0.05)
print('STOP', flush=True)
out = {'wall': clock[-1][0] - clock[0][0], 'sim': clock[-1][1] - clock[0][1],
       'setpoints': len(sp), 'odom': odom}
print(json.dumps(out), flush=True)
n.destroy_node()
rclpy.try_shutdown()
'''


def run(args, rtf, script, feedback='on'):
    import json
    import subprocess
    env = benchlib.ros_env()
    with benchlib.Children() as ch:
        node = ch.start([sys.executable, '-m', 'cpg_ros.ros.cpg_node', '--ros-args', '-p',
                         f'robot:={args.robot}', '-p', f'gait:={args.gait}', '-p',
                         f'stride_frequency_hz:={args.stride_frequency}', '-p',
                         f'rate_hz:={args.rate}', '-p', 'use_sim_time:=true', '-p',
                         f'feedback:={"true" if feedback == "on" else "false"}'], env)
        time.sleep(2.0)
        sim = ch.start([sys.executable, '-m', 'cpg_ros.ros.cpg_sim', '--ros-args', '-p',
                        f'robot:={args.robot}', '-p', f'real_time_factor:={rtf}'], env)
        watch = ch.start([sys.executable, script, str(args.seconds), '4.0'], env,
                         stdout=subprocess.PIPE)
        cpu0 = cpu1 = None
        result = None
        for line in watch.proc.stdout:
            if line.startswith('START'):
                cpu0, t0 = (node.cpu(), sim.cpu()), time.monotonic()
            elif line.startswith('STOP'):
                cpu1, t1 = (node.cpu(), sim.cpu()), time.monotonic()
            elif line.startswith('{'):
                result = json.loads(line)
                break
    if result is None or cpu1 is None:
        raise RuntimeError('the watcher gave no result')
    span = t1 - t0
    odom = result['odom']
    from cpg_ros.body.robot_profile import load_profile
    profile = load_profile(args.robot)
    dt_sim = odom[-1][0] - odom[0][0]
    speed = (odom[-1][1] - odom[0][1]) / dt_sim if dt_sim > 0 else float('nan')
    return {'rtf_asked': rtf, 'rtf': result['sim'] / result['wall'],
            'cpu_node': 100.0 * (cpu1[0] - cpu0[0]) / span,
            'cpu_sim': 100.0 * (cpu1[1] - cpu0[1]) / span,
            'setpoints_per_sim_s': result['setpoints'] / max(result['sim'], 1e-9),
            'bl_per_stride': speed / args.stride_frequency / profile.body.body_length,
            'fell': min(z for _, _, z in odom) < profile.criteria.fall_height}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument('--robot', default='unitree_go2')
    p.add_argument('--gait', default='trot')
    p.add_argument('--stride-frequency', type=float, default=2.0)
    p.add_argument('--rate', type=float, default=500.0, help='cpg_node rate_hz')
    p.add_argument('--rtf', default='1.0,0.5,2.0', help='real-time factors to run')
    p.add_argument('--feedback', default='on', help='cpg_node feedback: on, off or on,off')
    p.add_argument('--seconds', type=float, default=10.0)
    p.add_argument('--rounds', type=int, default=2)
    p.add_argument('--quick', action='store_true')
    args = p.parse_args(argv)
    if args.quick:
        args.rounds, args.seconds, args.rtf = 1, 5.0, '1.0'
    print(benchlib.machine())
    import tempfile
    fd, script = tempfile.mkstemp(prefix='cpg_simwatch_', suffix='.py')
    with os.fdopen(fd, 'w') as fh:
        fh.write(CHILD)
    rows = {}
    try:
        for r in range(args.rounds):
            for rtf, fb in [(float(x), f) for x in args.rtf.split(',')
                            for f in args.feedback.split(',')]:
                res = run(args, rtf, script, fb)
                rows.setdefault((rtf, fb), []).append(res)
                print(f'round {r + 1} rtf {rtf:g} feedback {fb}: achieved {res["rtf"]:.3f}, '
                      f'cpg_node '
                      f'{res["cpu_node"]:.1f} %, cpg_sim {res["cpu_sim"]:.1f} %, setpoints '
                      f'{res["setpoints_per_sim_s"]:.0f}/s sim, {res["bl_per_stride"]:.3f} '
                      f'BL/stride, fell {res["fell"]}', flush=True)
    finally:
        os.unlink(script)
    med = benchlib.median
    table = []
    for (rtf, fb), rs in rows.items():
        table.append([f'{rtf:g}', fb, f'{med([x["rtf"] for x in rs]):.3f}',
                      f'{med([x["cpu_node"] for x in rs]):.1f}',
                      f'{med([x["cpu_sim"] for x in rs]):.1f}',
                      f'{med([x["cpu_node"] + x["cpu_sim"] for x in rs]):.1f}',
                      f'{med([x["setpoints_per_sim_s"] for x in rs]):.0f}',
                      f'{med([x["bl_per_stride"] for x in rs]):.3f}',
                      'yes' if any(x['fell'] for x in rs) else 'no'])
    print()
    print(f'{args.robot}, {args.gait} at {args.stride_frequency:g} strides/s, cpg_node at '
          f'{args.rate:g} Hz of simulated time, {args.rounds} rounds of {args.seconds:g} s')
    print(benchlib.table(table, ['real-time factor asked', 'feedback', 'achieved',
                                 'cpg_node CPU %',
                                 'cpg_sim CPU %', 'both', 'setpoints / simulated s',
                                 'BL/stride', 'fell']))
    return 0


if __name__ == '__main__':
    sys.exit(main())
