"""``cpg set-gait`` and ``cpg watch``: talking to a running ``cpg_node`` and ``cpg_monitor``
(the rclpy half in ``cpg_ros.ros.cli_ros``, imported only by these subcommands)."""

from cpg_ros.cli.args import CliError, positive


def ros_module(module='cli_ros'):
    """The rclpy half of the command (``cpg_ros.ros.<module>``), imported only when a
    subcommand needs it."""
    import importlib
    try:
        return importlib.import_module(f'cpg_ros.ros.{module}')
    except ImportError as exc:
        raise CliError(f'this subcommand needs rclpy (ROS 2 Jazzy): {exc}') from None


def cmd_set_gait(args):
    ros = ros_module()
    ok, _ = ros.set_gait(args.gait, node=args.node, timeout=args.timeout, namespace=args.ns)
    return 0 if ok else 1


def cmd_watch(args):
    return ros_module().watch(node=args.node, monitor=args.monitor, interval=args.interval,
                              count=args.count, namespace=args.ns)


def _add_node_names(p):
    p.add_argument('--node', default='cpg_node',
                   help='the node: relative names are under --ns (default cpg_node)')
    p.add_argument('--ns', default=None,
                   help='namespace of relative names (default: $ROS_NAMESPACE, else /)')


def setup_set_gait(p):
    p.add_argument('gait', help='gait name (the node offers one service per gait, and stand)')
    _add_node_names(p)
    p.add_argument('--timeout', type=positive, default=5.0,
                   help='seconds to wait for the service (default 5)')


def setup_watch(p):
    _add_node_names(p)
    p.add_argument('--monitor', default='cpg_monitor',
                   help='the monitor (default cpg_monitor, under --ns)')
    p.add_argument('--interval', type=positive, default=1.0,
                   help='seconds between lines (default 1)')
    p.add_argument('--count', type=int, default=0, help='lines to print (default: until ^C)')
