"""`cpg set-gait` and `cpg watch` against cpg_node and cpg_monitor running in-process."""

import io
import re
import subprocess
import sys
import time

import pytest
import rclpy
from rclpy.parameter import Parameter

from cpg_ros import cli

from cpg_ros.ros import cli_ros
from cpg_ros.ros import cpg_node
from rosharness import spinning


def test_offline_cli_does_not_import_rclpy():
    code = ('import sys, cpg_ros.cli as c; rc = c.main(["gaits"]); '
            'assert "rclpy" not in sys.modules, "rclpy imported"; sys.exit(rc)')
    res = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                         timeout=120)
    assert res.returncode == 0, res.stderr


@pytest.fixture(scope='module')
def running():
    """cpg_node (5 strides/s) and cpg_monitor spun in a background thread."""
    rclpy.init()
    from cpg_ros.ros.cpg_monitor import CpgMonitor
    node = cpg_node.CpgNode(parameter_overrides=[Parameter('stride_frequency_hz', value=5.0)])
    mon = CpgMonitor()
    try:
        with spinning(node, mon):
            yield node, mon
    finally:
        rclpy.try_shutdown()


def test_watch_then_set_gait(running, capsys):
    node, mon = running
    deadline = time.monotonic() + 30         # the monitor has named the walk (Table 1)
    while mon.gait != 'walk+' and time.monotonic() < deadline:
        time.sleep(0.05)
    out = io.StringIO()
    assert cli_ros.watch(interval=0.5, count=2, out=out) == 0
    lines = out.getvalue().splitlines()
    assert len(lines) == 2
    last = lines[-1]
    # the node's library gait, the monitor's Table 1 pattern and its phases (walk+)
    assert 'node: walk' in last and 'monitor: walk+' in last, lines
    found = re.search(r'phases LH (\S+) RH (\S+) LF (\S+) RF (\S+)$', last)
    assert found, last                       # the monitor's estimate, as it stands
    assert [float(v) for v in found.groups()] == pytest.approx([0, 0.5, 0.25, 0.75],
                                                               abs=0.005)
    assert re.search(r' (4\.99\d|5\.00\d) Hz', last), last      # 5 strides a second

    assert cli.main(['set-gait', 'trot']) == 0
    assert capsys.readouterr().out.strip() == 'walk -> trot'
    deadline = time.monotonic() + 10
    while mon.gait != 'trot' and time.monotonic() < deadline:
        time.sleep(0.05)
    assert mon.gait == 'trot'

    assert cli.main(['set-gait', 'gallop', '--timeout', '2']) == 2
    err = capsys.readouterr().err
    assert err.startswith('cpg: error: /cpg_node has no gait') and 'trot' in err
    assert err.count('\n') == 1


def test_set_gait_without_a_node_is_one_line():
    res = subprocess.run([sys.executable, '-m', 'cpg_ros.cli', 'set-gait', 'trot', '--node',
                          '/nobody', '--timeout', '0.5'], capture_output=True, text=True,
                         timeout=120)
    assert res.returncode == 2
    assert res.stderr.strip() == ('cpg: error: no service /nobody/set_gait/trot within '
                                  '0.5 s: is /nobody running?')
