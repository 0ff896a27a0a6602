"""Which gait runs: the one owner of the node's gait state, free of ROS.

``GaitController`` knows the gait the engine plays (``running``, the engine's own), the gait
asked for whose limit cycle is still being computed (``pending``) and so the gait the node
is heading to (``target``): the ``gait`` parameter, ``~/gait`` and the services all read it
from here, and every change goes through ``request``.

- start-up: the gait to start with gets its cycle first (from the cache, computed in the
  node's process if quick, else by the worker process); ``start_gait`` waits for it at
  most ``design_timeout`` seconds after start-up began; the others arrive behind it
  (``poll``);
- switching: a gait whose cycle is ready is switched to at once; one still computing is
  waited for (the answer says so, the worker computes it next) and switched to when it
  arrives; one whose computation failed is refused;
- a divergence: the network reset itself to the stand; the whole engine (phases and
  shaping too) is switched to the stand, and the target says stand.

What the shell must hear of (log lines, the new target for ``~/gait`` and the ``gait``
parameter) goes to ``say`` (a ``Deferred``: left for after the next tick) and to
``changed``, a callable the shell gives.
"""

import time

from cpg_ros.cycles.gait_design import command
from cpg_ros.model.gaits import STAND


class GaitController:
    """``supply``: the ``CycleSupply``; ``library``, ``legs``, ``designed``: what the gaits
    are for (for the messages); ``asked``: the gait the node was started with; ``say``: a
    ``Deferred``; ``changed()``: called (through ``say``) when the target may have changed."""

    def __init__(self, supply, library, legs, designed, asked, design_timeout, say,
                 changed=lambda: None, gaits_file_given=False):
        self.supply = supply
        self.library, self.legs, self.designed = library, legs, designed
        self.asked = asked
        self.design_timeout = float(design_timeout)
        self.say, self.changed = say, changed
        self.gaits_file_given = gaits_file_given
        self.pending = None          # a gait switched to before its limit cycle was ready
        self.source = None           # the engine while configured (scheduling.sources)
        self._rewind = None
        self.diverged_at = None      # time.monotonic() of the last divergence

    @property
    def unavailable(self):
        """Gait -> why it cannot run (its limit cycle could not be computed)."""
        return self.supply.failed

    @property
    def running(self):
        """The gait the engine plays (the target of a switch in progress), or None."""
        return self.source.gait if self.source is not None else None

    @property
    def target(self):
        """The gait the node is heading to: the one waited for, else the one running, else
        the one asked for before the engine exists."""
        if self.pending is not None:
            return self.pending
        running = self.running
        return running if running is not None else self.asked

    def attach(self, source, rewind):
        """The engine of a configured node; ``rewind()`` puts it back at the last sample
        published before anything changes it."""
        self.source, self._rewind = source, rewind

    def detach(self):
        self.asked = self.target
        self.source = self._rewind = None

    # -- start-up --------------------------------------------------------------------

    def begin(self):
        """Start computing the limit cycles (once); True while some are still missing."""
        self.supply.start()
        return not self.supply.done

    def startable(self, now=None):
        """True once configuring need not wait any longer: the gait to start with has its
        cycle, or the ``design_timeout`` is over."""
        now = time.monotonic() if now is None else now
        return (self.supply.startable() is not None
                or now - self.supply.started >= self.design_timeout)

    def start_gait(self):
        """At configure: (gait to start with, '') once its limit cycle is there (waiting at
        most ``design_timeout`` s after start-up began), else (None, why)."""
        self.begin()
        start = self.supply.wait_startable(self.supply.started + self.design_timeout)
        if not start:
            return None, self._refusal_text(start)
        gait = self.asked
        if gait != STAND and gait not in self.supply.ready:
            self.say.warning(f'gait {gait!r} cannot run ({self.supply.failed.get(gait)}); '
                             f'starting {start!r}')
            gait = self.asked = start
            self.say.call(self.changed)
        return gait, ''

    def _refusal_text(self, start):
        lib, legs = self.library.path, self.legs
        more = f' --gaits-file {lib}' if self.gaits_file_given else ''
        if start == '':
            why = '; '.join(f'{n}: {w}' for n, w in self.supply.failed.items())
            if self.designed:
                first = next(iter(self.supply.jobs))
                return (f'no gait could be designed for {legs} legs ({why}); search with '
                        f'another seed: {command(legs, first, seed=1)}{more}')
            return f'no gait for {legs} legs in {lib} oscillates ({why})'
        name = next(n for n in self.supply.jobs if not self.supply.settled(n))
        t = self.design_timeout
        if self.designed:
            return (f'the gait library {lib} has no gaits for {legs} legs, and designing '
                    f'{name} did not finish within design_timeout={t:g} s; search it offline '
                    f'and store it: {command(legs, name)}{more}')
        return f'the limit cycle of {name} did not finish within design_timeout={t:g} s'

    def poll(self):
        """Take over the limit cycles that arrived (or failed) since the last poll; True
        while some are still missing."""
        for name in self.supply.poll():
            self._arrived(name)
        return not self.supply.done

    def _arrived(self, name):
        if name in self.supply.failed:
            why = self.supply.failed[name]
            self.say.warning(f'gait {name!r} cannot run: {why}')
            if self.pending == name:
                self.pending = None
                self.say.error(f'switch to {name} dropped ({why}); staying in '
                               f'{self.target}')
                self.say.call(self.changed)
            return
        if self.source is None:
            return     # configure takes it
        gait, cycle = self.supply.ready[name]
        self.source.add(name, gait, cycle)
        if self.pending == name:
            self.pending = None
            self.request(name, waited=True)

    # -- switching -------------------------------------------------------------------

    def refusal(self, name):
        """Why a switch to ``name`` cannot be taken, or ''."""
        if name in self.unavailable:
            return f'gait {name!r} cannot run: {self.unavailable[name]}'
        return ''

    def request(self, name, waited=False):
        """Switch to ``name`` now if its limit cycle is ready, else once it is; returns the
        answer (``walk -> trot``, ``already trot``, or that it waits)."""
        if name == self.target:
            return f'already {name}'
        before = self.running
        if name == STAND or name in self.source.cycles:
            self.pending = None
            self._rewind()
            moved = self.source.switch(name)
            self.say.call(self.changed)
            if moved:
                self.say.info(f'gait {before} -> {name}' + (
                    ' (its limit cycle is ready)' if waited else ''))
            return f'{before} -> {name}'
        self.pending = name
        self.say.call(self.changed)
        self.supply.prioritize(name)
        self.begin()
        text = (f'{before} -> {name}: waiting for its limit cycle '
                f'({self.supply.status(name)}); {before} until then')
        self.say.info(f'gait {text}')
        return text

    def check_divergence(self):
        """At a new batch: if the network diverged (and reset itself to the stand), switch
        the whole engine to the stand. Returns True if it did."""
        if not self.source.take_divergence():
            return False
        self.diverged_at = time.monotonic()
        self.pending = None
        self._rewind()
        self.source.switch(STAND)
        self.say.error('network state diverged; reset to the stand')
        self.say.call(self.changed)
        return True
