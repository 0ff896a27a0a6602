"""The node's samples on the tick grid, computed a few ticks ahead at a time.

A 1 kHz process pays for every distinct piece of code it runs in a tick: between ticks it
sleeps and its caches go cold, so a few microseconds of numpy in a tight loop cost several
times that in the live node. ``Lookahead`` therefore computes the setpoints of the next
``depth`` ticks in one go (a source of ``cpg_ros.scheduling.sources``: the network's signals
through the setpoint map, or a robot's joint targets), right after a tick has published,
and a tick only picks its sample.

The samples lie on a grid of times ``base + k period`` (the clock's nanoseconds), the
timer's own schedule where the node gives it (``anchor``); a tick at time ``now`` takes
the latest sample due by ``now`` (a tick late by less than a period takes its own; one
that comes before a new sample is due takes the next, never the same twice), and the
sample's time is the message's stamp. So no sample is stamped ahead of the tick that sends
it, and a tick late by a fraction of a period loses none. The values are those of the
engine advanced by one period per tick (``batching.run``: a steady gait integrated over
the batch in steps of up to ``h_max`` and sampled between them, a switch step by step).
Nothing is delayed by computing ahead: before anything changes the engine (a gait switch,
a parameter, a command), ``rewind()`` puts the source back at the last sample served
(its ``resume``) and drops the rest.

How many ticks go in a batch is a matter of cost (it moves the values only within the
integration error): at most ``horizon`` seconds' worth (and ``max_depth``); a batch that
took longer than 0.7 period (the next tick would wait) halves the next one, which then
grows back by one a batch, unless half as many ticks at that cost would take more than a
quarter of their time (``HALVING_SHARE``): a robot's output stage costs per call more than
per sample (about 2.5 ms a call for the Go2, compensated and closed loop), and batches of
one tick each would fall behind a 500 Hz grid for good. During a switch of the signal
source, which is integrated step by step and costs more a step, each tick computes its own
sample: computing more at once would only make one tick wait (the robot source, whose
output stage costs per call, keeps batching).
"""

import array
import time

import numpy as np

# a batch that makes the next tick wait is halved only while the halves, were they to cost
# as much as it did, would take at most this share of the ticks' time
HALVING_SHARE = 0.25


class Lookahead:

    def __init__(self, source, period_ns, horizon=0.025, max_depth=64, theta=0.0):
        self.source = source                 # sources: SignalSource, RobotSource
        self.horizon, self.max_depth = float(horizon), int(max_depth)
        self.cursor, self.count = 0, 0
        self._served_theta = theta
        self._served_ns = None
        self.base = None                     # the grid's origin (ns); None: the next tick
        self._saved = self._block = None     # the batch: where it started, what it gave
        self._theta, self.width, self.extra_width = [], 0, 0
        self._pos = self._vel = self._extra = array.array('d')
        self.period_ns, self.dt = 1, 1e-9            # set_period sets the tick grid
        self.depth_limit = self.depth = 1
        self.set_period(period_ns)

    def set_period(self, period_ns):
        """A new tick period (the engine is rewound first): the grid restarts at the next
        tick."""
        self.rewind()
        self.period_ns = max(1, int(period_ns))
        self.dt = self.period_ns * 1e-9
        self.depth_limit = max(1, min(self.max_depth, int(self.horizon / self.dt)))
        self.depth = self.depth_limit
        self.base = None

    def reanchor(self):
        """Restart the grid at the next tick (the clock jumped): rewinds."""
        self.rewind()
        self.base = None

    def anchor(self, origin_ns):
        """Put the grid on ``origin_ns + k period``: the schedule of the timer that will
        call ``sample`` (created at ``origin_ns``, read just before). Rewinds."""
        self.rewind()
        self.base = int(origin_ns)
        self.cursor = self.count = 0

    # -- serving ---------------------------------------------------------------------

    def sample(self, now_ns):
        """The sample for a tick at ``now_ns``: (position, velocity, stamp_ns), the values
        as ``array('d')`` rows of hip, knee per leg."""
        period = self.period_ns
        if self.base is None:
            self.base = now_ns - period
            self.cursor, self.count = 0, 0
        j = (now_ns - self.base) // period     # the latest sample due by now
        if j <= self.cursor:
            j = self.cursor + 1
        if j > self.count:       # past the batch (a late tick, a stall): go there
            self._skip(j)
            j = 1
        self.cursor = j
        self._served_theta = self._theta[j - 1]
        self._served_ns = t = self.base + j * period
        w = self.width
        return self._pos[(j - 1) * w:j * w], self._vel[(j - 1) * w:j * w], t

    def extra(self):
        """The extra values of the last sample served (``array('d')``; empty if the
        source has none)."""
        w, j = self.extra_width, self.cursor
        return self._extra[(j - 1) * w:j * w]

    @property
    def stamp_ns(self):
        """The time of the last sample served (None before the first)."""
        return self._served_ns

    @property
    def theta(self):
        """The reference phase (strides) of the last sample served."""
        return self._served_theta

    @property
    def exhausted(self):
        return self.base is not None and self.cursor >= self.count

    def prefetch(self):
        """After the last sample of a batch was served: compute the next batch now, so
        that the next tick only picks its sample. Not during a switch: its steps are
        computed when a tick needs them (one at a time, and a switch or parameter change
        in between, which switches make likely, wastes none)."""
        if self.exhausted and not self.source.switching:
            self.base += self.count * self.period_ns
            self._fill()

    def rewind(self):
        """Put the engine back at the last sample served and drop the samples computed
        beyond it (the generator's counters and divergence flag keep their values)."""
        if not self.count:
            return
        self.base += self.cursor * self.period_ns
        if self.cursor == self.count:  # the engine is at the last sample already
            self.cursor = self.count = 0
            return
        self.source.resume(self._saved, self._block, self.cursor)
        self.cursor = self.count = 0

    def rehearse(self):
        """Run the code of a switch, to every other gait there is, for two ticks each, and
        put everything back (the source's ``rehearse``): before the first tick, so that the
        first real switch pays none of the first-use costs (the first calls of the
        steering code and of numpy's functions on it, each network's first steps)."""
        self.source.rehearse(self.dt)

    def preview(self, every, n):
        """The samples ``every``, 2 ``every``, ... ``n every`` ticks after the last one
        served, on its grid: (positions, velocities) each (n, width), and their times (ns).
        Computed from the engine at that sample and undone: the batch ahead is dropped
        (the next tick computes its own), the generator's counters are kept. A source whose
        values depend on the grid they are drawn on (``grid_bound``: a compensated robot,
        whose acceleration feedforward differences the tick grid's samples) is run tick by
        tick and sampled."""
        self.rewind()
        src = self.source
        gen = src.generator
        counters = (gen.resets, gen.skipped_periods, gen.diverged)
        saved = src.save()
        step = every if getattr(src, 'grid_bound', False) else 1
        block = src.compute(self.dt * every / step, n * step)
        src.resume(saved, block, 0)
        gen.resets, gen.skipped_periods, gen.diverged = counters
        t0 = self._served_ns if self._served_ns is not None else self.base
        times = [t0 + k * every * self.period_ns for k in range(1, n + 1)]
        return block.pos[step - 1::step], block.vel[step - 1::step], times

    # -- computing -------------------------------------------------------------------

    def _skip(self, j):
        """Serve sample ``j`` > the batch: bring the engine from the batch's end to one
        period before it (bounded work, see ``PatternGenerator.advance``) and fill."""
        gap = j - 1 - self.count
        if gap > 0:
            self.source.skip(gap * self.dt)
        self.base += (j - 1) * self.period_ns
        self._fill()

    def _fill(self):
        src = self.source
        switching = src.switching   # step by step anyway: one sample at a time
        depth = 1 if switching else self.depth
        self._saved = src.save()
        t0 = time.perf_counter()
        self._block = block = src.compute(self.dt, depth)
        self._theta = np.asarray(block.theta).tolist()
        self.width = block.pos.shape[1]
        self._pos = array.array('d', np.ascontiguousarray(block.pos).tobytes())  # a tick
        self._vel = array.array('d', np.ascontiguousarray(block.vel).tobytes())  # slices
        if block.extra is not None:
            self.extra_width = block.extra.shape[1]
            self._extra = array.array('d', np.ascontiguousarray(block.extra).tobytes())
        self.cursor, self.count = 0, depth
        if switching:
            return
        took = time.perf_counter() - t0
        if took > 0.7 * self.dt:                      # the next tick would wait
            half = max(1, depth // 2)
            # unless a batch costs per call more than per sample (a robot's output stage):
            # then a smaller one would cost as much, and batches of one fall behind
            if took / half <= HALVING_SHARE * self.dt:
                self.depth = half
        elif depth < self.depth_limit:
            self.depth = depth + 1
