"""Recorder process of the benchmarks: ``_recorder.py TOPIC OUT.npy``.

Subscribes ``sensor_msgs/JointState`` on TOPIC (depth 1000, so that a burst is not lost at
the subscriber), prints ``READY`` once subscribed and ``FIRST <monotonic>`` at the first
message, and records (receive time on ``time.monotonic``, header stamp) of every message
until SIGINT; then writes them to OUT.npy as a (messages, 2) array and prints ``DONE``.
``time.monotonic`` is CLOCK_MONOTONIC, the same clock in every process of the machine.
"""

import sys
import time

import numpy as np
import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.experimental import EventsExecutor
from sensor_msgs.msg import JointState


def main():
    topic, out = sys.argv[1], sys.argv[2]
    rclpy.init()
    node = rclpy.create_node('bench_recorder')
    rows = []
    clock = time.monotonic

    def on_msg(msg):
        now = clock()
        if not rows:
            print(f'FIRST {now:.6f}', flush=True)
        s = msg.header.stamp
        rows.append((now, s.sec + 1e-9 * s.nanosec))

    node.create_subscription(JointState, topic, on_msg, 1000)
    ex = EventsExecutor()
    ex.add_node(node)
    print('READY', flush=True)
    try:
        while rclpy.ok():
            ex.spin_once(timeout_sec=0.05)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except Exception:  # noqa: BLE001 - a callback failing on the context SIGINT shut down
        if rclpy.ok():
            raise
    finally:
        np.save(out, np.array(rows, dtype=float).reshape(-1, 2))
        print('DONE', flush=True)
    ex.remove_node(node)
    ex.shutdown()
    node.destroy_node()
    rclpy.try_shutdown()


if __name__ == '__main__':
    main()
