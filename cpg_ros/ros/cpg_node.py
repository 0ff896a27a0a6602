"""cpg_node: integrates the CPG network in real time and publishes per-leg setpoints.

A thin ROS 2 shell (a managed, lifecycle node) around plain objects it owns: the limit-cycle
supply (``cycles.cycle_supply``), the gait controller (``scheduling.gait_control``: which
gait runs, which is waited for), the engine and its lookahead (``scheduling.sources``,
``scheduling.lookahead``) and the ticker (``scheduling.ticker``: the timer's hot path).
Parameters in, ``sensor_msgs/JointState`` out (with a robot profile, the robot's joint
targets, and ``joint_states`` in: how the joints follow them, and with ``imu``, ``odom`` and
``foot_contacts`` the closed loop, ``ros.body_inputs``, ``body.feedback``). See the
README for the interface. With ``autostart`` the node configures and activates itself
once its first gait's limit cycle is there (``ros.startup``).
"""

import gc
import sys

from diagnostic_msgs.msg import DiagnosticArray
from rcl_interfaces.msg import SetParametersResult
from rclpy.clock import Clock, ClockType
from rclpy.lifecycle import LifecycleNode, TransitionCallbackReturn

from cpg_ros.body.auto_gait import AUTO, AutoGait
from cpg_ros.cycles.cycle_supply import CycleJob, CycleSupply, first
from cpg_ros.rhythm.setpoints import FIELDS
from cpg_ros.scheduling.deferred import Deferred, warm_logging
from cpg_ros.scheduling.gait_control import GaitController
from cpg_ros.scheduling.lookahead import Lookahead
from cpg_ros.scheduling.sources import make_source
from cpg_ros.scheduling.ticker import TickCounters, Ticker
from cpg_ros.ros.body_inputs import (FEEDBACK_PARAMS, FeedbackInputs, JointStatesInput,
                                     make_feedback)
from cpg_ros.ros.controller_outputs import Outputs
from cpg_ros.ros.executor import run_node
from cpg_ros.ros.gait_interface import GaitInterface
from cpg_ros.ros.node_parameters import configure
from cpg_ros.ros.node_status import generator_status
from cpg_ros.ros.parameters import refusal
from cpg_ros.ros.startup import Startup
from cpg_ros.ros.robot_io import OVERRIDE_PARAMS, CommandInput


class CpgNode(LifecycleNode):

    def __init__(self, node_name='cpg_node', **kwargs):
        super().__init__(node_name, **kwargs)
        config = configure(self)
        self.profile, self.legs, self.specs = config.profile, config.legs, config.specs
        self.values = values = config.values    # the read-only ones are read at configure
        self.leg_names, self.joints = list(values['leg_names']), config.joints
        self.command, self.gait_names = config.command, config.gait_names
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self.add_post_set_parameters_callback(self._after_set_parameters)

        self.later = Deferred(self.get_logger())    # what callbacks leave for after a tick
        self.auto = AutoGait.for_profile(self.profile, self.gait_names) if config.auto else None
        asked = values['gait']
        if asked == AUTO:
            self.auto.on = True
            asked = config.auto
        self.gaits = GaitController(
            CycleSupply(first(config.jobs, config.start)), config.library, self.legs,
            config.designed, asked, values['design_timeout'], self.later,
            lambda: self.gait_io.changed(), gaits_file_given=bool(values['gaits_file']))
        if config.designed:
            self.get_logger().info(
                f'the gait library {config.library.path} has no gaits for {self.legs} legs: '
                f'designing {", ".join(self.gait_names[:-1])} at start ({config.start} '
                'first)')
        self.source = self.lookahead = self.ticker = self.outputs = self.timer = None
        self.joint_states = self.body_inputs = None
        self.active = False
        self.refusal = None     # why the node could not configure (autostart exits with it)
        self.steady_clock = Clock(clock_type=ClockType.STEADY_TIME)
        self.counters = TickCounters()
        self.diag_pub = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        self.diag_timer = self.create_timer(1.0, self._publish_diagnostics,
                                            clock=self.steady_clock)
        self.gait_io = GaitInterface(self, self.gaits, self.gait_names, self.later,
                                     auto=self.auto)
        self.commands = (CommandInput(self, self._command, values['cmd_vel_timeout'])
                         if self.profile else None)
        self.startup = Startup(self, values['autostart'])

    @property
    def generator(self):
        """The engine's pattern generator while configured (None otherwise)."""
        return self.source.generator if self.source is not None else None

    # -- parameters ------------------------------------------------------------------

    def _on_set_parameters(self, params):
        reason = refusal(self.specs, params)
        for p in params:
            if not reason and p.name == 'gait':
                reason = self.gaits.refusal(p.value)
        return SetParametersResult(successful=not reason, reason=reason)

    def _after_set_parameters(self, params):
        for p in params:
            if p.name == 'gait':
                self.gait_io.set(p.value)
            elif p.name == 'rate_hz' and self.timer is not None:
                self._make_timer()
            elif p.name == 'stride_frequency_hz' and self.source is not None:
                self._rewind()
                self.source.set_stride_frequency(float(p.value))
            elif p.name in FIELDS and self.source is not None:
                self._rewind()
                self.source.setpoints.set(p.name, p.value, self.stride_frequency())
            elif p.name in OVERRIDE_PARAMS and self.source is not None:
                self._rewind()
                self.source.set_overrides(**{p.name: float(p.value)})
            elif p.name == 'cmd_vel_timeout':
                self.commands.timeout = float(p.value)
            elif p.name == 'joint_adaptation' and self.joint_states is not None:
                self.joint_states.feedback.set_adapt(p.value)
            elif p.name == 'joint_states_timeout' and self.joint_states is not None:
                self.joint_states.feedback.timeout = float(p.value)
            elif p.name in FEEDBACK_PARAMS and self.body_inputs is not None:
                self.body_inputs.set(p.name, p.value, self._rewind)
            elif p.name == 'use_sim_time' and self.ticker is not None:
                self.ticker.clock = self._tick_clock()
                self.ticker.restart()
                self.lookahead.reanchor()

    def _rewind(self):
        """Before the engine changes: back to the last sample published (see
        ``lookahead``), so that the change takes effect from there (and a trajectory
        output sends the new future at the next tick)."""
        if self.lookahead is not None:
            self.lookahead.rewind()
            self.outputs.changed()

    def stride_frequency(self):
        return float(self.get_parameter('stride_frequency_hz').value)

    def set_step_gain(self, gain):
        """``gait:=auto``'s step gain (``LegOutput.set_step_gain``): from the last sample."""
        if self.source is not None:
            self._rewind()
            self.source.set_step_gain(gain)

    def _command(self, vx, vy, wz):
        """A body velocity from ``cmd_vel`` (or its time-out): from the last sample."""
        self.gait_io.commanded = float(vx)
        if self.source is not None:
            self._rewind()
            self.source.set_command(vx, vy, wz)

    # -- lifecycle -------------------------------------------------------------------

    def on_configure(self, state):
        self.startup.begin()
        gait, self.refusal = self.gaits.start_gait()
        if gait is None:
            self.get_logger().error(self.refusal)
            return TransitionCallbackReturn.FAILURE
        supply = self.gaits.supply
        gaits = {n: j.gait for n, j in supply.jobs.items() if isinstance(j, CycleJob)}
        gaits.update({n: g for n, (g, _) in supply.ready.items()})
        cycles = {n: c for n, (_, c) in supply.ready.items()}
        feedback = self.profile and make_feedback(
            self.profile, *(self.get_parameter(p).value for p in FEEDBACK_PARAMS))
        self.source = make_source(
            self.profile, self.legs, gaits, cycles, gait, self.stride_frequency(),
            {p: self.get_parameter(p).value for p in (OVERRIDE_PARAMS if self.profile
                                                      else FIELDS)},
            compensation=self.profile is not None and self.values['joint_compensation'],
            feedback=feedback)
        self.lookahead = Lookahead(self.source, self._period_ns(), theta=self.generator.theta)
        self.lookahead.rehearse()    # the first switch's first-use work, now
        self.gaits.attach(self.source, self._rewind)
        if self.profile is not None:
            self.joint_states = JointStatesInput.for_node(
                self, self.source.locomotion, self.get_parameter('joint_adaptation').value,
                self.get_parameter('joint_states_timeout').value)
            self.body_inputs = FeedbackInputs(self, feedback, self.joint_states)
        self.outputs = Outputs(self, self.values, self.leg_names, self.joints, self.lookahead,
                               self.profile, self.command, record=self.joint_states and
                               self.joint_states.feedback.record)
        self.ticker = Ticker(self._tick_clock(), self.lookahead, self.outputs.publish,
                             self.gaits, self._refresh, self.later, robot=bool(self.profile),
                             counters=self.counters, after=self.outputs.after)
        self.gait_io.publish()
        return TransitionCallbackReturn.SUCCESS

    def on_activate(self, state):
        self.lookahead.reanchor()
        self._make_timer()
        self.active = True
        gc.freeze()   # what exists now is never collected: no long collections in ticks
        if self.later.warming is None:
            self.later.warming = warm_logging()   # the first log line's cost, between ticks
        self.later.info(f'active: {self.gaits.running}; limit cycles ready: '
                        f'{", ".join(self.gaits.supply.ready)}')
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
        self.gaits.supply.close()         # the worker process, if any
        return super().destroy_node()

    def _teardown(self):
        self.active = False
        self._stop_timer()
        if self.outputs is not None:
            self.outputs.destroy()
            self.outputs = None
        if self.body_inputs is not None:
            self.body_inputs.destroy()
            self.body_inputs = None
        if self.joint_states is not None:
            self.joint_states.destroy()
            self.joint_states = None
        self.gaits.detach()
        self.source = self.lookahead = self.ticker = None

    # -- the timer -------------------------------------------------------------------

    def _tick_clock(self):
        return self.get_clock() if self.get_parameter('use_sim_time').value else (
            self.steady_clock)

    def _period_ns(self):
        return round(1e9 / float(self.get_parameter('rate_hz').value))

    def _make_timer(self):
        self._stop_timer()
        clock = self.ticker.clock = self._tick_clock()
        self.ticker.restart()
        self.lookahead.set_period(self._period_ns())
        if self.outputs.trajectory is not None:
            self.outputs.trajectory.set_period(self._period_ns())
        origin = clock.now().nanoseconds      # the timer's schedule: origin + k period
        self.timer = self.create_timer(1.0 / float(self.get_parameter('rate_hz').value),
                                       self.ticker.tick, clock=clock)
        self.lookahead.anchor(origin)
        self.later.ticking = True

    def _stop_timer(self):
        if self.timer is not None:
            self.destroy_timer(self.timer)
            self.timer = None
        self.later.ticking = False
        self.later.run_all()

    def _refresh(self, now_ns):
        """At a new batch, at most every 25 ms (the ticker): the stamps' clock offset, and
        which setpoint topics have subscribers."""
        self.outputs.topics.refresh(self.ticker.clock, self.get_clock())

    def _publish_diagnostics(self):
        arr = DiagnosticArray(status=[generator_status(self)])
        arr.header.stamp = self.get_clock().now().to_msg()
        self.diag_pub.publish(arr)


def main(args=None):
    return run_node(CpgNode, 'cpg_node', args)


if __name__ == '__main__':
    sys.exit(main())
