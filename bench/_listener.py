"""Listener process of the benchmarks: ``_listener.py TOPIC SECONDS WARMUP TIMEOUT``.

Subscribes ``sensor_msgs/JointState`` on TOPIC; after the first message and WARMUP seconds
prints ``START``, records receive times and header stamps for SECONDS, prints ``STOP`` and
one JSON line: count, rate and |interval - median interval| p50/p99/max of the stamps and
of the receive times (microseconds).
"""

import json
import sys
import time

import numpy as np
import rclpy
from rclpy.experimental import EventsExecutor
from sensor_msgs.msg import JointState


def stats(times):
    times = np.asarray(times, dtype=float)
    d = np.diff(times)
    period = float(np.median(d))
    dev = np.abs(d - period) * 1e6
    return {'rate_hz': float(d.size / (times[-1] - times[0])),
            'period_us': period * 1e6,
            'p50_us': float(np.percentile(dev, 50)), 'p99_us': float(np.percentile(dev, 99)),
            'max_us': float(np.max(dev))}


def main():
    topic, seconds, warmup, timeout = sys.argv[1], *map(float, sys.argv[2:5])
    rclpy.init()
    node = rclpy.create_node('bench_listener')
    recv, stamps = [], []
    state = {'first': None, 'start': None}
    clock = time.monotonic

    def on_msg(msg):
        now = clock()
        if state['start'] is not None:
            s = msg.header.stamp
            recv.append(now)
            stamps.append(s.sec + 1e-9 * s.nanosec)
        elif state['first'] is None:
            state['first'] = now

    node.create_subscription(JointState, topic, on_msg, 10)
    ex = EventsExecutor()
    ex.add_node(node)
    t_begin = clock()
    out = {}
    try:
        while True:
            ex.spin_once(timeout_sec=0.05)
            now = clock()
            if state['first'] is None:
                if now - t_begin > timeout:
                    out = {'error': f'no message on {topic} within {timeout:g} s'}
                    break
                continue
            if state['start'] is None and now - state['first'] >= warmup:
                state['start'] = now
                print('START', flush=True)
            if state['start'] is not None and now - state['start'] >= seconds:
                print('STOP', flush=True)
                break
        if not out:
            if len(recv) < 3:
                out = {'error': f'only {len(recv)} messages on {topic}'}
            else:
                out = {'count': len(recv), 'seconds': recv[-1] - recv[0],
                       'stamp': stats(stamps), 'recv': stats(recv)}
    except KeyboardInterrupt:
        out = {'error': 'interrupted'}
    print(json.dumps(out), flush=True)
    ex.remove_node(node)
    ex.shutdown()
    node.destroy_node()
    rclpy.try_shutdown()


if __name__ == '__main__':
    main()
