"""cpg_node: integrates the CPG network in real time and publishes per-leg setpoints.

A thin ROS 2 shell (a managed, lifecycle node) around ``PatternGenerator``: parameters in,
``sensor_msgs/JointState`` out. See the README for the interface.
"""

import sys
import time

import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rcl_interfaces.msg import (FloatingPointRange, IntegerRange, ParameterDescriptor,
                                ParameterType, SetParametersResult)
from rclpy.clock import Clock, ClockType
from rclpy.executors import ExternalShutdownException
from rclpy.lifecycle import LifecycleNode, TransitionCallbackReturn
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState
from std_msgs.msg import String
from std_srvs.srv import Trigger

from cpg_ros.ros.executor import spin
from cpg_ros.model.gaits import STAND, GaitFileError, load_library
from cpg_ros.engine.limit_cycle import NoLimitCycle, for_gait
from cpg_ros.engine.lookahead import Lookahead
from cpg_ros.engine.pattern_generator import PatternGenerator
from cpg_ros.engine.setpoints import FIELDS, SetpointMap

QUADRUPED_LEGS = ['left_hind', 'right_hind', 'left_fore', 'right_fore']
HEXAPOD_LEGS = ['left_hind', 'right_hind', 'left_middle', 'right_middle', 'left_fore',
                'right_fore']
DEFAULT_GAIT = {4: 'walk', 6: 'tripod'}
LATE_FACTOR = 1.5  # a tick later than this many periods after the previous one is late
REFRESH_NS = 25_000_000  # subscribers and clock offset looked up at most this often


def default_leg_names(legs):
    if legs == 4:
        return list(QUADRUPED_LEGS)
    if legs == 6:
        return list(HEXAPOD_LEGS)
    return [f'{side}_{k}' for k in range(1, legs // 2 + 1) for side in ('left', 'right')]


def default_gait(library, legs):
    names = library.names(legs)
    preferred = DEFAULT_GAIT.get(legs)
    return preferred if preferred in names else names[0]


def _descriptor(description, kind, read_only=False, lo=None, hi=None, step=None,
                constraints=''):
    d = ParameterDescriptor(description=description, type=kind, read_only=read_only,
                            additional_constraints=constraints)
    if kind == ParameterType.PARAMETER_INTEGER and lo is not None:
        d.integer_range = [IntegerRange(from_value=lo, to_value=hi, step=step or 1)]
    elif kind == ParameterType.PARAMETER_DOUBLE and lo is not None:
        d.floating_point_range = [FloatingPointRange(from_value=lo, to_value=hi, step=0.0)]
    return d


RANGES = {
    'rate_hz': (1.0, 2000.0),
    'stride_frequency_hz': (0.05, 10.0),
    'hip_amplitude': (0.0, 3.14159),
    'knee_amplitude': (0.0, 3.14159),
    'hip_offset': (-3.14159, 3.14159),
    'knee_offset': (-3.14159, 3.14159),
}


class StartupError(Exception):
    """A configuration the node cannot start with (one line, names the value)."""


class CpgNode(LifecycleNode):

    def __init__(self, node_name='cpg_node', **kwargs):
        super().__init__(node_name, **kwargs)
        self._unavailable = {}  # gait -> why it cannot run (no limit cycle)
        P = ParameterType
        legs = self.declare_parameter(
            'legs', 4, _descriptor('number of legs; the network has 2 x legs cells',
                                   P.PARAMETER_INTEGER, True, 2, 200, 2)).value
        if not isinstance(legs, int) or legs < 2 or legs > 200 or legs % 2:
            raise StartupError(f'parameter legs={legs!r} must be an even integer in 2..200')
        self.legs = legs
        gaits_file = self.declare_parameter(
            'gaits_file', '', _descriptor('gait library YAML; empty = the package\'s '
                                          'config/gaits.yaml', P.PARAMETER_STRING,
                                          True)).value
        try:
            self.library = load_library(gaits_file or None)
        except GaitFileError as exc:
            raise StartupError(str(exc)) from None
        if not self.library.gaits(legs):
            raise StartupError(
                f'parameter legs={legs}: the gait library {self.library.path} has no gaits '
                f'for {legs} legs (it has: {", ".join(map(str, self.library.leg_counts()))})')
        self.gait_names = self.library.names(legs)
        self.declare_parameter(
            'gait', default_gait(self.library, legs),
            _descriptor('active gait; setting it switches like ~/set_gait/<gait>',
                        P.PARAMETER_STRING, constraints='one of: ' + ', '.join(
                            self.gait_names)))
        self.declare_parameter(
            'rate_hz', 200.0, _descriptor('publishing rate, Hz', P.PARAMETER_DOUBLE, False,
                                          *RANGES['rate_hz']))
        self.declare_parameter(
            'stride_frequency_hz', 1.0,
            _descriptor('strides per second, whatever the gait', P.PARAMETER_DOUBLE, False,
                        *RANGES['stride_frequency_hz']))
        names = self.declare_parameter(
            'leg_names', default_leg_names(legs),
            _descriptor('leg names in leg order (pairs from the rear, left then right)',
                        P.PARAMETER_STRING_ARRAY, True)).value
        names = list(names)
        if len(names) != legs:
            raise StartupError(f'parameter leg_names has {len(names)} names {names!r}, '
                               f'legs={legs} needs {legs}')
        if len(set(names)) != legs or not all(names):
            raise StartupError(f'parameter leg_names={names!r} must be {legs} distinct, '
                               'non-empty names')
        self.leg_names = names
        for field, default in zip(FIELDS, (0.3, 0.0, 0.3, 0.0)):
            self.declare_parameter(
                field, default, _descriptor(f'{field.replace("_", " ")} of the setpoints, '
                                            'rad', P.PARAMETER_DOUBLE, False,
                                            *RANGES[field]))
        self.per_leg_topics = self.declare_parameter(
            'per_leg_topics', True, _descriptor('also publish ~/legs/<leg> (one message per '
                                                'leg per tick)', P.PARAMETER_BOOL,
                                                True)).value
        autostart = self.declare_parameter(
            'autostart', True, _descriptor('configure and activate at start',
                                           P.PARAMETER_BOOL, True)).value
        for name in ('rate_hz', 'stride_frequency_hz') + FIELDS:
            reason = self._check(name, self.get_parameter(name).value)
            if reason:
                raise StartupError(reason)
        reason = self._check('gait', self.get_parameter('gait').value)
        if reason:
            raise StartupError(reason)
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self.add_post_set_parameters_callback(self._after_set_parameters)

        self.joint_names = [f'{leg}_{j}' for leg in self.leg_names for j in ('hip', 'knee')]
        self.generator = None
        self.setpoints = None
        self.lookahead = None
        self.timer = None
        self.active = False
        self._steady = Clock(clock_type=ClockType.STEADY_TIME)
        self._last_ns = None
        self._ticks = 0
        self._late = 0
        self._late_total = 0
        self._clock_resets = 0
        self._window_start = None
        self._last_error = None
        gait_qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                              durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.gait_pub = self.create_publisher(String, '~/gait', gait_qos)
        self.diag_pub = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        self.diag_timer = self.create_timer(1.0, self._publish_diagnostics,
                                            clock=self._steady)
        self.gait_services = [
            self.create_service(Trigger, f'~/set_gait/{name}', self._gait_service(name))
            for name in self.gait_names]
        if autostart:
            self.trigger_configure()
            self.trigger_activate()

    # -- parameters ------------------------------------------------------------------

    def _check(self, name, value):
        """A reason (naming the value) why ``value`` is refused for ``name``, or ''."""
        if name == 'gait':
            if value not in self.gait_names:
                return (f'gait {value!r} is not available for {self.legs} legs '
                        f'(available: {", ".join(self.gait_names)})')
            if value in self._unavailable:
                return f'gait {value!r} cannot run: {self._unavailable[value]}'
            return ''
        if name in RANGES:
            lo, hi = RANGES[name]
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                return f'{name}={value!r} must be a number'
            if not (lo <= value <= hi):
                return f'{name}={value!r} is outside {lo}..{hi}'
        return ''

    def _on_set_parameters(self, params):
        for p in params:
            if p.name in ('legs', 'gaits_file', 'leg_names', 'autostart', 'per_leg_topics'):
                return SetParametersResult(successful=False,
                                           reason=f'{p.name} is read-only')
            reason = self._check(p.name, p.value)
            if reason:
                return SetParametersResult(successful=False, reason=reason)
        return SetParametersResult(successful=True)

    def _after_set_parameters(self, params):
        for p in params:
            if p.name == 'gait':
                self._apply_gait(p.value)
            elif p.name == 'rate_hz' and self.timer is not None:
                self._make_timer()
            elif p.name == 'stride_frequency_hz' and self.generator is not None:
                self._rewind()
                self.generator.stride_frequency = float(p.value)
            elif p.name in FIELDS and self.setpoints is not None:
                self._rewind()
                self.setpoints.set(p.name, p.value, self._stride_frequency())
            elif p.name == 'use_sim_time':
                self._clk = self._tick_clock()
                self._last_ns = self._refreshed = None
                if self.lookahead is not None:
                    self.lookahead.reanchor()

    def _rewind(self):
        """Before the engine changes: back to the last sample published (see
        ``lookahead``), so that the change takes effect from there."""
        if self.lookahead is not None:
            self.lookahead.rewind()

    def _stride_frequency(self):
        return float(self.get_parameter('stride_frequency_hz').value)

    def _apply_gait(self, name):
        if self.generator is None:
            return  # applied at configure
        before = self.generator.gait
        self._rewind()
        if self.generator.switch(name):
            self.get_logger().info(f'gait {before} -> {name}')
        self._publish_gait()

    def _gait_service(self, name):
        def callback(request, response):
            current = self.get_parameter('gait').value
            if name == current:
                response.success = True
                response.message = f'already {name}'
                return response
            result = self.set_parameters([Parameter('gait', Parameter.Type.STRING, name)])[0]
            response.success = result.successful
            response.message = f'{current} -> {name}' if result.successful else result.reason
            return response
        return callback

    # -- lifecycle -------------------------------------------------------------------

    def on_configure(self, state):
        gaits = self.library.gaits(self.legs)
        cycles = {}
        for name, gait in gaits.items():
            try:
                cycles[name] = for_gait(gait)
            except NoLimitCycle as exc:
                self._unavailable[name] = str(exc)
                self.get_logger().warning(f'gait {name!r} from {self.library.path} has no '
                                          f'stable oscillation ({exc}); it cannot be selected')
        if not cycles:
            self.get_logger().error(f'no gait for {self.legs} legs in {self.library.path} '
                                    'oscillates')
            return TransitionCallbackReturn.FAILURE
        gait = self.get_parameter('gait').value
        if gait in self._unavailable:
            fallback = next(iter(cycles))
            self.get_logger().warning(f'gait {gait!r} cannot run; starting {fallback!r}')
            gait = fallback
            self.set_parameters([Parameter('gait', Parameter.Type.STRING, gait)])
        self.generator = PatternGenerator(gaits, cycles, gait,
                                          stride_frequency=self._stride_frequency())
        self.setpoints = SetpointMap(self.legs, *(self.get_parameter(f).value
                                                  for f in FIELDS))
        self.lookahead = Lookahead(self.generator, self.setpoints, self._period_ns())
        self.setpoint_pub = self.create_lifecycle_publisher(JointState, '~/joint_setpoints',
                                                            10)
        self.leg_pubs = [self.create_lifecycle_publisher(JointState, f'~/legs/{leg}', 10)
                         for leg in self.leg_names] if self.per_leg_topics else []
        self._msg = JointState()
        self._msg.name = list(self.joint_names)
        self._leg_msgs = []
        for leg in self.leg_names:
            m = JointState()
            m.name = [f'{leg}_hip', f'{leg}_knee']
            self._leg_msgs.append(m)
        self._publish_gait()
        return TransitionCallbackReturn.SUCCESS

    def on_activate(self, state):
        self._last_ns = None
        self.lookahead.reanchor()
        self._make_timer()
        self.active = True
        return super().on_activate(state)

    def on_deactivate(self, state):
        self.active = False
        if self.timer is not None:
            self.destroy_timer(self.timer)
            self.timer = None
        return super().on_deactivate(state)

    def on_cleanup(self, state):
        self._teardown()
        return TransitionCallbackReturn.SUCCESS

    def on_shutdown(self, state):
        self._teardown()
        return TransitionCallbackReturn.SUCCESS

    def _teardown(self):
        self.active = False
        if self.timer is not None:
            self.destroy_timer(self.timer)
            self.timer = None
        for pub in [getattr(self, 'setpoint_pub', None)] + list(getattr(self, 'leg_pubs', [])):
            if pub is not None:
                self.destroy_lifecycle_publisher(pub)
        self.setpoint_pub, self.leg_pubs = None, []
        self.generator = self.lookahead = None

    def _tick_clock(self):
        if self.get_parameter('use_sim_time').value:
            return self.get_clock()
        return self._steady

    def _period_ns(self):
        return round(1e9 / float(self.get_parameter('rate_hz').value))

    def _make_timer(self):
        if self.timer is not None:
            self.destroy_timer(self.timer)
        self._period = 1.0 / float(self.get_parameter('rate_hz').value)
        self._last_ns = self._refreshed = None
        self._clk = self._tick_clock()
        self.lookahead.set_period(self._period_ns())
        self.timer = self.create_timer(self._period, self._tick, clock=self._clk)

    # -- the hot path ----------------------------------------------------------------

    def _tick(self):
        now = self._clk.now().nanoseconds  # _tick_clock(), kept by _make_timer
        la = self.lookahead
        last = self._last_ns
        self._last_ns = now
        if last is not None:
            if now < last:          # the clock jumped back (sim time restarted): re-anchor
                self._clock_resets += 1
                la.reanchor()
            elif now - last > LATE_FACTOR * la.period_ns:
                self._late += 1
        pos, vel, t_ns = la.sample(now)
        if la.cursor == 1:          # a new batch
            self._check_divergence()
            if self._refreshed is None or not 0 <= now - self._refreshed < REFRESH_NS:
                self._refresh()
                self._refreshed = now
        msg = self._msg
        stamp = msg.header.stamp
        stamp.sec, stamp.nanosec = divmod(t_ns + self._offset_ns, 1_000_000_000)
        msg.position = pos
        msg.velocity = vel
        if self._heard:
            self.setpoint_pub.publish(msg)
        for pub, leg_msg, i in self._legs_heard:
            leg_msg.header.stamp = stamp
            leg_msg.position = pos[i:i + 2]
            leg_msg.velocity = vel[i:i + 2]
            pub.publish(leg_msg)
        self._ticks += 1
        la.prefetch()               # the next ticks' samples, once this batch is out

    def _refresh(self):
        """At a new batch, at most every ``REFRESH_NS`` (see ``lookahead``): the node
        clock's offset from the tick clock, and which setpoint topics have subscribers
        (volatile topics: a message nobody hears is lost anyway, so it is not sent; a new
        subscriber is served within 25 ms)."""
        ros_clock = self.get_clock()
        self._offset_ns = 0
        if self._clk is not ros_clock:
            self._offset_ns = ros_clock.now().nanoseconds - self._clk.now().nanoseconds
        self._heard = self.setpoint_pub.get_subscription_count() > 0
        self._legs_heard = [(pub, m, 2 * k) for k, (pub, m) in enumerate(
            zip(self.leg_pubs, self._leg_msgs)) if pub.get_subscription_count()]

    def _check_divergence(self):
        if self.generator.take_divergence():
            self._last_error = (time.monotonic(), 'network state diverged; reset to the stand')
            self.get_logger().error('network state diverged; reset to the stand')
            self.set_parameters([Parameter('gait', Parameter.Type.STRING, STAND)])
            self._publish_gait()

    # -- status ----------------------------------------------------------------------

    def _publish_gait(self):
        gait = self.generator.gait if self.generator is not None else self.get_parameter(
            'gait').value
        self.gait_pub.publish(String(data=gait))

    def _publish_diagnostics(self):
        now = time.monotonic()
        start = self._window_start
        self._window_start = now
        ticks, late = self._ticks, self._late
        self._ticks = self._late = 0
        self._late_total += late
        rate = ticks / (now - start) if start is not None and now > start else 0.0
        gen = self.generator
        status = DiagnosticStatus(name=f'{self.get_name()}: pattern generator',
                                  hardware_id=self.get_fully_qualified_name())
        nominal = float(self.get_parameter('rate_hz').value)
        values = {
            'gait': gen.gait if gen else self.get_parameter('gait').value,
            'active': str(self.active).lower(),
            'legs': str(self.legs),
            'rate_hz': f'{nominal:g}',
            'achieved_rate_hz': f'{rate:.1f}',
            'late_ticks': str(late),
            'late_ticks_total': str(self._late_total),
            'transition_in_progress': str(bool(gen and gen.switching)).lower(),
            'stride_frequency_hz': f'{self._stride_frequency():g}',
            'divergence_resets': str(gen.resets if gen else 0),
            'clock_resets': str(self._clock_resets),
            'skipped_periods': str(gen.skipped_periods if gen else 0),
            'unavailable_gaits': ', '.join(sorted(self._unavailable)) or 'none',
        }
        if self._last_error and now - self._last_error[0] < 10.0:
            status.level, status.message = DiagnosticStatus.ERROR, self._last_error[1]
        elif not self.active:
            status.level, status.message = DiagnosticStatus.OK, 'inactive'
        elif start is not None and rate < 0.9 * nominal:
            status.level = DiagnosticStatus.WARN
            status.message = f'publishing at {rate:.1f} Hz of {nominal:g} Hz'
        elif late:
            status.level, status.message = DiagnosticStatus.WARN, f'{late} late ticks'
        else:
            status.level, status.message = DiagnosticStatus.OK, 'running'
        status.values = [KeyValue(key=k, value=v) for k, v in values.items()]
        arr = DiagnosticArray(status=[status])
        arr.header.stamp = self.get_clock().now().to_msg()
        self.diag_pub.publish(arr)


def main(args=None):
    rclpy.init(args=args)
    node = None
    code = 0
    try:
        node = CpgNode()
        spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except StartupError as exc:
        print(f'cpg_node: error: {exc}', file=sys.stderr)
        code = 1
    except rclpy.exceptions.InvalidParameterValueException as exc:
        print(f'cpg_node: error: {exc}', file=sys.stderr)
        code = 1
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return code


if __name__ == '__main__':
    sys.exit(main())
