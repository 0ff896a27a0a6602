"""The real-time pattern generator: the network integrated in strides, and gait switches.

This is the node's engine, free of ROS. ``PatternGenerator.advance(dt)`` integrates the
active gait's network (eq. 15) over ``dt`` seconds of the clock, where one period of the
gait's limit cycle takes ``1 / stride_frequency`` seconds; ``output()`` gives each leg's
normalised x and y (and their time derivatives, from the vector field) for the setpoints.
``cpg_ros.rhythm.batching.run`` does many ticks at once for the node's lookahead; a switch
steers the network into the new pattern (``cpg_ros.rhythm.steering``).
"""

import math
from dataclasses import dataclass
from typing import Optional, Tuple

import numpy as np

from cpg_ros.rhythm.steering import Shape, Transition, cycle_shape, stand_shape
from cpg_ros.model.gaits import STAND


@dataclass
class GeneratorState:
    """Everything that ``advance``, ``switch`` and ``start`` change (``save``/``restore``)."""

    z: np.ndarray
    theta: float
    gait: str
    network: object
    shape: Shape
    transition: Optional[Transition]
    progress: Optional[Tuple[float, float]]   # the transition's (progress, theta)
    field: Optional[tuple]                    # the remembered field (see ``_field``)
    norm: Optional[tuple]                     # the remembered normalisation


class PatternGenerator:
    """Integrates the network of the active gait in real time and steers gait switches.

    ``gaits``: name -> ``Gait``; ``cycles``: name -> ``LimitCycle`` (gaits without one
    cannot be selected). ``h_max``: largest integration step (model time units);
    ``max_steps``: bound on the steps of one ``advance`` call.
    """

    def __init__(self, gaits, cycles, gait, stride_frequency=1.0, h_max=0.05,
                 max_steps=400, transition_strides=1.0, hold_strides=0.25, gain=4.0,
                 divergence_bound=1e3):
        if not cycles:
            raise ValueError('no gait with a limit cycle to run')
        self.gaits, self.cycles = gaits, dict(cycles)
        self.networks = {name: _built(g.network()) for name, g in gaits.items()}
        self.shapes = {name: cycle_shape(c) for name, c in cycles.items()}
        self.h_max, self.max_steps = float(h_max), int(max_steps)
        self.transition_strides, self.hold_strides = transition_strides, hold_strides
        self.gain, self.divergence_bound = gain, divergence_bound
        self.stride_frequency = float(stride_frequency)
        first = next(iter(cycles))
        self.network = self.networks[first]     # the network being integrated
        self.equilibrium = self.network.cell.equilibrium()
        self.cells, self.dim = self.network.cells, self.network.dim
        self.legs = self.network.legs
        self.shape = self.shapes[first]         # normalisation and period when steady
        self.transition = None
        self.gait = None
        self.theta = 0.0        # cell 1's reference phase, strides
        self.resets = 0
        self.skipped_periods = 0
        self.diverged = False
        self.z = None
        self._fields = RememberedField()
        self._norm = None   # (shape, mid, half): the steady normalisation of output()
        self._steer_at = None  # (transition, progress, theta, gain, reference) at the state
        self.start(gait)

    def add(self, name, gait, cycle):
        """A gait whose limit cycle arrived after construction (computed behind the first):
        selectable from now on. Its network is built now, not at its first step."""
        self.gaits[name] = gait
        if name not in self.networks:
            self.networks[name] = _built(gait.network())
        self.shapes[name] = cycle_shape(cycle)
        self.cycles[name] = cycle

    # -- gait selection --------------------------------------------------------------

    def available(self):
        return list(self.cycles) + [STAND]

    def _check(self, name):
        if name != STAND and name not in self.cycles:
            known = ', '.join(self.available())
            raise KeyError(f'unknown gait {name!r} (available: {known})')

    def start(self, name, phase=0.0):
        """Jump straight onto ``name``'s limit cycle (or the stand): for the first start."""
        self._check(name)
        self.transition = None
        self.gait = name
        self.theta = phase
        if name == STAND:
            self.z = self._stand_state()
            return
        self.network = self.networks[name]
        self.shape = self.shapes[name]
        self.z = self.cycles[name].state_at(phase).copy()

    def switch(self, name):
        """Start a steered switch to ``name``; returns False if it is already the target."""
        self._check(name)
        if name == self.gait:
            return False
        if self.transition is not None:
            src = self.transition.snapshot()
            theta = self.transition.theta
        elif self.gait == STAND:
            src = stand_shape(self.equilibrium, self.shape)
            theta = self.theta
        else:
            src = self.shape
            theta = self.cycles[self.gait].phase_of(self.z)
        old = self.network if self.gait != STAND else None
        src_field = None
        if name == STAND:
            dst = stand_shape(self.equilibrium, src)
        else:
            dst = self.shapes[name]
            self.network = self.networks[name]
            if self.gait == STAND and self.transition is None:
                src = Shape(src.waveform, dst.phases.copy(), src.lo, src.hi, src.period)
            if old is not None and old is not self.network and not np.array_equal(
                    old.stand(), self.network.stand()):
                src_field = old.rhs   # the stand moved: blend the fields (``Transition``)
        self.transition = Transition(src, dst, theta, self.transition_strides,
                                     self.hold_strides, self.gain, src_field)
        self.gait = name
        return True

    @property
    def switching(self):
        return self.transition is not None

    # -- integration -----------------------------------------------------------------

    def period(self):
        """Model time units per stride now."""
        if self.transition is not None:
            return self.transition.period()
        return self.shape.period

    def model_rate(self):
        """Model time units per second of the clock."""
        return self.period() * self.stride_frequency

    def _stand_state(self):
        return np.repeat(self.equilibrium[:, None], self.cells, axis=1).reshape(-1)

    def advance(self, dt):
        """Integrate over ``dt`` seconds of the clock (bounded work, see ``max_steps``)."""
        if not dt > 0.0:
            return
        strides = dt * self.stride_frequency
        if self.transition is not None:
            strides = self._steer(strides)
            if strides <= 0.0:
                return
        if self.gait == STAND:
            self.theta += strides
            self.z = self._stand_state()
            return
        tau = strides * self.shape.period
        cap = self.max_steps * self.h_max
        if tau > cap:  # a stall: on the limit cycle, whole periods change nothing
            skip = math.ceil((tau - cap) / self.shape.period)
            tau -= skip * self.shape.period
            self.skipped_periods += skip
        self.theta += tau / self.shape.period
        steps = max(1, math.ceil(tau / self.h_max - 1e-9))
        with np.errstate(over='ignore', invalid='ignore'):
            self.z, fz = self.network.rk4(self.z, tau / steps, steps, self.field(),
                                          field=True)
        self._fields.put(self.network, self.z, fz)
        self._guard()

    def save(self):
        tr = self.transition
        return GeneratorState(self.z.copy(), self.theta, self.gait, self.network, self.shape,
                              tr, None if tr is None else (tr.progress, tr.theta),
                              self._fields.last, self._norm)

    def restore(self, saved):
        self.z = saved.z.copy()
        self.theta, self.gait, self.network = saved.theta, saved.gait, saved.network
        self.shape, self.transition = saved.shape, saved.transition
        self._fields.last, self._norm = saved.field, saved.norm
        if saved.transition is not None:
            saved.transition.progress, saved.transition.theta = saved.progress

    def set_state(self, z, field, theta):
        """Put the state at ``z`` (with the field ``field`` there) and the reference phase
        at ``theta``: for ``batching``, which integrates a steady gait itself."""
        self.z = z
        self._fields.put(self.network, z, field)
        self.theta = theta

    def field(self):
        """The vector field at the current state (remembered: ``RememberedField``)."""
        return self._fields(self.network, self.z)

    def _steer(self, strides):
        """Steer for up to ``strides`` strides; returns the strides left after the end."""
        tr = self.transition
        use = min(strides, tr.length - tr.progress)
        if use * tr.period() > self.max_steps * self.h_max:
            self._finish_transition()  # a stall longer than the switch: land directly
            return strides - use
        rhs = self.network.rhs if self.gait != STAND else None
        with np.errstate(over='ignore', invalid='ignore'):
            self.z, (gain, ref) = tr.integrate(self.z, use, self.h_max, rhs)
        self._steer_at = (tr, tr.progress, tr.theta, gain, ref)   # for derivative()
        self.theta = tr.theta
        self._guard()
        if tr.done:
            self._finish_transition(snap=False)
        return strides - use

    def _finish_transition(self, snap=True):
        tr = self.transition
        self.transition = None
        if self.gait == STAND:
            self.shape = tr.dst
            self.z = self._stand_state()
            return
        self.shape = self.shapes[self.gait]
        if snap:
            self.z = self.cycles[self.gait].state_at(tr.theta + (tr.length - tr.progress))
        self.theta = tr.theta

    def _guard(self):
        if not np.maximum.reduce(np.abs(self.z)) <= self.divergence_bound:  # NaN fails too
            self.resets += 1
            self.transition = None
            self.gait = STAND
            self.z = self._stand_state()
            self.diverged = True

    def take_divergence(self):
        """True once after the state diverged and was reset to the stand."""
        flag, self.diverged = self.diverged, False
        return flag

    # -- output ----------------------------------------------------------------------

    def derivative(self):
        """dz/dt in units per second of the clock (vector field incl. any steering)."""
        if self.gait == STAND and self.transition is None:
            return np.zeros_like(self.z)
        tr = self.transition
        if tr is None:
            dz = self.field()
        else:
            at = self._steer_at
            if at is not None and at[0] is tr and at[1] == tr.progress and at[2] == tr.theta:
                gain, ref = at[3], at[4]      # the last stage of the last step
            else:
                gain = tr.gains(tr.progress)
                ref = tr.references(tr.theta, tr.progress).reshape(-1)
            dz = ref - self.z
            dz *= gain
            if self.gait != STAND:
                dz += tr.field(self.z, self.network.rhs)
        return dz * self.model_rate()

    def ranges(self):
        if self.transition is not None:
            return self.transition.ranges()
        return self.shape.lo, self.shape.hi

    def normalisation(self):
        """(mid, half), each (dim, 1): the ranges' centre and half-width now."""
        norm = self._norm
        if self.transition is None and norm is not None and norm[0] is self.shape:
            return norm[1], norm[2]
        mid, half = normalisation(*self.ranges())
        mid, half = mid[:, None], half[:, None]
        if self.transition is None:
            self._norm = (self.shape, mid, half)
        return mid, half

    def output(self):
        """Normalised signals of the leg cells: (value, rate), each (dim, legs); value in
        [-1, 1] over the active gait's cycle, rate in 1/s."""
        mid, half = self.normalisation()
        legs = self.legs
        u = self.z.reshape(self.dim, self.cells)[:, :legs]
        du = self.derivative().reshape(self.dim, self.cells)[:, :legs]
        return (u - mid) / half, du / half


class RememberedField:
    """``network.rhs(z)`` remembered for the last state: the velocities of ``output()`` and
    the next step's k1 are the same evaluation. Keyed by the network and the state's bytes,
    so a state changed in place is evaluated afresh; ``last`` is what save/restore keep."""

    def __init__(self):
        self.last = None        # (network, state bytes, rhs)

    def __call__(self, network, z):
        key = z.tobytes()
        c = self.last
        if c is not None and c[0] is network and c[1] == key:
            return c[2]
        fz = network.rhs(z)
        self.last = (network, key, fz)
        return fz

    def put(self, network, z, fz):
        self.last = (network, z.tobytes(), fz)


def normalisation(lo, hi):
    """(mid, half): the centre and the half-width (at least 1e-12) of the ranges ``lo`` ..
    ``hi`` of the cell variables, which a normalised signal puts at 0 and +-1."""
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    return 0.5 * (lo + hi), np.maximum(0.5 * (hi - lo), 1e-12)


def _built(network):
    """``network`` with its matrix form built: the first evaluation does that (up to
    milliseconds for large networks), which must not fall into a tick."""
    network.rhs(network.stand())
    return network
