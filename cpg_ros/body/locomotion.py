"""The whole chain for one robot, per batch: network -> leg phases -> joint targets.

``Locomotion`` owns a ``PatternGenerator`` (the network, steered switches), a ``LegPhase``
(each leg's phase from its cell) and a ``LegOutput`` (foot paths, IK, the robot's joints),
and keeps the three in step: a gait switch starts the generator's steered switch, the
phase map's blend and the shaping blend at the same instant over the same window, a
stride frequency change reaches all three. ``run(dt, n)`` gives the joint targets of the
next n samples, ``dt`` seconds apart: what a ROS node calls once per batch of ticks (or a
simulator once per control period).

With the joint compensation (on by default when the profile states its joints' dynamics,
``LegController.dynamics_stated``), the targets are made for the joints to follow the path
through the profile's leg controller (``joint_follow``: ``Targets.q_cmd``, ``qd_cmd``, what
``Targets.commanded`` gives), the stance feet roll (``foot_roll``) and every gait is drawn
with the largest duty factor whose swing the joints can follow (``duty_governor``).
"""

from dataclasses import dataclass

import numpy as np

from cpg_ros.rhythm import batching
from cpg_ros.body.duty_governor import DutyGovernor
from cpg_ros.body.joint_follow import JointFollow
from cpg_ros.body.leg_output import LegOutput
from cpg_ros.body.leg_phase import LegPhase, maps_for
from cpg_ros.rhythm.limit_cycle import for_gait
from cpg_ros.rhythm.pattern_generator import PatternGenerator
from cpg_ros.model.gaits import STAND, load_library

# A steered switch over two strides (the generator's default is one): on the soft-PD Go2 in
# MuJoCo the 1-stride switches tilt the body up to 43 deg (pace -> trot at 1.5 strides/s)
# and fell once in the trot-walk-pace sequence; over two strides every one of the 30
# ordered switches stays within 23 deg (bench/locomotion.py).
TRANSITION = {'transition_strides': 2.0}


@dataclass
class Batch:
    """What ``Locomotion.run`` gives for n samples."""

    targets: object            # leg_output.Targets
    phase: np.ndarray          # (n, legs) leg phases, cycles since the start
    phase_rate: np.ndarray     # (n, legs) 1/s
    gait: str                  # the gait (target of a switch in progress) at the end
    switching: bool
    theta: np.ndarray = None   # (n,) cell 1's reference phase after each sample, strides


class Locomotion:
    """Joint targets for ``profile`` from the CPG.

    ``gait``: the starting gait; ``start``: ``'cycle'`` puts the network on the gait's limit
    cycle and the shaping at the stand, then blends the shaping in over one window (a
    standing start: no target jumps); ``'gait'`` starts both at the gait at once;
    ``'stand'`` starts standing (use ``switch`` to go); ``start_strides``: the standing
    start's blend (default: one switch window). ``library``: a ``GaitLibrary``
    (default the package's), or ``gaits`` (name -> ``Gait``) and their limit ``cycles``
    (those ready: the others may be ``add``-ed later); ``generator_options``: passed to
    ``PatternGenerator``. ``compensation``: the joint compensation (None: if the profile
    states its joints' dynamics); ``joint_dynamics``: the armature, damping and friction
    loss it is told instead of the profile's (``joint_follow.told_dynamics``); ``gains``:
    (kp, kd) of the controller the targets are for, if not the profile's; ``feedback``: a
    ``feedback.Feedback`` closing the loop through the body's measurements (None, or its
    ``enabled`` False: open loop, today's targets).
    """

    def __init__(self, profile, gait='trot', stride_frequency=1.0, library=None,
                 start='cycle', start_strides=None, generator_options=None, cycles=None,
                 gaits=None, compensation=None, joint_dynamics=None, gains=None,
                 feedback=None):
        self.profile = profile
        self.feedback = feedback
        if gaits is None:     # the library's for the robot's leg count
            gaits = (library or load_library()).gaits(profile.body.n_legs)
        if not gaits:
            raise ValueError(f'the gait library has no gaits for {profile.body.n_legs} legs')
        if start not in ('cycle', 'gait', 'stand'):
            raise ValueError(f"start must be 'cycle', 'gait' or 'stand', got {start!r}")
        # the gaits' limit cycles: given (those that oscillate), or computed here
        self.cycles = dict(cycles) if cycles is not None else {
            name: for_gait(g) for name, g in gaits.items()}
        opts = dict(TRANSITION)
        opts.update(generator_options or {})
        standing = start == 'stand' or gait == STAND
        first = next(iter(self.cycles)) if gait == STAND else gait
        self.generator = PatternGenerator(gaits, self.cycles, first,
                                          stride_frequency=stride_frequency, **opts)
        window = self.generator.transition_strides
        self.phases = LegPhase(maps_for(self.cycles), profile.body.n_legs, first)
        if compensation is None:
            compensation = profile.controller.dynamics_stated
        self.output = LegOutput(profile, gait if start == 'gait' else STAND,
                                stride_frequency, window=window, foot_roll=compensation)
        self.follow = self.governor = None
        if compensation:
            self.follow = JointFollow(profile, joint_dynamics, gains)
            self.governor = DutyGovernor(self.output, self.follow, {
                name: c.phases[:profile.body.n_legs] for name, c in self.cycles.items()})
        if standing:
            self.generator.start(STAND)
        elif start == 'cycle':
            self.output.switch(gait, window=start_strides)

    @property
    def compensated(self):
        return self.follow is not None

    @property
    def gait(self):
        return self.generator.gait

    @property
    def switching(self):
        return self.generator.switching or self.output.switching

    @property
    def stride_frequency(self):
        return self.generator.stride_frequency

    def switch(self, gait):
        """A steered switch to ``gait`` (or ``stand``); False if it is already the gait.
        (After the generator fell to the stand by itself, a divergence, the switch to
        ``stand`` moves the phases and the shaping there too.)"""
        moved = self.generator.switch(gait)
        if not moved and self.output.gait == gait:
            return False
        self.phases.switch(gait)
        self.output.switch(gait)
        return True

    def set_command(self, vx=None, vy=0.0, wz=0.0, ramp=True):
        """Body velocity command (m/s, m/s, rad/s), ramped over a stride; ``vx=None``: the
        gait's own step length forward."""
        self.output.set_command(vx, vy, wz, ramp)

    def set_stride_frequency(self, f):
        self.generator.stride_frequency = float(f)
        self.output.set_stride_frequency(f)

    def add(self, name, gait, cycle):
        """A gait whose limit cycle arrived after construction: selectable from now on
        (the generator's gait, and its phase map)."""
        self.cycles[name] = cycle
        self.generator.add(name, gait, cycle)
        self.phases.maps.update(maps_for({name: cycle}))
        if self.governor is not None:
            self.governor.offsets[name] = cycle.phases[:self.profile.body.n_legs]
            self.governor.prepare(name)

    def prepare(self):
        """The duty governor's tables of every gait for the present shaping, drawn now
        (otherwise at a gait's first use: a node calls this before it ticks)."""
        if self.governor is not None:
            self.governor.prepare()

    def set_joint_damping(self, damping):
        """The joints' damping (a number or (legs, joints), N m s/rad) the compensation
        uses from now on, reached smoothly (an online estimate); None: the told one."""
        if self.follow is None:
            return
        if damping is None:
            self.follow.reset_damping()
        else:
            self.follow.set_damping(damping)

    def set_step_gain(self, gain):
        """The forward step drawn ``gain`` times the command's (``LegOutput.set_step_gain``)."""
        self.output.set_step_gain(gain)

    def set_overrides(self, **values):
        """The shaping the node's parameters override (``LegOutput.set_overrides``; the
        duty governor's tables drawn again for it)."""
        self.output.set_overrides(**values)
        self.prepare()

    def run(self, dt, n):
        """The next ``n`` samples, ``dt`` seconds apart: a ``Batch``."""
        gen = self.generator
        legs = self.profile.body.n_legs
        if gen.transition is None and gen.gait != STAND:
            s = batching.run(gen, dt, n)
            value, rate, weight = s.value[:, :2, :legs], s.rate[:, :2, :legs], None
            theta = s.theta
        else:
            value = np.empty((n, 2, legs))
            rate = np.empty((n, 2, legs))
            weight = np.ones(n)
            theta = np.empty(n)
            for i in range(n):
                gen.advance(dt)
                v, r = gen.output()
                value[i], rate[i] = v[:2, :legs], r[:2, :legs]
                tr = gen.transition
                weight[i] = 1.0 if tr is None else tr.weight()
                theta[i] = gen.theta
        phase, prate = self.phases.update(value, rate, weight)
        if self.governor is not None:
            self.governor.update()
        fb = self.feedback if self.feedback is not None and self.feedback.enabled else None
        if fb is not None:
            fb.begin(dt, n, self.output)
            phase, prate = fb.phases(phase, prate)
        targets = self.output.run(phase, prate, dt, adjust=fb)
        if self.follow is not None:
            targets.q_cmd, targets.qd_cmd = self.follow.apply(targets, dt)
        return Batch(targets, phase, prate, gen.gait, self.switching, theta)

    # -- rewinding (for a node that computes ahead, like ``Lookahead``) ----------------

    def save(self):
        """Everything ``run``, ``switch``, ``set_command`` and ``set_stride_frequency``
        change, for ``restore``."""
        return (self.generator.save(), self.generator.stride_frequency, self.phases.save(),
                self.output.save(), None if self.follow is None else self.follow.save(),
                None if self.feedback is None else self.feedback.save())

    def restore(self, saved):
        """Back to a ``save()``: a node that computed a batch ahead and must act (a switch,
        a command) at its k-th sample restores the state saved before the batch and runs
        k samples again (the chain is deterministic)."""
        gen, f, phases, output, follow, feedback = saved
        if feedback is not None:
            self.feedback.restore(feedback)
        self.generator.restore(gen)
        self.generator.stride_frequency = f
        self.phases.restore(phases)
        self.output.restore(output)
        if follow is not None:
            self.follow.restore(follow)
