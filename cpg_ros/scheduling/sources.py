"""What the node's lookahead computes ahead: the setpoints of a batch of ticks.

A source turns the engine into rows of joint positions and velocities, ``n`` samples
``dt`` apart, and can be put back to where it was after any one of them (``resume``), so
that a change acting between two ticks acts from the sample last published. Two sources:

* ``SignalSource``: the network's own signals (``PatternGenerator`` and ``SetpointMap``:
  hip from x, knee from y), the node's output without a robot profile;
* ``RobotSource``: the whole chain for a robot (``Locomotion``: leg phases, foot paths,
  inverse kinematics, the joint compensation), the node's output with a profile, with each
  leg's phase and stance flag, the path's joint positions (what the joints should follow)
  and whether a target was clamped, as ``extra`` per sample.
"""

from typing import NamedTuple, Optional

import numpy as np

from cpg_ros.body.locomotion import Locomotion
from cpg_ros.rhythm import batching
from cpg_ros.rhythm.pattern_generator import PatternGenerator
from cpg_ros.rhythm.setpoints import SetpointMap


class Block(NamedTuple):
    """``n`` samples: positions and velocities (n, joints), the reference phase of cell 1
    (strides) after each, per-sample extra values (n, k) or None, and what ``resume``
    needs."""

    pos: np.ndarray
    vel: np.ndarray
    theta: np.ndarray
    extra: Optional[np.ndarray]
    state: object


class _Source:
    """What both sources tell of their pattern generator (``generator``)."""

    generator = None

    @property
    def gait(self):
        """The gait played (the target of a switch in progress)."""
        return self.generator.gait

    @property
    def cycles(self):
        """Gait -> limit cycle of the gaits that can be switched to."""
        return self.generator.cycles

    def take_divergence(self):
        """True once after the network diverged and reset itself to the stand."""
        return self.generator.take_divergence()


class SignalSource(_Source):
    """The normalised cell signals through the setpoint map (hip, knee per leg)."""

    def __init__(self, generator, setpoints):
        self.generator, self.setpoints = generator, setpoints

    @property
    def switching(self):
        """A switch integrates step by step anyway: one sample a batch is as cheap."""
        return self.generator.switching

    def save(self):
        return self.generator.save(), self.setpoints.save()

    def restore(self, saved):
        self.generator.restore(saved[0])
        self.setpoints.restore(saved[1])

    def compute(self, dt, n):
        samples = batching.run(self.generator, dt, n)
        pos, vel = self.setpoints.run(samples.value, samples.rate, dt)
        return Block(pos, vel, samples.theta, None, (samples, dt))

    def resume(self, saved, block, k):
        samples, dt = block.state
        batching.resume(self.generator, saved[0], samples, k)
        sp = self.setpoints
        sp.restore(saved[1])
        sp.run(samples.value[:k], samples.rate[:k], dt)   # the ramps again

    def skip(self, seconds):
        """Bring the engine ``seconds`` on without samples (a stall; bounded work)."""
        self.generator.advance(seconds)
        self.setpoints.advance(seconds)

    # -- what the node changes (after a rewind) ------------------------------------------

    def switch(self, gait):
        return self.generator.switch(gait)

    def set_stride_frequency(self, f):
        self.generator.stride_frequency = float(f)

    def add(self, name, gait, cycle):
        """A gait whose limit cycle arrived behind the first."""
        self.generator.add(name, gait, cycle)

    def rehearse(self, dt):
        rehearse(self, self.generator, dt)


class RobotSource(_Source):
    """A robot's joint targets from ``Locomotion`` (what its leg controller is sent:
    ``Targets.commanded``). ``extra`` per sample: every leg's phase in [0, 1) (0 =
    touch-down) and stance flag (1.0 in stance), interleaved, then the path's joint
    positions (the joints' order), then 1.0 if a target of that sample was clamped to a
    joint limit or its foot was out of reach."""

    switching = False      # batches during switches too: the output stage's cost is per call

    def __init__(self, locomotion):
        self.locomotion = locomotion
        self.generator = locomotion.generator
        self.legs = locomotion.profile.body.n_legs

    @property
    def grid_bound(self):
        """The values depend on the sampling grid (the compensation's accelerations)."""
        return self.locomotion.compensated

    def save(self):
        return self.locomotion.save()

    def restore(self, saved):
        self.locomotion.restore(saved)

    def compute(self, dt, n):
        b = self.locomotion.run(dt, n)
        q, qd = b.targets.commanded()
        path, _ = b.targets.flat()
        legs = self.legs
        extra = np.empty((n, 2 * legs + path.shape[1] + 1))
        extra[:, 0:2 * legs:2] = np.mod(b.phase, 1.0)
        extra[:, 1:2 * legs:2] = b.targets.stance
        extra[:, 2 * legs:-1] = path
        extra[:, -1] = b.targets.limited
        return Block(q, qd, b.theta, extra, (dt, n))

    def resume(self, saved, block, k):
        """The chain is deterministic: back to the batch's start, and ``k`` samples again."""
        self.locomotion.restore(saved)
        if k > 0:
            self.locomotion.run(block.state[0], k)

    def skip(self, seconds):
        self.locomotion.run(seconds, 1)

    # -- what the node changes (after a rewind) ------------------------------------------

    def switch(self, gait):
        return self.locomotion.switch(gait)

    def set_stride_frequency(self, f):
        self.locomotion.set_stride_frequency(f)

    def set_command(self, vx, vy, wz):
        self.locomotion.set_command(vx, vy, wz)

    @property
    def step_gain(self):
        return self.locomotion.output.step_gain

    def set_step_gain(self, gain):
        self.locomotion.set_step_gain(gain)

    def set_overrides(self, **values):
        self.locomotion.set_overrides(**values)

    def set_joint_damping(self, damping):
        """Not a change to rewind for: it takes effect from the next batch computed."""
        self.locomotion.set_joint_damping(damping)

    def add(self, name, gait, cycle):
        """A gait whose limit cycle arrived behind the first."""
        self.locomotion.add(name, gait, cycle)

    def rehearse(self, dt):
        rehearse(self, self.locomotion.generator, dt)


def rehearse(source, generator, dt):
    """A switch of ``source`` to every other gait of its ``generator``, two samples ``dt``
    apart and the return to the first of them each (what the lookahead does before acting
    on a change), then everything put back, the generator's counters too (see
    ``Lookahead.rehearse``)."""
    saved = source.save()
    counters = (generator.resets, generator.skipped_periods, generator.diverged)
    for name in generator.available():
        if name != generator.gait:
            source.switch(name)
            source.resume(saved, source.compute(dt, 2), 1)
            source.restore(saved)
    generator.resets, generator.skipped_periods, generator.diverged = counters


def make_source(profile, legs, gaits, cycles, gait, stride_frequency, settings,
                compensation=True, feedback=None):
    """The engine for ``legs`` legs: the network's signals through the setpoint map
    (``settings``: its ``FIELDS``), or with a robot ``profile`` the whole chain to the
    robot's joints (``settings``: the shaping overrides; ``compensation``: the joint
    compensation where the profile states its joints' dynamics, or never; ``feedback``:
    the closed loop, a ``body.feedback.Feedback``, or None), its duty governor's tables
    drawn now."""
    if profile is None:
        generator = PatternGenerator(gaits, cycles, gait, stride_frequency=stride_frequency)
        return SignalSource(generator, SetpointMap(legs, **settings))
    loco = Locomotion(profile, gait, stride_frequency, gaits=gaits, cycles=cycles,
                      compensation=None if compensation else False, feedback=feedback)
    loco.set_overrides(**settings)        # (draws the tables)
    return RobotSource(loco)
