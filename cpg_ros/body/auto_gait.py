"""``gait:=auto``: the node's gait chosen from the commanded speed, free of ROS.

``AutoGait`` holds a ``body.gait_choice.GaitChooser`` (the robot's cost table, else the
Froude-number rule) and is stepped by the node with the commanded forward speed and the
time since the last step. When the chooser changes its gait (after its hysteresis), the
node's gait controller is asked to switch (the steered switch of any other change). With a
cost table the stride frequency follows too: the frequencies the sweep found cheapest at
the gait's measured points, interpolated at the commanded speed (a step from one point's
to the next's cost the Go2's rotary gallop a fifth of its speed for a stride: 1.5 to 1
stride/s at 0.25 m/s), so that cmd_vel sets the stride frequency and the step together;
and the step is drawn longer than the command by the table's command over its measured
speed there (``CostCurve.step_gain``: the closed loop of the sweep fell that much short,
the rotary gallop's 9-13 % from 0.6 m/s up on the Go2; at most 5 %, fading to none at the
gait's reach). The stride frequency is raised where the step would not fit the leg's
reach: to at least the gained command over the gait's longest step (``longest_step``, the
output stage's limit 2 reach_x / duty, ``leg_output.stride_limit``), at most to the
highest of the gait's points. Past that limit the step is cut short, and the sweep's
cheapest run there made its speed on cut steps: the Go2's trot at 2 strides/s (step limit
0.4 m) made 0.92 of 1.0 m/s commanded, rolling 7 deg; at 2.5 strides/s 1.0, rolling 3 deg
(``cpg sim --robot unitree_go2 --gait trot --stride-frequency F --cmd-vel 1.0,0,0
--seconds 8 --feedback on``). A gait with a ``switch_phase`` in the table is switched to
when cell 1's phase (``step``'s ``phase``) next reaches it, at most a stride after the
choice (``body.gait_choice``); until then the gait playing keeps its frequency and gain.
``why`` says the reason of the choice for the diagnostics.
"""

import math

from cpg_ros.body.gait_choice import (GaitChooser, froude, leg_length, load_cost_table)
from cpg_ros.body.leg_output import stride_limit

AUTO = 'auto'            # the gait parameter's value
FREQUENCY_STEP = 0.05    # relative: a smaller change of the stride frequency is not made
GAIN_STEP = 0.01         # relative: nor a smaller change of the step gain
GAIN_FADE = 0.1          # of the reach's speed: the step gain fades to 1 over it


class AutoGait:
    """``chooser``: a ``GaitChooser``; ``request(gait)``: switch the engine to ``gait``;
    ``set_frequency(hz, step)``: the stride frequency, unless within ``step`` (relative) of
    the one in use; ``set_step_gain(gain, step)``: the step gain likewise (both called only
    with a cost table; the gain back to 1 when auto is turned off); ``longest_step``: gait
    -> its longest forward step a stride, m (``longest_steps``; a gait not in it: no
    limit)."""

    def __init__(self, chooser, request, set_frequency=None, set_step_gain=None,
                 longest_step=None):
        self.chooser, self.request, self.set_frequency = chooser, request, set_frequency
        self.set_step_gain = set_step_gain
        self.longest_step = dict(longest_step or {})
        self.on = False
        self.speed = 0.0
        self.step_gain = 1.0
        self.stride_frequency = None      # the one last set (None: not set yet)
        self.playing = chooser.current    # the gait last requested
        self.due = None                   # (gait, cell 1's phase at which to request it)

    @classmethod
    def for_profile(cls, profile, gait_names, request=None, set_frequency=None,
                    set_step_gain=None):
        """The chooser of ``profile`` among ``gait_names``: its cost table if it has one,
        else the Froude rule (which needs walk, trot and a gallop among them); None if
        neither can choose."""
        table = load_cost_table(profile.name)
        try:
            if table is not None:
                chooser = GaitChooser(table, gaits=gait_names)
            else:
                chooser = GaitChooser(leg_length=leg_length(profile), gaits=gait_names)
        except ValueError:
            return None
        return cls(chooser, request, set_frequency, set_step_gain,
                   longest_steps(profile, chooser.gaits))

    @property
    def gait(self):
        return self.chooser.current

    def enable(self, running):
        """Auto from now on, the chooser starting from the gait ``running``: the gait it
        prefers at the last commanded speed is taken after its hysteresis, as always."""
        self.on = True
        self.due = None
        if running in self.chooser.gaits:
            self.chooser.current = running
        else:
            self.chooser.current = self.chooser.preferred(self.speed)
            self.request(self.chooser.current)
        self.playing = self.chooser.current
        self.chooser.candidate, self.chooser.pending = None, 0.0
        self._frequency()

    def disable(self):
        self.on = False
        self.due = None
        self.step_gain = 1.0
        if self.set_step_gain is not None and self.chooser.table is not None:
            self.set_step_gain(1.0, 0.0)

    def step(self, speed, seconds, stride_frequency, phase=None):
        """``speed``: the commanded forward speed (m/s); ``seconds`` since the last step at
        ``stride_frequency`` strides/s; ``phase``: cell 1's phase now (strides, counted
        since the start; None: switches are requested at once)."""
        self.speed = abs(float(speed))
        if not self.on:
            return
        before = self.chooser.current
        gait = self.chooser.update(self.speed, seconds * stride_frequency)
        if gait != before:
            self.due = None
            at = self._switch_phase(gait)
            if at is not None and phase is not None and math.isfinite(phase):
                self.due = (gait, phase + (at - phase) % 1.0)
            else:
                self._switch(gait)
        if self.due is not None and phase is not None and phase >= self.due[1]:
            self._switch(self.due[0])
        self._frequency()

    def _switch_phase(self, gait):
        table = self.chooser.table
        return None if table is None else table.switch_phase.get(gait)

    def _switch(self, gait):
        self.due = None
        if gait != self.playing:
            self.playing = gait
            self.request(gait)

    def _frequency(self):
        if self.chooser.table is None:
            return
        curve = self.chooser.table.curves.get(self.playing)
        if curve is None or not curve.points:
            return
        # towards the gait's reach the step as commanded (past it the table's shortfall is
        # no guide), the gain fading over the last GAIN_FADE of the reach's speed
        reach = self.chooser.reach * curve.top_speed
        fade = min(max((reach - self.speed) / (GAIN_FADE * reach), 0.0), 1.0) if reach > 0 else 0.0
        self.step_gain = 1.0 + fade * (curve.step_gain(self.speed) - 1.0)
        self.stride_frequency = curve.stride_frequency(self.speed)
        longest = self.longest_step.get(self.playing)
        if longest:
            top = max(p.stride_frequency for p in curve.points)
            need = self.step_gain * self.speed / longest
            self.stride_frequency = max(self.stride_frequency, min(need, top))
        if self.set_frequency is not None:
            self.set_frequency(self.stride_frequency, FREQUENCY_STEP)
        if self.set_step_gain is not None:
            self.set_step_gain(self.step_gain, GAIN_STEP)

    def usable(self):
        """The current gait's usable range from the cost table (``CostCurve.usable``, to
        the table's reach) as text, or '' without a table."""
        c = self.chooser
        curve = c.table.curves.get(c.current) if c.table is not None else None
        u = curve.usable(c.reach) if curve is not None else None
        if u is None:
            return ''
        (v0, v1), (f0, f1), (s0, s1) = u['speed'], u['stride_frequency'], u['step']
        return (f'{c.current}: {v0:.2f}-{v1:.2f} m/s, {f0:g}-{f1:g} strides/s, steps '
                f'{s0:.3f}-{s1:.3f} m')

    def why(self):
        """The reason of the current choice, for the diagnostics."""
        c, v = self.chooser, self.speed
        if c.table is not None:
            costs = ', '.join(f'{g} {c.table.cost(g, v):.2f}' for g in c.gaits
                              if c.table.cost(g, v) < float('inf'))
            text = (f'{c.current} at {v:.2f} m/s: cost of transport {costs or "none"} '
                    f'({c.table.path}); step x{self.step_gain:.3f}'
                    + (f' at {self.stride_frequency:.2f} strides/s'
                       if self.stride_frequency is not None else ''))
        else:
            text = (f'{c.current} at {v:.2f} m/s: Froude number {froude(v, c.leg):.2f} '
                    f'(walk below {c.thresholds[0]:g}, trot below {c.thresholds[1]:g}; leg '
                    f'{c.leg:.3f} m; no cost table)')
        if c.candidate is not None:
            text += f'; {c.candidate} after {c.hold - c.pending:.2f} more strides'
        if self.due is not None:
            text += (f'; {self.due[0]} from cell 1\'s phase '
                     f'{self._switch_phase(self.due[0]):g}')
        return text


def longest_steps(profile, gaits):
    """{gait: its longest forward step a stride, m}: the output stage's limit
    (``leg_output.stride_limit``) from ``profile``'s shape of each of ``gaits``."""
    out = {}
    for g in gaits:
        shape = profile.shaping.gait_shape(g)
        if shape.duty > 0 and shape.reach[0] > 0:
            out[g] = stride_limit(shape.reach[0], shape.duty)
    return out
