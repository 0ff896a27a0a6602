"""The node's tick, free of ROS: the hot path of a 1 kHz timer.

Each tick takes the lookahead's sample of its time (``lookahead``), hands it to
``publish``, and, at a new batch, lets the gait controller check for a divergence and
calls ``refresh`` (which topics have subscribers, the clock offset) at most every
``REFRESH_NS``; after publishing it computes the next batch if this one is out and runs
one item that a callback left for after a tick (``deferred``). Nothing here allocates
beyond what the lookahead's batches do.
"""

from dataclasses import dataclass

LATE_FACTOR = 1.5  # a tick later than this many periods after the previous one is late
REFRESH_NS = 25_000_000  # subscribers and clock offset looked up at most this often


@dataclass
class TickCounters:
    ticks: int = 0           # since the last ``window()``
    late: int = 0            # since the last ``window()``
    late_total: int = 0
    clock_resets: int = 0    # the tick clock jumped back (simulated time restarted)
    limited: int = 0         # samples with a target clamped or a foot out of reach
    window_start: float = None   # when the window began (any clock, seconds)

    def window(self, now):
        """(ticks, late, seconds) since the last call (seconds None at the first), and
        start a new window at ``now``."""
        start, self.window_start = self.window_start, now
        out = (self.ticks, self.late, None if start is None else now - start)
        self.late_total += self.late
        self.ticks = self.late = 0
        return out


class Ticker:
    """``clock``: what ``now().nanoseconds`` reads the tick time from (rclpy's steady or
    ROS clock); ``lookahead``: a ``Lookahead``; ``publish(pos, vel, stamp_ns, extra)``: one
    tick's messages (``extra`` None without a robot); ``gaits``: a ``GaitController``;
    ``refresh(now_ns)``; ``later``: a ``Deferred``; ``robot``: the samples carry the robot
    source's extra row (its last value: a target limited); ``counters``: the
    ``TickCounters`` to count in (the node's, kept across configurations); ``after``:
    called with the tick's time after publishing, or None (a trajectory output's turn)."""

    def __init__(self, clock, lookahead, publish, gaits, refresh, later, robot=False,
                 counters=None, after=None):
        self.clock, self.lookahead = clock, lookahead
        self.publish, self.gaits, self.refresh, self.later = publish, gaits, refresh, later
        self.robot, self.after = robot, after
        self.counters = counters if counters is not None else TickCounters()
        self.restart()

    def restart(self):
        """A new timer (or clock): the next tick is not late, and refreshes."""
        self._last_ns = self._refreshed = None

    def tick(self):
        now = self.clock.now().nanoseconds
        la = self.lookahead
        last = self._last_ns
        self._last_ns = now
        count = self.counters
        if last is not None:
            if now < last:          # the clock jumped back (sim time restarted): re-anchor
                count.clock_resets += 1
                la.reanchor()
            elif now - last > LATE_FACTOR * la.period_ns:
                count.late += 1
        pos, vel, t_ns = la.sample(now)
        extra = la.extra() if self.robot else None    # copies: safe from a rewind below
        if la.cursor == 1:          # a new batch
            self.gaits.check_divergence()   # a switch to the stand acts after this sample
            if self._refreshed is None or not 0 <= now - self._refreshed < REFRESH_NS:
                self.refresh(now)
                self._refreshed = now
        self.publish(pos, vel, t_ns, extra)
        if extra is not None and extra[-1]:
            count.limited += 1
        count.ticks += 1
        if self.after is not None:
            self.after(now)
        la.prefetch()               # the next ticks' samples, once this batch is out
        if self.later:
            self.later.run_one()    # what a callback left for after a tick
