"""cpg_node: integrates the CPG network in real time and publishes per-leg setpoints.

A thin ROS 2 shell (a managed, lifecycle node) around the rhythm and the body:
parameters in, ``sensor_msgs/JointState`` out (with a robot profile, the robot's joint
targets). See the README for the interface. With ``autostart`` the node configures and
activates itself from a one-shot timer, once the executor spins, as soon as the limit cycle
of the gait to start with is there (``gait_control``): construction does not block and the
transitions can be observed.
"""

import gc
import sys
import time

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rcl_interfaces.msg import SetParametersResult
from rclpy.clock import Clock, ClockType
from rclpy.lifecycle import LifecycleNode, TransitionCallbackReturn
from std_msgs.msg import String
from std_srvs.srv import Trigger

from cpg_ros.cycles.cycle_supply import CycleJob, CycleSupply, first, gait_jobs
from cpg_ros.body.locomotion import Locomotion
from cpg_ros.scheduling.lookahead import Lookahead
from cpg_ros.rhythm.pattern_generator import PatternGenerator
from cpg_ros.body.robot_profile import ProfileError, load_profile
from cpg_ros.rhythm.setpoints import FIELDS, SetpointMap
from cpg_ros.scheduling.sources import RobotSource, SignalSource
from cpg_ros.model.gaits import STAND, GaitFileError, load_library
from cpg_ros.ros.deferred import Deferred, warm_logging
from cpg_ros.ros.executor import run_node
from cpg_ros.ros.gait_control import GaitControl
from cpg_ros.ros.node_parameters import BASE, default_gait, legs_spec, node_specs
from cpg_ros.ros.parameters import ConfigError, declare, refusal
from cpg_ros.ros.qos import LATCHED
from cpg_ros.ros.robot_io import OVERRIDE_PARAMS, CommandInput
from cpg_ros.ros.setpoint_topics import SetpointTopics
from cpg_ros.ros.ticking import Ticking


class CpgNode(GaitControl, Ticking, LifecycleNode):

    def __init__(self, node_name='cpg_node', **kwargs):
        super().__init__(node_name, **kwargs)
        base = declare(self, BASE)
        self.profile = None
        if base['robot']:
            try:
                self.profile = load_profile(base['robot'])
            except ProfileError as exc:
                raise ConfigError(f'parameter robot={base["robot"]!r}: {exc}') from None
        legs = legs_spec(self.profile.body.n_legs if self.profile else 4)
        self.legs = declare(self, [legs])['legs']
        if self.profile and self.legs != self.profile.body.n_legs:
            raise ConfigError(f'parameter legs={self.legs}: robot {self.profile.name!r} has '
                              f'{self.profile.body.n_legs} legs')
        try:
            self.library = load_library(base['gaits_file'] or None)
        except GaitFileError as exc:
            raise ConfigError(str(exc)) from None
        jobs, self.designed = gait_jobs(self.library, self.legs)
        self.gait_names = [job.name for job in jobs] + [STAND]
        default = jobs[0].name if self.designed else default_gait(self.library, self.legs)
        self.specs = BASE + [legs] + node_specs(self.legs, self.gait_names, default,
                                                self.profile)
        values = declare(self, self.specs[len(BASE) + 1:])
        self.leg_names = list(values['leg_names'])
        self.per_leg_topics = values['per_leg_topics']
        self.joints = ([[j.name for j in leg.joints] for leg in self.profile.body.legs]
                       if self.profile else [[f'{leg}_hip', f'{leg}_knee']
                                             for leg in self.leg_names])
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self.add_post_set_parameters_callback(self._after_set_parameters)

        self.design_timeout = float(values['design_timeout'])
        start = values['gait'] if values['gait'] != STAND else default
        self.supply = CycleSupply(first(jobs, start))   # limit cycles, that one first
        self.unavailable = self.supply.failed  # gait -> why it cannot run (no limit cycle)
        self.later = Deferred(self.get_logger())    # what callbacks leave for after a tick
        if self.designed:
            self.get_logger().info(
                f'the gait library {self.library.path} has no gaits for {self.legs} legs: '
                f'designing {", ".join(self.gait_names[:-1])} at start ({start} first)')
        self.generator = self.setpoints = self.source = self.lookahead = None
        self.timer = None
        self.active = False
        self.topics = None      # SetpointTopics, while configured
        self._steady = self.steady_clock = Clock(clock_type=ClockType.STEADY_TIME)
        self._clk = self._steady
        self._period = 1.0 / float(values['rate_hz'])
        self._last_ns = self._refreshed = None
        self.counters = {'ticks': 0, 'late': 0, 'late_total': 0, 'clock_resets': 0,
                         'limited': 0}
        self._window_start = None
        self.last_error = None
        self.gait_pub = self.create_publisher(String, '~/gait', LATCHED)
        self.diag_pub = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        self.diag_timer = self.create_timer(1.0, self._publish_diagnostics,
                                            clock=self._steady)
        self.gait_services = [
            self.create_service(Trigger, f'~/set_gait/{name}', self._gait_service(name))
            for name in self.gait_names]
        self.commands = (CommandInput(self, self._command, values['cmd_vel_timeout'])
                         if self.profile else None)
        self._autostart = None
        if values['autostart']:
            self._autostart = self.create_timer(0.0, self._start, clock=self._steady)

    # -- parameters ------------------------------------------------------------------

    def _on_set_parameters(self, params):
        reason = refusal(self.specs, params)
        for p in params:
            if not reason and p.name == 'gait' and p.value in self.unavailable:
                reason = f'gait {p.value!r} cannot run: {self.unavailable[p.value]}'
        return SetParametersResult(successful=not reason, reason=reason)

    def _after_set_parameters(self, params):
        for p in params:
            if p.name == 'gait':
                self._apply_gait(p.value)
            elif p.name == 'rate_hz' and self.timer is not None:
                self._make_timer()
            elif p.name == 'stride_frequency_hz' and self.source is not None:
                self._rewind()
                self.source.set_stride_frequency(float(p.value))
            elif p.name in FIELDS and self.setpoints is not None:
                self._rewind()
                self.setpoints.set(p.name, p.value, self.stride_frequency())
            elif p.name in OVERRIDE_PARAMS and self.source is not None:
                self._rewind()
                self.source.set_overrides(**{p.name: float(p.value)})
            elif p.name == 'cmd_vel_timeout':
                self.commands.timeout = float(p.value)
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

    def stride_frequency(self):
        return float(self.get_parameter('stride_frequency_hz').value)

    def _command(self, vx, vy, wz):
        """A body velocity from ``~/cmd_vel`` (or its time-out): from the last sample."""
        if self.source is not None:
            self._rewind()
            self.source.set_command(vx, vy, wz)

    # -- lifecycle -------------------------------------------------------------------

    def on_configure(self, state):
        gait = self._start_gait()    # its limit cycle is there (gait_control)
        if gait is None:
            return TransitionCallbackReturn.FAILURE
        ready = self.supply.ready
        gaits = {n: j.gait for n, j in self.supply.jobs.items() if isinstance(j, CycleJob)}
        gaits.update({n: g for n, (g, _) in ready.items()})
        cycles = {n: c for n, (_, c) in ready.items()}
        self.source = self._make_source(gaits, cycles, gait)
        self.lookahead = Lookahead(self.source, self._period_ns(), theta=self.generator.theta)
        self.lookahead.rehearse()    # the first switch's first-use work, now
        self.topics = SetpointTopics(self, self.leg_names, self.joints,
                                     per_leg=self.per_leg_topics, phases=bool(self.profile))
        self._publish_gait()
        return TransitionCallbackReturn.SUCCESS

    def _make_source(self, gaits, cycles, gait):
        """The engine: the network's signals through the setpoint map, or (with a robot)
        the whole chain to the robot's joints; ``generator`` is its pattern generator."""
        f = self.stride_frequency()
        if self.profile is None:
            self.generator = PatternGenerator(gaits, cycles, gait, stride_frequency=f)
            self.setpoints = SetpointMap(self.legs, *(self.get_parameter(p).value
                                                      for p in FIELDS))
            return SignalSource(self.generator, self.setpoints)
        loco = Locomotion(self.profile, gait, f, library=self.library, gaits=gaits,
                          cycles=cycles)
        loco.set_overrides(**{p: self.get_parameter(p).value for p in OVERRIDE_PARAMS})
        self.generator = loco.generator
        return RobotSource(loco)

    def on_activate(self, state):
        self._last_ns = None
        self.lookahead.reanchor()
        self._make_timer()
        self.active = True
        gc.freeze()   # what exists now is never collected: no long collections in ticks
        if self.later.warming is None:
            self.later.warming = warm_logging()   # the first log line's cost, between ticks
        self.later.info(f'active: {self.generator.gait}; limit cycles ready: '
                        f'{", ".join(self.supply.ready)}')
        return super().on_activate(state)

    def on_deactivate(self, state):
        self.active = False
        self._stop_timer()
        return super().on_deactivate(state)

    def on_cleanup(self, state):
        self._teardown()
        return TransitionCallbackReturn.SUCCESS

    def on_shutdown(self, state):
        self._teardown()
        return TransitionCallbackReturn.SUCCESS

    def on_error(self, state):
        """A transition raised: drop the engine and the publishers, back to unconfigured."""
        self.get_logger().error(f'error in state {state.label}; back to unconfigured')
        self._teardown()
        return TransitionCallbackReturn.SUCCESS

    def destroy_node(self):
        self.supply.close()         # the worker process, if any
        return super().destroy_node()

    def _teardown(self):
        self.active = False
        self._stop_timer()
        if self.topics is not None:
            self.topics.destroy()
            self.topics = None
        self.generator = self.setpoints = self.source = self.lookahead = None

    # -- status ----------------------------------------------------------------------

    def _publish_gait(self):
        gait = self.generator.gait if self.generator is not None else self.get_parameter(
            'gait').value
        self.gait_pub.publish(String(data=gait))

    def _publish_diagnostics(self):
        now = time.monotonic()
        start, self._window_start = self._window_start, now
        count = self.counters
        ticks, late = count['ticks'], count['late']
        count['ticks'] = count['late'] = 0
        count['late_total'] += late
        rate = ticks / (now - start) if start is not None and now > start else 0.0
        arr = DiagnosticArray(status=[generator_status(self, rate, late, start is not None,
                                                       now)])
        arr.header.stamp = self.get_clock().now().to_msg()
        self.diag_pub.publish(arr)


def generator_status(node, rate, late, measured, now):
    """The ``<node>: pattern generator`` status of ``node`` (a cpg_node) for one second of
    ``rate`` and ``late`` ticks (``measured``: a whole window lies behind it)."""
    gen = node.generator
    nominal = float(node.get_parameter('rate_hz').value)
    values = {
        'gait': gen.gait if gen else node.get_parameter('gait').value,
        'active': str(node.active).lower(),
        'legs': str(node.legs),
        'rate_hz': f'{nominal:g}',
        'achieved_rate_hz': f'{rate:.1f}',
        'late_ticks': str(late),
        'late_ticks_total': str(node.counters['late_total']),
        'transition_in_progress': str(bool(gen and gen.switching)).lower(),
        'stride_frequency_hz': f'{node.stride_frequency():g}',
        'divergence_resets': str(gen.resets if gen else 0),
        'clock_resets': str(node.counters['clock_resets']),
        'skipped_periods': str(gen.skipped_periods if gen else 0),
        'unavailable_gaits': ', '.join(sorted(node.unavailable)) or 'none',
        'waiting_for_gait': node.pending or 'none',
        'limit_cycles_ready': f'{len(node.supply.ready)} of {len(node.supply.jobs)}',
    }
    if node.profile is not None:
        values['robot'] = node.profile.name
        values['limited_ticks_total'] = str(node.counters['limited'])
        values.update(node.commands.status())
    status = DiagnosticStatus(name=f'{node.get_name()}: pattern generator',
                              hardware_id=node.get_fully_qualified_name(),
                              values=[KeyValue(key=k, value=v) for k, v in values.items()])
    if node.last_error and now - node.last_error[0] < 10.0:
        status.level, status.message = DiagnosticStatus.ERROR, node.last_error[1]
    elif not node.active:
        status.level, status.message = DiagnosticStatus.OK, 'inactive'
    elif measured and rate < 0.9 * nominal:
        status.level = DiagnosticStatus.WARN
        status.message = f'publishing at {rate:.1f} Hz of {nominal:g} Hz'
    elif late:
        status.level, status.message = DiagnosticStatus.WARN, f'{late} late ticks'
    else:
        status.level, status.message = DiagnosticStatus.OK, 'running'
    return status


def main(args=None):
    return run_node(CpgNode, 'cpg_node', args)


if __name__ == '__main__':
    sys.exit(main())
