"""The gait side of ``cpg_node``'s interface: ``~/gait``, the ``~/set_gait/<gait>``
services and the ``gait`` parameter kept equal to the gait controller's target
(``scheduling.gait_control``, which owns the state; this is its ROS adapter); with a robot,
``gait:=auto`` (``body.auto_gait``, stepped with the last commanded forward speed from a
timer on the node's clock: with ``use_sim_time`` simulated time, so that the chooser's hold
of a whole stride is a simulated stride however fast the simulation runs)."""

from rclpy.parameter import Parameter
from std_msgs.msg import String
from std_srvs.srv import Trigger

from cpg_ros.body.auto_gait import AUTO
from cpg_ros.ros.qos import LATCHED

# how often gait:=auto looks at the commanded speed and cell 1's phase (a switch due at a
# phase starts within 0.04 of a stride of it at 2 strides/s)
AUTO_S = 0.02


class GaitInterface:
    """For ``node`` (a cpg_node) and its ``gaits`` (a ``GaitController``): one service per
    name of ``names``; ``later``: the node's ``Deferred``; ``auto``: the node's
    ``AutoGait`` (then also ``~/set_gait/auto``), or None."""

    def __init__(self, node, gaits, names, later, auto=None):
        self.node, self.gaits, self.later, self.auto = node, gaits, later, auto
        self.pub = node.create_publisher(String, '~/gait', LATCHED)
        self.services = [node.create_service(Trigger, f'~/set_gait/{name}',
                                             self.service(name)) for name in names]
        self.commanded = 0.0          # the forward speed of the last cmd_vel, m/s
        self.timer = None
        if auto is not None:
            auto.request, auto.set_frequency = self._auto_request, self._auto_frequency
            auto.set_step_gain = self._auto_step_gain
            self.services.append(node.create_service(Trigger, f'~/set_gait/{AUTO}',
                                                     self.auto_service))
            self.timer = node.create_timer(AUTO_S, self._auto_step)   # the node's clock

    def set(self, value):
        """The ``gait`` parameter was set to ``value`` (accepted)."""
        auto = self.auto
        if value == AUTO:
            if not auto.on:
                auto.enable(self.gaits.target)
                self.later.call(self.changed)
            return
        if auto is not None and auto.on:
            auto.disable()
            self.later.call(self.changed)
        if self.gaits.source is None:
            self.gaits.asked = value
        elif value != self.gaits.target:
            self.gaits.request(value)

    def _auto_step(self):
        if self.node.active and self.auto.on:
            ahead = self.node.lookahead
            self.auto.step(self.commanded, AUTO_S, self.node.stride_frequency(),
                           None if ahead is None else ahead.theta)

    def _auto_request(self, gait):
        if self.gaits.source is None:
            self.gaits.asked = gait
        elif gait != self.gaits.target:
            self.gaits.request(gait)

    def _auto_frequency(self, hz, step):
        """The cost table's stride frequency for the gait and speed, if it differs from
        the one in use by more than ``step`` (relative)."""
        now = self.node.stride_frequency()
        if abs(hz - now) > step * now:
            self.node.set_parameters([Parameter('stride_frequency_hz', Parameter.Type.DOUBLE,
                                                float(hz))])

    def _auto_step_gain(self, gain, step):
        """The cost table's step gain for the gait and speed, if it differs from the one
        in use by more than ``step`` (relative)."""
        now = getattr(self.node.source, 'step_gain', None)
        if now is not None and abs(gain - now) > step * now:
            self.node.set_step_gain(gain)

    def changed(self):
        """(Deferred) the target may have changed: the ``gait`` parameter follows it (its
        event), then ``~/gait`` (one more item for after a tick)."""
        target = AUTO if self.auto is not None and self.auto.on else self.gaits.target
        if self.node.get_parameter('gait').value != target:
            self.node.set_parameters([Parameter('gait', Parameter.Type.STRING, target)])
        self.later.call(self.publish)

    def publish(self):
        gait = self.gaits.running or self.gaits.target
        self.pub.publish(String(data=f'{AUTO}: {gait}' if self.auto is not None and
                                self.auto.on else gait))

    def auto_service(self, request, response):
        if not self.node.active:
            response.success = False
            response.message = f'{self.node.get_name()} is not active'
            return response
        if self.auto.on:
            response.success, response.message = True, f'already {AUTO}: {self.auto.gait}'
            return response
        before = self.gaits.target
        self.node.set_parameters([Parameter('gait', Parameter.Type.STRING, AUTO)])
        response.success = True
        response.message = f'{before} -> {AUTO}: {self.auto.gait}'
        return response

    def service(self, name):
        def callback(request, response):
            if not self.node.active:
                response.success = False
                response.message = f'{self.node.get_name()} is not active'
                return response
            why = self.gaits.refusal(name) if name != self.gaits.target else ''
            response.success = not why
            response.message = why or self.gaits.request(name)
            return response
        return callback
