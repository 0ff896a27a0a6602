"""How both nodes are spun, and their ``main()``.

With the Jazzy wheels, rclpy's ``EventsExecutor`` runs a 1 kHz timer at about a fifth of the
CPU of the ``SingleThreadedExecutor``, but its ``spin()`` fires no timer and ignores SIGTERM;
``spin_once(timeout_sec=...)`` in a loop works. So the nodes spin with ``spin`` here.

SIGINT and SIGTERM stop the nodes between callbacks, never inside one. With rclpy's own
handlers the signal shuts the context down and raises ``KeyboardInterrupt`` wherever Python
happens to be: inside a timer callback (cpg_sim spends its time stepping the physics in one)
that is a logged "Exception in 'timers' callback" or a publish on a dead context. So
``run_node`` installs ``StopRequest`` instead: the signal sets a flag that the spin loop
reads after each ``spin_once``; a second signal, or one before spinning starts (a node
still being made), raises ``KeyboardInterrupt`` as before.
"""

import signal
import sys

import rclpy
from rclpy.exceptions import InvalidParameterTypeException, InvalidParameterValueException
from rclpy.executors import ExternalShutdownException
from rclpy.signals import SignalHandlerOptions

from cpg_ros.errors import CpgError

CONFIG_EXIT = 2   # exit status of a node refusing its configuration (as a CLI usage error)


class StopRequest:
    """SIGINT and SIGTERM as a request to stop spinning (see the module's docstring)."""

    SIGNALS = (signal.SIGINT, signal.SIGTERM)

    def __init__(self):
        self.spinning = False
        self.requested = False
        self._previous = {}

    def __enter__(self):
        for sig in self.SIGNALS:
            self._previous[sig] = signal.signal(sig, self._handle)
        return self

    def __exit__(self, *exc):
        for sig, handler in self._previous.items():
            signal.signal(sig, handler)
        return False

    def _handle(self, signum, frame):
        if self.requested or not self.spinning:
            raise KeyboardInterrupt
        self.requested = True


def spin(node, timeout_sec=0.1, stop=None):
    """Spin ``node`` until rclpy shuts down (``rclpy.shutdown``, or SIGINT and SIGTERM
    through rclpy's handlers) or ``stop`` (a ``StopRequest``) is requested."""
    from rclpy.experimental import EventsExecutor
    executor = EventsExecutor()
    executor.add_node(node)
    try:
        if stop is not None:
            stop.spinning = True
        while rclpy.ok() and not (stop is not None and stop.requested):
            executor.spin_once(timeout_sec=timeout_sec)
    except Exception:  # noqa: BLE001
        if rclpy.ok():
            raise
        # shutting down (SIGINT, SIGTERM): a callback that was running may fail to publish
        # on the context the signal handler just shut down; that is the normal way out
    finally:
        executor.remove_node(node)
        executor.shutdown()


def run_node(factory, prog, args=None):
    """The ``main()`` of both nodes, after Jazzy's ``demo_nodes_py``: ``rclpy.init``, make
    the node, spin until SIGINT, SIGTERM or shutdown, ``destroy_node``, ``try_shutdown``.
    Exit status 0 on a clean stop; a configuration the node refuses (the package's
    ``CpgError``, or a parameter override outside its declared range or type) is one line
    ``<prog>: error: ...`` on stderr and exit status ``CONFIG_EXIT``."""
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    node = None
    code = 0
    with StopRequest() as stop:
        try:
            node = factory()
            spin(node, stop=stop)
        except (KeyboardInterrupt, ExternalShutdownException):
            pass
        except (CpgError, InvalidParameterValueException,
                InvalidParameterTypeException) as exc:
            text = str(exc).strip()
            first = text.splitlines()[0] if text else type(exc).__name__
            print(f'{prog}: error: {first}', file=sys.stderr)
            code = CONFIG_EXIT
        finally:
            if node is not None:
                node.destroy_node()
            rclpy.try_shutdown()
    return code
