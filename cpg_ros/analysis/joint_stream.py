"""The input side of ``cpg_monitor``, without ROS: checking a stream of joint-state samples
and feeding the rhythm joints to a ``PhaseTracker``.

A sample is what a ``sensor_msgs/JointState`` carries (names, positions, the lengths of its
velocities and efforts, the header stamp) and the time it arrived. ``JointStream.add``
validates it in O(joints), maps the rhythm joints (the names ending in ``suffix``) to the
established legs, and stores the sample by its stamp. What it skips, and what it handles,
it counts by reason (``REASONS``):

* skipped: length mismatches, NaN/inf or |value| > ``MAX_ABS``, no rhythm joints, duplicate
  names, another set of legs, a stamp older than the newest sample or repeating it;
* handled: joints in another order (matched by name), bursts (messages arriving much closer
  together than their stamps: nothing to do, samples are timed by their stamps), a clock
  that went back and stayed there (``BACKWARDS_RESET`` messages: the estimate restarts);
  a different set of legs for ``LAYOUT_RESET`` messages in a row becomes the new layout.
"""

import math
from collections import Counter

import numpy as np

from cpg_ros.analysis.phase_tracking import PhaseTracker

REASONS = ('length_mismatch', 'non_finite', 'unusable', 'missing_joints', 'duplicate_names',
           'layout_changed', 'time_backwards', 'duplicate_stamp', 'reordered', 'burst',
           'time_reset')
HANDLED = ('reordered', 'burst', 'time_reset')
BACKWARDS_RESET = 10      # consecutive, increasing, older stamps: the clock was reset
LAYOUT_RESET = 50         # consecutive messages of one new layout: the publisher changed
BURST_RUN = 10            # messages in a row arriving < 1/4 of their stamp spacing apart
MAX_ABS = 1e6             # |position| above this is treated as garbage (rad)
STALE_S = 2.0             # no accepted input for max(this, 2 strides) of arrival time: stale


def _ignore(key, text):
    pass


class JointStream:
    """Validated samples of the rhythm joints of one stream, in a ``PhaseTracker``.

    ``warn(key, text)`` is told of every skipped or handled message (``text`` a string or a
    function making it, so that a flood of bad input stays cheap); ``on_layout(legs)`` of
    every new set of legs (their names: the rhythm joint names without the suffix).
    """

    def __init__(self, suffix, window_strides=3.0, consistency=0.025, warn=None,
                 on_layout=None):
        if not suffix:
            raise ValueError('the rhythm joint suffix must not be empty')
        self.suffix = suffix
        self.window_strides = float(window_strides)
        self.consistency = float(consistency)
        self.warn = warn or _ignore
        self.on_layout = on_layout
        self.counts = Counter()
        self.received = 0
        self.accepted = 0
        self.resets = 0           # layout changes taken
        self.legs = None          # leg names (rhythm joint names minus the suffix)
        self.joint_names = None   # rhythm joint names in leg order
        self.tracker = None
        self.first_arrival = None   # arrival of the first sample since the layout or reset
        self.last_accepted = None   # arrival of the newest accepted sample
        self.restarted = True       # no estimate since the start or the last reset
        self._cache_key = self._cache_idx = None   # names of the last accepted message
        self._candidate, self._candidate_n = None, 0   # a new layout seen repeatedly
        self._back_n, self._back_last = 0, None
        self._burst_run = 0
        self._last_arrival = None
        self._now = None          # arrival time of the sample being added

    def set_window(self, window_strides, consistency):
        self.window_strides, self.consistency = float(window_strides), float(consistency)
        if self.tracker is not None:
            self.tracker.window_strides = self.window_strides
            self.tracker.consistency = self.consistency

    def stale(self, now):
        """No accepted sample for max(``STALE_S``, 2 strides) of arrival time before
        ``now`` (or none at all)."""
        if self.last_accepted is None:
            return True
        period = self.tracker.period if self.tracker and self.tracker.period else 0.0
        return now - self.last_accepted > max(STALE_S, 2.0 * period)

    # -- one sample ------------------------------------------------------------------

    def add(self, names, positions, n_velocity, n_effort, stamp, arrival):
        """Check one sample and store its rhythm joints; True if it was accepted. Never
        raises on content: anything unusable is counted as ``unusable``."""
        self.received += 1
        try:
            return self._add(names, positions, n_velocity, n_effort, stamp, arrival)
        except Exception as exc:  # noqa: BLE001 - a malformed message must never kill us
            self._skip('unusable', f'unusable message ({type(exc).__name__}: {exc})')
            return False

    def _skip(self, reason, detail):
        self.counts[reason] += 1
        self.warn(reason, lambda: f'skipped a message: '
                  f'{detail() if callable(detail) else detail} (more are counted in '
                  '/diagnostics)')

    def _add(self, names, pos, n_velocity, n_effort, t, now):
        self._now = now
        n = len(names)
        if len(pos) != n or n_velocity not in (0, n) or n_effort not in (0, n):
            self._skip('length_mismatch', lambda: f'{n} names, {len(pos)} positions, '
                       f'{n_velocity} velocities, {n_effort} efforts')
            return False
        if n and not np.all(np.isfinite(np.asarray(pos, dtype=float))):
            self._skip('non_finite', 'a non-finite joint position')
            return False
        key = tuple(names)
        idx = self._cache_idx if key == self._cache_key else self._map_layout(key)
        if idx is None:
            return False
        values = np.fromiter((pos[i] for i in idx), dtype=float, count=len(idx))
        if np.any(np.abs(values) > MAX_ABS):
            self._skip('non_finite', lambda: f'rhythm joint value beyond {MAX_ABS:g} in '
                       f'{values}')
            return False
        t = float(t)
        if not math.isfinite(t):
            self._skip('non_finite', f'stamp {t!r}')
            return False
        last = self.tracker.last_t
        if last is not None and t <= last and not self._clock_went_back(t, last, now):
            return False
        self._watch_bursts(t, last, now)
        if not self.tracker.add(t, values):
            return False
        self.accepted += 1
        self.last_accepted = now
        self._cache_key, self._cache_idx = key, idx
        return True

    def _clock_went_back(self, t, last, now):
        """A stamp at or before the newest sample's: skipped (False), unless a run of them
        says the clock was reset (True: the estimate starts afresh)."""
        if t == last:
            self._skip('duplicate_stamp', lambda: f'stamp {t:.9f} repeats the previous one')
            return False
        if self._back_last is not None and t > self._back_last:
            self._back_n += 1
        else:
            self._back_n = 1
        self._back_last = t
        if self._back_n < BACKWARDS_RESET:
            self._skip('time_backwards', lambda: f'stamp {t:.9f} is {last - t:.6f} s '
                       'before the newest sample')
            return False
        self.counts['time_reset'] += 1
        self.warn('time_reset', f'stamps went back {last - t:.3f} s and stayed: starting the '
                  'estimate afresh')
        self.tracker.reset()
        self.restarted = True
        self.first_arrival = now
        self._back_n, self._back_last = 0, None
        return True

    def _watch_bursts(self, t, last, now):
        if t > (last if last is not None else -math.inf):
            self._back_n, self._back_last = 0, None
        if self._last_arrival is not None and last is not None:
            if now - self._last_arrival < 0.25 * (t - last):
                self._burst_run += 1
                if self._burst_run == BURST_RUN:
                    self.counts['burst'] += 1
                    self.warn('burst', 'messages arrive in bursts (handled: samples are '
                              'timed by their stamps)')
            else:
                self._burst_run = 0
        self._last_arrival = now

    # -- the legs --------------------------------------------------------------------

    def _set_layout(self, rhythm, names):
        self.joint_names = [names[i] for i in rhythm]
        self.legs = [nm[:-len(self.suffix)] or nm for nm in self.joint_names]
        self.tracker = PhaseTracker(len(self.legs), self.window_strides, self.consistency)
        self.restarted = True
        self.first_arrival = self._now
        if self.on_layout is not None:
            self.on_layout(list(self.legs))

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
            self._set_layout(rhythm, key)
            return rhythm
        where = {key[i]: i for i in rhythm}
        if set(where) == set(self.joint_names):
            idx = [where[nm] for nm in self.joint_names]
            if idx != rhythm:
                self.counts['reordered'] += 1
                self.warn('reordered', 'joints came in another order (handled: matched by '
                          'name)')
            self._candidate, self._candidate_n = None, 0
            return idx
        missing = [nm for nm in self.joint_names if nm not in where]
        new = tuple(key[i] for i in rhythm)
        if new == self._candidate:
            self._candidate_n += 1
        else:
            self._candidate, self._candidate_n = new, 1
        if self._candidate_n >= LAYOUT_RESET and len(rhythm) >= 2 and len(rhythm) % 2 == 0:
            self.warn('layout', f'the stream now carries legs {", ".join(new)}: starting '
                      'afresh')
            self.resets += 1
            self._candidate, self._candidate_n = None, 0
            self._back_n, self._back_last = 0, None
            self._set_layout(rhythm, key)
            return rhythm
        if missing:
            self._skip('missing_joints', lambda: f'missing rhythm joints {", ".join(missing)}')
        else:
            self._skip('layout_changed', lambda: f'unexpected rhythm joints {", ".join(new)}')
        return None
