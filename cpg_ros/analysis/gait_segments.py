"""The gait over time of a recorded JointState stream: the monitor run offline, as segments.

``analyze`` feeds the samples to a ``GaitMonitor`` (the code ``cpg_monitor`` runs) and
ticks it every ``1 / rate_hz`` seconds of *header stamp* time, as the node's timer would on
a live stream: each sample is added after the ticks due before its stamp, and the arrival
time ``JointStream`` sees is the stamp too (so a gap in the stamps makes the input stale,
as a silent topic does live). A run of ticks giving the same name is a ``Segment``:

* ``start``: the stamp of the tick that first gave the name (when the monitor would have
  said it); ``end``: the next segment's start (or the last sample's stamp);
* ``phases``: the circular mean of the leg phases of its settled ticks, those from one
  stride after its start on (all, if it is shorter): their newest stride is the gait's
  alone (Table 4 convention, relative to the first leg); ``spread``: the largest distance
  of a settled tick's phases from it; ``frequency``: the median of their stride
  frequencies, Hz.

``legs`` gives the leg order (cell order of the paper: left and right of the rearmost pair
first); by default it is the order of the first message, as for the monitor.
"""

from dataclasses import dataclass, field
from typing import Optional

import numpy as np

from cpg_ros.analysis.gait_monitor import GaitMonitor
from cpg_ros.errors import CpgError
from cpg_ros.model.crossings import circular_mean
from cpg_ros.model.legs import short_name
from cpg_ros.model.symmetry import circular_distance


class StreamError(CpgError):
    """A stream that gives nothing to analyse (one line)."""


@dataclass
class Segment:
    start: float
    end: float
    name: str
    kind: str                       # primary, secondary, stand, unknown
    legs: list
    phases: Optional[list] = None
    frequency: Optional[float] = None
    spread: Optional[float] = None
    ticks: int = 0
    library_gaits: list = field(default_factory=list)

    @property
    def strides(self):
        """Strides in the segment (its duration times its frequency; 0 without one)."""
        return (self.end - self.start) * self.frequency if self.frequency else 0.0

    def as_dict(self):
        return {'start': self.start, 'end': self.end, 'name': self.name,
                'kind': self.kind, 'legs': list(self.legs), 'phases': self.phases,
                'frequency': self.frequency, 'strides': self.strides, 'spread': self.spread,
                'ticks': self.ticks, 'library_gaits': list(self.library_gaits)}


@dataclass
class TickRecord:
    t: float
    gait: Optional[str]
    phases: Optional[list]
    frequency: Optional[float]


@dataclass
class Timeline:
    """The result of ``analyze``: segments, every tick, and what the input checking did."""

    segments: list
    ticks: list
    legs: list
    received: int
    accepted: int
    counts: dict
    first_stamp: Optional[float]
    last_stamp: Optional[float]

    def as_dict(self):
        return {'legs': self.legs, 'messages': self.received, 'accepted': self.accepted,
                'skipped_or_handled': dict(self.counts), 'first_stamp': self.first_stamp,
                'last_stamp': self.last_stamp,
                'segments': [s.as_dict() for s in self.segments]}


def _reorder(names, positions, wanted):
    """``names`` and ``positions`` with the joints ``wanted`` first, in that order."""
    where = {nm: i for i, nm in enumerate(names)}
    first = [where[w] for w in wanted if w in where]
    if len(first) != len(wanted):
        return names, positions
    chosen = set(first)
    idx = first + [i for i in range(len(names)) if i not in chosen]
    return [names[i] for i in idx], [positions[i] for i in idx]


def analyze(samples, suffix='_hip', rate_hz=10.0, window_strides=3.0, tolerance=0.05,
            stand_amplitude=0.01, library=None, legs=None, receive_time=False):
    """The gait over time of ``samples`` (``bags.JointSample``s, or anything with
    ``names, positions, n_velocity, n_effort, stamp, received``): a ``Timeline``.
    ``receive_time``: time the samples by ``received`` instead of their stamps."""
    if not rate_hz > 0:
        raise StreamError(f'the tick rate must be positive, got {rate_hz!r}')
    mon = GaitMonitor(suffix, window_strides, tolerance, stand_amplitude, library)
    wanted = [leg + suffix for leg in legs] if legs else None
    dt = 1.0 / rate_hz
    ticks, records = [], []
    next_t = None
    first = last = None
    layouts = resets = 0
    seen = None
    for k, s in enumerate(samples):
        t = float(s.received if receive_time else s.stamp)
        names, pos = list(s.names), s.positions
        seen = names if seen is None else seen
        if wanted:
            if k == 0:
                missing = [w for w in wanted if w not in names]
                if missing:
                    raise StreamError(f'no joint {", ".join(missing)} in the first message '
                                      f'(its joints: {", ".join(names) or "none"})')
            names, pos = _reorder(names, list(pos), wanted)
        while next_t is not None and next_t <= t:
            tick = mon.step(next_t)
            next_t += dt
            if tick is None:
                continue
            ticks.append((tick, list(mon.legs or [])))
            records.append(_record(tick))
            if tick.estimate is None and t - next_t > dt:
                # stale until this sample: every tick in between says the same
                next_t += np.floor((t - next_t) / dt) * dt
        accepted = mon.add(names, pos, s.n_velocity, s.n_effort, t, t)
        if accepted:
            first = t if first is None else first
            last = t
            fresh = (mon.stream.resets, mon.stream.counts['time_reset'])
            if next_t is None or fresh != (layouts, resets):
                next_t = t + dt
                layouts, resets = fresh
    if next_t is not None and last is not None and next_t - dt < last:
        tick = mon.step(last)
        if tick is not None:
            ticks.append((tick, list(mon.legs or [])))
            records.append(_record(tick))
    stream = mon.stream
    if stream.tracker is None:
        why = ', '.join(f'{v} {k}' for k, v in sorted(stream.counts.items())) or 'none'
        joints = ', '.join(seen[:12]) + (', ...' if len(seen) > 12 else '') if seen else 'none'
        raise StreamError(f'none of {stream.received} messages gave legs with rhythm joints '
                          f'*{suffix} (skipped: {why}; joints of the first: {joints})')
    segments = _segments(ticks, last)
    return Timeline(segments, records, list(mon.legs or []), stream.received,
                    stream.accepted, dict(stream.counts), first, last)


def _record(tick):
    est = tick.estimate
    ok = tick.published and est is not None
    return TickRecord(tick.t, tick.gait, [float(v) for v in est.phases] if ok else None,
                      float(est.frequency) if ok else None)


def _segments(ticks, last):
    runs, legs_of = [], []
    for tick, legs in ticks:
        if tick.gait is None:
            continue
        if runs and runs[-1][0].gait == tick.gait and not tick.changed:
            runs[-1].append(tick)
        else:
            runs.append([tick])
            legs_of.append(legs)
    out = []
    for i, run in enumerate(runs):
        head = run[0]
        legs = legs_of[i]
        rec = head.recognition
        kind = {'stand': 'stand', 'unknown': 'unknown'}.get(head.gait)
        if kind is None:
            kind = getattr(rec, 'kind', 'primary')
        nxt = runs[i + 1][0].t if i + 1 < len(runs) else max(last, run[-1].t)
        end = nxt if nxt >= head.t else run[-1].t
        timed = [(t.t, t.estimate) for t in run if t.published and t.estimate is not None]
        seg = Segment(head.t, end, head.gait, kind, legs, ticks=len(run),
                      library_gaits=list(getattr(rec, 'library_gaits', []) or []))
        if timed:
            # settled: from one stride after the start, the newest stride is the gait's alone
            period = 1.0 / float(np.median([e.frequency for _, e in timed]))
            est_rows = [e for t, e in timed if t >= head.t + period] or [e for _, e in timed]
            rows = np.array([e.phases for e in est_rows])
            mean = circular_mean(rows, axis=0)
            mean[0] = 0.0
            seg.phases = [float(v) for v in mean]
            seg.spread = float(np.max(circular_distance(rows, mean[None, :])))
            seg.frequency = float(np.median([e.frequency for e in est_rows]))
        out.append(seg)
    return out


def describe(timeline, t0=None):
    """Text lines: one per segment, times in s from ``t0`` (default the first stamp)."""
    t0 = timeline.first_stamp if t0 is None else t0
    labels = [short_name(leg) for leg in timeline.legs]
    head = '   start      end  strides  gait               frequency  phases'
    if labels:
        head += ' ' + ' '.join(f'{lb:>5}' for lb in labels)
    lines = [head]
    for s in timeline.segments:
        freq = f'{s.frequency:7.3f} Hz' if s.frequency else '         -'
        ph = ' '.join(f'{round(v, 3) % 1.0:5.3f}' for v in s.phases) if s.phases else '-'
        lines.append(f'{s.start - t0:8.2f} {s.end - t0:8.2f} {s.strides:8.1f}  '
                     f'{s.name:<18} {freq}  {ph}')
    return lines
