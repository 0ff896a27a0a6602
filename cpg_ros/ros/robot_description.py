"""A robot profile from the robot's URDF, as robot_state_publisher serves it: the
``robot_description`` parameter, or the latched ``robot_description`` topic
(``std_msgs/String``, transient local) in the node's namespace, read once at start.

``cpg_ros.body.urdf_profile`` turns the URDF (and an overlay file: what a URDF cannot know,
the shaping, the stance) into the profile; this is only how the node gets the text."""

import time

import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import String

from cpg_ros.body.robot_profile import ProfileError
from cpg_ros.body.urdf_profile import profile_from_urdf, read_overlay
from cpg_ros.ros.parameters import ConfigError

TOPIC = 'robot_description'
# robot_state_publisher's QoS for robot_description: reliable, transient local, depth 1
LATCHED_DESCRIPTION = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                                 durability=DurabilityPolicy.TRANSIENT_LOCAL)


def read_latched(node, timeout):
    """The latest ``robot_description`` message in ``node``'s namespace, waiting at most
    ``timeout`` seconds (a helper node of the same context spins meanwhile: the node
    itself is still being built); ``ConfigError`` if none comes."""
    helper = rclpy.create_node(f'{node.get_name()}_description_reader',
                               namespace=node.get_namespace(), context=node.context)
    box = []
    sub = helper.create_subscription(String, TOPIC, box.append, LATCHED_DESCRIPTION)
    executor = SingleThreadedExecutor(context=node.context)
    executor.add_node(helper)
    try:
        end = time.monotonic() + timeout
        while not box and time.monotonic() < end:
            executor.spin_once(timeout_sec=0.05)
        topic = sub.topic_name
    finally:
        executor.remove_node(helper)
        executor.shutdown()
        helper.destroy_node()
    if not box:
        raise ConfigError(f'parameter robot=robot_description: no URDF on {topic} within '
                          f'robot_description_timeout={timeout:g} s (is robot_state_publisher '
                          'running in this namespace?)')
    return box[-1].data


def urdf_profile(node, values):
    """The profile of ``robot:=robot_description`` (the ``robot_description`` parameter's
    URDF, else the topic's) or of ``robot:=<file>.urdf``, with ``robot_overlay``."""
    robot = values['robot']
    try:
        if robot.endswith('.urdf'):
            with open(robot, encoding='utf-8') as fh:
                text, source = fh.read(), robot
        elif values['robot_description']:
            text, source = values['robot_description'], 'parameter robot_description'
        else:
            text = read_latched(node, values['robot_description_timeout'])
            source = f'topic {node.get_namespace().rstrip("/")}/{TOPIC}'
        overlay = read_overlay(values['robot_overlay']) if values['robot_overlay'] else None
        return profile_from_urdf(text, overlay, source,
                                 values['robot_overlay'] or 'overlay')
    except OSError as exc:
        raise ConfigError(f'parameter robot={robot!r}: cannot read: '
                          f'{exc.strerror or exc}') from None
    except ProfileError as exc:      # a UrdfError too
        raise ConfigError(f'parameter robot={robot!r}: {exc}') from None
