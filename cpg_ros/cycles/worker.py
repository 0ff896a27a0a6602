"""A background process for a node's long computations (limit cycles, designs).

The node's process must not compute for long between its ticks, and a thread would hold the
GIL through most of such Python-heavy work (numpy and scipy release it only in their bigger
loops), delaying ticks by up to the interpreter's switch interval each time. So the work
goes to a child process: ``Worker`` starts ``python -c`` on ``serve()`` (not
``multiprocessing``, whose children import the parent's ``__main__``, here the ROS node and
rclpy), with this package's directory first on ``sys.path`` (the same ``cpg_ros`` as the
parent, whatever the working directory) and the parent's environment (so the ROS wheels'
start-up hook, which re-executes Python with ``LD_LIBRARY_PATH`` set, has already run and
does nothing). The child lowers its own priority (``nice`` 10). Jobs go one at a time, in
the order of the parent's queue, which ``prioritize`` can change while one runs; requests
and answers are pickles over a pipe, read by a thread of the parent that puts each answer
in a queue and calls ``notify``. ``close`` ends the child, even in the middle of a job.
"""

import collections
import importlib
import os
import pickle
import sys
import threading
import traceback
import weakref

BOOT = ('import sys; sys.path[0] = sys.argv[1]; '
        'from cpg_ros.cycles.worker import serve; serve()')


def _package_parent():
    import cpg_ros
    return os.path.dirname(os.path.dirname(os.path.abspath(cpg_ros.__file__)))


def _end(proc):
    """Stop the child now (it may be in the middle of a long job)."""
    import subprocess
    if proc.poll() is None:
        try:
            proc.stdin.close()
        except OSError:
            pass
        proc.terminate()
        try:
            proc.wait(2.0)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


class Worker:
    """One child process running ``module:function`` calls, one at a time.

    ``submit(key, target, *args)`` queues a call; answers come from ``results()`` as
    (key, True, value) or (key, False, 'why'); ``notify()`` (if given) is called from the
    reader thread after each answer. The child starts at the first ``submit``."""

    def __init__(self, notify=None, nice=10):
        self.notify, self.nice = notify, int(nice)
        self._queue = collections.OrderedDict()     # key -> (target, args), not yet sent
        self._answers = collections.deque()
        self._lock = threading.Lock()
        self._busy = None                           # the key the child works on
        self._proc = self._reader = None
        self._finalizer = None
        self.closed = False

    # -- the parent's side -----------------------------------------------------------

    def submit(self, key, target, *args):
        with self._lock:
            if self.closed:
                raise RuntimeError('worker closed')
            self._queue[key] = (target, args)
            self._ensure_started()
            self._send_next()

    def prioritize(self, key):
        """Run ``key`` next (after the job running now)."""
        with self._lock:
            if key in self._queue:
                self._queue.move_to_end(key, last=False)

    @property
    def busy(self):
        return self._busy

    def pending(self):
        """Keys not answered yet (the one running first)."""
        with self._lock:
            return ([self._busy] if self._busy is not None else []) + list(self._queue)

    def results(self):
        """The answers that arrived since the last call."""
        out = []
        while self._answers:
            out.append(self._answers.popleft())
        return out

    def close(self):
        with self._lock:
            self.closed = True
            self._queue.clear()
        if self._proc is not None:
            _end(self._proc)
        if self._finalizer is not None:
            self._finalizer.detach()

    def _ensure_started(self):
        if self._proc is not None:
            return
        import subprocess    # here: a node whose cycles are all cached starts no process
        self._proc = subprocess.Popen(
            [sys.executable, '-c', BOOT, _package_parent(), str(self.nice)],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, env=dict(os.environ),
            close_fds=True)
        self._finalizer = weakref.finalize(self, _end, self._proc)
        self._reader = threading.Thread(target=self._read, name='cpg-worker-reader',
                                        daemon=True)
        self._reader.start()

    def _send_next(self):   # with the lock held
        if self._busy is not None or not self._queue or self.closed:
            return
        key, (target, args) = self._queue.popitem(last=False)
        self._busy = key
        try:
            pickle.dump((key, target, args), self._proc.stdin,
                        protocol=pickle.HIGHEST_PROTOCOL)
            self._proc.stdin.flush()
        except (OSError, ValueError):
            self._busy = None
            self._answers.append((key, False, 'the worker process exited'))

    def _read(self):
        out = self._proc.stdout
        while True:
            try:
                key, ok, value = pickle.load(out)
            except Exception:  # noqa: BLE001 - EOF or a broken pipe: the child is gone
                break
            with self._lock:
                self._busy = None
                self._answers.append((key, ok, value))
                self._send_next()
            if self.notify is not None:
                self.notify()
        with self._lock:
            lost = ([self._busy] if self._busy is not None else []) + list(self._queue)
            self._busy = None
            self._queue.clear()
            if not self.closed:
                for key in lost:
                    self._answers.append((key, False, 'the worker process exited'))
        if lost and self.notify is not None and not self.closed:
            self.notify()


# -- the child's side ------------------------------------------------------------------

def resolve(target):
    module, _, name = target.partition(':')
    return getattr(importlib.import_module(module), name)


def serve():
    """The child: answer pickled (key, 'module:function', args) requests from stdin on a
    private copy of stdout (stdout itself goes to stderr, so that a print cannot corrupt the
    answers), until stdin closes."""
    try:
        os.nice(int(sys.argv[2]) if len(sys.argv) > 2 else 10)
    except (OSError, ValueError):
        pass
    answers = os.fdopen(os.dup(1), 'wb')
    os.dup2(2, 1)
    requests = sys.stdin.buffer
    while True:
        try:
            key, target, args = pickle.load(requests)
        except EOFError:
            break
        try:
            reply = (key, True, resolve(target)(*args))
        except Exception as exc:  # noqa: BLE001 - every failure is an answer
            text = str(exc).strip().splitlines()
            reply = (key, False, text[0] if text else type(exc).__name__)
            if not isinstance(exc, getattr(sys.modules.get('cpg_ros.errors'), 'CpgError',
                                           ())) and not _expected(exc):
                traceback.print_exc()
        pickle.dump(reply, answers, protocol=pickle.HIGHEST_PROTOCOL)
        answers.flush()


def _expected(exc):
    """The failures a job may end with (no traceback for them)."""
    names = {c.__name__ for c in type(exc).__mro__}
    return bool(names & {'NoLimitCycle', 'DesignError'})
