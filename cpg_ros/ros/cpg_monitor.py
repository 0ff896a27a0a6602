"""``cpg_monitor``: relative leg phases, stride frequency and the gait's name, from any
``sensor_msgs/JointState`` stream (by default the setpoints of ``cpg_node``).

The rhythm joint of each leg is the joint whose name ends in ``joint_suffix``; legs are
taken in the order of the first accepted message. Samples are timed by their header stamps.
The node wires ROS to ``cpg_ros.analysis.gait_monitor.GaitMonitor`` (input checking,
estimate, naming; the same code ``cpg analyze-bag`` runs over a bag). The message callback
only validates and stores (O(joints)); the estimate runs on a timer.
"""

import math
import sys
import time
from collections import Counter

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rcl_interfaces.msg import SetParametersResult
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.validate_topic_name import validate_topic_name
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64, Float64MultiArray, MultiArrayDimension, String

from cpg_ros.analysis.gait_monitor import GaitMonitor
from cpg_ros.analysis.gait_recognition import UNKNOWN, waveform_difference
from cpg_ros.analysis.joint_stream import HANDLED, REASONS
from cpg_ros.model import gaits as gait_mod
from cpg_ros.ros.executor import run_node
from cpg_ros.ros.parameters import ConfigError, Spec, declare, refusal
from cpg_ros.ros.qos import LATCHED, sensor_data

NODE_NAME = 'cpg_monitor'


def _topic_check(value):
    if not value:
        return f'parameter input_topic={value!r} must be a topic name'
    try:
        validate_topic_name(value)
    except Exception as exc:  # noqa: BLE001 - rclpy's InvalidTopicNameException
        first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        return f'parameter input_topic={value!r} is not a valid topic name: {first}'
    return ''


def _suffix_check(value):
    return '' if value else f'parameter joint_suffix={value!r} must be a non-empty string'


PARAMS = [
    Spec('input_topic', 'cpg_node/joint_setpoints', 'sensor_msgs/JointState topic to monitor '
         '(relative: under the node\'s namespace)', read_only=True, check=_topic_check),
    Spec('joint_suffix', '_hip', 'the joint of each leg that carries the rhythm: legs are the '
         'joints whose names end in it, in message order', read_only=True, check=_suffix_check),
    Spec('window_strides', 3.0, 'strides of history an estimate uses (phases use the whole '
         'strides of it)', 1.0, 20.0),
    Spec('publish_rate_hz', 10.0, 'rate of ~/phases and ~/frequency, Hz', 0.1, 100.0),
    Spec('stand_amplitude', 0.01, 'below this peak-to-peak swing (rad) on every leg the gait '
         'is stand', 0.0, 10.0),
    Spec('tolerance', 0.05, 'largest circular distance (cycles) of any leg phase from a '
         'pattern for the gait to take its name', 0.001, 0.25),
    Spec('gaits_file', '', 'gait library for the names of stored gaits (empty: the package '
         'config/gaits.yaml)', read_only=True),
]


def stamp_seconds(stamp):
    return float(stamp.sec) + 1e-9 * float(stamp.nanosec)


class CpgMonitor(Node):
    """Subscribes ``input_topic``; publishes ``~/phases``, ``~/frequency``, ``~/gait`` and
    ``/diagnostics``. The input checking is ``JointStream``'s; the node wires it to ROS."""

    def __init__(self, node_name=NODE_NAME, **kwargs):
        super().__init__(node_name, **kwargs)
        values = declare(self, PARAMS)
        self.input_topic = values['input_topic']
        self.suffix = values['joint_suffix']
        self.window_strides = float(values['window_strides'])
        self.publish_rate = float(values['publish_rate_hz'])
        self.stand_amplitude = float(values['stand_amplitude'])
        self.tolerance = float(values['tolerance'])
        try:
            self.library = gait_mod.load_library(values['gaits_file'] or None)
        except gait_mod.GaitFileError as exc:
            raise ConfigError(f'parameter gaits_file={values["gaits_file"]!r}: '
                              f'{exc.args[0]}') from None
        self.add_on_set_parameters_callback(self._on_set)
        self.add_post_set_parameters_callback(self._after_set)

        self.wall = time.monotonic    # arrival times and staleness (tests may replace it)
        self._warned = {}
        self._last_diag = (Counter(), 0, None)   # counts, received, wall time
        self.core = GaitMonitor(self.suffix, self.window_strides, self.tolerance,
                                self.stand_amplitude, self.library, warn=self._warn,
                                on_layout=self._on_layout)

        self.pub_phases = self.create_publisher(Float64MultiArray, '~/phases', 10)
        self.pub_freq = self.create_publisher(Float64, '~/frequency', 10)
        self.pub_gait = self.create_publisher(String, '~/gait', LATCHED)
        self.pub_diag = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        # a 1 kHz stream: up to 100 messages wait for the callback
        self.sub = self.create_subscription(JointState, self.input_topic, self.on_joint_state,
                                            sensor_data(depth=100))
        self._steady = Clock(clock_type=ClockType.STEADY_TIME)
        self.timer = self.create_timer(1.0 / self.publish_rate, self.on_timer)
        self.diag_timer = self.create_timer(1.0, self.on_diagnostics, clock=self._steady)
        self.get_logger().info(
            f'monitoring {self.sub.topic_name} (rhythm joints *{self.suffix}), window '
            f'{self.window_strides:g} strides, tolerance {self.tolerance:g} cycle')

    # ---------------------------------------------------------------- parameters
    def _on_set(self, params):
        reason = refusal(PARAMS, params)
        return SetParametersResult(successful=not reason, reason=reason)

    def _after_set(self, params):
        for p in params:
            if p.name == 'window_strides':
                self.window_strides = float(p.value)
            elif p.name == 'stand_amplitude':
                self.stand_amplitude = float(p.value)
            elif p.name == 'tolerance':
                self.tolerance = float(p.value)
            elif p.name == 'publish_rate_hz':
                self.publish_rate = float(p.value)
                self.timer.cancel()
                self.destroy_timer(self.timer)
                self.timer = self.create_timer(1.0 / self.publish_rate, self.on_timer)
        self.core.configure(self.window_strides, self.tolerance, self.stand_amplitude)

    # ---------------------------------------------------------------- input
    def _warn(self, key, text):
        """Log a warning at most every 5 s per ``key``; ``text`` is a string or a function
        making it (formatted only when logged)."""
        now = time.monotonic()
        if now - self._warned.get(key, -math.inf) < 5.0:
            return
        self._warned[key] = now
        text = text() if callable(text) else text
        self.get_logger().warning(f'{self.input_topic}: {text}')

    def _on_layout(self, legs):
        self.get_logger().info(f'{len(legs)} legs: {", ".join(legs)}')

    def on_joint_state(self, msg):
        """Validate and store one sample (``JointStream.add``). Never raises on content."""
        self.core.add(msg.name, msg.position, len(msg.velocity), len(msg.effort),
                      stamp_seconds(msg.header.stamp), self.wall())

    @property
    def stream(self):
        return self.core.stream

    @property
    def legs(self):
        return self.core.legs

    @property
    def recognizer(self):
        return self.core.recognizer

    @property
    def gait(self):
        return self.core.gait

    @property
    def last_estimate(self):
        return self.core.last_estimate

    @property
    def last_recognition(self):
        return self.core.last_recognition

    @property
    def tracker(self):
        return self.stream.tracker

    @property
    def counts(self):
        return self.stream.counts

    # ---------------------------------------------------------------- estimate
    def on_timer(self):
        """One tick of ``GaitMonitor.step`` on the arrival clock; publish what it says."""
        tick = self.core.step(self.wall())
        if tick is None:
            return
        if tick.published:
            est = tick.estimate
            legs = len(self.legs)
            msg = Float64MultiArray()
            msg.layout.dim = [MultiArrayDimension(label='legs', size=legs, stride=legs)]
            msg.data = [float(v) for v in est.phases]
            self.pub_phases.publish(msg)
            self.pub_freq.publish(Float64(data=float(est.frequency)))
        if tick.changed:
            self.pub_gait.publish(String(data=tick.gait))

    # ---------------------------------------------------------------- diagnostics
    def diagnostics(self):
        """The two DiagnosticStatus entries (estimate and input)."""
        return [gait_status(self), input_status(self)]

    def on_diagnostics(self):
        arr = DiagnosticArray()
        arr.header.stamp = self.get_clock().now().to_msg()
        arr.status = self.diagnostics()
        self.pub_diag.publish(arr)


def _key_values(pairs):
    return [KeyValue(key=k, value=v if isinstance(v, str) else f'{v:.6g}') for k, v in pairs]


def gait_status(mon):
    """``cpg_monitor: gait``: the gait, the estimate and the recognition behind it."""
    kv = [('gait', mon.gait or '')]
    est, rec = mon.last_estimate, mon.last_recognition
    if est is not None:
        kv.append(('estimate', 'ok' if est.ok else est.reason))
    if rec is not None:
        kv += [('kind', rec.kind), ('nearest pattern', rec.nearest),
               ('nearest distance (cycles)', rec.nearest_distance),
               ('tolerance (cycles)', mon.tolerance)]
        if rec.library_gaits:
            kv.append(('library gaits', ', '.join(rec.library_gaits)))
        if rec.kind == 'secondary' and est is not None and est.ok:
            wf = est.waveform
            b = rec.waveform.index('B')
            diff, ratio = waveform_difference(wf['t'], wf['x'], wf['period'], wf['t_end'], 0,
                                              b, est.phases[b])
            kv += [('secondary phi (cycles)', rec.phi),
                   ('waveforms (A/B per leg)', ' '.join(rec.waveform)),
                   ('waveform difference (relative RMS)', diff),
                   ('waveform amplitude ratio B/A', ratio)]
    if est is not None and est.ok:
        kv += [('frequency (Hz)', est.frequency), ('strides used', float(est.strides)),
               ('largest stride-to-stride spread (cycles)', float(np.max(est.spread)))]
    for i, leg in enumerate(mon.legs or []):
        if est is None:
            continue
        if est.ok:
            kv.append((f'{leg} phase (cycles)', float(est.phases[i])))
        kv += [(f'{leg} frequency (Hz)', float(est.leg_frequencies[i])),
               (f'{leg} swing (rad)', float(est.swings[i]))]
    st = DiagnosticStatus(name=f'{mon.get_name()}: gait', hardware_id=mon.input_topic,
                          level=DiagnosticStatus.OK, values=_key_values(kv))
    if mon.tracker is None:
        st.message = 'waiting for input'
    elif rec is not None and rec.name == UNKNOWN:
        st.message = f'unknown: nearest {rec.nearest} at {rec.nearest_distance:.3f} cycle'
    elif rec is not None and rec.kind in ('primary', 'secondary'):
        st.message = f'{rec.name} (distance {rec.distance:.4f} cycle)'
    else:
        st.message = mon.gait or (est.reason if est is not None else 'waiting')
    return st


def input_status(mon):
    """``cpg_monitor: input``: what came in, what was dropped or handled, and why."""
    stream = mon.stream
    now = time.monotonic()
    counts, received, then = mon._last_diag
    mon._last_diag = (Counter(stream.counts), stream.received, now)
    dt = now - then if then is not None else 1.0
    kv = [('input topic', mon.sub.topic_name), ('legs', ', '.join(stream.legs or [])),
          ('input rate (Hz)', (stream.received - received) / max(dt, 1e-9))]
    if stream.tracker is not None and len(stream.tracker) >= 2:
        t, _ = stream.tracker.data()
        kv.append(('sample rate by stamps (Hz)', (t.size - 1) / max(t[-1] - t[0], 1e-9)))
    dropped = sum(v for k, v in stream.counts.items() if k not in HANDLED)
    kv += [('messages received', float(stream.received)),
           ('messages accepted', float(stream.accepted)), ('messages dropped', float(dropped))]
    kv += [(('handled ' if r in HANDLED else 'dropped ') + r, float(stream.counts[r]))
           for r in REASONS]
    kv.append(('layout resets', float(stream.resets)))
    st = DiagnosticStatus(name=f'{mon.get_name()}: input', hardware_id=mon.input_topic,
                          values=_key_values(kv))
    recent = stream.counts - counts
    if recent:
        st.level = DiagnosticStatus.WARN
        st.message = 'in the last second: ' + ', '.join(
            f'{v} {k}' for k, v in sorted(recent.items()))
    elif stream.tracker is not None and stream.stale(mon.wall()):
        st.level, st.message = DiagnosticStatus.WARN, 'no input'
    elif stream.tracker is None:
        st.level = DiagnosticStatus.WARN if stream.received else DiagnosticStatus.OK
        st.message = 'waiting for input'
    else:
        st.level, st.message = DiagnosticStatus.OK, 'ok'
    return st


def main(args=None):
    return run_node(CpgMonitor, 'cpg_monitor', args)


if __name__ == '__main__':
    sys.exit(main())
