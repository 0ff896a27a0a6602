"""The stress suite over ROS: cpg_sim and cpg_node in one namespace, in this process, open
loop (cpg_node ``feedback:=false``) beside closed loop (``feedback:=true``, fed cpg_sim's
joint_states, imu, odom and foot_contacts).

``python bench/robustness_ros.py [--conditions flat,up20,...] [--seconds S]``

Every run: a fresh cpg_sim (``robot:=unitree_go2``, its ground parameters for the
condition, ``lockstep_lead:=0.007``: simulated time waits for cpg_node) and cpg_node (trot
at 2 strides/s, ``use_sim_time``, cmd_vel 0.5 m/s sent once, ``cmd_vel_timeout`` 60 s),
spun by one executor; times from the first setpoints cpg_sim takes (the walk's start):
the speed is the trunk's forward travel from 2 s (the standing start and a stride, as in
``bench/robustness.py``) to ``--seconds`` (default 8), over that time; a fall is cpg_sim's
(its fall criterion). Pushes are the bench's: ``World.push`` called at 3, 4.5 and 6 s
(cpg_sim has no push interface). Sequential, one run at a time (the
nodes share the process's executor).
"""

import argparse
import os
import random
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                'test'))

PUSH_TIMES = (3.0, 4.5, 6.0)     # s after the first setpoints
WARMUP = 2.0          # s: the standing start (3 strides) and a stride, as bench/robustness.py
CONDITIONS = {
    'flat': {},
    'payload3': {'payload': 3.0},
    'up10': {'slope': 10.0},
    'up20': {'slope': 20.0},
    'down20': {'slope': -20.0},
    'cross20': {'cross_slope': 20.0},
    'blocks4': {'blocks': 0.04},
    'step5': {'step_down': 0.05},
    'push_side1': {'push': (0.0, 1.0)},
    'push_fwd1': {'push': (1.0, 0.0)},
}


def run(condition, feedback, seconds, index):
    from geometry_msgs.msg import Twist
    from rclpy.parameter import Parameter
    from rosharness import Harness, all_cycles
    from cpg_ros.ros.cpg_node import CpgNode
    from cpg_ros.ros.cpg_sim import CpgSim
    ground = dict(CONDITIONS[condition])
    push = ground.pop('push', None)
    space = f'/bench_{index}'
    sim = CpgSim(node_name='cpg_sim', namespace=space, parameter_overrides=[
        Parameter('robot', value='unitree_go2'), Parameter('lockstep_lead', value=0.007)]
        + [Parameter(k, value=float(v)) for k, v in ground.items()])
    node = CpgNode(node_name='cpg_node', namespace=space, parameter_overrides=[
        Parameter(k, value=v) for k, v in {
            'robot': 'unitree_go2', 'gait': 'trot', 'stride_frequency_hz': 2.0,
            'use_sim_time': True, 'cmd_vel_timeout': 60.0, 'feedback': feedback}.items()])
    h = Harness(sim, node)
    wall = time.perf_counter()
    try:
        h.spin_until(lambda: node.active and all_cycles(node), 120.0)
        pub = h.probe.create_publisher(Twist, space + '/cmd_vel', 10)
        go = Twist()
        go.linear.x = 0.5
        pub.publish(go)
        h.spin_until(lambda: node.commands.command is not None, 10.0)
        h.spin_until(lambda: sim.targets.accepted > 0, 120.0)
        start = sim.sim_time                 # the first setpoints: the walk's start
        h.spin_until(lambda: sim.sim_time >= start + WARMUP or sim.falls, 600.0)
        if sim.falls:                        # before the measurement: no speed
            return float('nan'), sim.falls, sim.sim_time - start, time.perf_counter() - wall
        x0, t0 = sim.world.base()[0][0], sim.sim_time
        kicks = list(PUSH_TIMES) if push else []
        while sim.sim_time < start + seconds and not sim.falls:
            if kicks and sim.sim_time >= start + kicks[0]:
                kicks.pop(0)
                sim.world.push(*push)
            h.executor.spin_once(timeout_sec=0.01)
        x1, t1 = sim.world.base()[0][0], sim.sim_time
        falls, fell_at = sim.falls, sim.sim_time - start if sim.falls else None
    finally:
        h.close()
    return (x1 - x0) / (t1 - t0), falls, fell_at, time.perf_counter() - wall


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    p.add_argument('--conditions', default=','.join(CONDITIONS))
    p.add_argument('--seconds', type=float, default=8.0)
    args = p.parse_args(argv)
    names = args.conditions.split(',')
    unknown = [c for c in names if c not in CONDITIONS]
    if unknown:
        p.error(f'unknown conditions {unknown}; known: {", ".join(CONDITIONS)}')
    os.environ.setdefault('ROS_DOMAIN_ID', str(random.SystemRandom().randint(120, 215)))
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    import rclpy
    rclpy.init()
    print('condition | open: speed m/s, fall | closed: speed m/s, fall')
    k = 0
    for c in names:
        cells = []
        for fb in (False, True):
            k += 1
            v, falls, at, wall = run(c, fb, args.seconds, k)
            fall = f'fell {at:.1f} s' if falls else 'no fall'
            cells.append(f'{v:+.3f} ({100 * v / 0.5:.0f} %), {fall}, {wall:.0f} s wall')
        print(f'{c} | {cells[0]} | {cells[1]}', flush=True)
    rclpy.shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())
