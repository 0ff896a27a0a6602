"""The monitor without ROS: samples in, and at each tick the estimate and the gait's name.

``cpg_monitor`` (live, ticks on a timer, arrival times on the steady clock) and
``cpg analyze-bag`` (offline, ticks and arrival times on the header stamps) run this same
code: ``JointStream`` checks the input and keeps a ``PhaseTracker``; at a tick
``GaitMonitor.step`` estimates and names the gait with a ``GaitRecognizer``:

* stale input (nothing accepted for max(2 s, 2 strides)): ``unknown``;
* every leg swinging less than ``stand_amplitude`` over the newest stride: ``stand``;
* no estimate: ``unknown``, except at the start or after a reset while the rhythm may still
  show (``STARTUP_S``);
* else the recognizer's name, kept while a named gait stays within 1.2 x the tolerance
  (hysteresis).
"""

import math
from dataclasses import dataclass
from typing import Optional

import numpy as np

from cpg_ros.analysis.gait_recognition import STAND, UNKNOWN, GaitRecognizer
from cpg_ros.analysis.joint_stream import JointStream
from cpg_ros.analysis.phase_tracking import TrackEstimate

STARTUP_S = 20.0          # longest stride (0.05 Hz) before 'unknown' is said without rhythm
HYSTERESIS = 1.2          # a named gait is kept while within this x the tolerance


@dataclass
class Tick:
    """What one tick decided."""

    t: float                          # the tick's time (the ``now`` it was given)
    gait: Optional[str]               # the gait's name after the tick (None: not yet named)
    changed: bool                     # the name changed at this tick (publish it)
    estimate: Optional[TrackEstimate]  # the estimate (None when stale)
    recognition: object = None        # the recognizer's answer behind the name, if any
    published: bool = False           # phases and frequency are valid and go out


class GaitMonitor:
    """Input checking, estimate and naming of one JointState stream.

    ``suffix``: the rhythm joint of each leg; ``library``: a ``GaitLibrary`` whose gait names
    the recognizer reports; ``warn(key, text)`` and ``on_layout(legs)`` as for
    ``JointStream`` (``on_layout`` after the recognizer for the new legs is made).
    """

    def __init__(self, suffix, window_strides=3.0, tolerance=0.05, stand_amplitude=0.01,
                 library=None, warn=None, on_layout=None):
        self.window_strides = float(window_strides)
        self.tolerance = float(tolerance)
        self.stand_amplitude = float(stand_amplitude)
        self.library = library
        self.on_layout = on_layout
        self.recognizer = None
        self.gait = None
        self.last_estimate = self.last_recognition = None
        self.stream = JointStream(suffix, self.window_strides, 0.5 * self.tolerance,
                                  warn=warn, on_layout=self._layout)

    def configure(self, window_strides=None, tolerance=None, stand_amplitude=None):
        """Change settings while running (the node's parameters)."""
        if window_strides is not None:
            self.window_strides = float(window_strides)
        if stand_amplitude is not None:
            self.stand_amplitude = float(stand_amplitude)
        if tolerance is not None:
            self.tolerance = float(tolerance)
            if self.recognizer is not None:
                self.recognizer.tolerance = self.tolerance
        self.stream.set_window(self.window_strides, 0.5 * self.tolerance)

    def _layout(self, legs):
        n = len(legs)
        self.recognizer = (GaitRecognizer(n, self.tolerance, self.library)
                           if n >= 2 and n % 2 == 0 else None)
        self.last_estimate = self.last_recognition = None
        self.gait = None
        if self.on_layout is not None:
            self.on_layout(legs)

    @property
    def legs(self):
        return self.stream.legs

    def add(self, names, positions, n_velocity, n_effort, stamp, arrival):
        """One sample (``JointStream.add``); True if accepted."""
        return self.stream.add(names, positions, n_velocity, n_effort, stamp, arrival)

    def _name(self, t, name, est, published=False):
        changed = name != self.gait
        self.gait = name
        return Tick(t, name, changed, est, self.last_recognition, published)

    def step(self, now):
        """One tick at time ``now`` (the clock of the arrival times): ``None`` before any
        legs, else a ``Tick``."""
        stream = self.stream
        if stream.tracker is None:
            return None
        if stream.stale(now):
            self.last_estimate = None
            if self.gait is not None:
                return self._name(now, UNKNOWN, None)
            return Tick(now, None, False, None)
        est = stream.tracker.estimate()
        self.last_estimate = est
        if est.samples >= 4 and np.all(est.swings < self.stand_amplitude):
            self.last_recognition = self.recognizer.recognize(
                est.phases, est.swings, self.stand_amplitude) if self.recognizer else None
            stream.restarted = False
            return self._name(now, STAND, est)
        if not est.ok:
            # at start and after a reset, give the rhythm time to show before 'unknown'
            waited = now - (stream.first_arrival or now)
            if est.reason != 'waiting for samples' and (not stream.restarted
                                                        or waited > STARTUP_S):
                self.last_recognition = None
                return self._name(now, UNKNOWN, est)
            return Tick(now, self.gait, False, est, self.last_recognition)
        stream.restarted = False
        if not (np.all(np.isfinite(est.phases)) and math.isfinite(est.frequency)):
            return Tick(now, self.gait, False, est, self.last_recognition)
        if self.recognizer is None:
            return self._name(now, UNKNOWN, est, published=True)
        rec = self.recognizer.recognize(est.phases, est.swings, self.stand_amplitude)
        self.last_recognition = rec
        if (rec.name == UNKNOWN and self.gait not in (None, UNKNOWN, STAND)
                and rec.nearest == self.gait
                and rec.nearest_distance <= HYSTERESIS * self.tolerance):
            return Tick(now, self.gait, False, est, rec, published=True)
        return self._name(now, rec.name, est, published=True)
