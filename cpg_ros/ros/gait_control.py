"""The gaits of ``cpg_node``: their limit cycles arriving, and switching to them.

A mixin of ``CpgNode`` (the ROS side of ``cpg_ros.cycles.cycle_supply``), kept apart from
the node's lifecycle and hot path:

- start-up: the gait to start with gets its cycle first (from the cache, computed in the
  node's process if quick, else by the worker process); the autostart configures as soon as
  it is there, a configure without autostart waits for it, each at most ``design_timeout``
  seconds; the others arrive behind it, taken over by a 20 Hz poll (``_poll``) that
  exists only while some are missing;
- switching (``~/set_gait/<gait>`` and the ``gait`` parameter): a gait whose cycle is ready
  is switched to at once; one still computing is waited for (the answer and the log say so,
  the worker computes it next) and switched to when it arrives; one whose computation
  failed is refused. The callback changes only the engine: the log line, ``~/gait`` and
  the parameter's own update (its ``/parameter_events``) are deferred to after the next
  tick (``cpg_ros.ros.deferred``).
"""

import time

from rclpy.lifecycle import TransitionCallbackReturn
from rclpy.parameter import Parameter

from cpg_ros.cycles.gait_design import command
from cpg_ros.model.gaits import STAND
from cpg_ros.ros.parameters import ConfigError

POLL_S = 0.05     # how often arrived limit cycles are taken over while some are missing


class GaitControl:
    """Needs from the node: ``supply`` (CycleSupply), ``generator`` and ``source`` (its
    engine: ``engine.sources``, which switches and takes gaits arriving), ``later`` (Deferred),
    ``unavailable``, ``active``, ``legs``, ``library``, ``designed``, ``design_timeout``,
    ``_steady``, ``_rewind()``, ``_publish_gait()``."""

    pending = None          # a gait switched to before its limit cycle was ready
    refusal = None          # why the node could not configure (the autostart exits with it)
    _poll_timer = None
    _autostarting = False

    # -- start-up --------------------------------------------------------------------

    def _start(self):
        """The one-shot autostart: start the limit cycles; configure and activate once the
        gait to start with has one (the EventsExecutor may still deliver an event of the
        timer after it is cancelled)."""
        if self._autostart is None:
            return
        self._autostart.cancel()
        self.destroy_timer(self._autostart)
        self._autostart = None
        self._autostarting = True
        self._begin()
        self._poll()

    def _begin(self):
        self.supply.start()
        if not self.supply.done and self._poll_timer is None:
            self._poll_timer = self.create_timer(POLL_S, self._poll, clock=self._steady)

    def _poll(self):
        for name in self.supply.poll():
            self._arrived(name)
        if self._autostarting:
            self._autoconfigure()
        if self.supply.done and self._poll_timer is not None:
            self.destroy_timer(self._poll_timer)
            self._poll_timer = None

    def _autoconfigure(self):
        if self.supply.startable() is None and (
                time.monotonic() - self.supply.started < self.design_timeout):
            return
        self._autostarting = False
        if self.trigger_configure() == TransitionCallbackReturn.SUCCESS:
            self.trigger_activate()
        elif self.refusal:
            raise ConfigError(self.refusal)    # run_node: one line, exit status 2

    def _start_gait(self):
        """At configure: the gait to start with (waiting for its limit cycle, at most
        ``design_timeout`` s after start-up began), or None with ``refusal`` set."""
        self._begin()
        start = self.supply.wait_startable(self.supply.started + self.design_timeout)
        if not start:
            self.refusal = self._refusal_text(start)
            self.get_logger().error(self.refusal)
            return None
        self.refusal = None
        gait = self.get_parameter('gait').value
        if gait != STAND and gait not in self.supply.ready:
            self.get_logger().warning(f'gait {gait!r} cannot run '
                                      f'({self.supply.failed.get(gait)}); starting {start!r}')
            gait = start
            self.set_parameters([Parameter('gait', Parameter.Type.STRING, gait)])
        return gait

    def _refusal_text(self, start):
        lib, legs = self.library.path, self.legs
        more = f' --gaits-file {lib}' if self.get_parameter('gaits_file').value else ''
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

    def _arrived(self, name):
        """A limit cycle arrived (or its computation failed) after start-up began."""
        if name in self.supply.failed:
            why = self.supply.failed[name]
            self.later.warning(f'gait {name!r} cannot run: {why}')
            if self.pending == name:
                self.pending = None
                self.later.error(f'switch to {name} dropped ({why}); staying in '
                                 f'{self.generator.gait}')
                self.later.call(self._sync_gait)
            return
        if self.generator is None:
            return     # configure takes it
        gait, cycle = self.supply.ready[name]
        self.source.add(name, gait, cycle)
        if self.pending == name:
            self.pending = None
            self._switch(name, waited=True)

    # -- switching -------------------------------------------------------------------

    def _target(self):
        if self.pending is not None:
            return self.pending
        if self.generator is not None:
            return self.generator.gait
        return self.get_parameter('gait').value

    def _switch(self, name, waited=False):
        """Switch to ``name`` now if its limit cycle is ready, else once it is; returns
        the answer (``walk -> trot``, or that it waits)."""
        gen = self.generator
        before = gen.gait
        self.later.call(self._sync_gait)
        if name == STAND or name in gen.cycles:
            self.pending = None
            self._rewind()
            if self.source.switch(name):
                self.later.info(f'gait {before} -> {name}' + (
                    ' (its limit cycle is ready)' if waited else ''))
                self.later.call(self._publish_gait)
            return f'{before} -> {name}'
        self.pending = name
        self.supply.prioritize(name)
        self._begin()
        text = (f'{before} -> {name}: waiting for its limit cycle '
                f'({self.supply.status(name)}); {before} until then')
        self.later.info(f'gait {text}')
        return text

    def _sync_gait(self):
        """The ``gait`` parameter to the gait switched to (deferred: its parameter event)."""
        target = self._target()
        if self.get_parameter('gait').value != target:
            self.set_parameters([Parameter('gait', Parameter.Type.STRING, target)])

    def _apply_gait(self, name):
        """The ``gait`` parameter was set (remotely, or by ``_sync_gait``)."""
        if self.generator is not None and name != self._target():
            self._switch(name)

    def _gait_service(self, name):
        def callback(request, response):
            if not self.active:
                response.success = False
                response.message = f'{self.get_name()} is not active'
            elif name == self._target():
                response.success = True
                response.message = f'already {name}'
            elif name in self.unavailable:
                response.success = False
                response.message = f'gait {name!r} cannot run: {self.unavailable[name]}'
            else:
                response.success = True
                response.message = self._switch(name)
            return response
        return callback
