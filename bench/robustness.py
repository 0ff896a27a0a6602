"""Robustness bench: the Go2 (and the hexapod) open loop beside closed loop, across bodies,
loads, slopes, pushes and rough ground.

``python bench/robustness.py [--workers N] [--ray ADDRESS] [--damping D ...] [--gaits
trot,walk] [--conditions a,b,...] [--loops open,closed] [--inputs forces|efforts]
[--seconds S] [--gains k=v,...] [--no-hexapod] [--json FILE] [--cost]``

Every run: ``cpg_ros.sim.world.simulate`` (the project's generated model, PD kp 100 / kd
2 clipped to the torque limits, 2 ms physics, batches of 12 steps) of the Go2 profile with
its joints' damping set (``--damping``, default 2, the profile's, and 0.1; friction loss
0.2 and armature 0.01 as the profile states): the body and what the profile tells the
engine alike (the joint compensation, on as the profile states its joints' dynamics, and
the load estimate are told that damping). ``--seconds`` (default 8) from a standing start,
the speed measured after the warm-up (the standing start and a stride: 2 s at 2
strides/s, 2.7 s at 1.5) along the start heading. Trot at 2 strides/s with cmd_vel 0.5
m/s, walk at 1.5 with 0.3 m/s. ``closed``: a ``Feedback`` with the profile's gains
(``--gains`` over them), fed before each batch with the sensors of ``--inputs``:
``forces`` (joint states, IMU, odometry, foot forces) or ``efforts`` (the same without
the foot forces: loads from the joints' efforts).

Conditions (``CONDITIONS``): flat; +3 kg on the trunk; uphill 10 and 20 deg; downhill 10
and 20; cross-slope 20; pushes of 1.0 and 1.5 m/s sideways and forward at 3, 4.5 and 6 s;
blocks 4 cm, 2-4 cm and 2-6 cm (scattered ahead, seeded); a 5 cm step down 0.6 m ahead.
Printed: one row per condition, gait and damping, open beside closed: speed (m/s and % of
the command), BL/stride, fell (when), heading drift at the end (deg), and the goal:
speed within 10 % of the command (flat, payload, +-10 deg), within 20 % (uphill 20), at
least 70 % of the flat's (blocks), no fall (every row). The hexapod's tripod at 1.5
strides/s, its own step, open and closed (goal: >= 0.5 BL/stride closed).

``--cost``: the cost of one ``Locomotion.run`` batch (12 samples) open and closed, best of
5 x 200 batches, in-process.

Parallel: ``concurrent.futures.ProcessPoolExecutor`` with ``--workers`` (default 2)
processes; ``--ray ADDRESS`` runs the same jobs as Ray tasks on that cluster instead
(``ray`` imported only then; untested here: ray is not installed).
"""

import argparse
import dataclasses
import json
import math
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

PUSH_TIMES = (3.0, 4.5, 6.0)
GAITS = {'trot': (2.0, 0.5), 'walk': (1.5, 0.3)}
# name -> (label, simulate's keyword arguments besides the gait, goal)
# goal: ('speed', tolerance) within that share of the command; ('blocks', share) at least
# that share of the flat's speed; None: no fall only
CONDITIONS = {
    'flat': ('flat', {}, ('speed', 0.10)),
    'payload3': ('+3 kg on the trunk', {'payload': 3.0}, ('speed', 0.10)),
    'up10': ('uphill 10 deg', {'terrain': {'slope': 10.0}}, ('speed', 0.10)),
    'up20': ('uphill 20 deg', {'terrain': {'slope': 20.0}}, ('speed', 0.20)),
    'down10': ('downhill 10 deg', {'terrain': {'slope': -10.0}}, ('speed', 0.10)),
    'down20': ('downhill 20 deg', {'terrain': {'slope': -20.0}}, None),
    'cross20': ('cross-slope 20 deg', {'terrain': {'cross_slope': 20.0}}, None),
    'push_side1': ('push sideways 1.0 m/s x3', {'pushes': [(t, 0.0, 1.0) for t in PUSH_TIMES]},
                   None),
    'push_fwd1': ('push forward 1.0 m/s x3', {'pushes': [(t, 1.0, 0.0) for t in PUSH_TIMES]},
                  None),
    'push_side1.5': ('push sideways 1.5 m/s x3',
                     {'pushes': [(t, 0.0, 1.5) for t in PUSH_TIMES]}, None),
    'push_fwd1.5': ('push forward 1.5 m/s x3', {'pushes': [(t, 1.5, 0.0) for t in PUSH_TIMES]},
                    None),
    'blocks4': ('blocks 4 cm', {'terrain': {'blocks': (0.04, 0.04)}}, ('blocks', 0.70)),
    'blocks2-4': ('blocks 2-4 cm', {'terrain': {'blocks': (0.02, 0.04)}}, ('blocks', 0.70)),
    'blocks6': ('blocks 2-6 cm', {'terrain': {'blocks': (0.02, 0.06)}}, ('blocks', 0.70)),
    'step5': ('step down 5 cm', {'terrain': {'step_down': 0.05}}, None),
}
FIELDS = ('speed', 'bl_per_stride', 'fell', 'fell_at', 'heading_drift', 'lateral_drift',
          'max_roll', 'max_pitch', 'unreachable', 'clamped', 'wall')


@dataclasses.dataclass(frozen=True)
class Job:
    robot: str
    gait: str
    frequency: float
    command: object          # (vx, vy, wz) or None: the gait's own step
    condition: str
    damping: float
    loop: str                # 'open' or 'closed'
    inputs: str = 'forces'
    seconds: float = 8.0
    gains: tuple = ()        # ((name, value), ...)


def body_at(profile, damping):
    """``profile`` with every joint's damping ``damping`` (None: its own)."""
    if damping is None:
        return profile
    return dataclasses.replace(profile,
                               controller=profile.controller.with_dynamics(damping=damping))


def run(job):
    """One simulation: the figures of ``FIELDS`` and the job."""
    from cpg_ros.body.feedback.feedback import Feedback
    from cpg_ros.body.robot_profile import load_profile
    from cpg_ros.sim.sensors import INPUTS
    from cpg_ros.sim.terrain import Terrain
    from cpg_ros.sim.world import simulate
    profile = body_at(load_profile(job.robot), job.damping)
    kwargs = dict(CONDITIONS[job.condition][1])
    if 'terrain' in kwargs:
        kwargs['terrain'] = Terrain(**kwargs['terrain'])
    feedback = None
    if job.loop == 'closed':
        feedback = Feedback(profile, profile.feedback.replace(**dict(job.gains)))
    inputs = INPUTS if job.inputs == 'forces' else tuple(i for i in INPUTS if i != 'forces')
    r = simulate(profile, job.gait, job.frequency, job.seconds, cmd_vel=job.command,
                 feedback=feedback, inputs=inputs, **kwargs)
    out = {k: getattr(r, k) for k in FIELDS}
    out['body_length'] = profile.body.body_length
    return job, out


def _pct(job, r):
    if job.command is None or not math.isfinite(r['speed']):
        return float('nan')
    return 100.0 * r['speed'] / job.command[0]


def _cell(job, r):
    fell = f"fell {r['fell_at']:.1f}s" if r['fell'] else 'no fall'
    return (f"{r['speed']:+.3f} {_pct(job, r):5.0f}% {r['bl_per_stride']:+.2f} "
            f"{fell:>10} {r['heading_drift']:+6.1f}")


def goal_met(job, r, flat):
    """PASS / MISS of a closed-loop row (see the module docstring); flat: the same gait and
    damping's flat result (closed)."""
    if r['fell']:
        return False
    goal = CONDITIONS[job.condition][2] if job.robot == 'unitree_go2' else None
    if goal is None:
        return True
    kind, share = goal
    if kind == 'speed':
        return abs(r['speed'] - job.command[0]) <= share * job.command[0]
    return flat is not None and r['speed'] >= share * flat['speed']


def table(results):
    """The printed table: open beside closed for every (robot, gait, condition, damping)."""
    rows = {}
    for job, r in results:
        key = (job.robot, job.gait, job.damping, job.condition, job.inputs)
        rows.setdefault(key, {})[job.loop] = (job, r)
    lines = []
    head = 'speed m/s, % of command, BL/stride, fall, heading drift deg'
    lines.append(f"{'robot gait damping condition':<48} | {'open: ' + head:<52} | closed "
                 f"| goal")
    order = list(CONDITIONS)
    for key in sorted(rows, key=lambda k: (k[0], k[1], -(k[2] or 0.0), order.index(k[3]),
                                           k[4])):
        robot, gait, damping, cond, inputs = key
        pair = rows[key]
        flat = rows.get((robot, gait, damping, 'flat', inputs), {}).get('closed')
        label = (f"{robot} {gait} " + (f'd{damping:g} ' if damping is not None else '')
                 + CONDITIONS[cond][0] + (' efforts' if inputs != 'forces' else ''))
        cells = [(_cell(*pair[loop]) if loop in pair else '-') for loop in ('open', 'closed')]
        goal = ''
        if 'closed' in pair:
            goal = 'PASS' if goal_met(*pair['closed'], flat[1] if flat else None) else 'MISS'
        lines.append(f'{label:<48} | {cells[0]:<52} | {cells[1]:<44} | {goal}')
    return '\n'.join(lines)


def run_all(jobs, workers=2, ray_address=None):
    if ray_address:
        import ray                       # lazily: only for a cluster run
        ray.init(address=ray_address)
        remote = ray.remote(run)
        return ray.get([remote.remote(j) for j in jobs])
    with ProcessPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(run, jobs))


def cost(robot='unitree_go2', batch=12, reps=200):
    """Seconds per ``Locomotion.run`` batch, open and closed (best of 5)."""
    import numpy as np
    from cpg_ros.body.feedback.feedback import Feedback
    from cpg_ros.body.locomotion import Locomotion
    from cpg_ros.body.robot_profile import load_profile
    profile = load_profile(robot)
    n = profile.body.n_legs * profile.body.n_joints
    out = {}
    for loop in ('open', 'closed'):
        fb = Feedback(profile) if loop == 'closed' else None
        loco = Locomotion(profile, 'trot', 2.0, start='gait', feedback=fb)
        loco.set_command(0.5, 0.0, 0.0, ramp=False)
        best = math.inf
        for _ in range(5):
            t0 = time.perf_counter()
            for _ in range(reps):
                if fb is not None:     # what a node's callbacks give it, once a batch
                    fb.joint_states(np.zeros(n), np.zeros(n), np.zeros(n))
                    fb.imu((1.0, 0.0, 0.0, 0.0), np.zeros(3), np.zeros(3))
                    fb.odom((0.45, 0.0, 0.0), np.zeros(3))
                    fb.foot_forces(np.full(profile.body.n_legs, 30.0))
                loco.run(0.002, batch)
            best = min(best, (time.perf_counter() - t0) / reps)
        out[loop] = best
    return out


def jobs_for(args):
    jobs = []
    gains = tuple(sorted(args.gains.items()))
    for damping in args.damping:
        for gait in args.gaits:
            f, v = GAITS[gait]
            for cond in args.conditions:
                for loop in args.loops:
                    jobs.append(Job('unitree_go2', gait, f, (v, 0.0, 0.0), cond, damping, loop,
                                    args.inputs, args.seconds, gains))
    if args.hexapod:        # its profile's own joints
        for loop in args.loops:
            jobs.append(Job('hexapod', 'tripod', 1.5, None, 'flat', None, loop, args.inputs,
                            args.seconds, gains))
    return jobs


def _gains(text):
    out = {}
    for item in filter(None, text.split(',')):
        k, v = item.split('=')
        out[k.strip()] = float(v)
    return out


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    p.add_argument('--workers', type=int, default=2)
    p.add_argument('--ray', default=None, metavar='ADDRESS')
    p.add_argument('--damping', type=float, nargs='+', default=[2.0, 0.1])
    p.add_argument('--gaits', default='trot,walk')
    p.add_argument('--conditions', default=','.join(CONDITIONS))
    p.add_argument('--loops', default='open,closed')
    p.add_argument('--inputs', choices=('forces', 'efforts'), default='forces')
    p.add_argument('--seconds', type=float, default=8.0)
    p.add_argument('--gains', type=_gains, default={})
    p.add_argument('--no-hexapod', dest='hexapod', action='store_false')
    p.add_argument('--json', default=None)
    p.add_argument('--cost', action='store_true')
    args = p.parse_args(argv)
    args.gaits = args.gaits.split(',')
    args.conditions = args.conditions.split(',')
    args.loops = args.loops.split(',')
    unknown = [c for c in args.conditions if c not in CONDITIONS]
    if unknown:
        p.error(f'unknown conditions {unknown}; known: {", ".join(CONDITIONS)}')
    if args.cost:
        c = cost()
        print(f"Locomotion.run, 12 samples: open {c['open'] * 1e6:.0f} us, closed "
              f"{c['closed'] * 1e6:.0f} us ({100.0 * (c['closed'] / c['open'] - 1.0):+.0f} %)")
        return 0
    t0 = time.perf_counter()
    results = run_all(jobs_for(args), args.workers, args.ray)
    print(table(results))
    hexa = [(j, r) for j, r in results if j.robot == 'hexapod']
    for j, r in hexa:
        print(f"hexapod tripod 1.5 strides/s {j.loop}: "
              f"{r['bl_per_stride']:.2f} BL/stride, fell {r['fell']}")
    print(f'{len(results)} runs, {time.perf_counter() - t0:.0f} s wall, '
          f'{args.workers if not args.ray else "ray"} workers')
    if args.json:
        with open(args.json, 'w') as fh:
            json.dump([{'job': dataclasses.asdict(j), 'result': r} for j, r in results], fh,
                      indent=1, default=str)
    return 0


if __name__ == '__main__':
    sys.exit(main())
