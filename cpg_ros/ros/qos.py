"""The QoS profiles of the package's topics, in one place."""

from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

# latched: a late subscriber gets the last message (~/gait of both nodes)
LATCHED = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
