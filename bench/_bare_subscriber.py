"""The floor for a subscriber: ``_bare_subscriber.py TOPIC``, a JointState subscription
whose callback stores the stamp, spun as ``cpg_monitor`` is (``cpg_ros.ros.executor.spin``:
the EventsExecutor in ``spin_once`` steps), with the monitor's QoS."""

import sys

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState

from cpg_ros.ros.executor import spin


def main():
    rclpy.init()
    node = rclpy.create_node('bench_bare_subscriber')
    stamps = []
    qos = QoSProfile(depth=100, reliability=ReliabilityPolicy.BEST_EFFORT,
                     history=HistoryPolicy.KEEP_LAST)  # as cpg_monitor subscribes

    def on_msg(msg):
        stamps.append(msg.header.stamp.sec)
        if len(stamps) > 10000:
            del stamps[:]
    node.create_subscription(JointState, sys.argv[1], on_msg, qos)
    try:
        spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    main()
