"""The limit cycles of a node's gaits: from the cache, else computed, the active gait first.

``CycleSupply(jobs)`` takes one job per gait, in the order wanted (the active gait first):
a ``CycleJob`` for a stored gait, a ``gait_design.DesignJob`` for one to design. ``start()``
takes every cycle the cache has; if the first is missing and quick (a small stored gait,
``limit_cycle.NEWTON_MAX``: about 0.1 s), it computes it in the calling thread, so that a
node can start at once; everything else goes to a ``Worker`` process, one job at a time in
order (``prioritize`` moves one to the front: a switch waiting for it), and the process
ends once every gait is settled. ``poll()`` hands over what has finished since (never
blocking); ``wait_startable()`` blocks until the gait to start with is known (configure,
without autostart). The worker writes what it computes into the cache.
"""

import time
from dataclasses import dataclass

from cpg_ros.cycles.cycle_cache import CycleCache, cycle_key
from cpg_ros.cycles.gait_design import DesignJob, candidates
from cpg_ros.rhythm.limit_cycle import NEWTON_MAX, NoLimitCycle, compute
from cpg_ros.cycles.worker import Worker
from cpg_ros.errors import CpgError


@dataclass(frozen=True)
class CycleJob:
    """The limit cycle of a stored gait."""

    gait: object

    @property
    def name(self):
        return self.gait.name

    @property
    def quick(self):
        return 4 * self.gait.legs <= NEWTON_MAX

    def cached(self, cache):
        cycle = cache.load(cycle_key(self.gait))
        return None if cycle is None else (self.gait, cycle)

    def run(self, cache):
        cycle = compute(self.gait.network(), self.gait.pattern)
        cache.store(cycle_key(self.gait), cycle)
        return self.gait, cycle


def gait_jobs(library, legs):
    """The gaits of a node with ``legs`` legs, in library order: (jobs, designed). The
    library's for that leg count (``CycleJob``), or without any, the gaits
    ``gait_design.candidates`` designs (``DesignJob``)."""
    stored = library.gaits(legs)
    if stored:
        return [CycleJob(g) for g in stored.values()], False
    return [DesignJob(int(legs), name, pat) for name, pat in candidates(legs)], True


def first(jobs, name):
    """``jobs`` with the one of gait ``name`` first (the others in their order)."""
    return sorted(jobs, key=lambda j: j.name != name)


def run_job(job, cache_dir):
    """What the worker process runs: ``job.run`` on the cache at ``cache_dir``."""
    return job.run(CycleCache(cache_dir))


class CycleSupply:
    """See the module's docstring. ``ready``: name -> (gait, cycle); ``failed``: name ->
    why it cannot run; ``sources``: name -> 'cache', 'computed here' or 'worker'."""

    def __init__(self, jobs, cache=None, notify=None, worker=None):
        self.jobs = {job.name: job for job in jobs}
        self.cache = cache if cache is not None else CycleCache()
        self.worker = worker if worker is not None else Worker(notify)
        self.ready, self.failed, self.sources = {}, {}, {}
        self._fresh = []          # settled since the last poll(): names
        self.started = None       # time.monotonic() of start()

    def start(self):
        if self.started is not None:
            return
        self.started = time.monotonic()
        names = list(self.jobs)
        for name in names:
            found = self.jobs[name].cached(self.cache)
            if found is not None:
                self._settle(name, found, 'cache')
        first = names[0] if names else None
        if first is not None and first not in self.ready and self.jobs[first].quick:
            try:
                self._settle(first, self.jobs[first].run(self.cache), 'computed here')
            except (NoLimitCycle, CpgError) as exc:
                self._fail(first, str(exc))
        for name in names:
            if not self.settled(name):
                self.worker.submit(name, 'cpg_ros.cycles.cycle_supply:run_job',
                                   self.jobs[name], str(self.cache.directory))

    def settled(self, name):
        return name in self.ready or name in self.failed

    @property
    def done(self):
        return all(self.settled(n) for n in self.jobs)

    def status(self, name):
        if name in self.ready:
            return 'ready'
        if name in self.failed:
            return 'failed'
        return 'computing' if self.worker.busy == name else 'queued'

    def prioritize(self, name):
        self.worker.prioritize(name)

    def poll(self):
        """Names settled since the last call (without blocking), in order."""
        for name, ok, value in self.worker.results():
            if ok:
                self._settle(name, value, 'worker')
            else:
                self._fail(name, value)
        if self.done and self.worker is not None:
            self.worker.close()      # nothing left for it: the process ends
        out, self._fresh = self._fresh, []
        return out

    def startable(self):
        """The gait to start with: the first in order that is ready, once every one before
        it has failed; None while that is not known yet, '' if every gait failed."""
        for name in self.jobs:
            if name in self.ready:
                return name
            if name not in self.failed:
                return None
        return ''

    def wait_startable(self, deadline):
        """``startable()``, blocking until it is known or ``time.monotonic()`` passes
        ``deadline`` (then None)."""
        while True:
            self.poll()
            name = self.startable()
            if name is not None or time.monotonic() >= deadline:
                return name
            time.sleep(0.01)

    def close(self):
        self.worker.close()

    def _settle(self, name, found, source):
        if not self.settled(name):
            self.ready[name] = found
            self.sources[name] = source
            self._fresh.append(name)

    def _fail(self, name, why):
        if not self.settled(name):
            self.failed[name] = why
            self.sources[name] = 'failed'
            self._fresh.append(name)
