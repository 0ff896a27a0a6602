"""The gait for a commanded speed, as animals choose it: the cheapest one.

Hoyt & Taylor (Nature 1981): a horse's oxygen cost per distance against speed is U-shaped
for each gait, the gaits' curves cross, and the horse uses each gait near its minimum.
``GaitChooser`` does the same from a robot's *cost table* (the mechanical cost of transport
of each gait against its measured speed, ``config/cost_tables/<robot>.yaml``, written by
``cpg sim --cost-table --robot R --write``): at each speed the cheapest gait, with
hysteresis: the gait in use is kept until another is cheaper by ``margin`` (relative) for
a whole stride (``hold_strides``), so a noisy speed near a crossing does not chatter.

A horse uses three gaits, not every gait it can play. A table whose curves lie within a
few per cent of each other (within the noise of the runs that measured them) crosses
again and again, and the cheapest gait changes with every crossing. The table's ``cover``
(relative) makes the chooser use only the fewest gaits that keep within ``cover`` of the
cheapest at every speed of the table (``covering_gaits``, a greedy set cover on a 0.01
m/s grid); the hysteresis acts among those.

A horse leaves the trot before the trot gives out. A gait's ``top_speed`` is the fastest
it went in the sweep, at the edge of what it can do, and a switch made there is a switch out
of a gait that is already failing. The table's ``reach`` (relative, default 1) makes a gait
usable only up to ``reach`` times its top speed: beyond that the chooser prefers the gaits
still within their reach, and one of those takes over without the margin (the hold still
applies). ``CostCurve.usable`` gives each gait's usable speeds, stride frequencies and
steps (the table's points up to its reach): what the profile's table says the gait can do.

A horse changes gait at a set point of its stride, not at any moment. The table's
``switch_phase`` (gait -> the phase of cell 1's cycle, 0..1) makes a switch into that
gait start when cell 1 (the first leg) reaches that phase, at most a stride after the
chooser took it (``body.auto_gait``): on the Go2 the steered switch from the trot into the
rotary gallop, begun wherever it was chosen, slowed the trunk for a stride to 0.42-0.72 of
the command, and begun at 0.65 to 0.79-0.84.

A profile without a table falls back on the Froude number Fr = v^2 / (g h), h the leg
length (the hip height: the stance's body height, ``leg_length``): walk below 0.35 (the
walk-trot transition of horses, Griffin, Main & Farley, J. Exp. Biol. 2004), trot to 2.5
(the trot-gallop transition of quadrupeds at Fr 2-3, Alexander & Jayes, J. Zool. 1983),
then the gallop; the same hysteresis (the Froude number past a threshold by the margin,
for a whole stride).

No ROS: a node (or a simulation) calls ``GaitChooser.update(speed, strides)`` with the
speed commanded and the strides gone since its last call, and switches to the gait it
returns.

The table's format (every number with the command that measured it)::

    robot: unitree_go2
    source: cpg sim --cost-table --robot unitree_go2 --write
    conditions: {...}                 # what the sweep held fixed (damping, gains, ...)
    margin: 0.2                       # optional: the hysteresis (default 0.1)
    cover: 0.15                       # optional: only the gaits covering the cheapest
    reach: 0.85                       # optional: a gait is used up to this times its top
    switch_phase: {rotary_gallop: 0.65}   # optional: where a switch into the gait starts
    gaits:
      trot:
        top_speed: 0.9                # m/s: fastest measured before it fell or stopped
        points:                       #       gaining speed
          - {speed: 0.31, cot: 1.7, stride_frequency: 1.5, command: 0.3,
             source: 'cpg sim --robot unitree_go2 --gait trot ...'}
"""

import math
from dataclasses import dataclass, field

import numpy as np

from cpg_ros.errors import CpgError
from cpg_ros.share import config_path, read_yaml

GRAVITY = 9.81
FROUDE_WALK_TROT = 0.35      # Griffin et al. 2004
FROUDE_TROT_GALLOP = 2.5     # Alexander & Jayes 1983 (2 to 3)
GALLOPS = ('transverse_gallop', 'rotary_gallop', 'bound')   # the fallback's gallop, in order
MARGIN = 0.1                 # relative: another gait must be 10 % cheaper to take over
STEP_GAIN = (0.8, 1.05)      # the bounds of CostCurve.step_gain
HOLD_STRIDES = 1.0


class CostTableError(CpgError, ValueError):
    """A cost table that cannot be used; the message names the file and the field."""


def froude(speed, leg_length, g=GRAVITY):
    return speed * speed / (g * leg_length)


def froude_speed(number, leg_length, g=GRAVITY):
    """The speed (m/s) at Froude number ``number``."""
    return math.sqrt(number * g * leg_length)


def leg_length(profile):
    """The leg length of the Froude number: the hip height, i.e. the stance's body height
    (the hip joints sit at the trunk's height)."""
    return float(profile.body.stance.body_height)


@dataclass(frozen=True)
class CostPoint:
    speed: float              # m/s, measured
    cot: float                # mechanical cost of transport (sim/metrics.py)
    stride_frequency: float   # strides/s of the run
    command: float            # m/s commanded
    source: str               # the run's command line


@dataclass(frozen=True)
class CostCurve:
    """One gait's cost against speed: linear between the points, the first point's value
    below it, infinite above ``top_speed`` (the gait does not go that fast)."""

    gait: str
    points: tuple
    top_speed: float

    def cost(self, speed):
        pts = self.points
        if speed > self.top_speed or not pts:
            return math.inf
        if speed <= pts[0].speed:
            return pts[0].cot
        for a, b in zip(pts, pts[1:]):
            if speed <= b.speed:
                w = (speed - a.speed) / (b.speed - a.speed)
                return (1.0 - w) * a.cot + w * b.cot
        return pts[-1].cot

    def nearest(self, speed):
        """The measured point nearest ``speed`` (its stride frequency and command)."""
        return min(self.points, key=lambda p: abs(p.speed - speed))

    def stride_frequency(self, speed):
        """The points' stride frequency at ``speed``: linear between the points by measured
        speed, the end points' beyond them (None without points)."""
        if not self.points:
            return None
        return self._between(speed, [p.stride_frequency for p in self.points])

    def step_gain(self, speed):
        """The points' command over their measured speed at ``speed`` (linear between the
        points by measured speed, the end points' beyond them), within ``STEP_GAIN``: how
        much longer than the command the step must be drawn for the body to make ``speed``
        at the table's stride frequency (the sweep's closed loop fell short by that)."""
        if not self.points:
            return 1.0
        g = self._between(speed, [p.command / p.speed for p in self.points])
        return min(max(g, STEP_GAIN[0]), STEP_GAIN[1])

    def _between(self, speed, values):
        """``values`` (one a point) at ``speed``: linear between the points by measured
        speed, the end points' beyond them."""
        return float(np.interp(speed, [p.speed for p in self.points], values))

    def usable(self, reach=1.0):
        """What the gait can do, from the points measured up to ``reach`` times its top
        speed: {'speed': (slowest point, reach * top), 'stride_frequency': (lo, hi) Hz,
        'step': (lo, hi) m a stride (speed / stride frequency)}; None without points."""
        top = reach * self.top_speed
        pts = [p for p in self.points if p.speed <= top] or list(self.points[:1])
        if not pts:
            return None
        steps = [p.speed / p.stride_frequency for p in pts]
        freqs = [p.stride_frequency for p in pts]
        return {'speed': (pts[0].speed, top), 'stride_frequency': (min(freqs), max(freqs)),
                'step': (min(steps), max(steps))}


@dataclass(frozen=True)
class CostTable:
    robot: str
    curves: dict
    source: str = ''
    conditions: dict = field(default_factory=dict)
    path: str = ''
    margin: float = None      # the hysteresis this robot's curves need (None: MARGIN)
    cover: float = None       # use the gaits within this of the cheapest (None: all)
    reach: float = None       # a gait is used up to this times its top speed (None: 1)
    switch_phase: dict = field(default_factory=dict)   # gait -> cell 1's phase to start at

    def gaits(self):
        return list(self.curves)

    def cost(self, gait, speed):
        curve = self.curves.get(gait)
        return math.inf if curve is None else curve.cost(speed)

    def cheapest(self, speed, among=None):
        """(gait, cost) of the cheapest gait at ``speed`` (of ``among``, default all);
        (None, inf) if none goes that fast."""
        names = [g for g in self.curves if among is None or g in among]
        best = min(names, key=lambda g: self.cost(g, speed), default=None)
        return (best, self.cost(best, speed)) if best is not None else (None, math.inf)


def covering_gaits(table, cover, among=None, step=0.01):
    """The fewest gaits (of ``among``, default all; greedy: each time the gait within
    ``cover`` of the cheapest at the most speeds not yet covered) such that at every speed
    from the slowest point to the fastest top speed one of them costs at most (1 + cover)
    times the cheapest; in the order chosen."""
    names = [g for g in table.curves if among is None or g in among]
    pts = [p.speed for g in names for p in table.curves[g].points]
    if not pts:
        return names
    top = max(table.curves[g].top_speed for g in names)
    n = max(1, int(math.floor((top - min(pts)) / step + 1e-9)) + 1)
    grid = [min(pts) + k * step for k in range(n)]
    best = [table.cheapest(v, names)[1] for v in grid]
    within = {g: {k for k, v in enumerate(grid) if best[k] < math.inf
                  and table.cost(g, v) <= (1.0 + cover) * best[k]} for g in names}
    left = {k for k in range(n) if best[k] < math.inf}
    chosen = []
    while left:
        g = max(names, key=lambda g: len(within[g] & left))
        if not within[g] & left:
            break
        chosen.append(g)
        left -= within[g]
    return chosen


def _number(path, where, entry, key):
    v = entry.get(key) if isinstance(entry, dict) else None
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise CostTableError(f'{path}: {where}: field {key!r} must be a finite number, '
                             f'got {v!r}')
    return float(v)


def parse_cost_table(data, path='<data>'):
    """Validate a parsed cost-table document and build a ``CostTable``."""
    if not isinstance(data, dict) or not isinstance(data.get('gaits'), dict):
        raise CostTableError(f'{path}: expected a mapping with robot and gaits')
    curves = {}
    for gait, entry in data['gaits'].items():
        where = f'gait {gait!r}'
        if not isinstance(entry, dict) or not isinstance(entry.get('points'), list):
            raise CostTableError(f'{path}: {where}: expected top_speed and a list of points')
        pts = []
        for i, p in enumerate(entry['points']):
            here = f'{where}: points[{i}]'
            pts.append(CostPoint(*(_number(path, here, p, k) for k in
                                   ('speed', 'cot', 'stride_frequency', 'command')),
                                 str(p.get('source', ''))))
            if not pts[-1].speed > 0.0 or not pts[-1].cot > 0.0:
                raise CostTableError(f'{path}: {here}: speed and cot must be > 0')
        pts.sort(key=lambda p: p.speed)
        curves[str(gait)] = CostCurve(str(gait), tuple(pts),
                                      _number(path, where, entry, 'top_speed'))
    margin, cover = (_fraction(path, data, key) for key in ('margin', 'cover'))
    reach = _fraction(path, data, 'reach', share=True)
    return CostTable(str(data.get('robot', '')), curves, str(data.get('source', '')),
                     dict(data.get('conditions') or {}), str(path), margin, cover, reach,
                     _switch_phases(path, data, curves))


def _switch_phases(path, data, curves):
    """The table's optional ``switch_phase``: a mapping of its gaits to phases in [0, 1)."""
    given = data.get('switch_phase')
    if given is None:
        return {}
    if not isinstance(given, dict):
        raise CostTableError(f'{path}: switch_phase must map gaits to phases, got {given!r}')
    out = {}
    for gait, v in given.items():
        if gait not in curves:
            raise CostTableError(f'{path}: switch_phase: {gait!r} is not a gait of the table '
                                 f'({", ".join(curves)})')
        v = _number(path, 'switch_phase', given, gait)
        if not 0.0 <= v < 1.0:
            raise CostTableError(f'{path}: switch_phase: {gait!r} must be in [0, 1), '
                                 f'got {v!r}')
        out[str(gait)] = v
    return out


def _fraction(path, data, key, share=False):
    """The table's optional relative field ``key`` in [0, 1) (``share``: in (0, 1]), or
    None."""
    if data.get(key) is None:
        return None
    v = _number(path, 'the table', data, key)
    if not (0.0 < v <= 1.0 if share else 0.0 <= v < 1.0):
        raise CostTableError(f'{path}: {key} must be in {"(0, 1]" if share else "[0, 1)"}, '
                             f'got {v!r}')
    return v


def cost_table_path(robot):
    """``config/cost_tables/<robot>.yaml`` of this package (the source tree's, else the
    installed share's; the file may not exist)."""
    from pathlib import Path
    try:
        folder = config_path('cost_tables', kind='dir')
    except CpgError:
        folder = Path(__file__).resolve().parent.parent.parent / 'config' / 'cost_tables'
    return folder / f'{robot}.yaml'


def load_cost_table(robot_or_path):
    """The cost table of a robot (by profile name) or at a path; None if there is none."""
    text = str(robot_or_path)
    if text.endswith(('.yaml', '.yml')) or '/' in text:
        path = text
    else:
        path = str(cost_table_path(text))
    import os
    if not os.path.isfile(path):
        return None
    return parse_cost_table(read_yaml(path, CostTableError), path)


class GaitChooser:
    """The gait for the commanded speed (module docstring): from ``table`` (a
    ``CostTable``), else by the Froude number with ``leg_length`` (m). ``gaits``: the gaits
    that may be chosen (default: the table's, or walk, trot and the first of ``GALLOPS``
    for the Froude rule), of which the table's ``cover`` keeps the covering gaits;
    ``start``: the gait in use at first (default: the choice at speed 0)."""

    def __init__(self, table=None, leg_length=None, gaits=None, margin=None,
                 hold_strides=HOLD_STRIDES, thresholds=(FROUDE_WALK_TROT, FROUDE_TROT_GALLOP),
                 start=None):
        if table is None and leg_length is None:
            raise ValueError('a gait chooser needs a cost table or a leg length')
        self.table, self.leg = table, leg_length
        if margin is None:
            margin = table.margin if table is not None and table.margin is not None else MARGIN
        self.margin, self.hold = float(margin), float(hold_strides)
        self.reach = table.reach if table is not None and table.reach is not None else 1.0
        self.thresholds = tuple(thresholds)
        if table is not None:
            self.gaits = [g for g in table.gaits() if gaits is None or g in gaits]
            if table.cover is not None:
                keep = set(covering_gaits(table, table.cover, self.gaits))
                self.gaits = [g for g in self.gaits if g in keep]
        else:
            avail = list(gaits) if gaits is not None else ['walk', 'trot', GALLOPS[0]]
            gallop = next((g for g in GALLOPS if g in avail), None)
            if 'walk' not in avail or 'trot' not in avail or gallop is None:
                raise ValueError(f'the Froude rule needs walk, trot and a gallop '
                                 f'({", ".join(GALLOPS)}) among {avail}')
            self.gaits = ['walk', 'trot', gallop]
        if not self.gaits:
            raise ValueError('no gait to choose from')
        self.current = start if start is not None else self.preferred(0.0)
        self.candidate, self.pending = None, 0.0
        self.changes = 0

    def preferred(self, speed):
        """The gait the rule wants at ``speed`` without hysteresis."""
        if self.table is not None:
            within = [g for g in self.gaits if self._within_reach(g, speed)]
            return (self.table.cheapest(speed, within or self.gaits)[0]
                    or self.gaits[0])
        fr = froude(speed, self.leg)
        rank = sum(fr > th for th in self.thresholds)
        return self.gaits[rank]

    def _within_reach(self, gait, speed):
        curve = self.table.curves.get(gait)
        return curve is not None and speed <= self.reach * curve.top_speed

    def _beats(self, other, speed):
        """``other`` is better than the current gait by the margin at ``speed``, or (with
        a table) the current gait is past its reach and ``other`` is not."""
        if self.table is not None:
            if (not self._within_reach(self.current, speed)
                    and self._within_reach(other, speed)):
                return True
            now, new = self.table.cost(self.current, speed), self.table.cost(other, speed)
            return new < math.inf and now > (1.0 + self.margin) * new
        # past the threshold by the margin: the Froude number over (1 + margin) going up,
        # times it going down (the speed by the square root)
        root = math.sqrt(1.0 + self.margin)
        up = self.gaits.index(other) > self.gaits.index(self.current)
        return self.preferred(speed / root if up else speed * root) == other

    def update(self, speed, strides):
        """The gait after ``strides`` more strides at commanded ``speed`` (m/s)."""
        speed = abs(float(speed))
        best = self.preferred(speed)
        if best == self.current or not self._beats(best, speed):
            self.candidate, self.pending = None, 0.0
            return self.current
        if best != self.candidate:
            self.candidate, self.pending = best, 0.0
        self.pending += max(0.0, float(strides))
        if self.pending >= self.hold:
            self.current, self.candidate, self.pending = best, None, 0.0
            self.changes += 1
        return self.current
