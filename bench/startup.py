"""Time from process start to the first setpoint: cpg_node cold (no cache) and warm (cache
present) beside a bare rclpy node that creates the same publishers, in the same run; and,
for leg counts without stored gaits, the designs made at start, checked against eq. (12).

``python bench/startup.py [--legs 4,6,20,40] [--rounds R] [--baseline DIR] [--design 14,200]
[--design-random N] [--quick]``

1. For each round and leg count, in turn: ``bare_publisher.py --node-publishers`` (the
   publishers of cpg_node, a message on ``~/joint_setpoints`` each tick), cpg_node with
   ``CPG_ROS_CACHE_DIR`` pointed at an empty directory (cold), and cpg_node with it pointed
   at a directory a previous start filled (warm; the bench waits until every cycle of that
   leg count is there). All at 1000 Hz. Two times from just before ``Popen``, both on
   ``time.monotonic`` (CLOCK_MONOTONIC, the same clock in every process): *first tick*,
   printed by the process at its first timer callback (cpg_node through a wrapper that
   prints at the first tick: the node ready to publish), and *received*, the first
   message at ``_recorder.py``, subscribed before the process starts. The second includes
   DDS discovery, which here takes either about 0.01 s or about 3 s more, at random (a
   missed initial announcement waits for the periodic one; the same for every variant),
   so the goals are judged on the first tick. Medians over the rounds; the ratio is the
   median of the per-round ratios to the bare node. ``--baseline DIR`` adds cpg_node from
   another source tree (``PYTHONPATH=DIR``), which has no cache.
2. ``--design``: each leg count, once, cold: the time to the first setpoint (the first gait
   designed, then its limit cycle), then the node runs until every candidate is settled
   (designed or failed); each designed set is then checked offline as ``cpg design --check``
   does (``verify``: the seeded start and ``--design-random`` random starts, seed 0, every
   cell within 0.01 cycle of eq. (12)), and its limit cycle's phases against eq. (12).
"""

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchlib  # noqa: E402

sys.path.insert(0, benchlib.ROOT)    # this tree's cpg_ros, as the nodes it starts


NODE = r'''
import sys, time
import cpg_ros.ros.cpg_node as m
try:        # this tree: the timer calls the node's Ticker.tick; a baseline: CpgNode._tick
    import cpg_ros.scheduling.ticker as tk
    owner, attr = tk.Ticker, 'tick'
except ImportError:
    owner, attr = m.CpgNode, '_tick'
tick, seen = getattr(owner, attr), []
def first(self):
    if not seen:
        seen.append(1)
        print(f'TICK {time.monotonic():.6f}', flush=True)
    tick(self)
setattr(owner, attr, first)
sys.argv = ['cpg_node'] + sys.argv[1:]
sys.exit(m.main())
'''


def first_setpoint(env, argv, topic, cwd=None, hold=None):
    """(first tick, first message on ``topic``), seconds from just before starting ``argv``
    (which prints ``TICK <monotonic>``); then ``hold(child)`` (if given) while it runs; the
    child is stopped after."""
    fd, out = tempfile.mkstemp(prefix='cpg_start_', suffix='.npy')
    os.close(fd)
    try:
        with benchlib.Children() as ch:
            rec = ch.start([sys.executable, os.path.join(benchlib.HERE, '_recorder.py'),
                            topic, out], env, stdout=subprocess.PIPE)
            if not rec.proc.stdout.readline().startswith('READY'):
                raise RuntimeError('recorder did not start')
            time.sleep(0.5)                       # its subscription out on the network
            t0 = time.monotonic()
            child = ch.start(argv, env, cwd=cwd, stdout=subprocess.PIPE)
            tick = child.proc.stdout.readline()
            line = rec.proc.stdout.readline()
            if not line.startswith('FIRST') or not tick.startswith('TICK'):
                raise RuntimeError(f'no message on {topic}')
            took = float(tick.split()[1]) - t0, float(line.split()[1]) - t0
            if hold is not None:
                hold(child)
    finally:
        os.unlink(out)
    return took


def node_argv(legs, extra=()):
    return [sys.executable, '-c', NODE, '--ros-args', '-p', 'rate_hz:=1000.0', '-p',
            f'legs:={legs}', *extra]


def gait_count(legs):
    from cpg_ros.cycles.cycle_supply import gait_jobs
    from cpg_ros.model.gaits import load_library
    return len(gait_jobs(load_library(), legs)[0])


def wait_for_files(directory, suffix, count, child, timeout):
    end = time.monotonic() + timeout
    while len([f for f in os.listdir(directory) if f.endswith(suffix)]) < count:
        if time.monotonic() > end or not child.alive():
            return False
        time.sleep(0.2)
    return True


def startup_rows(args, env):
    legs_list = [int(x) for x in args.legs.split(',') if x]
    warm = {legs: tempfile.mkdtemp(prefix=f'cpg_warm_{legs}_') for legs in legs_list}
    variants = ('bare', 'cold', 'warm') + (('baseline',) if args.baseline else ())
    res = {(legs, v): [] for legs in legs_list for v in variants}
    try:
        for legs in legs_list:                  # fill the warm caches first
            e = dict(env, CPG_ROS_CACHE_DIR=warm[legs])
            n = gait_count(legs)
            first_setpoint(e, node_argv(legs), '/cpg_node/joint_setpoints', benchlib.ROOT,
                           hold=lambda c, d=warm[legs], n=n: wait_for_files(d, '.npz', n, c,
                                                                            600))
        for r in range(args.rounds):
            for legs in legs_list:
                bare = [sys.executable, os.path.join(benchlib.HERE, 'bare_publisher.py'),
                        '--rate', '1000', '--legs', str(legs), '--node-publishers',
                        '--first-tick']
                res[(legs, 'bare')].append(first_setpoint(env, bare, '/bare/joint_setpoints'))
                cold = tempfile.mkdtemp(prefix='cpg_cold_')
                try:
                    res[(legs, 'cold')].append(first_setpoint(
                        dict(env, CPG_ROS_CACHE_DIR=cold), node_argv(legs),
                        '/cpg_node/joint_setpoints', benchlib.ROOT))
                finally:
                    shutil.rmtree(cold, ignore_errors=True)
                res[(legs, 'warm')].append(first_setpoint(
                    dict(env, CPG_ROS_CACHE_DIR=warm[legs]), node_argv(legs),
                    '/cpg_node/joint_setpoints', benchlib.ROOT))
                if args.baseline:
                    base = os.path.abspath(args.baseline)
                    res[(legs, 'baseline')].append(first_setpoint(
                        dict(env, PYTHONPATH=base), node_argv(legs),
                        '/cpg_node/joint_setpoints', base))
                print(f'round {r + 1} legs {legs:3d} (first tick / received): ' + ', '.join(
                    f'{v} {res[(legs, v)][-1][0]:.3f} / {res[(legs, v)][-1][1]:.3f} s'
                    for v in variants), flush=True)
    finally:
        for d in warm.values():
            shutil.rmtree(d, ignore_errors=True)
    med = benchlib.median
    rows = []
    for legs in legs_list:
        b, c, w = (res[(legs, v)] for v in ('bare', 'cold', 'warm'))

        def both(runs):
            return ' / '.join(f'{med([r[i] for r in runs]):.3f}' for i in (0, 1))

        def ratio(runs):
            return f'{med([x[0] / y[0] for x, y in zip(runs, b)]):.2f}'
        row = [legs, both(b), both(c), both(w), ratio(c), ratio(w)]
        if args.baseline:
            row += [both(res[(legs, 'baseline')]), ratio(res[(legs, 'baseline')])]
        rows.append(row)
    head = ['legs', 'bare node s (first tick / received)', 'cold s (first tick / received)',
            'warm s (first tick / received)', 'cold / bare (first tick)',
            'warm / bare (first tick)']
    if args.baseline:
        head += ['baseline s (first tick / received)', 'baseline / bare (first tick)']
    return benchlib.table(rows, head)


def check_designs(legs, cache, n_random):
    """What ``cpg design --check`` measures, for every set designed at start."""
    from cpg_ros.analysis.design import verify
    from cpg_ros.cycles.cycle_cache import CycleCache
    from cpg_ros.cycles.cycle_supply import gait_jobs
    from cpg_ros.rhythm.limit_cycle import pattern_error
    from cpg_ros.model.gaits import load_library
    rows = []
    for job in gait_jobs(load_library(), legs)[0]:
        found = job.cached(CycleCache(cache))
        if found is None:
            rows.append([legs, job.name, job.pattern.name, 'not designed', '-', '-', '-',
                         '-'])
            continue
        gait, cycle = found
        t = time.monotonic()
        ver = verify(gait.network(), gait.pattern, n_random=n_random, seed=0)
        s = ver.seeded
        err = pattern_error(cycle, gait.pattern)
        rows.append([legs, job.name, gait.pattern.name, f'{err:.1e}',
                     'reached' if s.reached else 'missed', f'{s.cell_error:.4f}',
                     f'{ver.random_reached}/{len(ver.random)}', f'{cycle.period:.3f}'])
        print(f'  checked {legs} {job.name}: {rows[-1][3:]} ({time.monotonic() - t:.0f} s)',
              flush=True)
    return rows


def design_rows(args, env):
    rows, checks = [], []
    for legs in [int(x) for x in args.design.split(',') if x]:
        cache = tempfile.mkdtemp(prefix=f'cpg_design_{legs}_')
        n = gait_count(legs)
        info = {}

        def hold(child, cache=cache, n=n, info=info):
            t = time.monotonic()
            from cpg_ros.cycles.cycle_supply import gait_jobs
            from cpg_ros.model.gaits import load_library
            from cpg_ros.cycles.cycle_cache import CycleCache
            jobs = gait_jobs(load_library(), legs)[0]
            end = t + args.design_timeout
            while time.monotonic() < end and child.alive():
                done = sum(j.cached(CycleCache(cache)) is not None for j in jobs)
                info['done'] = done
                if done == n:
                    break
                time.sleep(2.0)
            info['all_s'] = time.monotonic() - t
        try:
            tick, took = first_setpoint(dict(env, CPG_ROS_CACHE_DIR=cache), node_argv(legs),
                                        '/cpg_node/joint_setpoints', benchlib.ROOT, hold=hold)
            print(f'legs {legs}: first tick {tick:.2f} s, first setpoint received {took:.2f} s;'
                  f' {info.get("done")} of {n} designed {info["all_s"]:.0f} s after it',
                  flush=True)
            rows.append([legs, f'{tick:.2f} / {took:.2f}', f'{info.get("done")} of {n}',
                         f'{took + info["all_s"]:.0f}'])
            checks += check_designs(legs, cache, args.design_random)
        finally:
            shutil.rmtree(cache, ignore_errors=True)
    return (benchlib.table(rows, ['legs', 'cold s (first tick / received)', 'gaits designed',
                                  'all settled after s']),
            benchlib.table(checks, ['legs', 'gait', 'pattern', 'cycle vs eq. (12), cycles',
                                    'seeded start', 'seeded error cycles',
                                    'random starts reaching', 'period']))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument('--legs', default='4,6,20,40')
    p.add_argument('--rounds', type=int, default=3)
    p.add_argument('--baseline', default=None)
    p.add_argument('--design', default='', help='leg counts without stored gaits, e.g. 14,200')
    p.add_argument('--design-random', type=int, default=5)
    p.add_argument('--design-timeout', type=float, default=1800.0,
                   help='seconds to wait for every design (default 1800)')
    p.add_argument('--quick', action='store_true')
    args = p.parse_args(argv)
    if args.quick:
        args.rounds, args.legs = 1, '4'
    env = benchlib.ros_env()
    env['PYTHONPATH'] = benchlib.ROOT
    print(f'# startup: time to the first setpoint; {benchlib.machine()}', flush=True)
    if args.legs:
        print()
        print(startup_rows(args, env))
    if args.design:
        designed, checked = design_rows(args, env)
        print()
        print(designed)
        print()
        print(checked)
    return 0


if __name__ == '__main__':
    sys.exit(main())
