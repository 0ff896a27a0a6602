"""The real-time pattern generator: the network integrated in strides, and gait switches.

This is the node's engine, free of ROS. ``PatternGenerator.advance(dt)`` integrates the
active gait's network (eq. 15) over ``dt`` seconds of the clock, where one period of the
gait's limit cycle takes ``1 / stride_frequency`` seconds; ``output()`` gives each leg's
normalised x and y (and their time derivatives, from the vector field) for the setpoints.

Switching gaits. Carrying the state over to the new parameters often fails (each gait's
symmetric state lies in an invariant subspace of the others' dynamics), and restarting near
the stand is slow (the walk grows at 0.0034 per time unit). So a switch *steers*: for
``transition_strides`` strides the new gait's network is integrated with an added input
K (r(t) - z), where the reference r(t) moves every cell smoothly from its phase in the old
pattern to its phase in the new one, and from the old waveform to the new one; then K is
released over ``hold_strides`` strides, with the state on the new gait's limit cycle. The
published values are always those of the integrated network.
"""

import functools
import math
from dataclasses import dataclass
from typing import NamedTuple, Optional, Tuple

import numpy as np

STAND = 'stand'


def smoothstep(s):
    s = min(max(s, 0.0), 1.0)
    return s * s * (3.0 - 2.0 * s)


class Samples(NamedTuple):
    """What ``PatternGenerator.run`` gives: see there."""

    value: np.ndarray
    rate: np.ndarray
    theta: np.ndarray
    steady: Optional[Tuple[np.ndarray, np.ndarray]]   # states and fields at the samples
    steps: Optional[list]                             # save() after each step otherwise


@dataclass
class Shape:
    """What a steering reference is made of: cell 1's waveform over one cycle (samples, dim),
    every cell's phase, the variable ranges and the period."""

    waveform: np.ndarray
    phases: np.ndarray
    lo: np.ndarray
    hi: np.ndarray
    period: float


def cycle_shape(cycle):
    return Shape(cycle.waveform(), cycle.phases.copy(), cycle.lo.copy(), cycle.hi.copy(),
                 cycle.period)


def stand_shape(equilibrium, like):
    """The stand as a shape: a constant waveform, keeping ``like``'s phases, ranges and
    period (so that the clock and the normalisation carry on)."""
    samples = like.waveform.shape[0]
    wave = np.repeat(np.asarray(equilibrium, dtype=float)[None, :], samples, axis=0)
    return Shape(wave, like.phases.copy(), like.lo.copy(), like.hi.copy(), like.period)


def _sample(waveform, phases):
    """waveform (samples, dim) at ``phases`` (..., cells) -> (..., dim, cells), linearly
    interpolated."""
    samples = waveform.shape[0]
    pos = np.mod(phases, 1.0) * samples
    i0 = pos.astype(np.intp)
    frac = (pos - i0)[..., None]
    i0 %= samples
    i1 = i0 + 1
    i1 %= samples
    out = waveform[i0] * (1.0 - frac)
    out += waveform[i1] * frac
    return np.swapaxes(out, -1, -2)


def _smoothstep_array(s):
    s = np.clip(s, 0.0, 1.0)
    return s * s * (3.0 - 2.0 * s)


@functools.lru_cache(maxsize=64)
def _hermite_weights(n, m):
    """Cubic Hermite interpolation of ``n`` equally spaced samples (at k m / n steps, k =
    1..n) from ``m`` steps, as a matrix over (the states at the m + 1 steps, h x the field
    there): error O(h^4); the last sample is the last step."""
    w = np.zeros((n, 2 * m + 2))
    pos = np.arange(1, n + 1) * (m / n)
    i = np.minimum(pos.astype(np.intp), m - 1)
    u = pos - i
    u2, u3 = u * u, u * u * u
    rows = np.arange(n)
    w[rows, i] = 2.0 * u3 - 3.0 * u2 + 1.0
    w[rows, i + 1] = 3.0 * u2 - 2.0 * u3
    w[rows, m + 1 + i] = u3 - 2.0 * u2 + u
    w[rows, m + 2 + i] = u3 - u2
    w[-1] = 0.0
    w[-1, m] = 1.0
    w.setflags(write=False)
    return w


class Transition:
    """A steered switch from shape ``src`` to shape ``dst`` (see the module docstring)."""

    def __init__(self, src, dst, theta, duration, hold, gain):
        self.src, self.dst = src, dst
        self.theta = theta                     # cell 1's reference phase, cycles
        self.duration, self.hold = duration, hold
        self.gain = gain
        self.progress = 0.0                    # strides since the start
        delta = np.mod(dst.phases - src.phases + 0.5, 1.0) - 0.5  # in [-0.5, 0.5)
        self.delta = delta
        self._both = None   # both waveforms side by side: one lookup for the two
        if src.waveform.shape[0] == dst.waveform.shape[0]:
            self._both = np.concatenate([src.waveform, dst.waveform], axis=1)

    @property
    def length(self):
        return self.duration + self.hold

    @property
    def done(self):
        return self.progress >= self.length

    def weight(self, progress=None):
        p = self.progress if progress is None else progress
        return smoothstep(p / self.duration)

    def gain_at(self, progress):
        if progress < 0.2 * self.duration:     # ramp in: the start may not sit on the ref
            return self.gain * smoothstep(progress / (0.2 * self.duration))
        if progress > self.duration:           # release over the hold
            return self.gain * (1.0 - smoothstep((progress - self.duration) / self.hold))
        return self.gain

    def period(self, progress=None):
        w = self.weight(progress)
        return (1.0 - w) * self.src.period + w * self.dst.period

    def ranges(self):
        w = self.weight()
        return (1.0 - w) * self.src.lo + w * self.dst.lo, (1.0 - w) * self.src.hi + w * (
            self.dst.hi)

    def reference(self, theta, progress):
        """The steering target, (dim, cells), at reference phase ``theta``."""
        return self.references(np.array([theta]), np.array([progress]))[0]

    def references(self, theta, progress):
        """``reference`` at many (theta, progress), arrays of one shape S -> S + (dim,
        cells), in one go."""
        w = _smoothstep_array(progress / self.duration)[..., None]
        ph = theta[..., None] + self.src.phases + w * self.delta
        if self._both is not None:
            ab = _sample(self._both, ph)
            dim = self.src.waveform.shape[1]
            a, b = ab[..., :dim, :], ab[..., dim:, :]
        else:
            a = _sample(self.src.waveform, ph)
            b = _sample(self.dst.waveform, ph)
        w = w[..., None]
        return a * (1.0 - w) + w * b

    def gains(self, progress):
        """``gain_at`` at every element of ``progress``."""
        return np.array([self.gain_at(p) for p in progress.ravel()]).reshape(progress.shape)

    def snapshot(self):
        """The shape the reference has now (to start another switch from mid-way)."""
        w = self.weight()
        wave = (1.0 - w) * self.src.waveform + w * self.dst.waveform
        lo, hi = self.ranges()
        return Shape(wave, np.mod(self.src.phases + w * self.delta, 1.0), lo, hi,
                     self.period())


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
        self.gaits, self.cycles = gaits, cycles
        self.networks = {name: gaits[name].network() for name in cycles}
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
        self.resets = 0
        self.skipped_periods = 0
        self.z = None
        self._fz = None     # (network, state bytes, rhs): the last vector field evaluated
        self._norm = None   # (shape, mid, half): the steady normalisation of output()
        self._steer_at = None  # (transition, progress, theta, gain, reference) at the state
        self.start(gait)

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
        if name == STAND:
            self.z = self._stand_state()
            self.theta = phase
            return
        self.network = self.networks[name]
        self.shape = self.shapes[name]
        self.z = self.cycles[name].state_at(phase).copy()
        self.theta = phase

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
        if name == STAND:
            dst = stand_shape(self.equilibrium, src)
        else:
            dst = self.shapes[name]
            self.network = self.networks[name]
            if self.gait == STAND and self.transition is None:
                src = Shape(src.waveform, dst.phases.copy(), src.lo, src.hi, src.period)
        self.transition = Transition(src, dst, theta, self.transition_strides,
                                     self.hold_strides, self.gain)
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
            strides = self._advance_transition(strides)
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
        with np.errstate(over='ignore', invalid='ignore'):
            self._rk4(self.network.rhs, tau)
        self._guard()

    def run(self, dt, n):
        """``n`` times ``advance(dt)``, each followed by ``output()``: for the node's
        lookahead. Returns ``Samples``: the outputs (value, rate), each (n, dim, legs), the
        reference phase (strides) after each step (n,), and what ``resume`` needs: for a
        steady gait the states and fields at the samples, otherwise ``save()`` after each
        step.

        A steady gait is integrated with steps of up to ``h_max`` over the whole span and
        sampled by cubic Hermite interpolation between the steps (from the states and the
        field at both ends; error O(h^4), below the RK4 step's own), the velocities from the
        vector field at the sampled states: so the work hardly depends on the tick rate.
        Switches and the stand go step by step, exactly as ``advance``.
        """
        value = np.empty((n, self.dim, self.legs))
        rate = np.empty((n, self.dim, self.legs))
        theta = np.empty(n)
        if dt > 0.0 and n > 0:
            steady = self._run_steady(dt, n, value, rate, theta)
            if steady is not None:
                return Samples(value, rate, theta, steady, None)
        steps = []
        for i in range(n):
            self.advance(dt)
            value[i], rate[i] = self.output()
            theta[i] = self.theta
            steps.append(self.save())
        return Samples(value, rate, theta, None, steps)

    def resume(self, saved, samples, k):
        """Back to where the generator was after the ``k``-th of ``samples``, which ``run``
        made from the state ``save()`` gave as ``saved`` (counters keep their values)."""
        if k <= 0:
            self.restore(saved)
            return
        if samples.steady is None:
            self.restore(samples.steps[k - 1])
            return
        self.restore(saved)
        states, fields = samples.steady
        self.z = states[k - 1].copy()
        self._fz = (self.network, self.z.tobytes(), fields[k - 1])
        self.theta = samples.theta[k - 1]

    def _run_steady(self, dt, n, value, rate, theta):
        if self.transition is not None or self.gait == STAND:
            return None
        period, net = self.shape.period, self.network
        tau = dt * self.stride_frequency * period
        if tau > self.max_steps * self.h_max:
            return None
        span = n * tau
        m = max(1, math.ceil(span / self.h_max - 1e-9))
        h = span / m
        z0 = self.z
        with np.errstate(over='ignore', invalid='ignore'):
            f0 = self._field(z0)
            out = net.rk4_samples(z0, h, 1, m, f0)
            if out is None:
                return None
            nodes, node_fields = out
            if not np.maximum.reduce(np.abs(nodes), axis=None) <= self.divergence_bound:
                return None  # diverges on the way: step by step, so the guard acts in time
        zs = np.empty((2 * m + 2, z0.size))   # states, then h x fields, at the steps
        zs[0], zs[1:m + 1], zs[m + 1] = z0, nodes, f0
        zs[m + 2:] = node_fields
        zs[m + 1:] *= h
        states = _hermite_weights(n, m) @ zs        # the last row is the last step
        fields = net.rhs_many(states)
        fields[-1] = node_fields[-1]
        self.z = nodes[-1]
        self._fz = (net, self.z.tobytes(), node_fields[-1])
        np.multiply(np.arange(1, n + 1), tau / period, out=theta)
        theta += self.theta
        self.theta = float(theta[-1])
        mid, half = self._normalisation()
        legs, cells = self.legs, self.cells
        np.subtract(states.reshape(n, self.dim, cells)[:, :, :legs], mid, out=value)
        value /= half
        np.multiply(fields.reshape(n, self.dim, cells)[:, :, :legs], self.model_rate(),
                    out=rate)
        rate /= half
        return states, fields

    # -- saving and restoring (the lookahead's rewind) ---------------------------------

    def save(self):
        """Everything that ``advance``, ``switch`` and ``start`` change, for ``restore``."""
        tr = self.transition
        return (self.z.copy(), self.theta, self.gait, self.network, self.shape, tr,
                None if tr is None else (tr.progress, tr.theta), self._fz, self._norm)

    def restore(self, saved):
        (z, self.theta, self.gait, self.network, self.shape, tr, progress, self._fz,
         self._norm) = saved
        self.z = z.copy()
        self.transition = tr
        if tr is not None:
            tr.progress, tr.theta = progress

    def _field(self, z):
        """``network.rhs(z)``, remembered for the last state: the velocities of
        ``output()`` and the next step's k1 are the same evaluation. Keyed by the state's
        bytes, so a state changed in place is evaluated afresh."""
        key = z.tobytes()
        c = self._fz
        if c is not None and c[0] is self.network and c[1] == key:
            return c[2]
        fz = self.network.rhs(z)
        self._fz = (self.network, key, fz)
        return fz

    def _rk4(self, f, tau):
        steps = max(1, math.ceil(tau / self.h_max - 1e-9))
        h = tau / steps
        hh, h6 = 0.5 * h, h / 6.0
        z = self.z
        if f == self.network.rhs:  # the network's own stepper (it also gives the field)
            out = self.network.rk4(z, h, steps, self._field(z), field=True)
            if out is not None:
                self.z, fz = out
                self._fz = (self.network, self.z.tobytes(), fz)
                return
        for i in range(steps):
            k1 = self._field(z) if i == 0 else f(z)
            t = hh * k1
            t += z
            k2 = f(t)
            t = hh * k2
            t += z
            k3 = f(t)
            t = h * k3
            t += z
            k4 = f(t)
            # z + (h / 6) * (k1 + 2 (k2 + k3) + k4), in that order, without temporaries
            acc = k2 + k3
            acc *= 2.0
            acc += k1
            acc += k4
            acc *= h6
            acc += z
            z = acc
        self.z = z

    def _advance_transition(self, strides):
        """Steer for up to ``strides`` strides; returns the strides left after the end."""
        with np.errstate(over='ignore', invalid='ignore'):
            return self._steer(strides)

    def _steer(self, strides):
        tr = self.transition
        left = tr.length - tr.progress
        use = min(strides, left)
        if use * tr.period() > self.max_steps * self.h_max:
            self._finish_transition()  # a stall longer than the switch: land directly
            return strides - use
        rhs = self.network.rhs if self.gait != STAND else None
        steps = max(1, math.ceil(use * tr.period() / self.h_max - 1e-9))
        ds = use / steps
        # every stage's (progress, phase) is known in advance: references all at once
        k = np.arange(steps) * ds
        p0, th0 = tr.progress + k, tr.theta + k
        stage = np.array([0.0, 0.5 * ds, ds])
        ps = p0[:, None] + stage
        refs = tr.references(th0[:, None] + stage, ps).reshape(steps, 3, -1)
        gains = tr.gains(ps).tolist()
        hs = [ds * tr.period(p) for p in p0.tolist()]
        z = self.z
        for i in range(steps):
            g0, gm, g1 = gains[i]
            r0, rm, r1 = refs[i]
            h = hs[i]
            k1 = r0 - z
            k1 *= g0
            if rhs is not None:
                k1 += rhs(z)
            t = z + (0.5 * h) * k1
            k2 = rm - t
            k2 *= gm
            if rhs is not None:
                k2 += rhs(t)
            t = z + (0.5 * h) * k2
            k3 = rm - t
            k3 *= gm
            if rhs is not None:
                k3 += rhs(t)
            t = z + h * k3
            k4 = r1 - t
            k4 *= g1
            if rhs is not None:
                k4 += rhs(t)
            k2 += k3
            k2 *= 2.0
            k2 += k1
            k2 += k4
            k2 *= h / 6.0
            z = z + k2
        tr.progress, tr.theta = float(p0[-1] + ds), float(th0[-1] + ds)
        self._steer_at = (tr, tr.progress, tr.theta, g1, r1)   # for derivative()
        self.z = z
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
        z = self.z
        if not np.maximum.reduce(np.abs(z)) <= self.divergence_bound:  # NaN, inf fail too
            self.resets += 1
            self.transition = None
            self.gait = STAND
            self.z = self._stand_state()
            self.diverged = True

    def take_divergence(self):
        """True once after the state diverged and was reset to the stand."""
        flag = getattr(self, 'diverged', False)
        self.diverged = False
        return flag

    # -- output ----------------------------------------------------------------------

    def derivative(self):
        """dz/dt in units per second of the clock (vector field incl. any steering)."""
        if self.gait == STAND and self.transition is None:
            return np.zeros_like(self.z)
        tr = self.transition
        if tr is None:
            dz = self._field(self.z)
        else:
            at = self._steer_at
            if at is not None and at[0] is tr and at[1] == tr.progress and at[2] == tr.theta:
                gain, ref = at[3], at[4]      # the last stage of the last step
            else:
                gain = tr.gain_at(tr.progress)
                ref = tr.reference(tr.theta, tr.progress).reshape(-1)
            dz = ref - self.z
            dz *= gain
            if self.gait != STAND:
                dz += self.network.rhs(self.z)
        return dz * self.model_rate()

    def ranges(self):
        if self.transition is not None:
            return self.transition.ranges()
        return self.shape.lo, self.shape.hi

    def _normalisation(self):
        """(mid, half), each (dim, 1): the ranges' centre and half-width now."""
        norm = self._norm
        if self.transition is None and norm is not None and norm[0] is self.shape:
            return norm[1], norm[2]
        lo, hi = self.ranges()
        mid = 0.5 * (hi + lo)[:, None]
        half = np.maximum(0.5 * (hi - lo), 1e-12)[:, None]
        if self.transition is None:
            self._norm = (self.shape, mid, half)
        return mid, half

    def output(self):
        """Normalised signals of the leg cells: (value, rate), each (dim, legs); value in
        [-1, 1] over the active gait's cycle, rate in 1/s."""
        mid, half = self._normalisation()
        legs = self.legs
        u = self.z.reshape(self.dim, self.cells)[:, :legs]
        du = self.derivative().reshape(self.dim, self.cells)[:, :legs]
        return (u - mid) / half, du / half
