"""Test isolation: every run gets its own random ROS domain, on loopback only."""

import os
import random

import pytest

os.environ.setdefault('ROS_DOMAIN_ID', str(random.SystemRandom().randint(1, 100)))
os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')


@pytest.fixture(scope='module')
def ros():
    """rclpy initialised for one test module (ROS tests name it in ``pytestmark``)."""
    import rclpy
    rclpy.init()
    yield
    rclpy.try_shutdown()
