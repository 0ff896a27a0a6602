"""The gait side of ``cpg_node``'s interface: ``~/gait``, the ``~/set_gait/<gait>``
services and the ``gait`` parameter kept equal to the gait controller's target
(``scheduling.gait_control``, which owns the state; this is its ROS adapter)."""

from rclpy.parameter import Parameter
from std_msgs.msg import String
from std_srvs.srv import Trigger

from cpg_ros.ros.qos import LATCHED
from cpg_ros.body.auto_gait import AUTO


class GaitInterface:
    """For ``node`` (a cpg_node) and its ``gaits`` (a ``GaitController``): one service per
    name of ``names``; ``later``: the node's ``Deferred``; ``auto``: the node's
    ``AutoGait`` (then also ``~/set_gait/auto``), or None."""

    def __init__(self, node, gaits, names, later, auto=None):
        self.node, self.gaits, self.later, self.auto = node, gaits, later, auto
        self.pub = node.create_publisher(String, '~/gait', LATCHED)
        self.services = [node.create_service(Trigger, f'~/set_gait/{name}',
                                             self.service(name)) for name in names]
        if auto is not None:
            self.services.append(node.create_service(Trigger, f'~/set_gait/{AUTO}',
                                                     self.auto_service))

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
