"""A commanded speed ramp in MuJoCo, the gait fixed or chosen by speed (issue 19's
acceptance run): ``cpg sim --ramp`` and ``bench/gait_speed.py --ramp``.

The forward command rises linearly from ``low`` to ``top`` over the first half of
``seconds`` and falls back over the second (after ``settle`` s standing and ``hold`` s at
``low``, not part of the ramp). With ``gait='auto'`` a ``body.auto_gait.AutoGait`` steps
every batch with the command, switching the engine (the steered switch) and, with a cost
table, setting its stride frequency; a fixed gait runs at ``stride_frequency``.

Measured, over windows of ``window`` s from the start of the ramp: the speed along the
initial heading against the mean command (their ratio), the mechanical cost of transport
(``metrics`` module: sum |tau q_dot| / (m g v)) in the windows centred where the command
passes each of ``cot_speeds``, the gait changes on the way up and on the way down, and
whether and when the robot fell, and after each switch the slowest 0.5 s of the next 5 s
(``dips``, its speed against the command).
"""

import math
from dataclasses import dataclass, field
from typing import List, Tuple

import numpy as np

from cpg_ros.body.auto_gait import AutoGait, longest_steps
from cpg_ros.body.gait_choice import GaitChooser, leg_length, load_cost_table
from cpg_ros.body.feedback.feedback import Feedback
from cpg_ros.body.locomotion import Locomotion
from cpg_ros.sim import metrics, sensors
from cpg_ros.sim.world import World, stand

BATCH = 12
HOLD_S = 4.0           # at the lowest speed before the ramp: the start and its blend
WINDOW_S = 2.0
DIP_S = (5.0, 0.5, 0.05)   # after a switch: over 5 s, the slowest 0.5 s (a stride at 2/s)


@dataclass
class RampResult:
    robot: str
    gait: str                                   # 'auto' or the fixed gait
    low: float
    top: float
    seconds: float
    fell_at: float                              # s after the ramp's start, or nan
    windows: List[dict] = field(default_factory=list)   # t, command, speed, ratio, gait
    changes_up: int = 0
    changes_down: int = 0
    gaits_used: List[Tuple[float, str]] = field(default_factory=list)   # (t, gait)
    cot: dict = field(default_factory=dict)     # speed -> [cot up, cot down]
    dips: List[dict] = field(default_factory=list)   # per switch: t, gait, ratio (DIP_S)

    @property
    def fell(self):
        return not math.isnan(self.fell_at)

    def worst_ratio(self, lo=None):
        """The window whose measured / commanded speed is farthest from 1 (of those whose
        command is at least ``lo``)."""
        ws = [w for w in self.windows if lo is None or w['command'] >= lo]
        return min(ws, key=lambda w: -abs(w['ratio'] - 1.0), default=None)

    def within(self, tolerance, lo=None):
        """The share of the windows within ``tolerance`` of the command."""
        ws = [w for w in self.windows if lo is None or w['command'] >= lo]
        return (sum(abs(w['ratio'] - 1.0) <= tolerance for w in ws) / len(ws)) if ws else 0.0


def command_at(t, low, top, seconds):
    """The ramp: low -> top over the first half, back to low over the second."""
    half = 0.5 * seconds
    x = t / half if t <= half else (seconds - t) / half
    return low + (top - low) * min(1.0, max(0.0, x))


def chooser_for(profile, gaits, table=None):
    """The robot's cost table (or ``table``), else the Froude rule."""
    table = table if table is not None else load_cost_table(profile.name)
    if table is not None:
        return GaitChooser(table, gaits=gaits)
    return GaitChooser(leg_length=leg_length(profile), gaits=gaits)


def ramp_run(profile, gait='auto', top=1.0, low=0.1, seconds=60.0, stride_frequency=2.0,
             settle=0.3, hold=HOLD_S, window=WINDOW_S, cot_speeds=(0.2, 0.5, 1.0),
             table=None, library=None, feedback=False):
    """Run the ramp (module docstring); a ``RampResult``. ``feedback``: close the loop
    (``body.feedback.Feedback`` with the profile's gains, fed the simulated sensors before
    each batch as ``world.simulate`` feeds it)."""
    world = World(profile, 'profile', 'profile')
    fb = Feedback(profile) if feedback else None

    def engine(first):
        return Locomotion(profile, first, stride_frequency, library=library, start='cycle',
                          feedback=fb)
    loco = engine('walk' if gait == 'auto' else gait)
    switches = []

    def request(g):
        loco.switch(g)
        switches.append((t_now[0], g))

    def frequency(hz, step):
        if abs(hz - loco.stride_frequency) > step * loco.stride_frequency:
            loco.set_stride_frequency(hz)

    def step_gain(g, step):
        if abs(g - loco.output.step_gain) > step * loco.output.step_gain:
            loco.set_step_gain(g)
    t_now = [0.0]
    auto = None
    if gait == 'auto':
        chooser = chooser_for(profile, list(loco.cycles), table)
        auto = AutoGait(chooser, request, frequency, step_gain,
                        longest_steps(profile, chooser.gaits))
        auto.speed = low
        first = chooser.preferred(low)
        if first != loco.gait:
            loco = engine(first)
        auto.enable(first)
    loco.set_command(low, 0.0, 0.0, ramp=False)
    pose = loco.output.stance_pose()
    world.reset(pose)
    stand(world, pose, settle)
    dt = world.dt
    n_hold, n_ramp = int(round(hold / dt)), int(round(seconds / dt))
    steps = n_hold + n_ramp
    trace = metrics.RunTrace(world, steps, 0)
    cmd = np.zeros(steps + 1)
    gait_at = ['' for _ in range(steps + 1)]
    freq = np.zeros(steps + 1)
    fell_at, i = None, 0
    while i < steps:
        t = max(0.0, (i - n_hold) * dt)
        t_now[0] = t
        v = command_at(t, low, top, seconds) if i >= n_hold else low
        loco.set_command(v, 0.0, 0.0, ramp=False)
        if auto is not None and i >= n_hold:
            auto.step(v, BATCH * dt, loco.stride_frequency, loco.generator.theta)
        if fb is not None:
            sensors.feed(world, fb)
        n = min(BATCH, steps - i)
        b = loco.run(dt, n)
        q_t, _ = b.targets.flat()
        q_s, qd_s = b.targets.commanded()
        for k in range(n):
            world.step(q_s[k], qd_s[k])
            trace.sample(i + k + 1, world, q_t[k], b.targets.stance[k])
            cmd[i + k + 1], gait_at[i + k + 1] = v, loco.gait
            freq[i + k + 1] = loco.stride_frequency
        i += n
        fall = trace.first_fall(i - n + 1, i + 1, profile.criteria)
        if fall is not None:
            fell_at = (fall - n_hold) * dt
            break
    res = RampResult(profile.name, gait, low, top, seconds,
                     float('nan') if fell_at is None else fell_at)
    _measure(res, trace, (cmd, gait_at, freq), i, n_hold, dt, window, cot_speeds, switches)
    return res


def _measure(res, trace, series, done, n_hold, dt, window, cot_speeds, switches):
    cmd, gait_at, freq = series
    path = metrics.Path(trace, done, dt)
    k = int(round(window / dt))
    for a in range(n_hold, done - k + 1, k):
        w = path.window(a, a + k)
        c = float(np.mean(cmd[a + 1:a + k + 1]))
        res.windows.append({'t': round((a - n_hold) * dt, 3), 'command': c, 'speed': w[0],
                            'ratio': w[0] / c, 'gait': gait_at[a + k],
                            'heading_deg': math.degrees(path.yaw[a + k] - path.heading0)})
    span, width, every = (int(round(x / dt)) for x in DIP_S)
    for t, g in switches:
        a0 = n_hold + int(round(t / dt))
        ratios = [path.window(a, a + width)[0]
                  / max(float(np.mean(cmd[a + 1:a + width + 1])), 1e-9)
                  for a in range(a0, min(a0 + span, done) - width + 1, every)]
        res.dips.append({'t': t, 'gait': g, 'ratio': min(ratios, default=float('nan'))})
    half = 0.5 * res.seconds
    res.gaits_used = [(0.0, gait_at[n_hold + 1])] + list(switches)
    res.changes_up = sum(t <= half for t, _ in switches)
    res.changes_down = sum(t > half for t, _ in switches)
    for v in cot_speeds:
        if not res.low < v <= res.top:
            continue
        x = (v - res.low) / (res.top - res.low) * half
        out = []
        for centre in (x, res.seconds - x):
            a = n_hold + int(round((centre - 0.5 * window) / dt))
            b = n_hold + int(round((centre + 0.5 * window) / dt))
            out.append(metrics.cost_of_transport(trace, path, a, b, freq[a + 1], dt)[0]
                       if b <= done else float('nan'))
        res.cot[v] = out
