"""cpg_node as a process: the console script, signals, bad files, and a real colcon build
found through the ament index the way `ros2 run cpg_ros cpg_node` finds it."""

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from rosharness import Harness, JointState

REPO = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent


pytestmark = pytest.mark.usefixtures('ros')  # conftest: rclpy for this module


def start(cmd, env=None, **kw):
    return subprocess.Popen([str(c) for c in cmd], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=env or os.environ.copy(),
                            **kw)


def receive(topic, seconds=20.0, count=50):
    h = Harness()
    try:
        msgs = h.collect(JointState, topic)
        h.spin_until(lambda: len(msgs) >= count, seconds)
        return msgs
    finally:
        h.close()


def stop(proc, sig=signal.SIGINT, timeout=10.0):
    proc.send_signal(sig)
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, err = proc.communicate()
        pytest.fail(f'no exit {timeout} s after {sig!r}: {err[-2000:]}')
    return proc.returncode, out, err


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM])
def test_console_script_publishes_and_stops_on_signal(sig):
    name = f'cpg_proc_{sig}'
    proc = start([BIN / 'cpg_node', '--ros-args', '-r', f'__node:={name}'])
    try:
        msgs = receive(f'/{name}/joint_setpoints')
        assert len(msgs) >= 50, proc.stderr.read() if proc.poll() is not None else ''
        assert list(msgs[0].name)[0] == 'left_hind_hip'
    finally:
        code, _, err = stop(proc, sig)
    assert code == 0, err                 # a clean stop, on SIGINT and SIGTERM alike
    assert 'Traceback' not in err


def test_remapping_and_namespace():
    """In a namespace the node's names resolve under it (its private ones under the
    namespace and its name), and a relative remap lands in the namespace too."""
    proc = start([BIN / 'cpg_node', '--ros-args', '-r', '__ns:=/robot', '-r',
                  '__node:=cpg_ns', '-r', '~/legs/left_fore:=left_fore_setpoints'])
    try:
        msgs = receive('/robot/cpg_ns/joint_setpoints')
        assert len(msgs) >= 50
        remapped = receive('/robot/left_fore_setpoints')
        assert len(remapped) >= 50
        assert list(remapped[0].name) == ['left_fore_hip', 'left_fore_knee']
        assert receive('/cpg_ns/joint_setpoints', seconds=1.0, count=1) == []
    finally:
        stop(proc)


@pytest.mark.parametrize('args,words', [
    (['-p', 'gaits_file:={bad}'], "bad.yaml: legs 4: gait 'trot': field 'alpha'"),
    (['-p', 'legs:=7'], 'legs'),
    (['-p', 'gait:=gallop'], 'gallop'),
    (['-p', 'leg_names:=[a,b]'], 'leg_names'),
])
def test_bad_configuration_stops_with_one_line(tmp_path, args, words):
    bad = tmp_path / 'bad.yaml'
    bad.write_text('legs: {4: {trot: {pattern: trot, c: 0.44, alpha: fast, beta: 0, '
                   'gamma: 0, delta: 0}}}\n')
    args = [a.replace('{bad}', str(bad)) for a in args]
    proc = subprocess.run([str(BIN / 'cpg_node'), '--ros-args'] + args, capture_output=True,
                          text=True, timeout=60)
    assert proc.returncode == 2                 # executor.CONFIG_EXIT, as cpg_monitor
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert 'Traceback' not in proc.stderr
    assert any(words in ln for ln in lines), proc.stderr
    assert len([ln for ln in lines if 'error' in ln.lower()]) == 1, proc.stderr


def test_params_file_has_every_parameter_and_its_default():
    """config/cpg_node.params.yaml lists exactly the node's parameters, each at the default
    the node declares (4 legs)."""
    import yaml
    from rclpy.parameter import Parameter  # noqa: F401 - rclpy is initialised (fixture)
    from cpg_ros.ros.cpg_node import CpgNode
    data = yaml.safe_load((REPO / 'config' / 'cpg_node.params.yaml').read_text())
    values = data['/**']['ros__parameters']
    node = CpgNode(node_name='cpg_params_probe', parameter_overrides=[
        Parameter('autostart', value=False)])
    try:
        names = [spec.name for spec in node.specs] + ['use_sim_time']   # and rclpy's own
        declared = {p: node.get_parameter(p).value for p in names}
    finally:
        node.destroy_node()
    declared['autostart'] = True            # overridden above only to keep the probe idle
    assert set(values) == set(declared)
    for name, value in declared.items():
        assert values[name] == (list(value) if isinstance(value, (list, tuple)) else value), \
            name


def test_params_file_is_accepted_and_its_values_used(tmp_path):
    """--params-file with the shipped file runs the node; a copy with other values is
    what the node then runs with (its stamps step by the file's rate)."""
    import yaml
    text = (REPO / 'config' / 'cpg_node.params.yaml').read_text()
    data = yaml.safe_load(text)
    data['/**']['ros__parameters'].update(rate_hz=100.0, gait='trot')
    mine = tmp_path / 'mine.yaml'
    mine.write_text(yaml.safe_dump(data))
    for path, step in ((REPO / 'config' / 'cpg_node.params.yaml', 0.005), (mine, 0.01)):
        name = 'cpg_params_' + path.stem.replace('.', '_')
        proc = start([BIN / 'cpg_node', '--ros-args', '--params-file', path, '-r',
                      f'__node:={name}'])
        try:
            msgs = receive(f'/{name}/joint_setpoints')
            assert len(msgs) >= 50, proc.stderr.read() if proc.poll() is not None else ''
            t = [m.header.stamp.sec + 1e-9 * m.header.stamp.nanosec for m in msgs]
            steps = [b - a for a, b in zip(t, t[1:])]
            assert min(steps) == pytest.approx(step, abs=1e-4)
        finally:
            code, _, err = stop(proc)
        assert code == 0, err


@pytest.mark.skipif(shutil.which('colcon', path=str(BIN)) is None, reason='no colcon')
def test_colcon_build_and_run_through_the_ament_index(tmp_path, monkeypatch):
    src = tmp_path / 'src' / 'cpg_ros'
    files = subprocess.run(['git', 'ls-files', '-co', '--exclude-standard'], cwd=REPO,
                           capture_output=True, text=True, check=True).stdout.split()
    for f in files:
        if (REPO / f).is_file():
            (src / f).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(REPO / f, src / f)
    build = subprocess.run([str(BIN / 'colcon'), 'build', '--base-paths', 'src'],
                           cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert build.returncode == 0, build.stdout[-3000:] + build.stderr[-3000:]
    prefix = tmp_path / 'install' / 'cpg_ros'
    monkeypatch.setenv('AMENT_PREFIX_PATH', str(prefix))
    from ament_index_python.packages import get_package_prefix, get_package_share_directory
    # what `ros2 run cpg_ros cpg_node` does: <package prefix>/lib/<package>/<executable>
    exe = Path(get_package_prefix('cpg_ros')) / 'lib' / 'cpg_ros' / 'cpg_node'
    assert exe.is_file() and os.access(exe, os.X_OK)
    share = Path(get_package_share_directory('cpg_ros'))
    assert (share / 'config' / 'gaits.yaml').is_file() and (share / 'package.xml').is_file()
    assert (share / 'config' / 'foxglove' / 'cpg.json').is_file()   # the Foxglove layout
    site = next(prefix.glob('lib/python3*/site-packages'))
    env = os.environ.copy()
    env['AMENT_PREFIX_PATH'] = str(prefix)
    env['PYTHONPATH'] = str(site) + os.pathsep + env.get('PYTHONPATH', '')
    # run from outside the source tree so that the installed package is the one imported
    proc = start([exe, '--ros-args', '-r', '__node:=cpg_colcon'], env=env, cwd=tmp_path)
    try:
        msgs = receive('/cpg_colcon/joint_setpoints')
        assert len(msgs) >= 50
    finally:
        stop(proc)
    probe = subprocess.run(
        [sys.executable, '-c', 'import cpg_ros.model.gaits as g; print(g.__file__); '
         'print(g.default_path())'], env=env, cwd=tmp_path, capture_output=True, text=True)
    out = probe.stdout.split()
    assert out[0].startswith(str(prefix)) and out[1].startswith(str(prefix)), probe.stdout


def test_sim_time_follows_clock_and_survives_a_jump_back():
    from rosgraph_msgs.msg import Clock
    from builtin_interfaces.msg import Time
    proc = start([BIN / 'cpg_node', '--ros-args', '-r', '__node:=cpg_sim', '-p',
                  'use_sim_time:=true'])
    h = Harness()
    try:
        pub = h.probe.create_publisher(Clock, '/clock', 10)
        msgs = h.collect(JointState, '/cpg_sim/joint_setpoints', 100)
        t = [100.0]

        def tick_clock(step):
            t[0] += step
            pub.publish(Clock(clock=Time(sec=int(t[0]), nanosec=int((t[0] % 1) * 1e9))))

        end = time.monotonic() + 30
        while len(msgs) < 50 and time.monotonic() < end:
            tick_clock(0.005)
            h.spin_for(0.005)
        assert len(msgs) >= 50
        stamp = msgs[-1].header.stamp
        assert abs(stamp.sec + stamp.nanosec * 1e-9 - t[0]) < 0.5  # stamped in sim time
        t[0] = 10.0                     # the clock jumps back
        n = len(msgs)
        end = time.monotonic() + 10
        while len(msgs) < n + 50 and time.monotonic() < end:
            tick_clock(0.005)
            h.spin_for(0.005)
        assert len(msgs) >= n + 50     # no stall after the jump
        late = msgs[-1].header.stamp
        assert late.sec < 20
    finally:
        h.close()
        stop(proc)


def test_a_design_that_cannot_finish_in_time_stops_with_the_command_to_run(tmp_path):
    """14 legs (no stored gaits) with design_timeout 0 and an empty cache: one line naming
    the cpg design command, exit status 2."""
    env = {**os.environ, 'CPG_ROS_CACHE_DIR': str(tmp_path / 'cache')}
    proc = subprocess.run([str(BIN / 'cpg_node'), '--ros-args', '-p', 'legs:=14', '-p',
                           'design_timeout:=0.0'], capture_output=True, text=True, timeout=120,
                          env=env)
    assert proc.returncode == 2, proc.stderr
    assert 'Traceback' not in proc.stderr
    errors = [ln for ln in proc.stderr.splitlines() if ln.startswith('cpg_node: error:')]
    assert len(errors) == 1, proc.stderr
    assert 'cpg design --legs 14 --gait wave_1 --seed 0 --write' in errors[0]
    assert 'design_timeout=0' in errors[0]


def test_limit_cycles_are_kept_across_runs(tmp_path):
    """The first run computes the nine quadruped cycles (Table 5's six and the three Table 4
    gaits of config/gaits.yaml) and leaves them in the cache; the next run has every one
    of them at configure (its log line says so)."""
    env = {**os.environ, 'CPG_ROS_CACHE_DIR': str(tmp_path / 'cache')}
    logs = []
    for run in range(2):
        name = f'cpg_cache_run_{run}'
        proc = start([BIN / 'cpg_node', '--ros-args', '-r', f'__node:={name}'], env=env)
        try:
            msgs = receive(f'/{name}/joint_setpoints')
            assert len(msgs) >= 50
            end = time.monotonic() + 120      # the cycles computed behind the first
            while len(list((tmp_path / 'cache').glob('*.npz'))) < 9 and \
                    time.monotonic() < end:
                time.sleep(0.1)
        finally:
            code, _, err = stop(proc)
        assert code == 0, err
        logs.append([ln for ln in err.splitlines() if 'active:' in ln][0])
    assert len(list((tmp_path / 'cache').glob('*.npz'))) == 9
    assert logs[0].endswith('limit cycles ready: walk')
    assert logs[1].endswith('limit cycles ready: walk, pronk, pace, bound, trot, jump, '
                            'transverse_gallop, rotary_gallop, canter')
