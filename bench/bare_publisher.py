"""The floor: a bare rclpy publisher of the JointState cpg_node publishes, nothing else.

``bare_publisher.py [--rate HZ] [--legs N] [--per-leg] [--executor events|single]
[--compute] [--per-tick] [--ops K] [--node-publishers]``

Node ``bare`` publishes ``/bare/joint_setpoints`` (2 x legs joints named like cpg_node's,
position and velocity filled from an array each tick, header stamp = node clock) on a
steady-clock timer; ``--per-leg`` also publishes ``/bare/legs/<leg>`` like cpg_node.
``events`` spins ``rclpy.experimental.EventsExecutor`` in ``spin_once`` steps exactly as
``cpg_node`` does; ``single`` spins the SingleThreadedExecutor with ``spin()``.
``--compute`` adds the node's computation (``Lookahead`` over PatternGenerator and
SetpointMap of the library's walk for ``legs``, as cpg_node runs it) to each tick and
publishes its values: to attribute the node's cost; with ``--per-tick``, the computation
before the lookahead instead (one ``advance`` and ``output`` per tick). ``--ops K``
adds K trivial numpy operations on a 16-element array (the quadruped's state) to each
tick: the price of one numpy call in a 1 kHz process. ``--node-publishers`` creates every
publisher cpg_node creates (``~/legs/<leg>`` for each leg, ``~/gait`` latched,
``/diagnostics``) and publishes on ``~/joint_setpoints`` only, as cpg_node does with one
listener there: the floor of the node's start-up (``startup.py``); ``--first-tick`` prints
``TICK <time.monotonic()>`` at the first tick.
"""

import argparse
import array

import numpy as np
import rclpy
from rclpy.clock import Clock, ClockType
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from sensor_msgs.msg import JointState


def leg_names(legs):
    if legs == 4:
        return ['left_hind', 'right_hind', 'left_fore', 'right_fore']
    return [f'{side}_{k}' for k in range(1, legs // 2 + 1) for side in ('left', 'right')]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument('--rate', type=float, default=1000.0)
    p.add_argument('--legs', type=int, default=4)
    p.add_argument('--per-leg', action='store_true')
    p.add_argument('--executor', choices=('events', 'single'), default='events')
    p.add_argument('--compute', action='store_true')
    p.add_argument('--per-tick', action='store_true')
    p.add_argument('--ops', type=int, default=0)
    p.add_argument('--node-publishers', action='store_true')
    p.add_argument('--first-tick', action='store_true')
    args = p.parse_args(argv)
    rclpy.init()
    node = rclpy.create_node('bare')
    legs = leg_names(args.legs)
    pub = node.create_publisher(JointState, '~/joint_setpoints', 10)
    msg = JointState()
    msg.name = [f'{leg}_{j}' for leg in legs for j in ('hip', 'knee')]
    leg_pubs, leg_msgs = [], []
    if args.per_leg:
        for leg in legs:
            leg_pubs.append(node.create_publisher(JointState, f'~/legs/{leg}', 10))
            m = JointState()
            m.name = [f'{leg}_hip', f'{leg}_knee']
            leg_msgs.append(m)
    if args.node_publishers:
        from diagnostic_msgs.msg import DiagnosticArray
        from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
        from std_msgs.msg import String
        latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                             durability=DurabilityPolicy.TRANSIENT_LOCAL)
        node.create_publisher(String, '~/gait', latched).publish(String(data='walk'))
        node.create_publisher(DiagnosticArray, '/diagnostics', 10)
        for leg in legs:
            node.create_publisher(JointState, f'~/legs/{leg}', 10)
    pos = np.linspace(-0.3, 0.3, 2 * len(legs))
    vel = np.linspace(0.1, 0.2, 2 * len(legs))
    clock = node.get_clock()
    if args.compute:
        from cpg_ros.model.gaits import load_library
        from cpg_ros.rhythm.limit_cycle import for_gait
        from cpg_ros.rhythm.pattern_generator import PatternGenerator
        from cpg_ros.rhythm.setpoints import SetpointMap
        gaits = load_library().gaits(args.legs)
        from cpg_ros.scheduling.lookahead import Lookahead
        from cpg_ros.scheduling.sources import SignalSource
        gen = PatternGenerator(gaits, {'walk': for_gait(gaits['walk'])}, 'walk')
        sp = SetpointMap(args.legs)
        pos, vel = sp.position, sp.velocity
        steady = Clock(clock_type=ClockType.STEADY_TIME)
        last = [steady.now().nanoseconds]
        ahead = None if args.per_tick else Lookahead(SignalSource(gen, sp), round(1e9 / args.rate))

    work = np.zeros(16)
    ops = range(args.ops)

    first = [args.first_tick]

    def tick():
        if first[0]:
            import time
            print(f'TICK {time.monotonic():.6f}', flush=True)
            first[0] = False
        for _ in ops:
            np.multiply(work, 1.0, out=work)
        if args.compute and ahead is not None:
            p_, v_, _ = ahead.sample(steady.now().nanoseconds)
            msg.header.stamp = clock.now().to_msg()
            msg.position, msg.velocity = p_, v_
            pub.publish(msg)
            if ahead.exhausted:
                ahead.prefetch()
            return
        if args.compute:
            now = steady.now().nanoseconds
            dt = (now - last[0]) * 1e-9
            last[0] = now
            gen.advance(dt)
            sp.advance(dt)
            sp.apply(*gen.output())
        stamp = clock.now().to_msg()
        msg.header.stamp = stamp
        msg.position = array.array('d', pos.tobytes())
        msg.velocity = array.array('d', vel.tobytes())
        pub.publish(msg)
        for i, (lp, lm) in enumerate(zip(leg_pubs, leg_msgs)):
            lm.header.stamp = stamp
            lm.position = array.array('d', pos[2 * i:2 * i + 2].tobytes())
            lm.velocity = array.array('d', vel[2 * i:2 * i + 2].tobytes())
            lp.publish(lm)

    node.create_timer(1.0 / args.rate, tick, clock=Clock(clock_type=ClockType.STEADY_TIME))
    try:
        if args.executor == 'events':
            from rclpy.experimental import EventsExecutor
            ex = EventsExecutor()
            ex.add_node(node)
            while rclpy.ok():
                ex.spin_once(timeout_sec=0.1)
        else:
            ex = SingleThreadedExecutor()
            ex.add_node(node)
            ex.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    main()
