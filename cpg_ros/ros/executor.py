"""How the nodes are spun.

With the Jazzy wheels, rclpy's ``EventsExecutor`` runs a 1 kHz timer at about a fifth of the
CPU of the ``SingleThreadedExecutor``, but its ``spin()`` fires no timer and ignores SIGTERM;
``spin_once(timeout_sec=...)`` in a loop works. So the nodes' ``main()`` spin with this.
"""

import rclpy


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
