"""The gait side of ``cpg_node``'s interface: ``~/gait``, the ``~/set_gait/<gait>``
services and the ``gait`` parameter kept equal to the gait controller's target
(``scheduling.gait_control``, which owns the state; this is its ROS adapter)."""

from rclpy.parameter import Parameter
from std_msgs.msg import String
from std_srvs.srv import Trigger

from cpg_ros.ros.qos import LATCHED


class GaitInterface:
    """For ``node`` (a cpg_node) and its ``gaits`` (a ``GaitController``): one service per
    name of ``names``; ``later``: the node's ``Deferred``."""

    def __init__(self, node, gaits, names, later):
        self.node, self.gaits, self.later = node, gaits, later
        self.pub = node.create_publisher(String, '~/gait', LATCHED)
        self.services = [node.create_service(Trigger, f'~/set_gait/{name}',
                                             self.service(name)) for name in names]

    def changed(self):
        """(Deferred) the target may have changed: the ``gait`` parameter follows it (its
        event), then ``~/gait`` (one more item for after a tick)."""
        target = self.gaits.target
        if self.node.get_parameter('gait').value != target:
            self.node.set_parameters([Parameter('gait', Parameter.Type.STRING, target)])
        self.later.call(self.publish)

    def publish(self):
        self.pub.publish(String(data=self.gaits.running or self.gaits.target))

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
