"""How the nodes stop (``cpg_ros.ros.executor``): SIGINT and SIGTERM end the spin between
callbacks, never inside one, so that a node busy in a long callback (cpg_sim steps its
physics in its timer) stops with exit status 0 and nothing logged."""

import signal
import subprocess
import sys
import time

import pytest

# A node whose timer callback runs Python for 1.5 s and says when it starts and ends: a
# signal sent after 'start' arrives inside the callback.
NODE = '''
import sys, time
from rclpy.node import Node
from cpg_ros.ros.executor import run_node


class Busy(Node):
    def __init__(self):
        super().__init__('busy_node')
        self.pub = self.create_publisher(__import__('std_msgs.msg').msg.Empty, 'busy', 1)
        self.timer = self.create_timer(0.01, self.tick)

    def tick(self):
        self.timer.cancel()
        print('start', flush=True)
        t = time.monotonic()
        while time.monotonic() - t < 1.5:
            pass
        self.pub.publish(__import__('std_msgs.msg').msg.Empty())
        print('end', flush=True)


sys.exit(run_node(Busy, 'busy_node'))
'''


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM])
def test_a_signal_inside_a_callback_lets_it_finish_then_stops(sig):
    proc = subprocess.Popen([sys.executable, '-c', NODE], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        assert proc.stdout.readline().strip() == 'start', proc.stderr.read()
        proc.send_signal(sig)
        out, err = proc.communicate(timeout=20)
    finally:
        if proc.poll() is None:
            proc.kill()
    # rclpy's own handlers raise KeyboardInterrupt in the callback: no 'end', and the
    # executor logs "Exception in 'timers' callback"
    assert out.strip() == 'end', err
    assert proc.returncode == 0, err
    assert 'Exception' not in err and 'Traceback' not in err, err


def test_a_second_signal_interrupts_the_callback():
    """A node that will not finish its callback can still be stopped: the second SIGINT
    raises KeyboardInterrupt where it lands, as rclpy's handlers would have."""
    proc = subprocess.Popen([sys.executable, '-c', NODE], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        assert proc.stdout.readline().strip() == 'start', proc.stderr.read()
        proc.send_signal(signal.SIGINT)
        time.sleep(0.3)         # two signals at once are one to Python's handler
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=20)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert out.strip() == '', (out, err)
