"""Work a callback leaves for after the next tick: log lines, status messages, parameter
events.

A service or parameter callback runs between two ticks; at 1 kHz whatever it does delays
the next one, and a log line through rclpy costs a few hundred microseconds (it inspects
the caller's frames and publishes on ``/rosout``), a parameter event as much. So a callback
does only what changes the engine and queues the rest here; the timer callback runs one
queued item right after it has published (the point with the most time before the next
tick). While the node does not tick, items run at once.

Log lines go through one method per severity (``info``, ``warning``, ``error``): rclpy keys
a logging call site to one severity.

The first log line of a process costs 10-30 ms: rclpy finds the caller's source file through
``inspect``, whose first lookup maps every loaded module to its file. ``warm_logging`` does
that lookup in a background thread, with the interpreter's switch interval at 0.1 ms
meanwhile, so that it runs while the node waits between ticks and a tick waits for the GIL
at most that long.
"""

import collections
import inspect
import sys
import threading

WARM_SWITCH_INTERVAL = 1e-4   # s, while the background warm-up runs


class Deferred:

    def __init__(self, logger):
        self.logger = logger
        self.ticking = False          # True while a tick will come to run the queue
        self.warming = None           # the warm_logging thread: nothing runs before it ends
        self._items = collections.deque()

    def __bool__(self):
        return bool(self._items)

    def __len__(self):
        return len(self._items)

    def call(self, fn, *args):
        if self.ticking:
            self._items.append((fn, args))
        else:
            fn(*args)

    def info(self, text):
        self.call(self._info, text)

    def warning(self, text):
        self.call(self._warning, text)

    def error(self, text):
        self.call(self._error, text)

    def run_one(self):
        """Run the oldest item (the timer callback, after publishing), once the logging is
        warm."""
        if self._items and (self.warming is None or not self.warming.is_alive()):
            fn, args = self._items.popleft()
            fn(*args)

    def run_all(self):
        while self._items:
            fn, args = self._items.popleft()
            fn(*args)

    def _info(self, text):
        self.logger.info(text)

    def _warning(self, text):
        self.logger.warning(text)

    def _error(self, text):
        self.logger.error(text)


_WARMING = threading.Lock()     # one warm-up at a time in a process (several nodes)


def warm_logging():
    """Start the background thread of ``inspect``'s first module lookup (see above);
    returns it."""
    def warm():
        with _WARMING:
            if __file__ in inspect.modulesbyfile:
                return                  # done already (another node of this process)
            previous = sys.getswitchinterval()
            sys.setswitchinterval(WARM_SWITCH_INTERVAL)
            try:
                inspect.getmodule(inspect.currentframe(), __file__)
            finally:
                sys.setswitchinterval(previous)
    th = threading.Thread(target=warm, name='cpg-warm-logging', daemon=True)
    th.start()
    return th
