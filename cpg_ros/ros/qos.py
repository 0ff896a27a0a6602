"""The QoS profiles of the package's topics, in one place."""

import copy

from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy, qos_profile_sensor_data

# latched: a late subscriber gets the last message (~/gait of both nodes)
LATCHED = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)


def sensor_data(depth=5):
    """rclpy's ``qos_profile_sensor_data`` (best effort, volatile: it receives from reliable
    and best-effort publishers alike) keeping the last ``depth`` messages."""
    qos = copy.copy(qos_profile_sensor_data)
    qos.depth = depth
    return qos
