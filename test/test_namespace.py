"""Both nodes under one namespace, beside another cpg_node in the root namespace: every
name is relative, so the monitor hears its own robot, and ``cpg set-gait`` resolves
``--node`` under ``--ns`` or ``ROS_NAMESPACE``."""

import threading

import pytest
import rclpy
from rclpy.parameter import Parameter

from cpg_ros import cli
from cpg_ros.ros.cli_ros import resolve
from cpg_ros.ros.cpg_monitor import CpgMonitor
from cpg_ros.ros.cpg_node import CpgNode
from rosharness import spinning


def test_resolve_follows_ros_name_rules(monkeypatch):
    monkeypatch.delenv('ROS_NAMESPACE', raising=False)
    assert resolve('cpg_node') == '/cpg_node'
    assert resolve('cpg_node', 'robot1') == '/robot1/cpg_node'
    assert resolve('/other/cpg_node', 'robot1') == '/other/cpg_node'
    monkeypatch.setenv('ROS_NAMESPACE', '/robot2/')
    assert resolve('cpg_node') == '/robot2/cpg_node'
    assert resolve('cpg_node', '') == '/cpg_node'


@pytest.fixture(scope='module')
def two_robots():
    rclpy.init()
    fast = [Parameter('stride_frequency_hz', value=5.0)]
    mine = CpgNode(namespace='/robot1', parameter_overrides=fast)   # walk, the default
    mon = CpgMonitor(namespace='/robot1')
    other = CpgNode(parameter_overrides=fast + [Parameter('gait', value='trot')])
    try:
        with spinning(mine, mon, other):
            yield mine, mon, other
    finally:
        rclpy.try_shutdown()


def wait_for(cond, timeout=30.0):
    done = threading.Event()
    for _ in range(int(timeout / 0.05)):
        if cond():
            return True
        done.wait(0.05)
    return cond()


def test_monitor_hears_its_own_robot(two_robots, monkeypatch, capsys):
    mine, mon, other = two_robots
    assert mon.sub.topic_name == '/robot1/cpg_node/joint_setpoints'
    assert wait_for(lambda: mon.gait == 'walk+'), mon.gait
    monkeypatch.delenv('ROS_NAMESPACE', raising=False)
    assert cli.main(['set-gait', 'pace', '--ns', 'robot1']) == 0
    assert capsys.readouterr().out.strip() == 'walk -> pace'
    assert wait_for(lambda: mon.gait == 'pace'), mon.gait
    monkeypatch.setenv('ROS_NAMESPACE', 'robot1')
    assert cli.main(['set-gait', 'bound']) == 0
    assert capsys.readouterr().out.strip() == 'pace -> bound'
    assert wait_for(lambda: mon.gait == 'bound'), mon.gait
    assert other.get_parameter('gait').value == 'trot'     # the other robot untouched
