"""How both nodes are spun, and their ``main()``.

With the Jazzy wheels, rclpy's ``EventsExecutor`` runs a 1 kHz timer at about a fifth of the
CPU of the ``SingleThreadedExecutor``, but its ``spin()`` fires no timer and ignores SIGTERM;
``spin_once(timeout_sec=...)`` in a loop works. So the nodes spin with ``spin`` here.
"""

import sys

import rclpy
from rclpy.exceptions import InvalidParameterTypeException, InvalidParameterValueException
from rclpy.executors import ExternalShutdownException

from cpg_ros.errors import CpgError

CONFIG_EXIT = 2   # exit status of a node refusing its configuration (as a CLI usage error)


def spin(node, timeout_sec=0.1):
    """Spin ``node`` until rclpy shuts down (SIGINT, SIGTERM or ``rclpy.shutdown``)."""
    from rclpy.experimental import EventsExecutor
    executor = EventsExecutor()
    executor.add_node(node)
    try:
        while rclpy.ok():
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
    rclpy.init(args=args)
    node = None
    code = 0
    try:
        node = factory()
        spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except (CpgError, InvalidParameterValueException, InvalidParameterTypeException) as exc:
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        print(f'{prog}: error: {first}', file=sys.stderr)
        code = CONFIG_EXIT
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return code
