"""A value moving from one end to another over a given length: the ramps and blends.

Nothing the engine publishes jumps when a parameter changes: a setpoint's amplitude, the
stride frequency, a commanded velocity, a gait's shaping numbers and the leg phases' maps
all move to their new values over a length counted in the caller's unit (strides or
seconds), linearly or by a smoothstep (zero slope at both ends). ``Ramp`` is one such value;
its batch methods take an array of progresses, one per sample.
"""

import numpy as np

# a progress this near the end (relative to the length) is at the end: one added up in
# steps that make the length exactly may fall short by a rounding error
END = 1.0 - 1e-12


def smoothstep(s):
    """3 s^2 - 2 s^3 on [0, 1], 0 below, 1 above; for a number or an array."""
    if isinstance(s, np.ndarray):
        s = np.clip(s, 0.0, 1.0)
    else:
        s = min(max(s, 0.0), 1.0)
    return s * s * (3.0 - 2.0 * s)


def smoothstep_slope(s):
    """d smoothstep / ds: 6 s (1 - s) inside [0, 1], 0 outside; for an array."""
    s = np.asarray(s, dtype=float)
    return np.where((s > 0.0) & (s < 1.0), 6.0 * s * (1.0 - s), 0.0)


def _copied(x):
    return x.copy() if isinstance(x, np.ndarray) else x


class Ramp:
    """A value moving from ``start`` to ``end`` (numbers or arrays of one shape) over
    ``length`` (> 0, in the caller's unit), linearly or, with ``smooth``, by a smoothstep;
    ``progress`` (0 .. ``length``) is how far along it is. Ends of other kinds (None, a
    tuple) can be kept too: ``weight_at`` then serves the caller's own blend."""

    __slots__ = ('start', 'end', 'length', 'progress', 'smooth')

    def __init__(self, start, end, length, smooth=False, progress=0.0):
        self.start, self.end = start, end
        self.length, self.smooth = float(length), bool(smooth)
        self.progress = float(progress)

    @classmethod
    def held(cls, value, length=1.0, smooth=False):
        """A ramp at its end: ``value`` now and on."""
        return cls(value, value, length, smooth, progress=length)

    def weight_at(self, progress):
        """How far the value has moved from ``start`` (0) to ``end`` (1) at ``progress``
        (a number or an array)."""
        s = progress / self.length
        if self.smooth:
            return smoothstep(s)
        if isinstance(s, np.ndarray):
            return np.minimum(np.maximum(s, 0.0), 1.0)
        return min(max(s, 0.0), 1.0)

    def value_at(self, progress):
        """The value at ``progress``: for an array of progresses (n,), the values (n,) +
        the ends' shape."""
        w = self.weight_at(progress)
        if isinstance(w, np.ndarray) and isinstance(self.start, np.ndarray):
            w = w.reshape(w.shape + (1,) * self.start.ndim)
        return (1.0 - w) * self.start + w * self.end

    def rate_at(self, progress):
        """d value / d progress at ``progress`` (a number or an array): 0 before the start
        and from the end on."""
        s = progress / self.length
        if self.smooth:
            d = smoothstep_slope(s)
        elif isinstance(s, np.ndarray):
            d = ((s >= 0.0) & (s < END)).astype(float)
        else:
            d = 1.0 if 0.0 <= s < END else 0.0
        if isinstance(d, np.ndarray) and isinstance(self.start, np.ndarray):
            d = d.reshape(d.shape + (1,) * self.start.ndim)
        return d * ((self.end - self.start) / self.length)

    @property
    def weight(self):
        return self.weight_at(self.progress)

    @property
    def value(self):
        return self.value_at(self.progress)

    @property
    def done(self):
        return self.progress >= self.length

    @property
    def remaining(self):
        """What is left of the length (0 when done)."""
        return max(self.length - self.progress, 0.0)

    def advance(self, by):
        """Move on by ``by`` (the caller's unit); the progress stops at the end."""
        self.move_to(self.progress + float(by))

    def move_to(self, progress):
        """Put the progress at ``progress``, at most the end (and at the end if that near,
        see ``END``)."""
        p = float(progress)
        self.progress = self.length if p >= END * self.length else p

    def retarget(self, end, length=None, start=None):
        """Move to ``end`` over ``length`` (default: the length as it was) from ``start``
        (default: the present value), starting now."""
        self.start = self.value if start is None else start
        self.end = end
        if length is not None:
            self.length = float(length)
        self.progress = 0.0

    def save(self):
        """The ramp as a plain tuple (arrays copied), for ``restore``."""
        return (_copied(self.start), _copied(self.end), self.length, self.progress,
                self.smooth)

    def restore(self, saved):
        start, end, self.length, self.progress, self.smooth = saved
        self.start, self.end = _copied(start), _copied(end)
