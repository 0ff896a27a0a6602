"""The ticks of ``cpg_node``: its timer on the tick clock, the hot path, and what a new
batch looks up.

A mixin of ``CpgNode``, kept apart from its parameters and lifecycle. Each tick takes the
lookahead's sample of its time, publishes it (``SetpointTopics``), and, at a new batch,
checks the engine for a divergence and refreshes the subscribers and the clock offset at
most every ``REFRESH_NS``; after publishing it computes the next batch if this one is out
and runs one item that a callback left for after a tick (``deferred``).
"""

import time

from rclpy.parameter import Parameter

from cpg_ros.model.gaits import STAND

LATE_FACTOR = 1.5  # a tick later than this many periods after the previous one is late
REFRESH_NS = 25_000_000  # subscribers and clock offset looked up at most this often
OFFSET_READ_NS = 20_000  # a clock offset read taking longer is not trusted


class Ticking:
    """Needs from the node: ``lookahead``, ``topics``, ``generator``, ``profile``,
    ``counters``, ``later``, ``timer``, ``_steady``, ``_clk``, ``_last_ns``,
    ``_refreshed``, ``_publish_gait()``."""

    def _stop_timer(self):
        if self.timer is not None:
            self.destroy_timer(self.timer)
            self.timer = None
        self.later.ticking = False
        self.later.run_all()

    def _tick_clock(self):
        if self.get_parameter('use_sim_time').value:
            return self.get_clock()
        return self._steady

    def _period_ns(self):
        return round(1e9 / float(self.get_parameter('rate_hz').value))

    def _make_timer(self):
        self._stop_timer()
        self._period = 1.0 / float(self.get_parameter('rate_hz').value)
        self._last_ns = self._refreshed = None
        self._clk = self._tick_clock()
        self.lookahead.set_period(self._period_ns())
        origin = self._clk.now().nanoseconds   # the timer's schedule: origin + k period
        self.timer = self.create_timer(self._period, self._tick, clock=self._clk)
        self.lookahead.anchor(origin)
        self.later.ticking = True

    # -- the hot path ----------------------------------------------------------------

    def _tick(self):
        now = self._clk.now().nanoseconds  # _tick_clock(), kept by _make_timer
        la = self.lookahead
        last = self._last_ns
        self._last_ns = now
        count = self.counters
        if last is not None:
            if now < last:          # the clock jumped back (sim time restarted): re-anchor
                count['clock_resets'] += 1
                la.reanchor()
            elif now - last > LATE_FACTOR * la.period_ns:
                count['late'] += 1
        pos, vel, t_ns = la.sample(now)
        if la.cursor == 1:          # a new batch
            self._check_divergence()
            if self._refreshed is None or not 0 <= now - self._refreshed < REFRESH_NS:
                self._refresh()
                self._refreshed = now
        if self.profile is None:
            self.topics.publish(pos, vel, t_ns)
        else:
            extra = la.extra()
            self.topics.publish(pos, vel, t_ns, extra)
            if extra[-1]:
                count['limited'] += 1
        count['ticks'] += 1
        la.prefetch()               # the next ticks' samples, once this batch is out
        if self.later:
            self.later.run_one()    # what a callback left for after a tick

    def _refresh(self):
        """At a new batch, at most every ``REFRESH_NS`` (see ``lookahead``): the node
        clock's offset from the tick clock, and which setpoint topics have subscribers (a
        new subscriber is served within 25 ms)."""
        ros_clock = self.get_clock()
        offset = 0
        if self._clk is not ros_clock:   # read between two reads of the tick clock: a
            before = self._clk.now().nanoseconds      # read interrupted by more than
            offset = ros_clock.now().nanoseconds      # 20 us keeps the last offset
            after = self._clk.now().nanoseconds
            offset -= (before + after) // 2
            if after - before > OFFSET_READ_NS and self.topics.offset_ns:
                offset = self.topics.offset_ns
        self.topics.refresh(offset)

    def _check_divergence(self):
        if self.generator.take_divergence():
            self.last_error = (time.monotonic(), 'network state diverged; reset to the stand')
            self.get_logger().error('network state diverged; reset to the stand')
            self.set_parameters([Parameter('gait', Parameter.Type.STRING, STAND)])
            self._publish_gait()
