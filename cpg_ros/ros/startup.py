"""``cpg_node``'s start-up: the one-shot autostart and the poll of the limit cycles that
arrive from the background (``scheduling.gait_control.GaitController.poll``) while some are
still missing.

With ``autostart`` a zero-period timer fires once the executor spins: the limit cycles'
computation begins, and once the gait to start with has its cycle (or the design timeout
is over) the node configures and activates itself; construction does not block and the
transitions can be observed. A refusal at configure ends the node (``ConfigError``: one
line, exit status 2, from ``run_node``).
"""

from rclpy.lifecycle import TransitionCallbackReturn

from cpg_ros.ros.parameters import ConfigError

POLL_S = 0.05     # how often arrived limit cycles are taken over while some are missing


class Startup:
    """For ``node`` (a ``CpgNode``: its ``gaits``, ``steady_clock`` and ``refusal``)."""

    def __init__(self, node, autostart):
        self.node = node
        self.poll_timer = None
        self.timer, self.starting = None, False
        if autostart:
            self.timer = node.create_timer(0.0, self.start, clock=node.steady_clock)

    def start(self):
        """The one-shot autostart (the EventsExecutor may still deliver an event of the
        timer after it is cancelled)."""
        if self.timer is None:
            return
        self.timer.cancel()
        self.node.destroy_timer(self.timer)
        self.timer = None
        self.starting = True
        self.begin()
        self.poll()

    def begin(self):
        """The limit cycles' computation begins (once), polled while some are missing."""
        if self.node.gaits.begin() and self.poll_timer is None:
            self.poll_timer = self.node.create_timer(POLL_S, self.poll,
                                                     clock=self.node.steady_clock)

    def poll(self):
        node = self.node
        missing = node.gaits.poll()
        if self.starting and node.gaits.startable():
            self.starting = False
            if node.trigger_configure() == TransitionCallbackReturn.SUCCESS:
                node.trigger_activate()
            elif node.refusal:
                raise ConfigError(node.refusal)    # run_node: one line, exit status 2
        if not missing and self.poll_timer is not None:
            node.destroy_timer(self.poll_timer)
            self.poll_timer = None
