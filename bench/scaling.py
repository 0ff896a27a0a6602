"""Cost per tick against the number of legs, and the largest leg count within half a core.

``python bench/scaling.py [--legs 4,8,20,40,100,200] [--rates 1000,200] [--quick]
[--skip-node]``

1. In process, no ROS: the node's computation per tick at 1 kHz (``Lookahead``: batches of
   ``PatternGenerator.run`` and ``SetpointMap.run`` spread over the ticks) and the message
   filling plus ``publish()`` of the all-legs JointState and the per-leg ones (rclpy
   publishers without a subscriber), in microseconds per tick; leg counts alternate within
   each round, median of the rounds.
2. As a process: ``cpg_node`` (``_synthetic_node.py``) at each rate and leg count, with
   ``per_leg_topics`` true (default) and false, a listener subscribed to
   ``~/joint_setpoints`` only (so the node sends no per-leg message: it sends only to
   topics with subscribers); CPU % of a core from /proc/<pid>/stat and the achieved rate.
   "Sustained" = median achieved rate >= 98 % of nominal and median CPU <= 50 % of a
   core over the rounds (configurations alternate within each round).

Leg counts without gaits in config/gaits.yaml use the synthetic walk of ``synthetic.py``.
"""

import argparse
import array
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchlib  # noqa: E402
import synthetic  # noqa: E402


def compute_cost(legs, ticks):
    """The node's computation per tick at 1 kHz (``Lookahead``: batches of
    ``PatternGenerator.run`` and ``SetpointMap.run``, a tick picks its sample)."""
    from cpg_ros.scheduling.lookahead import Lookahead
    from cpg_ros.scheduling.sources import SignalSource
    from cpg_ros.rhythm.setpoints import SetpointMap
    pg = synthetic.generator(legs)
    sp = SetpointMap(legs)
    la = Lookahead(SignalSource(pg, sp), 1_000_000)
    now = 0

    def tick():
        nonlocal now
        now += 1_000_000
        out = la.sample(now)
        if la.exhausted:
            la.prefetch()
        return out
    for _ in range(50):
        tick()
    t0 = time.perf_counter()
    for _ in range(ticks):
        pos, vel, _ = tick()
    return (time.perf_counter() - t0) / ticks * 1e6, np.array(pos), np.array(vel)


class Publishing:
    def __init__(self, node, legs):
        from sensor_msgs.msg import JointState
        names = [f'leg{i}' for i in range(legs)]
        self.pub = node.create_publisher(JointState, f'all_{legs}', 10)
        self.msg = JointState()
        self.msg.name = [f'{n}_{j}' for n in names for j in ('hip', 'knee')]
        self.leg_pubs = [node.create_publisher(JointState, f'leg_{legs}_{n}', 10)
                         for n in names]
        self.leg_msgs = []
        for n in names:
            m = JointState()
            m.name = [f'{n}_hip', f'{n}_knee']
            self.leg_msgs.append(m)
        self.clock = node.get_clock()

    def cost(self, pos, vel, ticks, per_leg):
        msg = self.msg
        t0 = time.perf_counter()
        for _ in range(ticks):
            stamp = self.clock.now().to_msg()
            msg.header.stamp = stamp
            pb, vb = pos.tobytes(), vel.tobytes()
            msg.position = array.array('d', pb)
            msg.velocity = array.array('d', vb)
            self.pub.publish(msg)
            if per_leg:
                i = 0
                for p, m in zip(self.leg_pubs, self.leg_msgs):
                    m.header.stamp = stamp
                    m.position = array.array('d', pb[i:i + 16])
                    m.velocity = array.array('d', vb[i:i + 16])
                    p.publish(m)
                    i += 16
        return (time.perf_counter() - t0) / ticks * 1e6


def in_process(legs_list, rounds, ticks):
    import rclpy
    benchlib.isolate()
    rclpy.init()
    node = rclpy.create_node('bench_scaling')
    pubs = {n: Publishing(node, n) for n in legs_list}
    res = {n: {'compute': [], 'publish_all': [], 'publish_per_leg': []} for n in legs_list}
    try:
        for _ in range(rounds):
            for n in legs_list:
                k = max(200, ticks // max(1, n // 4))
                us, pos, vel = compute_cost(n, k)
                res[n]['compute'].append(us)
                res[n]['publish_all'].append(pubs[n].cost(pos, vel, k, False))
                res[n]['publish_per_leg'].append(pubs[n].cost(pos, vel, max(100, k // 4),
                                                              True))
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    rows = []
    for n in legs_list:
        keys = ('compute', 'publish_all', 'publish_per_leg')
        c, a, p = (benchlib.median(res[n][k]) for k in keys)
        rows.append([n, 'library' if n in synthetic.LIB.leg_counts() else 'synthetic',
                     f'{c:.0f}', f'{a:.0f}', f'{p:.0f}', f'{(c + a) / 10:.1f}',
                     f'{(c + p) / 10:.1f}'])
    return benchlib.table(rows, ['legs', 'gaits', 'compute us/tick', 'fill+publish 1 msg us',
                                 'fill+publish 1+legs msgs us',
                                 'at 1 kHz: % core (1 msg)', 'at 1 kHz: % core (1+legs)'])


def node_run(legs, rate, per_leg, seconds, warmup):
    env = benchlib.ros_env()
    argv = [sys.executable, os.path.join(benchlib.HERE, '_synthetic_node.py'), str(legs),
            '--ros-args', '-p', f'rate_hz:={float(rate)}', '-p',
            f'per_leg_topics:={"true" if per_leg else "false"}']
    with benchlib.Children() as ch:
        node = ch.start(argv, env)
        res, cpu, _ = benchlib.listen(ch, env, '/cpg_node/joint_setpoints', seconds,
                                      warmup=warmup, watch=[node])
    return 100.0 * cpu[node.pid], res['stamp']['rate_hz'], res['recv']['p99_us']


def as_process(legs_list, rates, seconds, warmup, rounds):
    configs = [(rate, per_leg, n) for rate in rates for per_leg in (True, False)
               for n in legs_list]
    runs = {c: [] for c in configs}
    for r in range(rounds):          # every configuration once per round, in turn
        for c in configs:
            runs[c].append(node_run(c[2], c[0], c[1], seconds, warmup))
            print(f'round {r + 1}: {c[0]:g} Hz, per-leg {c[1]}, {c[2]} legs: CPU '
                  f'{runs[c][-1][0]:.1f} %, {runs[c][-1][1]:.1f} Hz', flush=True)
    rows = []
    best = {}
    for (rate, per_leg, n), rs in runs.items():
        cpu, achieved, p99 = (benchlib.median([x[i] for x in rs]) for i in range(3))
        ok = achieved >= 0.98 * rate and cpu <= 50.0
        if ok:
            best[(rate, per_leg)] = max(best.get((rate, per_leg), 0), n)
        rows.append([f'{rate:g}', 'yes' if per_leg else 'no', n, f'{cpu:.1f}',
                     f'{achieved:.1f}', f'{p99:.0f}', 'yes' if ok else 'no'])
    out = benchlib.table(rows, ['rate Hz', 'per-leg topics', 'legs', 'CPU % core',
                                'achieved Hz', 'recv jitter p99 us', 'sustained'])
    lines = [out, '']
    for (rate, per_leg), n in sorted(best.items()):
        lines.append(f'largest sustained at {rate:g} Hz, per-leg topics '
                     f'{"on" if per_leg else "off"}: {n} legs (of {legs_list})')
    return '\n'.join(lines)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument('--legs', default='4,8,20,40,100,200')
    p.add_argument('--rates', default='1000,200')
    p.add_argument('--rounds', type=int, default=3, help='rounds of both parts')
    p.add_argument('--ticks', type=int, default=4000, help='ticks timed per run (4 legs)')
    p.add_argument('--seconds', type=float, default=6.0, help='node measuring window')
    p.add_argument('--skip-node', action='store_true', help='only the in-process part')
    p.add_argument('--quick', action='store_true')
    args = p.parse_args(argv)
    if args.quick:
        args.rounds, args.ticks, args.seconds = 1, 1000, 3.0
    legs_list = [int(v) for v in args.legs.split(',')]
    rates = [float(v) for v in args.rates.split(',')]
    print(f'# scaling: legs {legs_list}; {benchlib.machine()}', flush=True)
    np.seterr(over='ignore')
    print(in_process(legs_list, args.rounds, args.ticks), flush=True)
    if not args.skip_node:
        print()
        print(as_process(legs_list, rates, args.seconds, 1.0 if args.quick else 2.0,
                         args.rounds))
    return 0


if __name__ == '__main__':
    sys.exit(main())
