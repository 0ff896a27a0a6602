"""``cpg_monitor``: relative leg phases, stride frequency and the gait's name, from any
``sensor_msgs/JointState`` stream (by default the setpoints of ``cpg_node``).

The rhythm joint of each leg is the joint whose name ends in ``joint_suffix``; legs are
taken in the order of the first accepted message. Samples are timed by their header stamps.
Estimation: ``cpg_ros.phase_tracking``; naming: ``cpg_ros.gait_recognition``. The message
callback only validates and stores (O(joints)); the estimate runs on a timer.
"""

import math
import sys
import time
from collections import Counter

import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rcl_interfaces.msg import FloatingPointRange, ParameterDescriptor, SetParametersResult
from rclpy.exceptions import InvalidParameterTypeException, InvalidParameterValueException
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.qos import (DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy)
from rclpy.validate_topic_name import validate_topic_name
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64, Float64MultiArray, MultiArrayDimension, String

from cpg_ros.model import gaits as gait_mod
from cpg_ros.ros.executor import spin
from cpg_ros.analysis.gait_recognition import (STAND, UNKNOWN, GaitRecognizer, waveform_difference)
from cpg_ros.analysis.phase_tracking import PhaseTracker

NODE_NAME = 'cpg_monitor'
# reasons a message is skipped (or, for the last three, handled), as counted in diagnostics
REASONS = ('length_mismatch', 'non_finite', 'unusable', 'missing_joints', 'duplicate_names',
           'layout_changed', 'time_backwards', 'duplicate_stamp', 'reordered', 'burst',
           'time_reset')
HANDLED = ('reordered', 'burst', 'time_reset')
BACKWARDS_RESET = 10      # consecutive, increasing, older stamps: the clock was reset
LAYOUT_RESET = 50         # consecutive messages of one new layout: the publisher changed
BURST_RUN = 10            # messages in a row arriving < 1/4 of their stamp spacing apart
MAX_ABS = 1e6             # |position| above this is treated as garbage (rad)
STALE_S = 2.0             # no accepted input for max(this, 2 strides) of wall time: stale
STARTUP_S = 20.0          # longest stride (0.05 Hz) before 'unknown' is said without rhythm


class ConfigError(ValueError):
    """A parameter value the node cannot run with; the message names it."""


def _range(lo, hi):
    return [FloatingPointRange(from_value=float(lo), to_value=float(hi), step=0.0)]


PARAMS = {
    # name: (default, description, floating-point range or None, read-only)
    'input_topic': ('/cpg_node/joint_setpoints',
                    'sensor_msgs/JointState topic to monitor', None, True),
    'joint_suffix': ('_hip', 'the joint of each leg that carries the rhythm: legs are the '
                     'joints whose names end in it, in message order', None, True),
    'window_strides': (3.0, 'strides of history an estimate uses (phases use the whole '
                       'strides of it)', _range(1.0, 20.0), False),
    'publish_rate_hz': (10.0, 'rate of ~/phases and ~/frequency, Hz', _range(0.1, 100.0),
                        False),
    'stand_amplitude': (0.01, 'below this peak-to-peak swing (rad) on every leg the gait is '
                        'stand', _range(0.0, 10.0), False),
    'tolerance': (0.05, 'largest circular distance (cycles) of any leg phase from a pattern '
                  'for the gait to take its name', _range(0.001, 0.25), False),
    'gaits_file': ('', 'gait library for the names of stored gaits (empty: the package '
                   'config/gaits.yaml)', None, True),
}


def stamp_seconds(stamp):
    return float(stamp.sec) + 1e-9 * float(stamp.nanosec)


class CpgMonitor(Node):
    """Subscribes ``input_topic``; publishes ``~/phases``, ``~/frequency``, ``~/gait`` and
    ``/diagnostics``."""

    def __init__(self, **kwargs):
        super().__init__(NODE_NAME, **kwargs)
        for name, (default, desc, rng, ro) in PARAMS.items():
            d = ParameterDescriptor(description=desc, read_only=ro)
            if rng is not None:
                d.floating_point_range = rng
                d.additional_constraints = (f'{rng[0].from_value:g} to '
                                            f'{rng[0].to_value:g}')
            try:
                self.declare_parameter(name, default, d)
            except InvalidParameterTypeException:
                value = self._override(name)
                kind = 'a floating-point number (e.g. 3.0)' if isinstance(default, float) \
                    else 'a string'
                raise ConfigError(f'parameter {name}={value!r} must be {kind}') from None
            except InvalidParameterValueException:
                value = self._override(name)
                raise ConfigError(self._check(name, value)
                                  or f'parameter {name}={value!r} is out of range') from None
        values = {n: self.get_parameter(n).value for n in PARAMS}
        for name, value in values.items():
            err = self._check(name, value)
            if err:
                raise ConfigError(err)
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

        self.counts = Counter()
        self._warned = {}
        self._last_diag_counts = Counter()
        self.received = 0
        self.accepted = 0
        self._reset_layout()

        gait_qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                              durability=DurabilityPolicy.TRANSIENT_LOCAL,
                              history=HistoryPolicy.KEEP_LAST)
        self.pub_phases = self.create_publisher(Float64MultiArray, '~/phases', 10)
        self.pub_freq = self.create_publisher(Float64, '~/frequency', 10)
        self.pub_gait = self.create_publisher(String, '~/gait', gait_qos)
        self.pub_diag = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        # best effort receives from reliable and best-effort publishers alike
        in_qos = QoSProfile(depth=100, reliability=ReliabilityPolicy.BEST_EFFORT,
                            history=HistoryPolicy.KEEP_LAST)
        self.sub = self.create_subscription(JointState, self.input_topic, self.on_joint_state,
                                            in_qos)
        self.timer = self.create_timer(1.0 / self.publish_rate, self.on_timer)
        self.diag_timer = self.create_timer(1.0, self.on_diagnostics)
        self.get_logger().info(
            f'monitoring {self.sub.topic_name} (rhythm joints *{self.suffix}), window '
            f'{self.window_strides:g} strides, tolerance {self.tolerance:g} cycle')

    # ---------------------------------------------------------------- parameters
    def _override(self, name):
        p = self._parameter_overrides.get(name)
        return p.value if p is not None else None

    @staticmethod
    def _check(name, value):
        """An error message naming the value, or ''."""
        if name in ('window_strides', 'publish_rate_hz', 'stand_amplitude', 'tolerance'):
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                return f'parameter {name}={value!r} must be a number'
            if not math.isfinite(value):
                return f'parameter {name}={value!r} must be finite'
            lo, hi = PARAMS[name][2][0].from_value, PARAMS[name][2][0].to_value
            if not lo <= value <= hi:
                return f'parameter {name}={value!r} is outside {lo:g}..{hi:g}'
        elif name == 'joint_suffix':
            if not isinstance(value, str) or not value:
                return f'parameter joint_suffix={value!r} must be a non-empty string'
        elif name == 'input_topic':
            if not isinstance(value, str) or not value:
                return f'parameter input_topic={value!r} must be a topic name'
            try:
                validate_topic_name(value)
            except Exception as exc:  # noqa: BLE001 - rclpy's InvalidTopicNameException
                first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
                return f'parameter input_topic={value!r} is not a valid topic name: {first}'
        elif name == 'gaits_file':
            if not isinstance(value, str):
                return f'parameter gaits_file={value!r} must be a path'
        return ''

    def _on_set(self, params):
        for p in params:
            if p.name in PARAMS:
                err = self._check(p.name, p.value)
                if err:
                    return SetParametersResult(successful=False, reason=err)
        return SetParametersResult(successful=True)

    def _after_set(self, params):
        for p in params:
            if p.name == 'window_strides':
                self.window_strides = float(p.value)
                if self.tracker is not None:
                    self.tracker.window_strides = self.window_strides
            elif p.name == 'stand_amplitude':
                self.stand_amplitude = float(p.value)
            elif p.name == 'tolerance':
                self.tolerance = float(p.value)
                if self.recognizer is not None:
                    self.recognizer.tolerance = self.tolerance
                if self.tracker is not None:
                    self.tracker.consistency = 0.5 * self.tolerance
            elif p.name == 'publish_rate_hz':
                self.publish_rate = float(p.value)
                self.timer.cancel()
                self.destroy_timer(self.timer)
                self.timer = self.create_timer(1.0 / self.publish_rate, self.on_timer)

    # ---------------------------------------------------------------- input
    def _reset_layout(self):
        self.legs = None          # leg names (rhythm joint names minus the suffix)
        self.joint_names = None   # rhythm joint names in leg order
        self.tracker = None
        self.recognizer = None
        self._cache_key = None    # name tuple of the last accepted message
        self._cache_idx = None
        self._candidate = None    # a new layout seen repeatedly
        self._candidate_n = 0
        self._back_n = 0
        self._back_last = None
        self._burst_run = 0
        self._last_arrival = None
        self._last_wall_accept = None
        self.last_estimate = None
        self.last_recognition = None
        self.gait = None
        self._first_sample_wall = None
        self._fresh = True        # no estimate since the start or the last reset
        self.resets = getattr(self, 'resets', 0)

    def _warn(self, key, text):
        """Log a warning at most every 5 s per ``key``; ``text`` is a string or a function
        making it (formatted only when logged: a flood of bad input stays cheap)."""
        now = time.monotonic()
        if now - self._warned.get(key, -math.inf) < 5.0:
            return
        self._warned[key] = now
        self.get_logger().warning(text() if callable(text) else text)

    def _skip(self, reason, detail):
        self.counts[reason] += 1
        self._warn(reason, lambda: f'skipped a message on {self.input_topic}: '
                   f'{detail() if callable(detail) else detail} (more are counted in '
                   '/diagnostics)')

    def _setup_layout(self, rhythm, names):
        self.joint_names = [names[i] for i in rhythm]
        self.legs = [n[:-len(self.suffix)] or n for n in self.joint_names]
        n = len(self.legs)
        self.tracker = PhaseTracker(n, self.window_strides, consistency=0.5 * self.tolerance)
        self.recognizer = (GaitRecognizer(n, self.tolerance, self.library)
                           if n >= 2 and n % 2 == 0 else None)
        self._first_sample_wall = time.monotonic()
        self.get_logger().info(f'{n} legs: {", ".join(self.legs)}')

    def on_joint_state(self, msg):
        """Validate and store one sample. Never raises on content."""
        self.received += 1
        try:
            self._ingest(msg)
        except Exception as exc:  # noqa: BLE001 - a malformed message must never kill us
            self._skip('unusable', f'unusable message ({type(exc).__name__}: {exc})')

    def _ingest(self, msg):
        names, pos = msg.name, msg.position
        n = len(names)
        if len(pos) != n or len(msg.velocity) not in (0, n) or len(msg.effort) not in (0, n):
            self._skip('length_mismatch', lambda: f'{n} names, {len(pos)} positions, '
                       f'{len(msg.velocity)} velocities, {len(msg.effort)} efforts')
            return
        if n and not np.all(np.isfinite(np.asarray(pos, dtype=float))):
            self._skip('non_finite', 'a non-finite joint position')
            return
        key = tuple(names)
        if key == self._cache_key:
            idx = self._cache_idx
        else:
            idx = self._map_layout(key)
            if idx is None:
                return
        values = np.fromiter((pos[i] for i in idx), dtype=float, count=len(idx))
        if not np.all(np.isfinite(values)) or np.any(np.abs(values) > MAX_ABS):
            self._skip('non_finite', lambda: f'rhythm joint value beyond {MAX_ABS:g} in '
                       f'{values}')
            return
        t = stamp_seconds(msg.header.stamp)
        last = self.tracker.last_t
        if last is not None and t <= last:
            if t == last:
                self._skip('duplicate_stamp', lambda: f'stamp {t:.9f} repeats the previous one')
                return
            # older than the newest sample: skip, unless a run of them says the clock reset
            if self._back_last is not None and t > self._back_last:
                self._back_n += 1
            else:
                self._back_n = 1
            self._back_last = t
            if self._back_n < BACKWARDS_RESET:
                self._skip('time_backwards', lambda: f'stamp {t:.9f} is {last - t:.6f} s '
                           'before the newest sample')
                return
            self.counts['time_reset'] += 1
            self._warn('time_reset', f'stamps on {self.input_topic} went back '
                       f'{last - t:.3f} s and stayed: starting the estimate afresh')
            self.tracker.reset()
            self._fresh = True
            self._first_sample_wall = time.monotonic()
            self._back_n = 0
            self._back_last = None
        else:
            self._back_n = 0
            self._back_last = None
        now = time.monotonic()
        if self._last_arrival is not None and last is not None:
            if now - self._last_arrival < 0.25 * (t - last):
                self._burst_run += 1
                if self._burst_run == BURST_RUN:
                    self.counts['burst'] += 1
                    self._warn('burst', f'messages on {self.input_topic} arrive in bursts '
                               '(handled: samples are timed by their stamps)')
            else:
                self._burst_run = 0
        self._last_arrival = now
        if self.tracker.add(t, values):
            self.accepted += 1
            self._last_wall_accept = now
            self._cache_key, self._cache_idx = key, idx

    def _map_layout(self, key):
        """Indices of the rhythm joints of the established legs in a message with joint
        names ``key``; sets the layout on the first good message. ``None`` = skip."""
        rhythm = [i for i, nm in enumerate(key) if isinstance(nm, str)
                  and nm.endswith(self.suffix)]
        if len(set(key)) != len(key):
            self._skip('duplicate_names', 'a joint name appears twice')
            return None
        if not rhythm:
            self._skip('missing_joints', f'no joint name ends in {self.suffix!r}')
            return None
        if self.joint_names is None:
            if len(rhythm) < 2 or len(rhythm) % 2:
                self._skip('missing_joints', f'{len(rhythm)} joints end in {self.suffix!r}; '
                           'need an even number, at least 2 (left/right pairs)')
                return None
            self._setup_layout(rhythm, key)
            return rhythm
        where = {key[i]: i for i in rhythm}
        if set(where) == set(self.joint_names):
            idx = [where[nm] for nm in self.joint_names]
            if idx != rhythm:
                self.counts['reordered'] += 1
                self._warn('reordered', f'joints on {self.input_topic} came in another '
                           'order (handled: matched by name)')
            self._candidate, self._candidate_n = None, 0
            return idx
        missing = [nm for nm in self.joint_names if nm not in where]
        new = tuple(key[i] for i in rhythm)
        if new == self._candidate:
            self._candidate_n += 1
        else:
            self._candidate, self._candidate_n = new, 1
        if self._candidate_n >= LAYOUT_RESET and len(rhythm) >= 2 and len(rhythm) % 2 == 0:
            self.get_logger().warning(f'{self.input_topic} now carries legs '
                                      f'{", ".join(new)}: starting afresh')
            self.resets += 1
            self._reset_layout()
            self._setup_layout(rhythm, key)
            return rhythm
        if missing:
            self._skip('missing_joints', lambda: f'missing rhythm joints {", ".join(missing)}')
        else:
            self._skip('layout_changed', lambda: f'unexpected rhythm joints {", ".join(new)}')
        return None

    # ---------------------------------------------------------------- estimate
    def _stale(self, now):
        if self._last_wall_accept is None:
            return True
        period = self.tracker.period if self.tracker and self.tracker.period else 0.0
        return now - self._last_wall_accept > max(STALE_S, 2.0 * period)

    def on_timer(self):
        if self.tracker is None:
            return
        now = time.monotonic()
        if self._stale(now):
            if self.gait is not None:
                self._set_gait(UNKNOWN)
            self.last_estimate = None
            return
        est = self.tracker.estimate()
        self.last_estimate = est
        if est.samples >= 4 and np.all(est.swings < self.stand_amplitude):
            self.last_recognition = self.recognizer.recognize(
                est.phases, est.swings, self.stand_amplitude) if self.recognizer else None
            self._fresh = False
            self._set_gait(STAND)
            return
        if not est.ok:
            # at start and after a reset, give the rhythm time to show before 'unknown'
            waited = now - (self._first_sample_wall or now)
            if est.reason != 'waiting for samples' and (not self._fresh
                                                        or waited > STARTUP_S):
                self.last_recognition = None
                self._set_gait(UNKNOWN)
            return
        self._fresh = False
        if not (np.all(np.isfinite(est.phases)) and math.isfinite(est.frequency)):
            return
        msg = Float64MultiArray()
        msg.layout.dim = [MultiArrayDimension(label='legs', size=len(self.legs),
                                              stride=len(self.legs))]
        msg.data = [float(v) for v in est.phases]
        self.pub_phases.publish(msg)
        self.pub_freq.publish(Float64(data=float(est.frequency)))
        if self.recognizer is None:
            self._set_gait(UNKNOWN)
            return
        rec = self.recognizer.recognize(est.phases, est.swings, self.stand_amplitude)
        self.last_recognition = rec
        # hysteresis: keep a named gait while it stays within 1.2 x the tolerance
        if (rec.name == UNKNOWN and self.gait not in (None, UNKNOWN, STAND)
                and rec.nearest == self.gait and rec.nearest_distance <= 1.2 * self.tolerance):
            return
        self._set_gait(rec.name)

    def _set_gait(self, name):
        if name != self.gait:
            self.gait = name
            self.pub_gait.publish(String(data=name))

    # ---------------------------------------------------------------- diagnostics
    def diagnostics(self):
        """The two DiagnosticStatus entries (estimate and input)."""
        kv = []

        def add(k, v):
            kv.append(KeyValue(key=k, value=v if isinstance(v, str) else f'{v:.6g}'))

        gait = DiagnosticStatus(name=f'{self.get_name()}: gait', hardware_id=self.input_topic)
        est, rec = self.last_estimate, self.last_recognition
        add('gait', self.gait or '')
        if est is not None:
            add('estimate', 'ok' if est.ok else est.reason)
        if rec is not None:
            add('kind', rec.kind)
            add('nearest pattern', rec.nearest)
            add('nearest distance (cycles)', rec.nearest_distance)
            add('tolerance (cycles)', self.tolerance)
            if rec.library_gaits:
                add('library gaits', ', '.join(rec.library_gaits))
            if rec.kind == 'secondary' and est is not None and est.ok:
                wf = est.waveform
                b = rec.waveform.index('B')
                diff, ratio = waveform_difference(wf['t'], wf['x'], wf['period'],
                                                  wf['t_end'], 0, b, est.phases[b])
                add('secondary phi (cycles)', rec.phi)
                add('waveforms (A/B per leg)', ' '.join(rec.waveform))
                add('waveform difference (relative RMS)', diff)
                add('waveform amplitude ratio B/A', ratio)
        if est is not None and est.ok:
            add('frequency (Hz)', est.frequency)
            add('strides used', float(est.strides))
            add('largest stride-to-stride spread (cycles)', float(np.max(est.spread)))
        for i, leg in enumerate(self.legs or []):
            if est is None:
                continue
            if est.ok:
                add(f'{leg} phase (cycles)', float(est.phases[i]))
            add(f'{leg} frequency (Hz)', float(est.leg_frequencies[i]))
            add(f'{leg} swing (rad)', float(est.swings[i]))
        gait.values = kv
        gait.level = DiagnosticStatus.OK
        if self.tracker is None:
            gait.message = 'waiting for input'
        elif rec is not None and rec.name == UNKNOWN:
            gait.message = (f'unknown: nearest {rec.nearest} at {rec.nearest_distance:.3f} '
                            'cycle')
        elif rec is not None and rec.kind in ('primary', 'secondary'):
            gait.message = f'{rec.name} (distance {rec.distance:.4f} cycle)'
        else:
            gait.message = self.gait or (est.reason if est is not None else 'waiting')

        inp = DiagnosticStatus(name=f'{self.get_name()}: input',
                               hardware_id=self.input_topic)
        kv = []
        add('input topic', self.sub.topic_name)
        add('legs', ', '.join(self.legs or []))
        now = time.monotonic()
        dt = now - getattr(self, '_last_diag_wall', now - 1.0)
        self._last_diag_wall = now
        add('input rate (Hz)', (self.received - getattr(self, '_last_received', 0)) /
            max(dt, 1e-9))
        self._last_received = self.received
        if self.tracker is not None and len(self.tracker) >= 2:
            t, _ = self.tracker.data()
            add('sample rate by stamps (Hz)', (t.size - 1) / max(t[-1] - t[0], 1e-9))
        add('messages received', float(self.received))
        add('messages accepted', float(self.accepted))
        dropped = sum(v for k, v in self.counts.items() if k not in HANDLED)
        add('messages dropped', float(dropped))
        for r in REASONS:
            add(('handled ' if r in HANDLED else 'dropped ') + r, float(self.counts[r]))
        add('layout resets', float(self.resets))
        inp.values = kv
        recent = self.counts - self._last_diag_counts
        self._last_diag_counts = Counter(self.counts)
        stale = self.tracker is not None and self._stale(now)
        if recent:
            inp.level = DiagnosticStatus.WARN
            inp.message = 'in the last second: ' + ', '.join(
                f'{v} {k}' for k, v in sorted(recent.items()))
        elif stale:
            inp.level = DiagnosticStatus.WARN
            inp.message = 'no input'
        elif self.tracker is None:
            inp.level = DiagnosticStatus.WARN if self.received else DiagnosticStatus.OK
            inp.message = 'waiting for input'
        else:
            inp.level = DiagnosticStatus.OK
            inp.message = 'ok'
        return [gait, inp]

    def on_diagnostics(self):
        arr = DiagnosticArray()
        arr.header.stamp = self.get_clock().now().to_msg()
        arr.status = self.diagnostics()
        self.pub_diag.publish(arr)


def main(args=None):
    rclpy.init(args=args)
    node = None
    try:
        node = CpgMonitor()
        spin(node)
    except ConfigError as exc:
        print(f'cpg_monitor: error: {exc}', file=sys.stderr)
        return 2
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())
