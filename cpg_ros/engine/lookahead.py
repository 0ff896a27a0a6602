"""The node's samples on the tick grid, computed a few ticks ahead at a time.

A 1 kHz process pays for every distinct piece of code it runs in a tick: between ticks it
sleeps and its caches go cold, so a few microseconds of numpy in a tight loop cost several
times that in the live node. ``Lookahead`` therefore computes the setpoints of the next
``depth`` ticks in one go (``batching.run`` and ``SetpointMap.run``), right after a
tick has published, and a tick only picks its sample.

The samples lie on a grid of times ``base + k period`` (the clock's nanoseconds), the
timer's own schedule where the node gives it (``anchor``); a tick at time ``now`` takes
the latest sample due by ``now`` (a tick late by less than a period takes its own; one
that comes before a new sample is due takes the next, never the same twice), and the
sample's time is the message's stamp. So no sample is stamped ahead of the tick that sends
it, and a tick late by a fraction of a period loses none. The values are those of the
engine advanced by one period per tick (``batching.run``: a steady gait integrated over
the batch in steps of up to ``h_max`` and sampled between them, a switch step by step).
Nothing is delayed by computing ahead: before anything changes the engine (a gait switch,
a parameter), ``rewind()`` puts the generator and the setpoint map back at the last sample served
(``batching.resume``) and drops the rest.

How many ticks go in a batch is a matter of cost (it moves the values only within the
integration error): at most ``horizon`` seconds' worth (and ``max_depth``); a batch that
took longer than 0.7 period (the next tick would wait) halves the next one, which then
grows back by one a batch. During a switch, which is integrated step by step and costs
more a step, each tick computes its own sample: computing more at once would only make one
tick wait.
"""

import array
import time

from cpg_ros.engine import batching


class Lookahead:

    def __init__(self, generator, setpoints, period_ns, horizon=0.025, max_depth=64):
        self.generator, self.setpoints = generator, setpoints
        self.horizon, self.max_depth = float(horizon), int(max_depth)
        self.cursor, self.count = 0, 0
        self._served_theta = generator.theta
        self._served_ns = None
        self.base = None                     # the grid's origin (ns); None: the next tick
        self._saved = self._samples = None   # the batch: where it started, what run() gave
        self._theta, self.width = [], 0
        self._pos = self._vel = array.array('d')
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
        if self.exhausted and not self.generator.switching:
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
        k = self.cursor
        batching.resume(self.generator, self._saved[0], self._samples, k)
        sp = self.setpoints
        sp.restore(self._saved[1])
        sp.run(self._samples.value[:k], self._samples.rate[:k], self.dt)  # the ramps again
        self.cursor = self.count = 0

    def rehearse(self):
        """Run the code of a switch, to every other gait there is, for two ticks each, and
        put everything back: before the first tick, so that the first real switch pays
        none of the first-use costs (the first calls of the steering code and of numpy's
        functions on it, each network's first steps)."""
        gen, sp = self.generator, self.setpoints
        saved, sp_saved = gen.save(), sp.save()
        counters = (gen.resets, gen.skipped_periods, gen.diverged)
        for name in gen.available():
            if name == gen.gait:
                continue
            gen.switch(name)
            samples = batching.run(gen, self.dt, 2)
            sp.run(samples.value, samples.rate, self.dt)
            batching.resume(gen, saved, samples, 1)
            gen.restore(saved)
        sp.restore(sp_saved)
        gen.resets, gen.skipped_periods, gen.diverged = counters

    # -- computing -------------------------------------------------------------------

    def _skip(self, j):
        """Serve sample ``j`` > the batch: bring the engine from the batch's end to one
        period before it (bounded work, see ``PatternGenerator.advance``) and fill."""
        gap = j - 1 - self.count
        if gap > 0:
            self.generator.advance(gap * self.dt)
            self.setpoints.advance(gap * self.dt)
        self.base += (j - 1) * self.period_ns
        self._fill()

    def _fill(self):
        gen, sp = self.generator, self.setpoints
        switching = gen.switching   # step by step anyway: one sample at a time
        depth = 1 if switching else self.depth
        self._saved = (gen.save(), sp.save())
        t0 = time.perf_counter()
        self._samples = samples = batching.run(gen, self.dt, depth)
        self._theta = samples.theta.tolist()
        pos, vel = sp.run(samples.value, samples.rate, self.dt)
        self.width = pos.shape[1]
        self._pos = array.array('d', pos.tobytes())    # a tick takes a slice
        self._vel = array.array('d', vel.tobytes())
        self.cursor, self.count = 0, depth
        if switching:
            return
        if time.perf_counter() - t0 > 0.7 * self.dt:  # the next tick would wait
            self.depth = max(1, depth // 2)
        elif depth < self.depth_limit:
            self.depth = depth + 1
